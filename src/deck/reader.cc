#include "railfreq/deck/reader.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <optional>
#include <system_error>
#include <utility>

#include "railfreq/core/text.h"
#include "railfreq/deck/deck_error.h"
#include "railfreq/deck/field_value.h"
#include "deck/internal/utf8.h"

namespace railfreq::deck {
namespace fs = std::filesystem;
namespace {

struct Token {
  std::string text;
  int column = 0;  // 1-based
  bool quoted = false;
};

struct ScannedLine {
  std::vector<Token> tokens;
  bool continued = false;  // last non-comment character was '&'
};

struct Parameter {
  std::string value;
  SourceLocation where;
};

bool IsBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }
bool IsSeparator(char c) { return IsBlank(c) || c == ','; }
bool IsNameStart(char c) { return std::isalpha(static_cast<unsigned char>(c)) != 0; }
bool IsNameChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_'; }

bool IsName(std::string_view text) {
  if (text.empty() || !IsNameStart(text[0])) return false;
  for (char c : text) {
    if (!IsNameChar(c)) return false;
  }
  return true;
}

// A card name: a name (above), or digits followed by a name, as the report's 2HL, 2L, 2B
// (Figure 6-2); text that reads as a number ("2E5", "1D3") is not a card name.
bool IsCardName(std::string_view text) {
  size_t digits = 0;
  while (digits < text.size() && std::isdigit(static_cast<unsigned char>(text[digits])) != 0) {
    ++digits;
  }
  if (!IsName(text.substr(digits))) return false;
  return digits == 0 || !ParseReal(text).has_value();
}

using core::Upper;

constexpr std::string_view kUtf8Bom = "\xEF\xBB\xBF";

std::string Mebibytes(size_t bytes) { return std::to_string(bytes >> 20) + " MiB"; }

// The rest of `stream`, read with a bound: at most `budget` bytes are kept, so a device
// (/dev/zero) or a FIFO, which has no size, is refused as soon as it passes the budget.
// Returns std::nullopt if the file has more than `budget` bytes.
std::optional<std::string> ReadBounded(std::ifstream& stream, size_t budget) {
  std::string text;
  char buffer[1 << 16];
  while (stream) {
    stream.read(buffer, sizeof buffer);
    const size_t got = static_cast<size_t>(stream.gcount());
    if (got > budget - text.size()) return std::nullopt;
    text.append(buffer, got);
  }
  return text;
}

// Splits a file's text into lines (LF, CRLF or CR alone end a line; a leading UTF-8
// byte-order mark is dropped), checking NUL bytes, the line length and the line budget.
std::vector<std::string> SplitLines(std::string_view text, const std::string& display,
                                    size_t* lines_left) {
  if (text.substr(0, kUtf8Bom.size()) == kUtf8Bom) text.remove_prefix(kUtf8Bom.size());
  std::vector<std::string> lines;
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find_first_of("\r\n", start);
    if (end == std::string_view::npos) end = text.size();
    const int line_number = static_cast<int>(lines.size()) + 1;
    if (*lines_left == 0) {
      throw DeckError({display, line_number, 1}, "", "",
                      "the deck and its included files have more than " +
                          std::to_string(kMaxDeckLines) + " lines (the limit)");
    }
    --*lines_left;
    const std::string_view line = text.substr(start, end - start);
    if (line.size() > kMaxLineBytes) {
      throw DeckError({display, line_number, static_cast<int>(kMaxLineBytes) + 1}, "", "",
                      "line longer than the limit of " + std::to_string(kMaxLineBytes) +
                          " bytes (continue a long card on the next line after '&')");
    }
    const size_t nul = line.find('\0');
    if (nul != std::string_view::npos) {
      throw DeckError({display, line_number, static_cast<int>(nul) + 1}, "", "",
                      "NUL byte (0x00): a deck is text (is this a binary file?)");
    }
    lines.emplace_back(line);
    start = end + 1;
    if (end < text.size() && text[end] == '\r' && start < text.size() && text[start] == '\n') {
      ++start;
    }
  }
  return lines;
}

