#pragma once
/// Reads a LATERAL deck (free-field or FORMAT FIXED) into LateralInputs (SI).
/// @throws deck::DeckError on any user error, with file:line:column.
#include <filesystem>
#include <string>
#include <string_view>

#include "railfreq/tsc/lateral/lateral_inputs.h"

namespace railfreq::tsc {

LateralInputs ReadLateralDeck(const std::filesystem::path& path);
/// Same, from text; `file_name` is used in messages, INCLUDE is relative to `base_dir`.
LateralInputs ParseLateralDeck(std::string_view text, const std::string& file_name,
                         const std::filesystem::path& base_dir = ".");

}  // namespace railfreq::tsc
