#pragma once
// Small text helpers shared by the contact module's file readers (not public API).
#include <string_view>
#include <vector>

namespace railfreq::contact::internal {

/// Lines of `text` without their terminators ("\n", "\r\n" or "\r"); a final line
/// without a terminator is included.
std::vector<std::string_view> SplitLines(std::string_view text);

/// `s` without leading and trailing blanks, tabs, CR, LF, form feeds.
std::string_view Trim(std::string_view s);

/// Fields separated by blanks, tabs, ',' or ';' (empty fields are skipped).
std::vector<std::string_view> SplitFields(std::string_view line);

/// 1-based column of `field` (a view into `line`) on `line`; 0 if it is not inside it.
int ColumnOf(std::string_view line, std::string_view field);

/// Parses the whole of `field` as a finite decimal number (C locale, Fortran 'D'/'d'
/// exponents accepted). Returns false otherwise.
bool ParseNumber(std::string_view field, double* value);

}  // namespace railfreq::contact::internal
