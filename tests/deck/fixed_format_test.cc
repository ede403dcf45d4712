// FORMAT FIXED: Fortran edit descriptors, implied decimals, records and format reversion.
// Records are built with Rjust so that each field's columns are explicit in the test.
#include "support/deck_error.h"
#include "railfreq/deck/fixed_format.h"

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "railfreq/deck/deck_error.h"
#include "railfreq/deck/field_value.h"
#include "railfreq/deck/reader.h"

namespace railfreq::deck {
namespace {

template <typename F>
std::string ErrorOf(F&& parse) {
  return testing::DeckErrorOf(std::forward<F>(parse));
}

// `text` right-justified in `width` columns.
std::string Rjust(const std::string& text, size_t width) {
  return std::string(width - text.size(), ' ') + text;
}

EditDescriptor F(int w, int d) { return {'F', w, d}; }

TEST(DeckFixedFormatTest, ParsesEditDescriptors) {
  const std::vector<EditDescriptor> three = ParseFortranFormat("3I2");
  ASSERT_EQ(three.size(), 3u);
  EXPECT_EQ(three[2].kind, 'I');
  EXPECT_EQ(three[2].width, 2);
  const std::vector<EditDescriptor> mixed = ParseFortranFormat("(F10.5, I10, 2X, E10.2, 2L6)");
  ASSERT_EQ(mixed.size(), 6u);
  EXPECT_EQ(mixed[0].kind, 'F');
  EXPECT_EQ(mixed[0].decimals, 5);
  EXPECT_EQ(mixed[1].kind, 'I');
  EXPECT_EQ(mixed[2].kind, 'X');
  EXPECT_EQ(mixed[2].width, 2);
  EXPECT_EQ(mixed[3].kind, 'F');  // E reads as F
  EXPECT_EQ(mixed[3].decimals, 2);
  EXPECT_EQ(mixed[5].kind, 'L');
  EXPECT_EQ(mixed[5].width, 6);
  EXPECT_EQ(ParseFortranFormat("8F10.4").size(), 8u);
  // A number beyond any card format (fuzz: "I1001211210…" overflowed int): malformed.
  EXPECT_EQ(ParseFortranFormat("999X,I2").size(), 2u);
  for (const char* bad : {"", "F10", "3Q2", "I", "F10.5,", "2X", "0I2", "F.5", "I1000",
                          "F10.1001211210", "99999999999I2"}) {
    EXPECT_THROW(ParseFortranFormat(bad), std::invalid_argument) << bad;
  }
}

TEST(DeckFixedFormatTest, ImpliedDecimalsOfFwd) {
  // No decimal point: the last d digits are the fraction.
  EXPECT_EQ(ReadFortranField("  12345", F(7, 3)), "12.345");
  EXPECT_EQ(ReadFortranField("     -5", F(7, 3)), "-0.005");
  EXPECT_EQ(ReadFortranField("    800", F(7, 0)), "800");
  EXPECT_EQ(ReadFortranField("      12", F(8, 4)), "0.0012");
  // An explicit point overrides d.
  EXPECT_EQ(ReadFortranField("    1.5", F(7, 3)), "1.5");
  EXPECT_EQ(ReadFortranField("  80.  ", F(7, 3)), "80");
  // Exponents: letter E or D, or a bare sign; implied decimals apply to the mantissa.
  EXPECT_EQ(ReadFortranField("12345E2", F(7, 3)), "12.345E2");
  EXPECT_EQ(ReadFortranField(" 1.5D3 ", F(7, 3)), "1.5E3");
  EXPECT_EQ(ReadFortranField("  15+2 ", F(7, 1)), "1.5E+2");
  // Blank field = 0; embedded blanks ignored (BN).
  EXPECT_EQ(ReadFortranField("       ", F(7, 3)), "0");
  EXPECT_EQ(ReadFortranField(" 1 2 3", F(6, 1)), "12.3");
  // Not a number: passed through, trimmed, for schema validation to report.
  EXPECT_EQ(ReadFortranField("  ab   ", F(7, 3)), "ab");
  EXPECT_EQ(ReadFortranField(" 1.2.3 ", F(7, 3)), "1.2.3");
}

TEST(DeckFixedFormatTest, ImpliedDecimalsGiveTheRightNumber) {
  EXPECT_EQ(ParseReal(ReadFortranField("  12345", F(7, 3))).value(), 12.345);
  EXPECT_EQ(ParseReal(ReadFortranField("12345E2", F(7, 3))).value(), 1234.5);
  EXPECT_EQ(ParseReal(ReadFortranField("       ", F(7, 3))).value(), 0.0);
  EXPECT_EQ(ParseReal(ReadFortranField("    -25", F(10, 4))).value(), -0.0025);
}

TEST(DeckFixedFormatTest, IntegerAndLogicalFields) {
  const EditDescriptor i2{'I', 2, 0};
  const EditDescriptor l6{'L', 6, 0};
  EXPECT_EQ(ReadFortranField(" 7", i2), "7");
  EXPECT_EQ(ReadFortranField("  ", i2), "0");
  EXPECT_EQ(ReadFortranField("+3", i2), "3");
  EXPECT_EQ(ReadFortranField("-3", i2), "-3");
  EXPECT_EQ(ReadFortranField("2.", i2), "2.");  // rejected later: "expected an integer"
  EXPECT_EQ(ReadFortranField(".TRUE.", l6), "T");
  EXPECT_EQ(ReadFortranField("     t", l6), "T");
  EXPECT_EQ(ReadFortranField(" FALSE", l6), "F");
  EXPECT_EQ(ReadFortranField("      ", l6), "F");
  EXPECT_EQ(ReadFortranField("   yes", l6), "yes");
}

TEST(DeckFixedFormatTest, ReadCardsLocatesEachFieldAtItsFirstNonBlankColumn) {
  FixedRecordReader records({" 2 1 3", " 12345"}, "d", 5);
  const std::vector<Card> cards = records.ReadCards("3I2", {"NDF", "IFREQ", "N1"});
  ASSERT_EQ(cards.size(), 3u);
  EXPECT_EQ(cards[0].name, "NDF");
  EXPECT_EQ(cards[0].fields[0].text, "2");
  EXPECT_EQ(cards[0].fields[0].where.ToString(), "d:5:2");
  EXPECT_EQ(cards[1].fields[0].where.ToString(), "d:5:4");
  EXPECT_EQ(cards[2].fields[0].text, "3");
  EXPECT_EQ(cards[2].where.ToString(), "d:5:6");
  const std::vector<Card> next = records.ReadCards("F6.2", {"X"});
  EXPECT_EQ(next[0].fields[0].text, "123.45");
  EXPECT_EQ(next[0].fields[0].where.ToString(), "d:6:2");
  EXPECT_EQ(records.cards().size(), 4u);
  EXPECT_EQ(records.lines_consumed(), 2);
}

TEST(DeckFixedFormatTest, ShortRecordsArePaddedWithBlanks) {
  FixedRecordReader records({"  5"}, "d", 1);
  const std::vector<Card> cards = records.ReadCards("I2,I2,F5.2", {"A", "B", "C"});
  EXPECT_EQ(cards[0].fields[0].text, "0");
  EXPECT_EQ(cards[0].fields[0].where.column, 1);
  EXPECT_EQ(cards[1].fields[0].text, "5");
  EXPECT_EQ(cards[1].fields[0].where.column, 3);
  EXPECT_EQ(cards[2].fields[0].text, "0");
  EXPECT_EQ(cards[2].fields[0].where.column, 5);
}

TEST(DeckFixedFormatTest, ArraysContinueOnTheNextRecordByFormatReversion) {
  std::string first;
  for (int k = 1; k <= 8; ++k) first += Rjust(std::to_string(k) + ".5", 10);
  const std::string second = Rjust("9.5", 10) + Rjust("105", 10);  // 105 → 0.0105 (F10.4)
  FixedRecordReader records({first, "$ comment between records", "", second}, "d", 10);
  const Card fl = records.ReadArray("8F10.4", "FL", 10);
  ASSERT_EQ(fl.fields.size(), 10u);
  EXPECT_EQ(fl.name, "FL");
  EXPECT_EQ(fl.fields[0].text, "1.5");
  EXPECT_EQ(fl.fields[0].where.ToString(), "d:10:8");
  EXPECT_EQ(fl.fields[7].text, "8.5");
  EXPECT_EQ(fl.fields[7].where.ToString(), "d:10:78");
  EXPECT_EQ(fl.fields[8].text, "9.5");
  EXPECT_EQ(fl.fields[8].where.ToString(), "d:13:8");
  EXPECT_EQ(fl.fields[9].text, "0.0105");
  EXPECT_EQ(fl.fields[9].where.ToString(), "d:13:18");
  EXPECT_EQ(records.lines_consumed(), 4);
}

TEST(DeckFixedFormatTest, DollarEndsARecordAndBlankLinesAreSkipped) {
  FixedRecordReader records({"", "   $ comment", " 2 $ trailing comment"}, "d", 1);
  const std::vector<Card> cards = records.ReadCards("I2", {"NDF"});
  EXPECT_EQ(cards[0].fields[0].text, "2");
  EXPECT_EQ(cards[0].fields[0].where.ToString(), "d:3:2");
  EXPECT_EQ(records.lines_consumed(), 3);
}

TEST(DeckFixedFormatTest, TextAfterTheLastFieldReadIsAnError) {
  FixedRecordReader records({" 2 1   9"}, "d", 4);
  EXPECT_EQ(ErrorOf([&] { records.ReadCards("2I2", {"NDF", "IFREQ"}); }),
            "d:4:8: error: IFREQ: unexpected text '9' after column 4 of a fixed-format record "
            "(format 2I2)");
}

TEST(DeckFixedFormatTest, RunningOutOfRecordsIsAnError) {
  FixedRecordReader records({" 2"}, "d", 3);
  records.ReadCards("I2", {"NDF"});
  EXPECT_EQ(ErrorOf([&] { records.ReadArray("7I4", "DF", 2); }),
            "d:3:1: error: DF: end of file while reading fixed-format record DF(1..2) "
            "(format 7I4)");
  FixedRecordReader none({}, "e", 8);
  EXPECT_EQ(ErrorOf([&] { none.ReadCards("3F7.3", {"V", "L", "A2"}); }),
            "e:7:1: error: V: end of file while reading fixed-format record V L A2 "
            "(format 3F7.3)");
}

TEST(DeckFixedFormatTest, TabsAreRejected) {
  FixedRecordReader records({"\t2"}, "d", 3);
  EXPECT_EQ(ErrorOf([&] { records.ReadCards("I2", {"NDF"}); }),
            "d:3:1: error: NDF: tab character in a fixed-format record (columns would be "
            "ambiguous)");
}

// A small program layout: record 1 "N" (I2), record 2 X(1..N) (3F5.1).
void TinyLayout(FixedRecordReader& records) {
  const std::vector<Card> n = records.ReadCards("I2", {"N"});
  records.ReadArray("3F5.1", "X", std::stoi(n[0].fields[0].text));
}

TEST(DeckFixedFormatTest, ReaderHandsFormatFixedToTheLayoutThenContinuesFreeField) {
  ReaderOptions options;
  options.fixed_layout = TinyLayout;
  const Deck deck = ParseDeck(
      "TITLE fixed\n"
      "UNITS SI\n"
      "FORMAT FIXED\n"
      " 4\n"
      "   15  2.5 -3.0\n"
      "   40\n"
      "K1 5 $ free field again\n",
      "d", ".", options);
  EXPECT_EQ(deck.title, "fixed");
  EXPECT_EQ(deck.units, units::UnitSystem::kSi);
  ASSERT_EQ(deck.cards.size(), 3u);
  EXPECT_EQ(deck.cards[0].name, "N");
  EXPECT_EQ(deck.cards[0].where.ToString(), "d:4:2");
  const Card& x = deck.cards[1];
  ASSERT_EQ(x.fields.size(), 4u);
  EXPECT_EQ(x.fields[0].text, "1.5");
  EXPECT_EQ(x.fields[1].text, "2.5");
  EXPECT_EQ(x.fields[2].text, "-3.0");
  EXPECT_EQ(x.fields[2].where.ToString(), "d:5:12");
  EXPECT_EQ(x.fields[3].text, "4.0");
  EXPECT_EQ(x.fields[3].where.ToString(), "d:6:4");
  EXPECT_EQ(deck.cards[2].name, "K1");
  EXPECT_EQ(deck.cards[2].where.ToString(), "d:7:1");
}

TEST(DeckFixedFormatTest, FormatFixedOnlyOnceAndUnitsFirst) {
  ReaderOptions options;
  options.fixed_layout = TinyLayout;
  EXPECT_EQ(ErrorOf([&] {
              ParseDeck("FORMAT FIXED\n 1\n  1.0\nFORMAT FIXED\n 1\n  1.0\n", "d", ".", options);
            }),
            "d:4:8: error: FORMAT mode: fixed-format records were already read (FORMAT FIXED at "
            "d:1:1)");
  EXPECT_EQ(ErrorOf([&] { ParseDeck("FORMAT FIXED\n 1\n  1.0\nUNITS SI\n", "d", ".", options); }),
            "d:4:1: error: UNITS: must precede all data cards (first data card at d:2:2)");
}

}  // namespace
}  // namespace railfreq::deck
