#include "railfreq/deck/fixed_format.h"

#include <algorithm>
#include <cctype>
#include <stdexcept>
#include <utility>

#include "railfreq/deck/deck_error.h"
#include "deck/internal/utf8.h"

namespace railfreq::deck {
namespace {

bool IsDigit(char c) { return c >= '0' && c <= '9'; }
bool IsBlank(char c) { return c == ' ' || c == '\t'; }

std::string Trim(std::string_view text) {
  size_t begin = 0;
  size_t end = text.size();
  while (begin < end && IsBlank(text[begin])) ++begin;
  while (end > begin && IsBlank(text[end - 1])) --end;
  return std::string(text.substr(begin, end - begin));
}

std::string WithoutBlanks(std::string_view text) {
  std::string out;
  for (char c : text) {
    if (!IsBlank(c)) out += c;
  }
  return out;
}

// Fw.d (and E, D, G) field: see the rules in fixed_format.h.
std::string ReadRealField(std::string_view raw, int decimals) {
  const std::string s = WithoutBlanks(raw);
  if (s.empty()) return "0";
  size_t i = 0;
  std::string sign;
  if (s[i] == '+' || s[i] == '-') {
    if (s[i] == '-') sign = "-";
    ++i;
  }
  std::string integer_digits;
  std::string fraction_digits;
  bool has_point = false;
  while (i < s.size() && IsDigit(s[i])) integer_digits += s[i++];
  if (i < s.size() && s[i] == '.') {
    has_point = true;
    ++i;
    while (i < s.size() && IsDigit(s[i])) fraction_digits += s[i++];
  }
  if (integer_digits.empty() && fraction_digits.empty()) return Trim(raw);
  std::string exponent;
  if (i < s.size()) {
    const char c = static_cast<char>(std::toupper(static_cast<unsigned char>(s[i])));
    if (c == 'E' || c == 'D') ++i;
    else if (c != '+' && c != '-') return Trim(raw);
    std::string exponent_sign;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) exponent_sign = s[i++];
    std::string exponent_digits;
    while (i < s.size() && IsDigit(s[i])) exponent_digits += s[i++];
    if (exponent_digits.empty() || i != s.size()) return Trim(raw);
    exponent = "E" + exponent_sign + exponent_digits;
  }
  if (!has_point) {
    // Implied decimal point: the last `decimals` digits are the fraction.
    std::string digits = integer_digits;
    if (static_cast<int>(digits.size()) <= decimals) {
      digits.insert(0, static_cast<size_t>(decimals) + 1 - digits.size(), '0');
    }
    integer_digits = digits.substr(0, digits.size() - static_cast<size_t>(decimals));
    fraction_digits = digits.substr(digits.size() - static_cast<size_t>(decimals));
  }
  if (integer_digits.empty()) integer_digits = "0";
  std::string text = sign + integer_digits;
  if (!fraction_digits.empty()) text += "." + fraction_digits;
  return text + exponent;
}

std::string ReadIntegerField(std::string_view raw) {
  const std::string s = WithoutBlanks(raw);
  if (s.empty()) return "0";
  size_t i = (s[0] == '+' || s[0] == '-') ? 1 : 0;
  if (i == s.size()) return Trim(raw);
  for (size_t k = i; k < s.size(); ++k) {
    if (!IsDigit(s[k])) return Trim(raw);
  }
  return s[0] == '+' ? s.substr(1) : s;
}

std::string ReadLogicalField(std::string_view raw) {
  const std::string s = Trim(raw);
  if (s.empty()) return "F";
  size_t i = (s[0] == '.') ? 1 : 0;
  if (i < s.size()) {
    const char c = static_cast<char>(std::toupper(static_cast<unsigned char>(s[i])));
    if (c == 'T') return "T";
    if (c == 'F') return "F";
  }
  return s;
}

std::string Join(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& name : names) out += (out.empty() ? "" : " ") + name;
  return out;
}

}  // namespace

std::vector<EditDescriptor> ParseFortranFormat(std::string_view format) {
  std::string text = WithoutBlanks(format);
  if (text.size() >= 2 && text.front() == '(' && text.back() == ')') {
    text = text.substr(1, text.size() - 2);
  }
  std::vector<EditDescriptor> out;
  size_t i = 0;
  auto bad = [&]() {
    return std::invalid_argument("malformed Fortran format '" + std::string(format) + "'");
  };
  // Repeat counts, widths and decimals of a card format are below 1000 (a card has 80
  // columns); a longer digit string is malformed, not an int overflow (found by the
  // fixed_format fuzz target: "I1001211210…").
  constexpr int kMaxFormatNumber = 999;
  auto read_number = [&](int* value) {
    if (i >= text.size() || !IsDigit(text[i])) return false;
    *value = 0;
    while (i < text.size() && IsDigit(text[i])) {
      *value = *value * 10 + (text[i++] - '0');
      if (*value > kMaxFormatNumber) throw bad();
    }
    return true;
  };
  while (i < text.size()) {
    int repeat = 1;
    const bool has_repeat = read_number(&repeat);
    if (i >= text.size()) throw bad();
    char kind = static_cast<char>(std::toupper(static_cast<unsigned char>(text[i++])));
    EditDescriptor descriptor;
    if (kind == 'X') {
      descriptor.kind = 'X';
      descriptor.width = repeat;
      repeat = 1;
    } else {
      if (kind == 'E' || kind == 'D' || kind == 'G') kind = 'F';
      if (kind != 'F' && kind != 'I' && kind != 'L') throw bad();
      descriptor.kind = kind;
      if (!read_number(&descriptor.width) || descriptor.width <= 0) throw bad();
      if (kind == 'F') {
        if (i >= text.size() || text[i] != '.') throw bad();
        ++i;
        if (!read_number(&descriptor.decimals)) throw bad();
      }
    }
    if (has_repeat && repeat <= 0) throw bad();
    for (int r = 0; r < repeat; ++r) out.push_back(descriptor);
    if (i < text.size()) {
      if (text[i] != ',') throw bad();
      ++i;
      if (i == text.size()) throw bad();
    }
  }
  bool has_data = false;
  for (const EditDescriptor& d : out) has_data = has_data || d.kind != 'X';
  if (!has_data) throw bad();
  return out;
}

