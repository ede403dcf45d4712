#include "studies/internal/critical_speed_search.h"

namespace railfreq::studies::internal {

std::optional<SpeedRange> DeckCriticalRange(const general_vehicle::VehicleInputs& in) {
  if (!in.has_critical_range) return std::nullopt;
  return SpeedRange{in.critical_min_mps, in.critical_max_mps, in.critical_step_mps};
}

analysis::CriticalSpeedOptions CriticalSpeedSearch(const general_vehicle::VehicleInputs& in,
                                                   const std::optional<SpeedRange>& range,
                                                   double threshold) {
  analysis::CriticalSpeedOptions o;
  if (range) {
    o.v_min_mps = range->min_mps;
    o.v_max_mps = range->max_mps;
    o.v_step_mps = range->step_mps;
  }
  o.damping_threshold = threshold;
  o.tolerance_mps = in.tolerance_mps;
  o.max_frequency_hz = in.max_mode_frequency_hz;
  return o;
}

}  // namespace railfreq::studies::internal
