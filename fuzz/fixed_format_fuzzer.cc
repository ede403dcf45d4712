// libFuzzer target: FORMAT FIXED records (deck/fixed_format.h) as the TSC decks read them.
// Input: the first line is a list of READ statements separated by ';', each
//   FORMAT=NAME NAME ...   FixedRecordReader::ReadCards (one value per name), or
//   FORMAT#COUNT           FixedRecordReader::ReadArray (COUNT values, clamped to 1..1000);
// the remaining lines are the records. The formats are the programs' own (never user text),
// so a malformed one (std::invalid_argument) or one with a repeat count or width above 999
// is skipped; the records are user text: deck::DeckError is documented, anything else is a
// finding. Each descriptor also reads the record text with ReadFortranField.
#include <cctype>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "fuzz_support.h"
#include "railfreq/deck/deck_error.h"
#include "railfreq/deck/fixed_format.h"

namespace {

std::vector<std::string> Split(const std::string& text, char sep) {
  std::vector<std::string> parts;
  size_t begin = 0;
  for (;;) {
    const size_t end = text.find(sep, begin);
    parts.push_back(text.substr(begin, end == std::string::npos ? std::string::npos : end - begin));
    if (end == std::string::npos) return parts;
    begin = end + 1;
  }
}

// The programs' formats have repeat counts and widths below 100.
bool PlausibleFormat(const std::string& format) {
  int digits = 0;
  for (char c : format) {
    digits = std::isdigit(static_cast<unsigned char>(c)) ? digits + 1 : 0;
    if (digits > 3) return false;
  }
  return !format.empty() && format.size() < 64;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace railfreq;
  const std::string buffer(fuzz::AsText(data, size));
  const size_t nl = buffer.find('\n');
  const std::string program = buffer.substr(0, nl);
  std::vector<std::string> lines;
  if (nl != std::string::npos) lines = Split(buffer.substr(nl + 1), '\n');
  std::vector<std::vector<deck::EditDescriptor>> formats;
  const std::vector<std::string> reads = Split(program, ';');
  if (reads.size() > 32) return -1;
  for (const std::string& read : reads) {
    const std::string format = read.substr(0, read.find_first_of("=#"));
    if (!PlausibleFormat(format)) return -1;
    try {
      formats.push_back(deck::ParseFortranFormat(format));
    } catch (const std::invalid_argument&) {
      return -1;
    }
  }
  // Every descriptor on the first record, field by field.
  if (!lines.empty()) {
    for (const auto& descriptors : formats) {
      size_t column = 0;
      for (const deck::EditDescriptor& d : descriptors) {
        if (column >= lines[0].size()) break;
        deck::ReadFortranField(std::string_view(lines[0]).substr(column, d.width), d);
        column += static_cast<size_t>(d.width);
      }
    }
  }
  try {
    deck::FixedRecordReader records(lines, "fuzz.deck", 2);
    for (const std::string& read : reads) {
      const size_t at = read.find_first_of("=#");
      const std::string format = read.substr(0, at);
      if (at != std::string::npos && read[at] == '#') {
        int count = 1;
        try {
          count = std::stoi(read.substr(at + 1));
        } catch (const std::exception&) {
        }
        count = std::max(1, std::min(count, 1000));
        records.ReadArray(format, "ARRAY", count);
      } else {
        std::vector<std::string> names;
        if (at != std::string::npos) {
          for (const std::string& name : Split(read.substr(at + 1), ' ')) {
            if (!name.empty()) names.push_back(name);
          }
        }
        if (names.empty()) names.push_back("X");
        if (names.size() > 64) names.resize(64);
        records.ReadCards(format, names);
      }
    }
  } catch (const deck::DeckError&) {
  }
  return 0;
}
