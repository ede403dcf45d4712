#pragma once
/// Linear critical speed: the lowest speed V at which the damping ratio of a tracked
/// oscillatory mode of M q̈ + C(V) q̇ + K(V) q = 0 falls to a threshold ζ*,
///   ζ_k(V) = −Re λ_k(V) / |λ_k(V)| = ζ*   (ζ* = 0: the linear stability limit, Hopf).
/// Procedure: (1) scan V = v_min, v_min + Δv, …, v_max (last point v_max) and compute the
/// modes at each speed (ComputeModes, kReduced); (2) keep only the oscillatory modes
/// (min_frequency_hz < damped_frequency_hz ≤ max_frequency_hz; real eigenvalues and first-order states are ignored) and give
/// them identities through the scan with MatchModes (MAC, greedy), so a mode keeps its
/// track id through frequency crossings; a mode that finds no match ends its track, a new
/// unmatched mode starts one; (3) each sign change of ζ_k − ζ* of a track between two scan
/// points is bracketed and refined by bisection on ζ_k − ζ* of that tracked mode (identified
/// at each mid-point by MAC against the mode at the lower bracket end) until the bracket is
/// no wider than tolerance_mps; the crossing is the bracket mid-point.
/// The critical speed is the lowest crossing in which a tracked mode's ζ falls to ζ*
/// (kDestabilising); later crossings of any track, including re-stabilisation (ζ back above
/// ζ*), are all listed. A sign change hidden between two scan points (ζ dips below ζ* and
/// recovers within one Δv) is not seen: choose Δv accordingly.
/// Numerical failure of ComputeModes is a returned status with a message, never an
/// exception; exceptions thrown by the builder (user errors) propagate.
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "railfreq/analysis/complex_modes.h"
#include "railfreq/linearize/linear_system.h"

