#pragma once
/// The generic deck reader: card syntax and the reader's own directives.
///
/// Syntax (free field):
///   - one card per line, the card name first (a letter, then letters, digits, '_'; or
///     digits, then such a name, as the report's 2HL — but not a number such as 2E5;
///     case-insensitive, stored upper-case); fields separated by blanks, tabs and/or
///     commas (consecutive separators are one separator: there are no null fields);
///   - NAME=value fields (also "NAME = value"); NAME is stored upper-case in Field::key;
///   - a '"' opening a field quotes it up to the next '"' (quotes removed), for fields
///     with blanks, commas, '$' or '&'; elsewhere '"' is an ordinary character;
///   - '$' outside a quoted field starts a comment to the end of the line;
///   - a line whose last non-comment character is '&' continues on the next line: its
///     fields join the same card, each keeping its own line and column; blank and
///     comment-only lines between are skipped;
///   - blank lines are ignored.
/// Text: UTF-8 (a byte-order mark at the start of a file is skipped); lines end in LF,
/// CRLF or CR alone (old Mac), mixed freely. Every byte outside a comment (TITLE, card
/// names, fields, quoted fields, FORMAT FIXED records) must be well-formed UTF-8, else
/// "file:line:col: error: byte 0x80 is not UTF-8; save the deck as UTF-8"; a comment may
/// hold any byte but NUL (comments are never written to an output). A NUL byte anywhere
/// is an error (a deck is text).
/// Limits (each a located error naming the limit, checked while reading, before the text
/// is kept): kMaxIncludeDepth, kMaxDeckBytes, kMaxDeckLines, kMaxLineBytes.
/// Directives (not returned as cards):
///   TITLE text            the rest of the line verbatim ('$' and '&' included), trimmed
///   UNITS SI | US         default US; at most once, before the first data card
///   INCLUDE path          path relative to the including file; nested up to
///                         kMaxIncludeDepth files deep; cycles are errors
///   PARAM name value      defines &name (names case-insensitive); a whole field "&name"
///                         (or the value of NAME=&name) is replaced by the value text,
///                         keeping the field's location; undefined or redefined: error
///   FORMAT FREE | FIXED   FIXED hands the following lines to the program's fixed-column
///                         layout (ReaderOptions::fixed_layout, fixed_format.h); after its
///                         last record the deck continues in free field
/// Every user error throws DeckError "file:line:column: error: CARD field: message".
#include <cstddef>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "railfreq/deck/deck.h"
#include "railfreq/deck/fixed_format.h"

namespace railfreq::deck {

/// Deepest INCLUDE nesting (the top-level deck is depth 0): 64, 16x the deepest chain of a
/// shipped deck (2) and far below what the reader's recursion could overflow.
inline constexpr int kMaxIncludeDepth = 64;
/// Bytes of the deck and all its included files together: 16 MiB, 3000x the largest shipped
/// deck (5.5 kB); a larger "deck" is a wrong file (a device such as /dev/zero, a binary).
inline constexpr size_t kMaxDeckBytes = 16u << 20;
/// Lines of the deck and all its included files together: 10^6, 5000x the longest shipped
/// deck (about 200 lines); bounds the memory of the line table (a file of newlines).
inline constexpr size_t kMaxDeckLines = 1000000;
/// Bytes of one line: 64 KiB, 500x the longest shipped line (116); a longer card is
/// written over several lines with '&'.
inline constexpr size_t kMaxLineBytes = 64u << 10;

struct ReaderOptions {
  /// Reads a program's FORMAT FIXED records (see FixedRecordReader); empty: FORMAT FIXED
  /// is an error.
  std::function<void(FixedRecordReader&)> fixed_layout;
  /// Values (text) that replace the deck's own PARAM values, or define new ones, e.g. for
  /// a parameter sweep; names case-insensitive.
  std::map<std::string, std::string> param_overrides;
};

/// @throws DeckError on any user error, including an unreadable file or one over a limit.
Deck ReadDeck(const std::filesystem::path& path, const ReaderOptions& options = {});
/// Same from text (any bytes: the entry point for fuzzing); `file_name` is used in
/// messages and INCLUDE is relative to `base_dir`.
Deck ParseDeck(std::string_view text, const std::string& file_name,
               const std::filesystem::path& base_dir = ".", const ReaderOptions& options = {});

/// The directive names handled by the reader itself: TITLE UNITS INCLUDE PARAM FORMAT.
const std::vector<std::string>& DirectiveNames();

}  // namespace railfreq::deck
