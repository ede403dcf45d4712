#pragma once
/// CONTACT name TYPE=CONICAL|PROFILE … of the general deck (general_vehicle/vehicle_deck.h):
/// the wheel–rail contact specification shared by wheelsets.
#include <filesystem>
#include <string>

#include "general_vehicle/internal/keyed_card.h"
#include "railfreq/general_vehicle/vehicle_inputs.h"

namespace railfreq::general_vehicle::internal {

/// The NAME= keys of a CONTACT card.
const std::vector<std::string>& ContactKeys();

/// Reads a CONTACT card (its keys checked by `k`) as `name`; relative profile paths are
/// taken from `card_dir`, the directory of the file holding the card.
/// @throws deck::DeckError at the offending field.
VehicleContactInput ReadContactCard(const KeyedCard& k, std::string name,
                                    const std::filesystem::path& card_dir);

}  // namespace railfreq::general_vehicle::internal