// The located error for a deck (card "") or an INCLUDE over kMaxDeckBytes.
DeckError TooLarge(const SourceLocation& where, const std::string& card,
                    const std::string& display) {
  const std::string limit =
      Mebibytes(kMaxDeckBytes) + " (" + std::to_string(kMaxDeckBytes) + " bytes)";
  if (card.empty()) {
    return DeckError(where, "", "",
                     "the deck is larger than the limit of " + limit +
                         " for a deck and its included files: a deck is a text file of cards");
  }
  return DeckError(where, card, "path",
                   "'" + display + "' brings the deck and its included files over the limit "
                   "of " + limit);
}

// Throws at the first byte of `text` that is not UTF-8.
void CheckUtf8(std::string_view text, const SourceLocation& line_start,
               const std::string& card = "") {
  const size_t bad = internal::FindInvalidUtf8(text);
  if (bad == std::string_view::npos) return;
  SourceLocation where = line_start;
  where.column = static_cast<int>(bad) + 1;
  throw DeckError(where, card, "",
                  internal::InvalidUtf8Message(static_cast<unsigned char>(text[bad])));
}

// Splits one free-field line into tokens. A '$' outside a quoted field starts the comment;
// a '"' at the start of a field quotes it up to the next '"'; a trailing '&' on the last
// unquoted field (or standing alone) marks a continuation.
ScannedLine ScanLine(const std::string& line, const SourceLocation& line_start) {
  ScannedLine scanned;
  size_t i = 0;
  while (i < line.size()) {
    const char c = line[i];
    if (IsSeparator(c)) {
      ++i;
      continue;
    }
    if (c == '$') break;
    Token token;
    token.column = static_cast<int>(i) + 1;
    if (c == '"') {
      const size_t close = line.find('"', i + 1);
      if (close == std::string::npos) {
        SourceLocation where = line_start;
        where.column = token.column;
        throw DeckError(where, "", "", "unterminated quoted field");
      }
      token.text = line.substr(i + 1, close - i - 1);
      token.quoted = true;
      i = close + 1;
    } else {
      while (i < line.size() && !IsSeparator(line[i]) && line[i] != '$') token.text += line[i++];
    }
    scanned.tokens.push_back(std::move(token));
  }
  CheckUtf8(std::string_view(line).substr(0, i), line_start);  // i: the comment's start
  if (!scanned.tokens.empty() && !scanned.tokens.back().quoted &&
      scanned.tokens.back().text.back() == '&') {
    scanned.continued = true;
    scanned.tokens.back().text.pop_back();
    if (scanned.tokens.back().text.empty()) scanned.tokens.pop_back();
  }
  return scanned;
}

class DeckReader {
 public:
  explicit DeckReader(const ReaderOptions& options) : options_(options) {
    for (const auto& [name, value] : options.param_overrides) {
      overrides_[Upper(name)] = value;
    }
  }

  Deck Read(std::string_view text, const std::string& display, const fs::path& dir,
            const fs::path& identity) {
    deck_.file = display;
    if (text.size() > kMaxDeckBytes) throw TooLarge({display, 1, 1}, "", display);
    bytes_left_ = kMaxDeckBytes - text.size();
    const std::vector<std::string> lines = SplitLines(text, display, &lines_left_);
    deck_.end = {display, std::max(1, static_cast<int>(lines.size())), 1};
    for (const auto& [name, value] : overrides_) {
      parameters_[name] = Parameter{value, SourceLocation{}};
    }
    ReadLines(lines, display, dir, identity);
    return std::move(deck_);
  }

 private:
  struct OpenFile {
    std::string display;
    fs::path identity;
  };

