#pragma once
/// Evaluation of a sweep's points on a pool of std::threads.
///
/// The quantity is a callback (programs/sweep.cc binds studies::EvaluateStabilityQuantity),
/// called once per point with that point's PARAM overrides; calls for different points run
/// concurrently, so it must be thread-safe. Results are stored by point, so the outcome does
/// not depend on the number of threads or the order in which points finish.
///
/// Failures:
///  - The shard's first point is evaluated alone, on the calling thread, before any other.
///    If it throws deck::DeckError, RunSweep rethrows it and evaluates nothing else: a deck
///    that does not read (syntax, missing card, bad value) is a user error of the whole sweep
///    (railfreq-sweep exit code 2), not a per-point failure.
///  - Any exception from a later point — a deck::DeckError too (an override value the deck
///    rejects, e.g. a negative stiffness at one end of a range) — and any exception other
///    than deck::DeckError from the first point, is recorded as that point's status "error"
///    with what() as the message; the sweep continues.
///  - The callback's own statuses ("not_found", "numerical_failure", …) are kept; the value
///    is forced to NaN unless the status is "ok", and an "ok" with a non-finite value or an
///    empty status becomes "error".
#include <chrono>
#include <cstddef>
#include <functional>
#include <limits>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "railfreq/core/phase_timings.h"
#include "railfreq/sweep/parameter_range.h"
#include "railfreq/sweep/sweep_plan.h"

namespace railfreq::sweep {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// What the callback returns for one point (mirrors studies::StabilityQuantityValue).
struct Evaluation {
  double value = kNaN;          ///< in the quantity's unit; NaN unless status == "ok"
  std::string status;           ///< "ok", "not_found", "unstable_at_minimum", "numerical_failure", "error"
  std::string mode;             ///< label of the critical (least-damped) mode, may be empty
  double frequency_hz = kNaN;   ///< its damped frequency (NaN: none)
  std::string message;          ///< detail for non-ok statuses
};

using Evaluator = std::function<Evaluation(const std::map<std::string, std::string>& overrides)>;

struct PointResult {
  std::size_t point = 0;        ///< global index p (sweep_plan.h)
  std::vector<double> values;   ///< parameter values at p, in parameter order
  Evaluation evaluation;
};

/// A sweep's (or one shard's) results, points in ascending p.
struct SweepResults {
  std::string deck;             ///< deck path as given on the command line
  std::string quantity;         ///< studies::StabilityQuantity::Name(), e.g. "critical_speed"
  std::string unit;             ///< "m/s", "1"
  std::vector<ParameterRange> parameters;
  Shard shard;
  std::size_t total_points = 0; ///< P of the whole sweep
  std::vector<PointResult> points;
  /// Wall seconds per phase of the run that writes these results (results.json
  /// `timings_s`, left out when empty; not read back: a merge records its own).
  core::PhaseTimings timings;
};

/// True for the statuses that mean no answer was obtained: "error", "numerical_failure".
bool IsFailureStatus(const std::string& status);
/// True if there is at least one point and every point failed (railfreq-sweep exit code 3).
bool AllPointsFailed(const SweepResults& results);

struct RunOptions {
  int threads = 0;   ///< worker threads; ≤ 0: std::thread::hardware_concurrency() (at least 1)
  /// Called after each point with (points done, points of the shard), never concurrently
  /// (under the runner's lock); may be empty.
  std::function<void(std::size_t done, std::size_t total)> progress;
};

/// Evaluates every point of `plan` (its shard). deck, quantity and unit of the result are
/// left empty for the caller to fill.
/// @throws deck::DeckError from the first point (above); nothing else.
SweepResults RunSweep(const SweepPlan& plan, const Evaluator& evaluate, const RunOptions& options);

/// "sweep: 37/120 points (31 %), elapsed 12 s, eta 26 s" (percent and seconds rounded to
/// integers; "eta ?" before the first point is done).
std::string FormatProgress(std::size_t done, std::size_t total, double elapsed_s);

/// Progress of a sweep on a stream (stderr; never stdout). On a terminal: one line redrawn
/// with '\r', "[#####.....] " then FormatProgress; otherwise a FormatProgress line
/// each time another 10 % of the points is done (and at the end).
class ProgressReporter {
 public:
  ProgressReporter(std::ostream& out, bool terminal);
  /// Reports `done` of `total` points; not thread-safe (RunOptions::progress is serialised).
  void Update(std::size_t done, std::size_t total);
  /// Ends the terminal line (no-op otherwise or if nothing was drawn).
  void Finish();

 private:
  std::ostream& out_;
  bool terminal_;
  std::chrono::steady_clock::time_point start_;
  std::size_t last_decile_ = 0;
  std::size_t last_length_ = 0;
  bool drawn_ = false;
};

/// True if standard error is a terminal (isatty).
bool StderrIsTerminal();

}  // namespace railfreq::sweep
