// libFuzzer target: the FLEX report deck (tsc::ParseFlexDeck: free field, FORMAT FIXED,
// INCLUDE, PARAM). Documented: deck::DeckError; anything else is a finding.
#include <cstddef>
#include <cstdint>

#include "fuzz_support.h"
#include "railfreq/tsc/flex/flex_deck.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace railfreq;
  return fuzz::FuzzDeckReader(data, size, [](const std::string& text, const std::string& name,
                                             const std::filesystem::path& dir) {
    tsc::ParseFlexDeck(text, name, dir);
  });
}