namespace railfreq::analysis {

/// At most this many scan speeds: a 0.1 m/s step over the whole plausible range 0–1000 m/s
/// is 1e4 speeds; 1e5 is ten times the finest scan a study needs, and at ~20 µs per speed of
/// a two-DOF system (~30 ms for a 58-DOF car) the bound keeps the work finite.
constexpr double kMaxCriticalScanPoints = 1e5;
/// The kept scan (every mode's shape at every speed, estimated by CriticalScanBytes) may use
/// at most 1 GB: a quarter of a small 4 GB machine; the 116-speed scan of the 58-DOF
/// Manchester car needs 14 MB.
constexpr double kMaxCriticalScanBytes = 1e9;
/// The bisection tolerance must be at least this fraction of v_max_mps: 1e-9·V is ~4.5e6
/// ulp of V, so the bisection reaches it in a few dozen steps (1e-14 at 120 m/s is below one
/// ulp, 1.4e-14: the bracket never gets there); 1e-9 × 100 m/s = 0.1 µm/s is finer than
/// any study needs.
constexpr double kMinRelativeCriticalTolerance = 1e-9;

struct CriticalSpeedOptions;

/// The number of scan speeds v_min, v_min + Δv, …, v_max (a double: no overflow for any
/// finite input; +∞ if Δv ≤ 0 or not finite).
double CriticalScanPointCount(const CriticalSpeedOptions& options);

/// The speeds of the uniform scan (m/s): v_min + k·Δv below v_max, then v_max
/// (CriticalScanPointCount of them). Options assumed valid.
std::vector<double> ScanSpeeds(const CriticalSpeedOptions& options);

/// Estimated bytes the scan keeps for a system of num_dofs DOFs: at most 2·n modes per
/// speed, each with an n-component complex shape plus ~128 bytes of bookkeeping:
///   speeds × 2n × (16 n + 128).
double CriticalScanBytes(const CriticalSpeedOptions& options, int num_dofs);

/// How FindCriticalSpeed scans and refines (both find every crossing the other finds when
/// no dip of ζ below ζ* is narrower than the scan step; issue 16 compares them).
enum class CriticalSpeedMethod {
  /// Uniform scan at v_step_mps, bisection with a full ComputeModes per step (the method
  /// described above).
  kScan,
  /// Adaptive scan and secant refinement (README "critical-speed methods"), with the
  /// systems from SpeedDependence (speed_dependence.h) fitted on [v_min, v_max] where its
  /// check holds (else from the builder at every speed):
  ///  - the first step is kMaxTrackStepFraction·(v_max − v_min); a step whose tracking is
  ///    doubtful (a mode left unmatched, or a match whose MAC is below kMinTrackMac while the
  ///    step is above v_step_mps) is halved and redone, an accepted one doubles the next (up
  ///    to that maximum); a step never ends more than v_step_mps past the speed at which the
  ///    chord through the last two points of a track approaching ζ* reaches it (a convex
  ///    ζ_k(V), such as a dip below ζ*, is reached by its chord first, so a dip wider than
  ///    v_step_mps is not stepped over), and this limit does not slow the later steps;
  ///  - each sign change is refined by the Illinois variant of regula falsi on ζ_k(V) − ζ*,
  ///    each trial speed's eigenpair by RefineEigenpair (Newton, from the interpolated
  ///    eigenvalue and the nearer bracket end's shape), until |ζ − ζ*| ≤ 1e-12 or the
  ///    bracket is below 1e-6·tolerance_mps; the mode at the crossing is then checked
  ///    against a full ComputeModes (its eigenvalue to 1e-8 relative). Where Newton fails or
  ///    the check does not hold, kScan's bisection is used for that crossing.
  ///  The scan computes only the oscillatory modes (ComputeModesInBand: eigenvalues without
  ///  Schur vectors, shapes by inverse iteration); the scan points kept
  ///  (CriticalSpeedResult::scan) are the adaptive ones, with those modes only.
  kTrack,
};
const char* ToString(CriticalSpeedMethod method);   ///< "scan", "track"

/// kTrack: the largest step as a fraction of the range, and the MAC below which a match
/// over a step longer than v_step_mps is doubted.
constexpr double kMaxTrackStepFraction = 0.125;
constexpr double kMinTrackMac = 0.9;

struct CriticalSpeedOptions {
  CriticalSpeedMethod method = CriticalSpeedMethod::kScan;
  double v_min_mps = 1.0;            ///< lowest scan speed (m/s), ≥ 0
  double v_max_mps = 100.0;          ///< highest scan speed (m/s), > v_min_mps
  double v_step_mps = 1.0;           ///< scan step Δv (m/s), > 0
  double damping_threshold = 0.0;    ///< ζ*, in (−1, 1); 0 = stability limit
  /// Width of the final bisection bracket (m/s), ≥ kMinRelativeCriticalTolerance·v_max_mps.
  /// The bisection takes at most ⌈log2(Δv / tolerance)⌉ + 4 steps (kNumericalFailure past it).
  double tolerance_mps = 0.01;
  /// Oscillatory modes are those with a damped frequency above this (Hz), ≥ 0. The default
  /// 0.01 Hz (a 100 s period, below any vehicle mode) leaves out the pairs into which
  /// round-off splits multiple zero roots (rigid longitudinal drift, wheelset rotation
  /// about its axle: |λ| ~ √ε·|λ|max) and pairs about to become real.
  double min_frequency_hz = 0.01;
  /// ... and at most this (Hz), > min_frequency_hz; default ∞. A stability study may
  /// leave out the high-frequency wheelset modes on the contact stiffness (~200 Hz), which
  /// have almost no damping at any speed and so would sit below any positive threshold.
  double max_frequency_hz = std::numeric_limits<double>::infinity();
  /// Threads computing the modes of the uniform scan (kScan's scan and ScanModes), ≥ 1; the
  /// speeds are split among them and the tracking done in order afterwards, so the result is
  /// the same for any count. The builder must then be safe to call concurrently.
  int threads = 1;
  /// True if the options are usable (finite, ordered, at most kMaxCriticalScanPoints speeds,
  /// the tolerance resolvable); otherwise false with the reason in *why (if not null).
  bool IsValid(std::string* why) const;
};

/// Builds the linear system at a speed, e.g.
///   [&](double v) { return linearize::Linearize(vehicle, {.speed_mps = v}); }
using LinearSystemBuilder = std::function<linearize::LinearSystem(double speed_mps)>;

enum class CriticalSpeedStatus {
  kFound,               ///< a tracked mode's ζ falls to ζ* inside (v_min, v_max]
  kNotFoundInRange,     ///< every tracked mode keeps ζ > ζ* over the whole scan
  kBelowThresholdAtMinimum,  ///< some oscillatory mode already has ζ ≤ ζ* at v_min
  kNumericalFailure,    ///< ComputeModes failed at some speed (see message)
  kInvalidOptions,      ///< options.IsValid failed (see message)
};
const char* ToString(CriticalSpeedStatus status);

enum class CrossingDirection {
  kDestabilising,  ///< ζ falls through ζ* as the speed increases
  kRestabilising,  ///< ζ rises back above ζ* as the speed increases
};

struct ThresholdCrossing {
  double speed_mps = 0.0;   ///< refined to the bisection tolerance
  CrossingDirection direction = CrossingDirection::kDestabilising;
  int track_id = -1;        ///< the mode track that crosses (ScanPoint::track_ids)
  Mode mode;                ///< that mode at the crossing (bracket mid-point)
};

/// Modes at one scan speed, for damping-vs-speed plots.
struct ScanPoint {
  double speed_mps = 0.0;
  std::vector<Mode> modes;      ///< all modes of ComputeModes, sorted by natural frequency
                                ///< (kTrack's scan: the oscillatory modes only)
  std::vector<int> track_ids;   ///< per mode: its track id, −1 for non-oscillatory modes
};

struct CriticalSpeedResult {
  CriticalSpeedStatus status = CriticalSpeedStatus::kNotFoundInRange;
  std::string message;
  double critical_speed_mps = 0.0;   ///< valid when status == kFound (or v_min for kBelowThresholdAtMinimum)
  Mode critical_mode;                ///< the mode at onset (eigenvalue, frequencies, shape)
  int critical_track_id = -1;
  std::vector<ThresholdCrossing> crossings;  ///< all crossings in the range, by speed ascending
  std::vector<ScanPoint> scan;               ///< every scan speed computed (up to a failure)
  bool found() const { return status == CriticalSpeedStatus::kFound; }
};

/// Finds the linear critical speed of the systems builder(V), V in [v_min, v_max].
/// Never throws for numerical failure (status kNumericalFailure: ComputeModes fails, a
/// tracked mode is lost or the bisection does not converge) or invalid options (status
/// kInvalidOptions, also when the scan would need more than kMaxCriticalScanBytes: checked
/// after the first speed, whose system gives the size); exceptions of `builder` propagate.
CriticalSpeedResult FindCriticalSpeed(const LinearSystemBuilder& builder,
                                      const CriticalSpeedOptions& options);

/// Steps (1) and (2) of kScan alone: the uniform scan with MAC tracking, no refinement
/// (for damping-vs-speed plots); with method kTrack, the systems from SpeedDependence as
/// kTrack takes them. status kFound/kNotFoundInRange are not set: kNotFoundInRange
/// on success, or kNumericalFailure / kInvalidOptions as FindCriticalSpeed.
CriticalSpeedResult ScanModes(const LinearSystemBuilder& builder, const CriticalSpeedOptions& options);

}  // namespace railfreq::analysis