  void ReadLines(const std::vector<std::string>& lines, const std::string& display,
                 const fs::path& dir, const fs::path& identity) {
    open_files_.push_back({display, identity});
    size_t i = 0;
    while (i < lines.size()) {
      const int line_number = static_cast<int>(i) + 1;
      const SourceLocation line_start{display, line_number, 1};
      const std::string& line = lines[i];
      ++i;
      if (ReadTitle(line, line_start)) continue;
      ScannedLine scanned = ScanLine(line, line_start);
      if (scanned.tokens.empty() && !scanned.continued) continue;
      if (scanned.tokens.empty()) {
        throw DeckError(line_start, "", "", "continuation line without a card name");
      }
      const Token& name_token = scanned.tokens.front();
      Card card;
      card.where = {display, line_number, name_token.column};
      if (name_token.quoted || !IsCardName(name_token.text)) {
        throw DeckError(card.where, name_token.text, "",
                        "not a card name (a card name begins with a letter, or with digits "
                        "and a letter as 2HL, followed by letters, digits or '_')");
      }
      card.name = Upper(name_token.text);
      std::vector<std::pair<Token, int>> tokens;  // token, line number
      for (size_t k = 1; k < scanned.tokens.size(); ++k) {
        tokens.emplace_back(scanned.tokens[k], line_number);
      }
      int continued_from = line_number;
      while (scanned.continued) {
        bool found = false;
        while (i < lines.size()) {
          const int next_number = static_cast<int>(i) + 1;
          scanned = ScanLine(lines[i], {display, next_number, 1});
          ++i;
          if (scanned.tokens.empty() && !scanned.continued) continue;
          for (Token& token : scanned.tokens) tokens.emplace_back(std::move(token), next_number);
          continued_from = next_number;
          found = true;
          break;
        }
        if (!found) {
          throw DeckError({display, continued_from, 1}, card.name, "",
                          "line ends with '&' but no continuation line follows");
        }
      }
      card.fields = MakeFields(tokens, card, display);
      Dispatch(std::move(card), lines, &i, display, dir);
    }
    open_files_.pop_back();
  }

  // TITLE takes the rest of the line verbatim; returns false if the line is not a TITLE.
  bool ReadTitle(const std::string& line, const SourceLocation& line_start) {
    size_t i = 0;
    while (i < line.size() && IsBlank(line[i])) ++i;
    const size_t name_start = i;
    while (i < line.size() && IsNameChar(line[i])) ++i;
    if (Upper(std::string_view(line).substr(name_start, i - name_start)) != "TITLE") return false;
    if (i < line.size() && !IsBlank(line[i])) return false;
    SourceLocation where = line_start;
    where.column = static_cast<int>(name_start) + 1;
    CheckUtf8(line, line_start, "TITLE");  // the whole line: TITLE has no comment
    if (!deck_.title_where.file.empty()) {
      throw DeckError(where, "TITLE", "",
                      "duplicate card (first given at " + deck_.title_where.ToString() + ")");
    }
    size_t begin = i;
    size_t end = line.size();
    while (begin < end && IsBlank(line[begin])) ++begin;
    while (end > begin && IsBlank(line[end - 1])) --end;
    deck_.title = line.substr(begin, end - begin);
    deck_.title_where = where;
    return true;
  }

  // Turns tokens into fields: NAME=value pairs, then &param substitution.
  std::vector<Field> MakeFields(const std::vector<std::pair<Token, int>>& tokens,
                                const Card& card, const std::string& display) {
    std::vector<Field> fields;
    auto location = [&](size_t k) {
      return SourceLocation{display, tokens[k].second, tokens[k].first.column};
    };
    auto error_at = [&](size_t k, const std::string& message) {
      return DeckError(location(k), card.name, "", message);
    };
    auto set_key = [&](Field* field, const std::string& key, size_t k) {
      if (!IsName(key)) throw error_at(k, "invalid field name '" + key + "' before '='");
      field->key = Upper(key);
    };
    for (size_t k = 0; k < tokens.size(); ++k) {
      const Token& token = tokens[k].first;
      const bool has_next = k + 1 < tokens.size();
      if (token.quoted) {
        fields.push_back({token.text, "", location(k)});
        continue;
      }
      const size_t equals = token.text.find('=');
      if (equals == std::string::npos) {
        fields.push_back({token.text, "", location(k)});
        continue;
      }
      if (token.text == "=") {  // "NAME = value"
        if (fields.empty() || !fields.back().key.empty() || !has_next) {
          throw error_at(k, "'=' must stand between a field name and a value");
        }
        set_key(&fields.back(), fields.back().text, k - 1);
        fields.back().text = tokens[++k].first.text;
        continue;
      }
      if (equals == 0) {  // "NAME =value"
        if (fields.empty() || !fields.back().key.empty()) {
          throw error_at(k, "'=' must stand between a field name and a value");
        }
        set_key(&fields.back(), fields.back().text, k - 1);
        fields.back().text = token.text.substr(1);
        continue;
      }
      Field field{"", "", location(k)};
      set_key(&field, token.text.substr(0, equals), k);
      if (equals + 1 == token.text.size()) {  // "NAME= value"
        if (!has_next) throw error_at(k, "missing value after '" + token.text + "'");
        field.text = tokens[++k].first.text;
      } else {
        field.text = token.text.substr(equals + 1);
      }
      fields.push_back(std::move(field));
    }
    // &param substitution (not for PARAM's own name field).
    const bool is_param = card.name == "PARAM";
    for (size_t k = is_param ? 1 : 0; k < fields.size(); ++k) {
      Field& field = fields[k];
      if (field.text.size() < 2 || field.text[0] != '&' || !IsName(field.text.substr(1))) continue;
      const auto found = parameters_.find(Upper(field.text.substr(1)));
      if (found == parameters_.end()) {
        throw DeckError(field.where, card.name,
                        FieldLabel(field, static_cast<int>(k), static_cast<int>(fields.size())),
                        "undefined parameter '" + field.text + "' (define it with PARAM)");
      }
      field.text = found->second.value;
    }
    return fields;
  }

