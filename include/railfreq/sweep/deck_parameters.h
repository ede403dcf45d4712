#pragma once
/// Whether a deck uses the sweep's parameters: a --param NAME that changes nothing in the
/// deck would run every point identically (robustness #17).
#include <filesystem>
#include <string>
#include <vector>

#include "railfreq/sweep/parameter_range.h"

namespace railfreq::sweep {

/// Each parameter must change the deck: read with deck::ReadDeck (INCLUDEs followed) once
/// with the value "1" and once with "2" for it (the other parameters at their first
/// values), some card must differ. A PARAM that no field references counts as unused.
/// @throws std::invalid_argument "error: --param NAME: …" naming the PARAM names of the deck
///         and its INCLUDEs (deck::Deck::params) and the nearest one (deck::SuggestName); deck::DeckError if the deck does not read.
void CheckDeckUsesParameters(const std::filesystem::path& deck,
                             const std::vector<ParameterRange>& parameters);

}  // namespace railfreq::sweep
