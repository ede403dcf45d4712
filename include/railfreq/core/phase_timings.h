#pragma once
/// Wall-clock time per phase of a program run, for `timings_s` in results.json (issue 16):
/// seconds of std::chrono::steady_clock per named phase ("setup", "linearisation",
/// "eigen", "critical_speed", "solve", "output", …), in the order the phases were first
/// timed; a phase timed twice accumulates. Wall time, not CPU time: on a loaded machine it
/// includes waiting. Phases may nest (a phase inside another is counted in both).
#include <chrono>
#include <string>
#include <utility>
#include <vector>

namespace railfreq::core {

class PhaseTimings {
 public:
  /// Adds `seconds` (≥ 0) to `phase`.
  void Add(const std::string& phase, double seconds);
  /// Seconds recorded for `phase`, 0 if none.
  double Seconds(const std::string& phase) const;
  /// (phase, seconds) in the order of first recording.
  const std::vector<std::pair<std::string, double>>& phases() const { return phases_; }
  /// Sum of the phases (nested phases count twice: use a "total" phase for the run).
  double Sum() const;
  /// Runs f() and adds its wall time to `phase`; returns what f returns. An exception of
  /// f propagates, with the time up to it added.
  template <class F>
  decltype(auto) Time(const std::string& phase, F&& f);

 private:
  std::vector<std::pair<std::string, double>> phases_;
};

/// Adds the wall time between its construction and destruction (or Stop()) to a phase.
class ScopedPhase {
 public:
  ScopedPhase(PhaseTimings* timings, std::string phase)
      : timings_(timings), phase_(std::move(phase)), start_(std::chrono::steady_clock::now()) {}
  ScopedPhase(const ScopedPhase&) = delete;
  ScopedPhase& operator=(const ScopedPhase&) = delete;
  ~ScopedPhase() { Stop(); }
  /// Records now (once); later calls do nothing.
  void Stop();

 private:
  PhaseTimings* timings_;
  std::string phase_;
  std::chrono::steady_clock::time_point start_;
};

template <class F>
decltype(auto) PhaseTimings::Time(const std::string& phase, F&& f) {
  ScopedPhase scope(this, phase);
  return f();
}

}  // namespace railfreq::core