  void Dispatch(Card card, const std::vector<std::string>& lines, size_t* next_line,
                const std::string& display, const fs::path& dir) {
    if (card.name == "UNITS") return ReadUnits(card);
    if (card.name == "INCLUDE") return ReadInclude(card, dir);
    if (card.name == "PARAM") return ReadParam(card);
    if (card.name == "FORMAT") return ReadFormat(card, lines, next_line, display);
    if (first_data_card_.file.empty()) first_data_card_ = card.where;
    deck_.cards.push_back(std::move(card));
  }

  static void RequireFieldCount(const Card& card, size_t count, const std::string& what) {
    if (card.fields.size() < count) throw DeckError(card.where, card.name, "", "expected " + what);
    if (card.fields.size() > count) {
      throw DeckError(card.fields[count].where, card.name, "",
                      "unexpected field '" + card.fields[count].text + "': expected " + what);
    }
  }

  void ReadUnits(const Card& card) {
    if (!deck_.units_where.file.empty()) {
      throw DeckError(card.where, card.name, "",
                      "duplicate card (first given at " + deck_.units_where.ToString() + ")");
    }
    if (!first_data_card_.file.empty()) {
      throw DeckError(card.where, card.name, "",
                      "must precede all data cards (first data card at " +
                          first_data_card_.ToString() + ")");
    }
    RequireFieldCount(card, 1, "SI or US");
    const std::string system = Upper(card.fields[0].text);
    if (system == "SI") {
      deck_.units = units::UnitSystem::kSi;
    } else if (system == "US") {
      deck_.units = units::UnitSystem::kUs;
    } else {
      throw DeckError(card.fields[0].where, card.name, "system",
                      "expected SI or US, got '" + card.fields[0].text + "'");
    }
    deck_.units_where = card.where;
  }

  void ReadInclude(const Card& card, const fs::path& dir) {
    RequireFieldCount(card, 1, "a file name");
    const Field& field = card.fields[0];
    const fs::path target = dir / fs::path(field.text);
    const std::string display = target.lexically_normal().string();
    std::ifstream stream(target, std::ios::binary);
    std::error_code ec;
    if (!stream || fs::is_directory(target, ec)) {
      throw DeckError(field.where, card.name, "path", "cannot open '" + display + "'");
    }
    const fs::path identity = fs::weakly_canonical(target, ec);
    for (size_t k = 0; k < open_files_.size(); ++k) {
      if (!open_files_[k].identity.empty() && open_files_[k].identity == identity) {
        throw DeckError(field.where, card.name, "path",
                        "include cycle: " + Chain(k, display));
      }
    }
    if (open_files_.size() > static_cast<size_t>(kMaxIncludeDepth)) {
      throw DeckError(field.where, card.name, "path",
                      "nested deeper than the limit of " + std::to_string(kMaxIncludeDepth) +
                          " INCLUDE levels: " + Chain(0, display));
    }
    const std::optional<std::string> text = ReadBounded(stream, bytes_left_);
    if (!text) throw TooLarge(field.where, card.name, display);
    bytes_left_ -= text->size();
    ReadLines(SplitLines(*text, display, &lines_left_), display, target.parent_path(), identity);
  }

  // "a -> b -> c" from open file `first` to `last`; a chain of more than 8 files names the
  // first 3 and the last 4 around "... (N files) ...".
  std::string Chain(size_t first, const std::string& last) const {
    std::vector<std::string> names;
    for (size_t k = first; k < open_files_.size(); ++k) names.push_back(open_files_[k].display);
    names.push_back(last);
    std::string chain;
    for (size_t k = 0; k < names.size(); ++k) {
      if (names.size() > 8 && k == 3) {
        chain += "... (" + std::to_string(names.size() - 7) + " files) ... -> ";
        k = names.size() - 5;
        continue;
      }
      chain += names[k] + (k + 1 < names.size() ? " -> " : "");
    }
    return chain;
  }

