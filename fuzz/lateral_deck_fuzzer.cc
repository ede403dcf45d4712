// libFuzzer target: the LATERAL report deck (tsc::ParseLateralDeck: free field, FORMAT FIXED,
// INCLUDE, PARAM). Documented: deck::DeckError; anything else is a finding.
#include <cstddef>
#include <cstdint>

#include "fuzz_support.h"
#include "railfreq/deck/deck_error.h"
#include "railfreq/tsc/lateral/lateral_deck.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace railfreq;
  const std::string_view buffer = fuzz::AsText(data, size);
  if (fuzz::NamesSpecialFile(buffer)) return -1;
  const std::string text = fuzz::SplitFiles(buffer);
  try {
    tsc::ParseLateralDeck(text, "fuzz.deck", fuzz::ScratchDir());
  } catch (const deck::DeckError&) {
  }
  return 0;
}