std::string ReadFortranField(std::string_view raw, const EditDescriptor& descriptor) {
  switch (descriptor.kind) {
    case 'I': return ReadIntegerField(raw);
    case 'L': return ReadLogicalField(raw);
    default: return ReadRealField(raw, descriptor.decimals);
  }
}

FixedRecordReader::FixedRecordReader(std::vector<std::string> lines, std::string file,
                                     int first_line)
    : lines_(std::move(lines)), file_(std::move(file)), first_line_(first_line) {}

bool FixedRecordReader::NextRecord() {
  while (next_line_ < lines_.size()) {
    std::string line = lines_[next_line_];
    const int line_number = first_line_ + static_cast<int>(next_line_);
    ++next_line_;
    const size_t comment = line.find('$');
    if (comment != std::string::npos) line.erase(comment);
    if (Trim(line).empty()) continue;
    const size_t bad = internal::FindInvalidUtf8(line);
    if (bad != std::string::npos) {
      throw DeckError({file_, line_number, static_cast<int>(bad) + 1}, "", "",
                      internal::InvalidUtf8Message(static_cast<unsigned char>(line[bad])));
    }
    record_ = std::move(line);
    record_line_ = line_number;
    return true;
  }
  return false;
}

std::vector<Field> FixedRecordReader::ReadValues(const std::vector<EditDescriptor>& format,
                                                 std::string_view format_text,
                                                 const std::vector<std::string>& names,
                                                 int count) {
  const std::string what =
      names.size() == 1 && count > 1
          ? names[0] + "(1.." + std::to_string(count) + ")"
          : Join(names);
  auto next_record = [&](const std::string& card) {
    if (NextRecord()) {
      const size_t tab = record_.find('\t');
      if (tab != std::string::npos) {
        throw DeckError({file_, record_line_, static_cast<int>(tab) + 1}, card, "",
                        "tab character in a fixed-format record (columns would be ambiguous)");
      }
      return;
    }
    const int last_line = first_line_ + static_cast<int>(lines_.size()) - 1;
    throw DeckError({file_, std::max(last_line, 1), 1}, card, "",
                    "end of file while reading fixed-format record " + what + " (format " +
                        std::string(format_text) + ")");
  };
  auto check_rest = [&](size_t column, const std::string& card) {
    for (size_t k = column; k < record_.size(); ++k) {
      if (IsBlank(record_[k])) continue;
      throw DeckError({file_, record_line_, static_cast<int>(k) + 1}, card, "",
                      "unexpected text '" + Trim(record_.substr(k)) + "' after column " +
                          std::to_string(column) + " of a fixed-format record (format " +
                          std::string(format_text) + ")");
    }
  };

  std::vector<Field> fields;
  auto name_of = [&](size_t value_index) {
    return names.size() == 1 ? names[0] : names[value_index];
  };
  next_record(name_of(0));
  size_t column = 0;  // 0-based next column of the record
  size_t item = 0;
  while (static_cast<int>(fields.size()) < count) {
    if (item == format.size()) {  // format reversion: restart on a new record
      check_rest(column, name_of(fields.size() - 1));
      next_record(name_of(fields.size()));
      column = 0;
      item = 0;
    }
    const EditDescriptor& d = format[item++];
    if (d.kind == 'X') {
      column += static_cast<size_t>(d.width);
      continue;
    }
    std::string raw = column < record_.size() ? record_.substr(column, d.width) : std::string();
    raw.resize(static_cast<size_t>(d.width), ' ');
    size_t offset = 0;
    while (offset < raw.size() && IsBlank(raw[offset])) ++offset;
    if (offset == raw.size()) offset = 0;
    Field field;
    field.text = ReadFortranField(raw, d);
    field.where = {file_, record_line_, static_cast<int>(column + offset) + 1};
    fields.push_back(std::move(field));
    column += static_cast<size_t>(d.width);
  }
  check_rest(column, name_of(fields.size() - 1));
  return fields;
}

std::vector<Card> FixedRecordReader::ReadCards(std::string_view format,
                                               const std::vector<std::string>& names) {
  if (names.empty()) throw std::invalid_argument("FixedRecordReader::ReadCards: no names");
  const std::vector<Field> fields =
      ReadValues(ParseFortranFormat(format), format, names, static_cast<int>(names.size()));
  std::vector<Card> cards;
  for (size_t k = 0; k < names.size(); ++k) {
    Card card;
    card.name = names[k];
    card.where = fields[k].where;
    card.fields.push_back(fields[k]);
    cards.push_back(card);
    cards_.push_back(std::move(card));
  }
  return cards;
}

Card FixedRecordReader::ReadArray(std::string_view format, const std::string& name, int count) {
  if (count < 1) throw std::invalid_argument("FixedRecordReader::ReadArray: count < 1");
  Card card;
  card.name = name;
  card.fields = ReadValues(ParseFortranFormat(format), format, {name}, count);
  card.where = card.fields.front().where;
  cards_.push_back(card);
  return card;
}

}  // namespace railfreq::deck
