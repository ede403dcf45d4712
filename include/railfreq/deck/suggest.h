#pragma once
/// "Did you mean": the candidate nearest to a misspelt card or field name.
#include <string>
#include <string_view>
#include <vector>

namespace railfreq::deck {

/// The candidate nearest to `name` by edit distance (insertions, deletions, substitutions
/// and a swap of two neighbours each count 1): within 1 for names of up to 3 characters,
/// within 2 otherwise, and less than the name's length; the first candidate wins a tie;
/// "" if none.
std::string SuggestName(std::string_view name, const std::vector<std::string_view>& candidates);

}  // namespace railfreq::deck
