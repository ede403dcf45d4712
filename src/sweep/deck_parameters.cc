#include "railfreq/sweep/deck_parameters.h"

#include <map>
#include <stdexcept>
#include <string_view>

#include <fmt/format.h>

#include "railfreq/core/text.h"
#include "railfreq/deck/reader.h"
#include "railfreq/deck/suggest.h"

namespace railfreq::sweep {
namespace {

bool SameCards(const deck::Deck& a, const deck::Deck& b) {
  if (a.cards.size() != b.cards.size()) return false;
  for (std::size_t i = 0; i < a.cards.size(); ++i) {
    const deck::Card& x = a.cards[i];
    const deck::Card& y = b.cards[i];
    if (x.name != y.name || x.fields.size() != y.fields.size()) return false;
    for (std::size_t k = 0; k < x.fields.size(); ++k) {
      if (x.fields[k].text != y.fields[k].text || x.fields[k].key != y.fields[k].key) return false;
    }
  }
  return true;
}

deck::Deck ReadWith(const std::filesystem::path& deck, const std::vector<ParameterRange>& params,
                    std::size_t k, const std::string& value) {
  deck::ReaderOptions options;
  for (std::size_t j = 0; j < params.size(); ++j) {
    options.param_overrides[params[j].name] = j == k ? value : params[j].texts.front();
  }
  return deck::ReadDeck(deck, options);
}

}  // namespace

void CheckDeckUsesParameters(const std::filesystem::path& deck,
                             const std::vector<ParameterRange>& parameters) {
  for (std::size_t k = 0; k < parameters.size(); ++k) {
    const deck::Deck one = ReadWith(deck, parameters, k, "1");
    if (!SameCards(one, ReadWith(deck, parameters, k, "2"))) continue;
    std::vector<std::string> names;   // as written, INCLUDEs followed
    for (const deck::Field& f : one.params) names.push_back(f.text);
    std::vector<std::string> upper;   // PARAM names are case-insensitive
    for (const std::string& n : names) upper.push_back(core::Upper(n));
    const std::vector<std::string_view> candidates(upper.begin(), upper.end());
    const std::string suggestion = deck::SuggestName(core::Upper(parameters[k].name), candidates);
    std::string nearest;
    for (std::size_t i = 0; i < upper.size(); ++i) {
      if (!suggestion.empty() && upper[i] == suggestion) nearest = names[i];
    }
    std::string list;
    for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
    throw std::invalid_argument(fmt::format(
        "--param {}: '{}' changes nothing in {}: it is not a PARAM the deck uses ({}){}",
        parameters[k].name, parameters[k].name, deck.string(),
        names.empty() ? "the deck has no PARAM card" : "its PARAM names: " + list,
        nearest.empty() ? "" : fmt::format("; did you mean '{}'?", nearest)));
  }
}

}  // namespace railfreq::sweep
