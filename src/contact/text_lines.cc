#include "contact/internal/text_lines.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

namespace railfreq::contact::internal {

std::vector<std::string_view> SplitLines(std::string_view text) {
  std::vector<std::string_view> lines;
  std::size_t start = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\n' || text[i] == '\r') {
      lines.push_back(text.substr(start, i - start));
      if (text[i] == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
      start = i + 1;
    }
  }
  if (start < text.size()) lines.push_back(text.substr(start));
  return lines;
}

std::string_view Trim(std::string_view s) {
  const char* const ws = " \t\r\n\f\v";
  const std::size_t b = s.find_first_not_of(ws);
  if (b == std::string_view::npos) return {};
  const std::size_t e = s.find_last_not_of(ws);
  return s.substr(b, e - b + 1);
}

std::vector<std::string_view> SplitFields(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t i = 0;
  auto sep = [](char c) { return c == ' ' || c == '\t' || c == ',' || c == ';' || c == '\r'; };
  while (i < line.size()) {
    while (i < line.size() && sep(line[i])) ++i;
    const std::size_t b = i;
    while (i < line.size() && !sep(line[i])) ++i;
    if (i > b) fields.push_back(line.substr(b, i - b));
  }
  return fields;
}

int ColumnOf(std::string_view line, std::string_view field) {
  const auto begin = reinterpret_cast<std::uintptr_t>(line.data());
  const auto at = reinterpret_cast<std::uintptr_t>(field.data());
  if (at < begin || at > begin + line.size()) return 0;
  return static_cast<int>(at - begin) + 1;
}

bool ParseNumber(std::string_view field, double* value) {
  if (field.empty() || field.size() > 64) return false;
  std::string s(field);
  for (char& c : s) {
    if (c == 'D' || c == 'd') c = 'e';
  }
  // strtod accepts "inf", "nan" and hex; only plain decimals are numbers here.
  for (char c : s) {
    if (!((c >= '0' && c <= '9') || c == '+' || c == '-' || c == '.' || c == 'e' || c == 'E')) {
      return false;
    }
  }
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || !std::isfinite(v)) return false;
  *value = v;
  return true;
}

}  // namespace railfreq::contact::internal
