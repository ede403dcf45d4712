#pragma once
// UTF-8 validation of deck text (the deck's one encoding rule, reader.h).
#include <cstddef>
#include <string>
#include <string_view>

namespace railfreq::deck::internal {

/// Offset of the first byte of `text` that does not start or continue a well-formed UTF-8
/// sequence (Unicode 15 Table 3-7: no overlong forms, no surrogates, nothing above
/// U+10FFFF); std::string_view::npos if `text` is valid UTF-8.
size_t FindInvalidUtf8(std::string_view text);

/// "byte 0x80 is not UTF-8; save the deck as UTF-8".
std::string InvalidUtf8Message(unsigned char byte);

}  // namespace railfreq::deck::internal