  void ReadParam(const Card& card) {
    RequireFieldCount(card, 2, "a parameter name and a value");
    const Field& name_field = card.fields[0];
    if (!name_field.key.empty() || !IsName(name_field.text)) {
      throw DeckError(name_field.where, card.name, "name",
                      "invalid parameter name '" + name_field.text +
                          "' (a name begins with a letter)");
    }
    const std::string name = Upper(name_field.text);
    const auto previous = defined_in_deck_.find(name);
    if (previous != defined_in_deck_.end()) {
      throw DeckError(name_field.where, card.name, "name",
                      "parameter '" + name + "' already defined at " +
                          previous->second.ToString());
    }
    defined_in_deck_[name] = name_field.where;
    deck_.params.push_back(name_field);
    if (overrides_.count(name) != 0) return;  // the override wins
    parameters_[name] = Parameter{card.fields[1].text, name_field.where};
  }

  void ReadFormat(const Card& card, const std::vector<std::string>& lines, size_t* next_line,
                  const std::string& display) {
    RequireFieldCount(card, 1, "FREE or FIXED");
    const std::string mode = Upper(card.fields[0].text);
    if (mode == "FREE") return;
    if (mode != "FIXED") {
      throw DeckError(card.fields[0].where, card.name, "mode",
                      "expected FREE or FIXED, got '" + card.fields[0].text + "'");
    }
    if (!options_.fixed_layout) {
      throw DeckError(card.fields[0].where, card.name, "mode",
                      "this program has no fixed-format layout");
    }
    if (!fixed_where_.file.empty()) {
      throw DeckError(card.fields[0].where, card.name, "mode",
                      "fixed-format records were already read (FORMAT FIXED at " +
                          fixed_where_.ToString() + ")");
    }
    fixed_where_ = card.where;
    std::vector<std::string> rest(lines.begin() + static_cast<std::ptrdiff_t>(*next_line),
                                  lines.end());
    FixedRecordReader records(std::move(rest), display, static_cast<int>(*next_line) + 1);
    options_.fixed_layout(records);
    *next_line += static_cast<size_t>(records.lines_consumed());
    for (const Card& fixed_card : records.cards()) {
      if (first_data_card_.file.empty()) first_data_card_ = fixed_card.where;
      deck_.cards.push_back(fixed_card);
    }
  }

  const ReaderOptions& options_;
  Deck deck_;
  std::map<std::string, std::string> overrides_;
  std::map<std::string, Parameter> parameters_;
  std::map<std::string, SourceLocation> defined_in_deck_;
  std::vector<OpenFile> open_files_;
  SourceLocation first_data_card_;
  SourceLocation fixed_where_;
  size_t bytes_left_ = kMaxDeckBytes;  // of the deck and its included files
  size_t lines_left_ = kMaxDeckLines;
};

fs::path Identity(const fs::path& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) return {};
  return fs::weakly_canonical(path, ec);
}

}  // namespace

Deck ReadDeck(const fs::path& path, const ReaderOptions& options) {
  std::ifstream stream(path, std::ios::binary);
  std::error_code ec;
  if (!stream || fs::is_directory(path, ec)) {
    throw DeckError({path.string(), 1, 1}, "DECK", "", "cannot open '" + path.string() + "'");
  }
  const std::optional<std::string> text = ReadBounded(stream, kMaxDeckBytes);
  if (!text) throw TooLarge({path.string(), 1, 1}, "", path.string());
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  return DeckReader(options).Read(*text, path.string(), dir, Identity(path));
}

Deck ParseDeck(std::string_view text, const std::string& file_name, const fs::path& base_dir,
               const ReaderOptions& options) {
  return DeckReader(options).Read(text, file_name, base_dir, Identity(base_dir / file_name));
}

const std::vector<std::string>& DirectiveNames() {
  static const std::vector<std::string> names = {"TITLE", "UNITS", "INCLUDE", "PARAM", "FORMAT"};
  return names;
}

}  // namespace railfreq::deck
