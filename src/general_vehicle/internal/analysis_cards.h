#pragma once
/// The top-level cards of the general deck that are not part of the vehicle
/// (general_vehicle/vehicle_deck.h): the analysis cards GRAVITY SPEED CRITICAL THRESHOLD
/// TOLERANCE FMAX, the random-response cards PSD PSDFREQ PSDBAND OCTAVE RIDEPOINT and the
/// time-domain cards DURATION OUTPUTSTEP INITIAL SHIFT SEED RAMP.
#include <string>
#include <vector>

#include "railfreq/deck/card.h"
#include "railfreq/general_vehicle/vehicle_inputs.h"

namespace railfreq::general_vehicle::internal {

/// Every top-level card name, in the order of the deck documentation.
const std::vector<std::string>& TopLevelCardNames();
/// A top-level card given at most once (all but RIDEPOINT and INITIAL).
bool IsAnalysisCard(const std::string& name);
/// A card allowed only at top level (not inside an ASSEMBLY).
bool IsTopLevelOnly(const std::string& name);

/// Reads the top-level cards of `top` into `in` (GRAVITY first: US weights need it), with
/// in->units set. @throws deck::DeckError on a user error, at the card or field.
void ReadTopLevelCards(const std::vector<deck::Card>& top, VehicleInputs* in);

}  // namespace railfreq::general_vehicle::internal
