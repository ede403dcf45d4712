// libFuzzer target: the general 3-D vehicle deck (general_vehicle::ParseVehicleDeck through
// deck::ParseDeck: INCLUDE, PARAM, ASSEMBLY/PLACE, profile contacts via WPROF=/RPROF= of the
// "$$FILE" parts). Documented: deck::DeckError; anything else is a finding.
#include <cstddef>
#include <cstdint>

#include "fuzz_support.h"
#include "railfreq/deck/deck_error.h"
#include "railfreq/general_vehicle/vehicle_deck.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace railfreq;
  const std::string_view buffer = fuzz::AsText(data, size);
  if (fuzz::NamesSpecialFile(buffer)) return -1;
  const std::string text = fuzz::SplitFiles(buffer);
  try {
    general_vehicle::ParseVehicleDeck(text, "fuzz.deck", fuzz::ScratchDir());
  } catch (const deck::DeckError&) {
  }
  return 0;
}
