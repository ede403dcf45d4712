#include "deck/internal/utf8.h"

#include <fmt/format.h>

namespace railfreq::deck::internal {
namespace {

bool InRange(unsigned char c, unsigned char low, unsigned char high) {
  return c >= low && c <= high;
}

// Length of the well-formed sequence starting at text[i], 0 if it is ill-formed.
size_t SequenceLength(std::string_view text, size_t i) {
  const auto byte = [&](size_t k) {
    return i + k < text.size() ? static_cast<unsigned char>(text[i + k]) : 0;
  };
  const unsigned char c = byte(0);
  if (c < 0x80) return 1;
  auto tail = [&](size_t k) { return InRange(byte(k), 0x80, 0xBF); };
  if (InRange(c, 0xC2, 0xDF)) return tail(1) ? 2 : 0;
  if (InRange(c, 0xE0, 0xEF)) {
    const unsigned char low = c == 0xE0 ? 0xA0 : 0x80;   // no overlong form
    const unsigned char high = c == 0xED ? 0x9F : 0xBF;  // no surrogate
    return InRange(byte(1), low, high) && tail(2) ? 3 : 0;
  }
  if (InRange(c, 0xF0, 0xF4)) {
    const unsigned char low = c == 0xF0 ? 0x90 : 0x80;   // no overlong form
    const unsigned char high = c == 0xF4 ? 0x8F : 0xBF;  // nothing above U+10FFFF
    return InRange(byte(1), low, high) && tail(2) && tail(3) ? 4 : 0;
  }
  return 0;
}

}  // namespace

size_t FindInvalidUtf8(std::string_view text) {
  size_t i = 0;
  while (i < text.size()) {
    const size_t length = SequenceLength(text, i);
    if (length == 0) return i;
    i += length;
  }
  return std::string_view::npos;
}

std::string InvalidUtf8Message(unsigned char byte) {
  return fmt::format("byte 0x{:02X} is not UTF-8; save the deck as UTF-8", byte);
}

}  // namespace railfreq::deck::internal
