#include "railfreq/core/text.h"
#include "railfreq/deck/field_value.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <string>

#include <fmt/format.h>

namespace railfreq::deck {
namespace {

bool IsDigit(char c) { return c >= '0' && c <= '9'; }

using core::Upper;

// The Fortran-style spelling of a real (field_value.h) normalized for std::from_chars
// ("+1.5D3" -> "1.5e3"); std::nullopt if `text` is not spelled as a real.
std::optional<std::string> NormalizedReal(std::string_view text) {
  std::string normalized;
  size_t i = 0;
  if (i < text.size() && (text[i] == '+' || text[i] == '-')) {
    if (text[i] == '-') normalized += '-';
    ++i;
  }
  int mantissa_digits = 0;
  while (i < text.size() && IsDigit(text[i])) normalized += text[i++], ++mantissa_digits;
  if (i < text.size() && text[i] == '.') {
    normalized += text[i++];
    while (i < text.size() && IsDigit(text[i])) normalized += text[i++], ++mantissa_digits;
  }
  if (mantissa_digits == 0) return std::nullopt;
  if (i < text.size() && (text[i] == 'E' || text[i] == 'e' || text[i] == 'D' || text[i] == 'd')) {
    normalized += 'e';
    ++i;
    if (i < text.size() && (text[i] == '+' || text[i] == '-')) normalized += text[i++];
    int exponent_digits = 0;
    while (i < text.size() && IsDigit(text[i])) normalized += text[i++], ++exponent_digits;
    if (exponent_digits == 0) return std::nullopt;
  }
  if (i != text.size()) return std::nullopt;
  return normalized;
}

}  // namespace

std::optional<double> ParseReal(std::string_view text) {
  // Validate the Fortran-style spelling first; std::from_chars alone would accept
  // "inf", "nan" and would reject the D exponent and a leading '+'.
  const std::optional<std::string> normalized = NormalizedReal(text);
  if (!normalized) return std::nullopt;
  double value = 0.0;
  const char* begin = normalized->data();
  const char* end = begin + normalized->size();
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec != std::errc() || ptr != end || !std::isfinite(value)) return std::nullopt;
  return value;
}

std::optional<long> ParseInteger(std::string_view text) {
  size_t i = 0;
  if (i < text.size() && text[i] == '+') ++i;
  std::string_view digits = text.substr(i);
  if (digits.empty()) return std::nullopt;
  const size_t start = (digits[0] == '-') ? 1 : 0;
  if (start == digits.size()) return std::nullopt;
  for (size_t k = start; k < digits.size(); ++k) {
    if (!IsDigit(digits[k])) return std::nullopt;
  }
  if (i == 1 && start == 1) return std::nullopt;  // "+-5"
  long value = 0;
  const auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (ec != std::errc() || ptr != digits.data() + digits.size()) return std::nullopt;
  return value;
}

std::optional<bool> ParseLogical(std::string_view text) {
  const std::string upper = Upper(text);
  if (upper == "T" || upper == "TRUE" || upper == ".TRUE." || upper == "1") return true;
  if (upper == "F" || upper == "FALSE" || upper == ".FALSE." || upper == "0") return false;
  return std::nullopt;
}

std::string FieldTypeDescription(FieldType type) {
  switch (type) {
    case FieldType::kReal: return "a real number";
    case FieldType::kInteger: return "an integer";
    case FieldType::kLogical: return "a logical (T, F, TRUE, FALSE, .TRUE., .FALSE., 1, 0)";
    case FieldType::kText: return "text";
  }
  return "text";
}

std::string TypeMismatchMessage(FieldType type, std::string_view text) {
  std::string message =
      "expected " + FieldTypeDescription(type) + ", got '" + std::string(text) + "'";
  if (type == FieldType::kReal && NormalizedReal(text)) {
    message += " (outside the range of a double, 4.9e-324 to 1.8e+308 in magnitude)";
  }
  return message;
}

std::string FormatNumber(double value) { return fmt::format("{}", value); }

}  // namespace railfreq::deck
