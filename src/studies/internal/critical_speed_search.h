#pragma once
// The linear critical-speed search of a general vehicle deck, shared by the stability study
// and the sweep quantity: the deck's CRITICAL, TOLERANCE and FMAX cards as
// analysis::CriticalSpeedOptions, checked before the scan starts.
#include <optional>
#include <string>

#include "railfreq/analysis/critical_speed.h"
#include "railfreq/general_vehicle/vehicle_inputs.h"
#include "railfreq/studies/speed_range.h"

namespace railfreq::studies::internal {

/// The CRITICAL card's range V1:V2:dV (m/s), if the deck has one.
std::optional<SpeedRange> DeckCriticalRange(const general_vehicle::VehicleInputs& in);

/// The search over `range` (without one: CriticalSpeedOptions' default range) for the damping
/// ratio `threshold`, to the deck's TOLERANCE, modes up to its FMAX, checked for a system of
/// num_dofs DOFs: a tolerance double precision cannot resolve (analysis::
/// kMinRelativeCriticalTolerance) at the TOLERANCE card, too many speeds or too much memory
/// (kMaxCriticalScanPoints, kMaxCriticalScanBytes) at the range's origin: `option` names the
/// command-line option it came from ("--speeds"), empty for the CRITICAL card.
/// @throws deck::DeckError (deck values) or std::invalid_argument "<option>: …".
analysis::CriticalSpeedOptions CriticalSpeedSearch(const general_vehicle::VehicleInputs& in,
                                                   const std::optional<SpeedRange>& range,
                                                   double threshold, int num_dofs,
                                                   const std::string& option = "");

/// Throws the error of an unusable range, at the range's origin as CriticalSpeedSearch.
[[noreturn]] void ThrowRangeError(const general_vehicle::VehicleInputs& in,
                                  const std::string& option, const std::string& message);

}  // namespace railfreq::studies::internal
