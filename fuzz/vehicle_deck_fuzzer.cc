// libFuzzer target: the general 3-D vehicle deck (general_vehicle::ParseVehicleDeck through
// deck::ParseDeck: INCLUDE, PARAM, ASSEMBLY/PLACE, profile contacts via WPROF=/RPROF= of the
// "$$FILE" parts). Documented: deck::DeckError; anything else is a finding.
#include <cstddef>
#include <cstdint>

#include "fuzz_support.h"
#include "railfreq/general_vehicle/vehicle_deck.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace railfreq;
  return fuzz::FuzzDeckReader(data, size, [](const std::string& text, const std::string& name,
                                             const std::filesystem::path& dir) {
    general_vehicle::ParseVehicleDeck(text, name, dir);
  });
}
