#pragma once
// The linear critical-speed search of a general vehicle deck, shared by the stability study
// and the sweep quantity: the deck's CRITICAL, TOLERANCE and FMAX cards as
// analysis::CriticalSpeedOptions.
#include <optional>

#include "railfreq/analysis/critical_speed.h"
#include "railfreq/general_vehicle/vehicle_inputs.h"
#include "railfreq/studies/speed_range.h"

namespace railfreq::studies::internal {

/// The CRITICAL card's range V1:V2:dV (m/s), if the deck has one.
std::optional<SpeedRange> DeckCriticalRange(const general_vehicle::VehicleInputs& in);

/// The search over `range` (without one: CriticalSpeedOptions' default range) for the damping
/// ratio `threshold`, to the deck's TOLERANCE, modes up to its FMAX.
analysis::CriticalSpeedOptions CriticalSpeedSearch(const general_vehicle::VehicleInputs& in,
                                                   const std::optional<SpeedRange>& range,
                                                   double threshold);

}  // namespace railfreq::studies::internal
