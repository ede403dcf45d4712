#include "railfreq/core/phase_timings.h"

#include <algorithm>

namespace railfreq::core {

void PhaseTimings::Add(const std::string& phase, double seconds) {
  seconds = std::max(0.0, seconds);
  for (auto& [name, s] : phases_) {
    if (name == phase) {
      s += seconds;
      return;
    }
  }
  phases_.emplace_back(phase, seconds);
}

double PhaseTimings::Seconds(const std::string& phase) const {
  for (const auto& [name, s] : phases_) {
    if (name == phase) return s;
  }
  return 0.0;
}

double PhaseTimings::Sum() const {
  double sum = 0.0;
  for (const auto& p : phases_) sum += p.second;
  return sum;
}

void ScopedPhase::Stop() {
  if (timings_ == nullptr) return;
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start_;
  timings_->Add(phase_, elapsed.count());
  timings_ = nullptr;
}

}  // namespace railfreq::core
