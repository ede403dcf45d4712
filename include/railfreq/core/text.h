#pragma once
/// Small text helpers shared by every layer (ASCII only: deck cards, field names, options;
/// ValidUtf8 for free text written out).
#include <string>
#include <string_view>

namespace railfreq::core {

/// `text` with a–z mapped to A–Z (other bytes unchanged).
std::string Upper(std::string_view text);

/// `text` with A–Z mapped to a–z (other bytes unchanged).
std::string Lower(std::string_view text);

/// `text` without leading and trailing white space (std::isspace: blank, tab, CR, LF, FF, VT).
std::string Trim(std::string_view text);

/// The encoding rule of every writer (JSON, CSV, SVG, HTML): `text` with each byte that does
/// not start a well-formed UTF-8 sequence (overlong forms, surrogates and code points above
/// U+10FFFF are ill-formed) replaced by U+FFFD; valid text is returned unchanged.
std::string ValidUtf8(std::string_view text);

/// True if `text` is well-formed UTF-8 (ValidUtf8(text) == text).
bool IsValidUtf8(std::string_view text);

}  // namespace railfreq::core
