// The deck reader's text rules and limits (reader.h): UTF-8 byte-order mark, LF / CRLF / CR
// line ends, the UTF-8 rule outside comments, NUL bytes, and the size, line and INCLUDE
// depth limits. Expected locations are counted by hand from each test's text.
#include "support/deck_error.h"
#include "railfreq/deck/reader.h"

#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "railfreq/deck/fixed_format.h"
#include "support/scratch_files.h"

namespace railfreq::deck {
namespace {

namespace fs = std::filesystem;

std::string ParseError(const std::string& text, const ReaderOptions& options = {}) {
  return testing::DeckErrorOf([&] { ParseDeck(text, "d", ".", options); });
}

void WriteFile(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// Card names and "line:column" of the cards of `deck`.
std::vector<std::string> CardsAndPlaces(const Deck& deck) {
  std::vector<std::string> out;
  for (const Card& card : deck.cards) {
    out.push_back(card.name + "@" + std::to_string(card.where.line) + ":" +
                  std::to_string(card.where.column));
  }
  return out;
}

TEST(DeckTextTest, ByteOrderMarkIsSkipped) {
  const Deck deck = ParseDeck("\xEF\xBB\xBFTITLE probe\nK1 1\n", "d");
  EXPECT_EQ(deck.title, "probe");
  EXPECT_EQ(deck.title_where.ToString(), "d:1:1");
  EXPECT_EQ(CardsAndPlaces(deck), (std::vector<std::string>{"K1@2:1"}));
  // Before a data card too, and only at the start: a BOM later is a character of a card.
  EXPECT_EQ(CardsAndPlaces(ParseDeck("\xEF\xBB\xBFK1 1\n", "d")),
            (std::vector<std::string>{"K1@1:1"}));
  EXPECT_EQ(ParseError("K1 1\n\xEF\xBB\xBFK2 2\n").substr(0, 24),
            "d:2:1: error: \xEF\xBB\xBFK2: not");
}

TEST(DeckTextTest, ByteOrderMarkOfAnIncludedFileIsSkipped) {
  testing::ScratchDirectory dir("deck_text");
  WriteFile(dir.path() / "leaf.inc", "\xEF\xBB\xBFK2 2\r\n");
  const Deck deck = ParseDeck("\xEF\xBB\xBFK1 1\nINCLUDE leaf.inc\n", "d", dir.path());
  EXPECT_EQ(CardsAndPlaces(deck), (std::vector<std::string>{"K1@1:1", "K2@1:1"}));
}

TEST(DeckTextTest, LfCrLfAndCrAloneEndLines) {
  const std::vector<std::string> expected = {"K1@1:1", "K2@3:1", "K3@4:2"};
  EXPECT_EQ(CardsAndPlaces(ParseDeck("K1 1\n$ c\nK2 2\n K3 3\n", "d")), expected);
  EXPECT_EQ(CardsAndPlaces(ParseDeck("K1 1\r\n$ c\r\nK2 2\r\n K3 3\r\n", "d")), expected);
  EXPECT_EQ(CardsAndPlaces(ParseDeck("K1 1\r$ c\rK2 2\r K3 3\r", "d")), expected);
  EXPECT_EQ(CardsAndPlaces(ParseDeck("K1 1\r$ c\r\nK2 2\n K3 3", "d")), expected);
  // CR alone keeps the fields apart (before, a CR-only deck was one line).
  const Deck deck = ParseDeck("BETA 0.1 &\r 0.2\rK1 5\r", "d");
  ASSERT_EQ(deck.cards.size(), 2u);
  ASSERT_EQ(deck.cards[0].fields.size(), 2u);
  EXPECT_EQ(deck.cards[0].fields[1].where.ToString(), "d:2:2");
  EXPECT_EQ(deck.cards[1].fields[0].text, "5");
  EXPECT_EQ(deck.end.ToString(), "d:3:1");
}

void ReadTwoFixedRecords(FixedRecordReader& records) {
  records.ReadCards("2I3", {"NDF", "N1"});
  records.ReadArray("2F5.1", "FL", 2);
}

TEST(DeckTextTest, FixedFormatRecordsTakeEveryLineEnd) {
  ReaderOptions options;
  options.fixed_layout = ReadTwoFixedRecords;
  for (const std::string end : {"\n", "\r\n", "\r"}) {
    const std::string text =
        "FORMAT FIXED" + end + "  1  2" + end + "  0.5 20.0" + end + "K1 3" + end;
    const Deck deck = ParseDeck(text, "d", ".", options);
    ASSERT_EQ(deck.cards.size(), 4u);
    EXPECT_EQ(deck.cards[1].fields[0].text, "2");
    EXPECT_EQ(deck.cards[2].fields[1].text, "20.0");
    EXPECT_EQ(deck.cards[2].fields[1].where.ToString(), "d:3:7");
    EXPECT_EQ(CardsAndPlaces(deck).back(), "K1@4:1");
  }
}

TEST(DeckTextTest, BytesThatAreNotUtf8AreLocatedErrorsOutsideComments) {
  const std::string message = ": byte 0x80 is not UTF-8; save the deck as UTF-8";
  EXPECT_EQ(ParseError("K1 1\nNAME ab\x80z\n"), "d:2:8: error" + message);
  EXPECT_EQ(ParseError("TITLE caf\x80 $ x\n"), "d:1:10: error: TITLE" + message);
  EXPECT_EQ(ParseError("  title $ \x80\n"), "d:1:11: error: TITLE" + message);  // verbatim
  EXPECT_EQ(ParseError("NAME \"a b\x80\"\n"), "d:1:10: error" + message);
  EXPECT_EQ(ParseError("NAME x &\n  \x80\n"), "d:2:3: error" + message);
  // Ill-formed sequences: overlong '/' (C0 AF), a surrogate (ED A0 80), a code point above
  // U+10FFFF (F4 90 80 80), a lead byte without its continuation at the end of the line.
  EXPECT_EQ(ParseError("N \xC0\xAF\n"),
            "d:1:3: error: byte 0xC0 is not UTF-8; save the deck as UTF-8");
  EXPECT_EQ(ParseError("N \xED\xA0\x80\n"),
            "d:1:3: error: byte 0xED is not UTF-8; save the deck as UTF-8");
  EXPECT_EQ(ParseError("N \xF4\x90\x80\x80\n"),
            "d:1:3: error: byte 0xF4 is not UTF-8; save the deck as UTF-8");
  EXPECT_EQ(ParseError("N ab\xC3\n"),
            "d:1:5: error: byte 0xC3 is not UTF-8; save the deck as UTF-8");
  // In a comment any byte but NUL is allowed: comments are not written anywhere.
  EXPECT_EQ(ParseDeck("K1 1 $ caf\xE9 (Latin-1)\n$ \x80\xFF\n", "d").cards.size(), 1u);
  // Well-formed UTF-8 of 2, 3 and 4 bytes is kept verbatim.
  EXPECT_EQ(ParseDeck("TITLE \xC3\xA9 \xE2\x82\xAC \xF0\x9F\x98\x80\n", "d").title,
            "\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x98\x80");
}

TEST(DeckTextTest, FixedFormatRecordsMustBeUtf8BeforeTheirComment) {
  ReaderOptions options;
  options.fixed_layout = ReadTwoFixedRecords;
  EXPECT_EQ(ParseError("FORMAT FIXED\n  1 \x80\n", options),
            "d:2:5: error: byte 0x80 is not UTF-8; save the deck as UTF-8");
  EXPECT_EQ(ParseDeck("FORMAT FIXED\n  1  2 $ \x80\n  0.5 20.0\n", "d", ".", options).cards.size(),
            3u);
}

TEST(DeckTextTest, NulByteIsALocatedErrorEvenInAComment) {
  const std::string message = ": NUL byte (0x00): a deck is text (is this a binary file?)";
  EXPECT_EQ(ParseError(std::string("K1 1\nK2 \0 2\n", 11)), "d:2:4: error" + message);
  EXPECT_EQ(ParseError(std::string("K1 1 $ \0\n", 9)), "d:1:8: error" + message);
}

TEST(DeckTextTest, LineLongerThanTheLimit) {
  const std::string limit = std::to_string(kMaxLineBytes);
  const std::string longest = "K1 1 $" + std::string(kMaxLineBytes - 6, 'x');
  EXPECT_EQ(ParseDeck(longest + "\n", "d").cards.size(), 1u);
  EXPECT_EQ(ParseError("K1 1\n" + longest + "x\n"),
            "d:2:" + std::to_string(kMaxLineBytes + 1) + ": error: line longer than the limit of " +
                limit + " bytes (continue a long card on the next line after '&')");
}

TEST(DeckTextTest, MoreLinesThanTheLimit) {
  // Line 1000001 is the first over the limit (one deck of 10^6 lines is read whole).
  EXPECT_EQ(ParseError(std::string(kMaxDeckLines, '\n') + "K1 1\n"),
            "d:1000001:1: error: the deck and its included files have more than 1000000 lines "
            "(the limit)");
}

TEST(DeckTextTest, DeckLargerThanTheLimit) {
  EXPECT_EQ(kMaxDeckBytes, 16777216u);
  EXPECT_EQ(ParseError(std::string(kMaxDeckBytes + 1, ' ')),
            "d:1:1: error: the deck is larger than the limit of 16 MiB (16777216 bytes) for a "
            "deck and its included files: a deck is a text file of cards");
}

TEST(DeckTextTest, IncludeOfADeviceStopsAtTheLimit) {
  // /dev/zero has no size and no end: it is read with the bound, not until memory runs out.
  EXPECT_EQ(ParseError("K1 1\nINCLUDE /dev/zero\n"),
            "d:2:9: error: INCLUDE path: '/dev/zero' brings the deck and its included files "
            "over the limit of 16 MiB (16777216 bytes)");
  EXPECT_EQ(testing::DeckErrorOf([] { ReadDeck("/dev/zero"); }),
            "/dev/zero:1:1: error: the deck is larger than the limit of 16 MiB (16777216 "
            "bytes) for a deck and its included files: a deck is a text file of cards");
}

TEST(DeckTextTest, IncludedFilesCountTowardsTheSizeLimit) {
  testing::ScratchDirectory dir("deck_text");
  std::string half;  // 8 MiB in lines of 1 KiB
  for (size_t k = 0; k < kMaxDeckBytes / 2 / 1024; ++k) half += std::string(1023, ' ') + "\n";
  WriteFile(dir.path() / "half.inc", half);
  // deck (17 bytes) + 2 x 8 MiB passes the limit at the second INCLUDE, line 2.
  EXPECT_EQ(testing::DeckErrorOf([&] {
              ParseDeck("INCLUDE half.inc\nINCLUDE half.inc\n", "d", dir.path());
            }),
            "d:2:9: error: INCLUDE path: '" + (dir.path() / "half.inc").string() +
                "' brings the deck and its included files over the limit of 16 MiB "
                "(16777216 bytes)");
}

// i0.inc includes i1.inc, …, i<n-1>.inc holds K1 1: a chain n files deep under "d".
void WriteChain(const fs::path& dir, int n) {
  for (int i = 0; i < n; ++i) {
    WriteFile(dir / ("i" + std::to_string(i) + ".inc"),
              i + 1 < n ? "INCLUDE i" + std::to_string(i + 1) + ".inc\n" : "K1 1\n");
  }
}

TEST(DeckTextTest, IncludeDepthLimit) {
  testing::ScratchDirectory dir("deck_text");
  WriteChain(dir.path(), kMaxIncludeDepth);  // i63.inc is at depth 64: accepted
  EXPECT_EQ(ParseDeck("INCLUDE i0.inc\n", "d", dir.path()).cards.size(), 1u);
  WriteChain(dir.path(), kMaxIncludeDepth + 1);  // i64.inc at depth 65: refused
  const std::string p = dir.path().string() + "/";
  EXPECT_EQ(testing::DeckErrorOf([&] { ParseDeck("INCLUDE i0.inc\n", "d", dir.path()); }),
            p + "i63.inc:1:9: error: INCLUDE path: nested deeper than the limit of 64 INCLUDE "
                "levels: d -> " + p + "i0.inc -> " + p + "i1.inc -> ... (59 files) ... -> " + p +
                "i61.inc -> " + p + "i62.inc -> " + p + "i63.inc -> " + p + "i64.inc");
}

TEST(DeckTextTest, DeepIncludeChainOfTheReproducerIsRefusedQuickly) {
  // robustness #3: 4000 nested files crashed the reader (stack overflow); now the 65th stops
  // it, so a chain of 300 (the reader never opens more than 66 of them) stands for it.
  testing::ScratchDirectory dir("deck_text");
  WriteChain(dir.path(), 300);
  const std::string error =
      testing::DeckErrorOf([&] { ParseDeck("INCLUDE i0.inc\n", "d", dir.path()); });
  EXPECT_NE(error.find("i63.inc:1:9: error: INCLUDE path: nested deeper than the limit of 64"),
            std::string::npos)
      << error;
}

}  // namespace
}  // namespace railfreq::deck
