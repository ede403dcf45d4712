// Deck syntax and the reader's directives. Expected locations are counted by hand from
// the deck text in each test (columns are 1-based).
#include "support/deck_error.h"
#include "railfreq/deck/reader.h"

#include <filesystem>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "railfreq/deck/deck_error.h"

namespace railfreq::deck {
namespace {

namespace fs = std::filesystem;

const fs::path kDataDir = fs::path(RAILFREQ_SOURCE_DIR) / "tests" / "deck" / "data";

template <typename F>
std::string ErrorOf(F&& parse) {
  return testing::DeckErrorOf(std::forward<F>(parse));
}

std::string ParseError(const std::string& text, const ReaderOptions& options = {}) {
  return ErrorOf([&] { ParseDeck(text, "d", ".", options); });
}

TEST(DeckReaderTest, CardsFieldsCommasAndComments) {
  const Deck deck = ParseDeck("k1 1.5, 2 $ comment, 3\n\n   $ only a comment\nBeta,0.1\n", "d");
  ASSERT_EQ(deck.cards.size(), 2u);
  const Card& k1 = deck.cards[0];
  EXPECT_EQ(k1.name, "K1");
  EXPECT_EQ(k1.where.ToString(), "d:1:1");
  ASSERT_EQ(k1.fields.size(), 2u);
  EXPECT_EQ(k1.fields[0].text, "1.5");
  EXPECT_EQ(k1.fields[0].where.ToString(), "d:1:4");
  EXPECT_EQ(k1.fields[1].text, "2");
  EXPECT_EQ(k1.fields[1].where.ToString(), "d:1:9");
  EXPECT_EQ(deck.cards[1].name, "BETA");
  ASSERT_EQ(deck.cards[1].fields.size(), 1u);
  EXPECT_EQ(deck.cards[1].fields[0].where.ToString(), "d:4:6");
}

TEST(DeckReaderTest, ConsecutiveSeparatorsAreOneAndCrLfIsAccepted) {
  const Deck deck = ParseDeck("FL 1,, 2 ,\t3\r\nK1 4\r\n", "d");
  ASSERT_EQ(deck.cards.size(), 2u);
  ASSERT_EQ(deck.cards[0].fields.size(), 3u);
  EXPECT_EQ(deck.cards[0].fields[2].text, "3");
  EXPECT_EQ(deck.cards[1].fields[0].text, "4");
}

TEST(DeckReaderTest, ContinuationJoinsFieldsKeepingTheirLocations) {
  const Deck deck = ParseDeck(
      "BETA 0.1 0.2 &\n"
      "$ a comment line between\n"
      "\n"
      "   0.3, 0.4&\n"
      "0.5\n"
      "K1 5\n",
      "d");
  ASSERT_EQ(deck.cards.size(), 2u);
  const Card& beta = deck.cards[0];
  ASSERT_EQ(beta.fields.size(), 5u);
  EXPECT_EQ(beta.fields[1].where.ToString(), "d:1:10");
  EXPECT_EQ(beta.fields[2].text, "0.3");
  EXPECT_EQ(beta.fields[2].where.ToString(), "d:4:4");
  EXPECT_EQ(beta.fields[3].text, "0.4");
  EXPECT_EQ(beta.fields[3].where.ToString(), "d:4:9");
  EXPECT_EQ(beta.fields[4].where.ToString(), "d:5:1");
  EXPECT_EQ(deck.cards[1].where.ToString(), "d:6:1");
}

TEST(DeckReaderTest, ContinuationAtEndOfFileIsAnError) {
  EXPECT_EQ(ParseError("K2 1\nBETA 0.1 &\n$ nothing follows\n"),
            "d:2:1: error: BETA: line ends with '&' but no continuation line follows");
}

TEST(DeckReaderTest, NameEqualsValueFields) {
  const Deck deck = ParseDeck("OPT opt2=F OPT1 = T X= 3 Y =4\n", "d");
  ASSERT_EQ(deck.cards.size(), 1u);
  const auto& f = deck.cards[0].fields;
  ASSERT_EQ(f.size(), 4u);
  EXPECT_EQ(f[0].key, "OPT2");
  EXPECT_EQ(f[0].text, "F");
  EXPECT_EQ(f[0].where.column, 5);
  EXPECT_EQ(f[1].key, "OPT1");
  EXPECT_EQ(f[1].text, "T");
  EXPECT_EQ(f[1].where.column, 12);
  EXPECT_EQ(f[2].key, "X");
  EXPECT_EQ(f[2].text, "3");
  EXPECT_EQ(f[2].where.column, 21);
  EXPECT_EQ(f[3].key, "Y");
  EXPECT_EQ(f[3].text, "4");
  EXPECT_EQ(f[3].where.column, 26);
}

TEST(DeckReaderTest, MisplacedEqualsIsAnError) {
  EXPECT_EQ(ParseError("OPT = T\n"),
            "d:1:5: error: OPT: '=' must stand between a field name and a value");
  EXPECT_EQ(ParseError("OPT 1X=T\n"), "d:1:5: error: OPT: invalid field name '1X' before '='");
}

TEST(DeckReaderTest, QuotedFieldKeepsBlanksCommasAndDollar) {
  const Deck deck = ParseDeck("NAME \"a b, c $d\" x\n", "d");
  ASSERT_EQ(deck.cards[0].fields.size(), 2u);
  EXPECT_EQ(deck.cards[0].fields[0].text, "a b, c $d");
  EXPECT_EQ(deck.cards[0].fields[0].where.column, 6);
  EXPECT_EQ(deck.cards[0].fields[1].where.column, 18);
  EXPECT_EQ(ParseError("K1 \"abc\n"), "d:1:4: error: unterminated quoted field");
}

TEST(DeckReaderTest, DollarEndsAFieldAndQuotesOnlyOpenAField) {
  const Deck deck = ParseDeck("NAME a\"b $ c \"d\nK1 5$no space\nK2 \"x&\"\n", "d");
  ASSERT_EQ(deck.cards.size(), 3u);
  ASSERT_EQ(deck.cards[0].fields.size(), 1u);
  EXPECT_EQ(deck.cards[0].fields[0].text, "a\"b");
  ASSERT_EQ(deck.cards[1].fields.size(), 1u);
  EXPECT_EQ(deck.cards[1].fields[0].text, "5");
  EXPECT_EQ(deck.cards[2].fields[0].text, "x&");  // a quoted '&' does not continue the line
}

TEST(DeckReaderTest, TitleIsTheRestOfTheLineVerbatim) {
  const Deck deck = ParseDeck("  title  Car 1 $5 & more  \nK1 1\n", "d");
  EXPECT_EQ(deck.title, "Car 1 $5 & more");
  EXPECT_EQ(deck.title_where.ToString(), "d:1:3");
  ASSERT_EQ(deck.cards.size(), 1u);
  EXPECT_EQ(ParseError("TITLE a\nTITLE b\n"),
            "d:2:1: error: TITLE: duplicate card (first given at d:1:1)");
}

TEST(DeckReaderTest, UnitsDefaultUsAndSiSelectable) {
  EXPECT_EQ(ParseDeck("K1 1\n", "d").units, units::UnitSystem::kUs);
  EXPECT_TRUE(ParseDeck("K1 1\n", "d").units_where.file.empty());
  const Deck si = ParseDeck("UNITS si\nK1 1\n", "d");
  EXPECT_EQ(si.units, units::UnitSystem::kSi);
  EXPECT_EQ(si.units_where.ToString(), "d:1:1");
  EXPECT_EQ(ParseDeck("UNITS US\n", "d").units, units::UnitSystem::kUs);
}

TEST(DeckReaderTest, UnitsErrors) {
  EXPECT_EQ(ParseError("UNITS CGS\n"), "d:1:7: error: UNITS system: expected SI or US, got 'CGS'");
  EXPECT_EQ(ParseError("K1 1\nUNITS SI\n"),
            "d:2:1: error: UNITS: must precede all data cards (first data card at d:1:1)");
  EXPECT_EQ(ParseError("UNITS SI\nUNITS US\n"),
            "d:2:1: error: UNITS: duplicate card (first given at d:1:1)");
  EXPECT_EQ(ParseError("UNITS\n"), "d:1:1: error: UNITS: expected SI or US");
}

TEST(DeckReaderTest, IncludeIsRelativeToTheIncludingFile) {
  const fs::path main = kDataDir / "include_main.deck";
  const Deck deck = ReadDeck(main);
  EXPECT_EQ(deck.title, "Include test");
  ASSERT_EQ(deck.cards.size(), 3u);
  const std::string child = (kDataDir / "sub/child.deck").lexically_normal().string();
  const std::string leaf = (kDataDir / "include_leaf.deck").lexically_normal().string();
  EXPECT_EQ(deck.cards[0].name, "K2");
  EXPECT_EQ(deck.cards[0].where.ToString(), child + ":2:1");
  EXPECT_EQ(deck.cards[1].name, "W1");
  EXPECT_EQ(deck.cards[1].where.ToString(), leaf + ":1:1");
  EXPECT_EQ(deck.cards[2].name, "K1");
  EXPECT_EQ(deck.cards[2].where.ToString(), main.string() + ":4:1");
  // The deck's end is the top-level file's.
  EXPECT_EQ(deck.end.ToString(), main.string() + ":4:1");
}

TEST(DeckReaderTest, IncludeFromTextIsRelativeToBaseDir) {
  const Deck deck = ParseDeck("INCLUDE include_leaf.deck\n", "text.deck", kDataDir);
  ASSERT_EQ(deck.cards.size(), 1u);
  EXPECT_EQ(deck.cards[0].name, "W1");
}

TEST(DeckReaderTest, MissingIncludeIsReportedAtThePathField) {
  EXPECT_EQ(ParseError("K1 1\nINCLUDE   missing.deck\n"),
            "d:2:11: error: INCLUDE path: cannot open 'missing.deck'");
  EXPECT_EQ(ParseError("INCLUDE\n"), "d:1:1: error: INCLUDE: expected a file name");
  EXPECT_EQ(ParseError("INCLUDE a b\n"),
            "d:1:11: error: INCLUDE: unexpected field 'b': expected a file name");
}

TEST(DeckReaderTest, IncludeCycleIsDetected) {
  const fs::path a = kDataDir / "cycle_a.deck";
  const std::string b = (kDataDir / "cycle_b.deck").lexically_normal().string();
  const std::string a_again = a.lexically_normal().string();
  EXPECT_EQ(ErrorOf([&] { ReadDeck(a); }), b + ":2:9: error: INCLUDE path: include cycle: " +
                                               a.string() + " -> " + b + " -> " + a_again);
}

TEST(DeckReaderTest, ParamSubstitutesWholeFieldsKeepingTheirLocation) {
  const Deck deck = ParseDeck(
      "PARAM ks 2.5E4\n"
      "PARAM B &KS\n"
      "K1 &KS, 7\n"
      "OPT OPT2=&ks\n"
      "K2 &b\n"
      "NAME x&KS\n",
      "d");
  ASSERT_EQ(deck.cards.size(), 4u);  // PARAM cards are not data cards
  EXPECT_EQ(deck.cards[0].fields[0].text, "2.5E4");
  EXPECT_EQ(deck.cards[0].fields[0].where.ToString(), "d:3:4");
  EXPECT_EQ(deck.cards[1].fields[0].key, "OPT2");
  EXPECT_EQ(deck.cards[1].fields[0].text, "2.5E4");
  EXPECT_EQ(deck.cards[2].fields[0].text, "2.5E4");
  EXPECT_EQ(deck.cards[3].fields[0].text, "x&KS");  // only whole fields are references
}

TEST(DeckReaderTest, ParamErrors) {
  EXPECT_EQ(ParseError("K1 &KX\n"),
            "d:1:4: error: K1 value: undefined parameter '&KX' (define it with PARAM)");
  EXPECT_EQ(ParseError("K1 1 &KX\n"),
            "d:1:6: error: K1 value 2: undefined parameter '&KX' (define it with PARAM)");
  EXPECT_EQ(ParseError("K1 &A\nPARAM A 1\n"),
            "d:1:4: error: K1 value: undefined parameter '&A' (define it with PARAM)");
  EXPECT_EQ(ParseError("PARAM A 1\nPARAM a 2\n"),
            "d:2:7: error: PARAM name: parameter 'A' already defined at d:1:7");
  EXPECT_EQ(ParseError("PARAM 1x 2\n"),
            "d:1:7: error: PARAM name: invalid parameter name '1x' (a name begins with a letter)");
  EXPECT_EQ(ParseError("PARAM A\n"), "d:1:1: error: PARAM: expected a parameter name and a value");
}

TEST(DeckReaderTest, ParamOverridesWinOverTheDeck) {
  ReaderOptions options;
  options.param_overrides["ks"] = "9";
  options.param_overrides["NEW"] = "3";
  const Deck deck = ParseDeck("PARAM KS 1\nK1 &ks\nK2 &new\n", "d", ".", options);
  EXPECT_EQ(deck.cards[0].fields[0].text, "9");
  EXPECT_EQ(deck.cards[1].fields[0].text, "3");
  // Deck::params: the deck's PARAM names as written, overridden or not; NEW is not a card.
  ASSERT_EQ(deck.params.size(), 1u);
  EXPECT_EQ(deck.params[0].text, "KS");
  EXPECT_EQ(deck.params[0].where.ToString(), "d:1:7");
}

TEST(DeckReaderTest, ParamNamesAreListedInTheOrderRead) {
  const Deck deck = ParseDeck("PARAM kY 1\nK1 &ky\nPARAM lam &KY\n", "d");
  ASSERT_EQ(deck.params.size(), 2u);
  EXPECT_EQ(deck.params[0].text, "kY");
  EXPECT_EQ(deck.params[1].text, "lam");
  EXPECT_EQ(deck.params[1].where.ToString(), "d:3:7");
}

TEST(DeckReaderTest, LineMustStartWithACardName) {
  EXPECT_EQ(ParseError("K1 1\n 12.5 3\n"),
            "d:2:2: error: 12.5: not a card name (a card name begins with a letter, or with "
            "digits and a letter as 2HL, followed by letters, digits or '_')");
  // Digits then a letter is a name (the report's 2HL, 2L, 2B); a number is not.
  EXPECT_EQ(ParseError("K1 1\n2E5 3\n"),
            "d:2:1: error: 2E5: not a card name (a card name begins with a letter, or with "
            "digits and a letter as 2HL, followed by letters, digits or '_')");
  EXPECT_EQ(ParseError("K1 1\n2_ 3\n"),
            "d:2:1: error: 2_: not a card name (a card name begins with a letter, or with "
            "digits and a letter as 2HL, followed by letters, digits or '_')");
}

TEST(DeckReaderTest, CardNamesMayStartWithDigits) {
  const Deck deck = ParseDeck("2hl 8.5\n2L 4.83, 12B_x 3\n", "d");
  ASSERT_EQ(deck.cards.size(), 2u);
  EXPECT_EQ(deck.cards[0].name, "2HL");
  EXPECT_EQ(deck.cards[0].fields[0].text, "8.5");
  EXPECT_EQ(deck.cards[1].name, "2L");
  EXPECT_EQ(deck.cards[1].fields.size(), 3u);
  EXPECT_EQ(deck.cards[1].fields[1].text, "12B_x");
}

TEST(DeckReaderTest, FormatDirective) {
  EXPECT_EQ(ParseDeck("FORMAT FREE\nK1 1\n", "d").cards.size(), 1u);
  EXPECT_EQ(ParseError("FORMAT WIDE\n"),
            "d:1:8: error: FORMAT mode: expected FREE or FIXED, got 'WIDE'");
  EXPECT_EQ(ParseError("FORMAT FIXED\n"),
            "d:1:8: error: FORMAT mode: this program has no fixed-format layout");
}

TEST(DeckReaderTest, EndIsTheLastLineOfTheDeck) {
  EXPECT_EQ(ParseDeck("K1 1\nK2 2\n", "d").end.ToString(), "d:2:1");
  EXPECT_EQ(ParseDeck("K1 1\nK2 2", "d").end.ToString(), "d:2:1");
  EXPECT_EQ(ParseDeck("K1 1\n\n\n", "d").end.ToString(), "d:3:1");
  EXPECT_EQ(ParseDeck("", "d").end.ToString(), "d:1:1");
}

TEST(DeckReaderTest, UnreadableDeckFile) {
  EXPECT_EQ(ErrorOf([] { ReadDeck("/nonexistent/x.deck"); }),
            "/nonexistent/x.deck:1:1: error: DECK: cannot open '/nonexistent/x.deck'");
}

TEST(DeckReaderTest, DirectiveNames) {
  EXPECT_EQ(DirectiveNames(),
            (std::vector<std::string>{"TITLE", "UNITS", "INCLUDE", "PARAM", "FORMAT"}));
}

TEST(DeckErrorTest, WhatHasLocationCardFieldAndMessage) {
  const DeckError with_field({"f.deck", 3, 7}, "K1", "value 2", "must be > 0, got -1");
  EXPECT_STREQ(with_field.what(), "f.deck:3:7: error: K1 value 2: must be > 0, got -1");
  EXPECT_EQ(with_field.card(), "K1");
  EXPECT_EQ(with_field.field(), "value 2");
  EXPECT_EQ(with_field.message(), "must be > 0, got -1");
  EXPECT_EQ(with_field.where().line, 3);
  const DeckError whole_card({"f.deck", 1, 1}, "K1", "", "duplicate card");
  EXPECT_STREQ(whole_card.what(), "f.deck:1:1: error: K1: duplicate card");
}

}  // namespace
}  // namespace railfreq::deck
