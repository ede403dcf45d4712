#pragma once
/// Reads a FLEX deck (free-field or FORMAT FIXED) into FlexInputs (SI).
/// @throws deck::DeckError on any user error, with file:line:column.
#include <filesystem>
#include <string>
#include <string_view>

#include "railfreq/tsc/flex/flex_inputs.h"

namespace railfreq::tsc {

FlexInputs ReadFlexDeck(const std::filesystem::path& path);
/// Same, from text; `file_name` is used in messages, INCLUDE is relative to `base_dir`.
FlexInputs ParseFlexDeck(std::string_view text, const std::string& file_name,
                         const std::filesystem::path& base_dir = ".");

}  // namespace railfreq::tsc
