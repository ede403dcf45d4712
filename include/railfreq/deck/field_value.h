#pragma once
/// Conversion of one field's text to a value, with the deck's accepted spellings.
///   real:     [+-]digits[.digits][(E|D)[+-]digits]  (also ".5", "5.", "1.5D3"); no inf/nan/hex
///   integer:  [+-]digits
///   logical:  T F TRUE FALSE .TRUE. .FALSE. 1 0   (case-insensitive)
/// Each returns std::nullopt when the text is not of that type; the caller reports
///   "expected a real number, got 'abc'"  (see TypeMismatchMessage).
#include <optional>
#include <string>
#include <string_view>

namespace railfreq::deck {

enum class FieldType { kReal, kInteger, kLogical, kText };

std::optional<double> ParseReal(std::string_view text);
std::optional<long> ParseInteger(std::string_view text);
std::optional<bool> ParseLogical(std::string_view text);

/// "a real number", "an integer", "a logical (T, F, TRUE, FALSE, .TRUE., .FALSE., 1, 0)", "text".
std::string FieldTypeDescription(FieldType type);
/// "expected <FieldTypeDescription(type)>, got '<text>'", plus " (outside the range of a
/// double, ...)" for a real spelled correctly but not representable ("1e400", "1e-400").
std::string TypeMismatchMessage(FieldType type, std::string_view text);
/// Shortest text that reads back as `value` ("0.1", "-5", "1e+30").
std::string FormatNumber(double value);

}  // namespace railfreq::deck
