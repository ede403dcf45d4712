#pragma once
/// Small text helpers shared by every layer (ASCII only: deck cards, field names, options).
#include <string>
#include <string_view>

namespace railfreq::core {

/// `text` with a–z mapped to A–Z (other bytes unchanged).
std::string Upper(std::string_view text);

/// `text` with A–Z mapped to a–z (other bytes unchanged).
std::string Lower(std::string_view text);

/// `text` without leading and trailing white space (std::isspace: blank, tab, CR, LF, FF, VT).
std::string Trim(std::string_view text);

}  // namespace railfreq::core
