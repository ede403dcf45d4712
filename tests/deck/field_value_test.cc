#include "railfreq/deck/field_value.h"

#include <gtest/gtest.h>

namespace railfreq::deck {
namespace {

TEST(DeckFieldValueTest, RealSpellings) {
  EXPECT_EQ(ParseReal("1.5").value(), 1.5);
  EXPECT_EQ(ParseReal("-2").value(), -2.0);
  EXPECT_EQ(ParseReal("+3.25").value(), 3.25);
  EXPECT_EQ(ParseReal(".5").value(), 0.5);
  EXPECT_EQ(ParseReal("5.").value(), 5.0);
  EXPECT_EQ(ParseReal("2.5E4").value(), 25000.0);
  EXPECT_EQ(ParseReal("2.5e-1").value(), 0.25);
  EXPECT_EQ(ParseReal("1.5D3").value(), 1500.0);  // Fortran double-precision exponent
  EXPECT_EQ(ParseReal("1d+2").value(), 100.0);
}

TEST(DeckFieldValueTest, RealRejections) {
  for (const char* bad : {"", "abc", "1.2.3", "1e", "e5", "+", ".", "inf", "nan", "0x10",
                          "1,5", "1.5f", "--1", "1e400"}) {
    EXPECT_FALSE(ParseReal(bad).has_value()) << bad;
  }
}

TEST(DeckFieldValueTest, Integers) {
  EXPECT_EQ(ParseInteger("7").value(), 7);
  EXPECT_EQ(ParseInteger("-7").value(), -7);
  EXPECT_EQ(ParseInteger("+7").value(), 7);
  for (const char* bad : {"", "2.5", "2.", "1e3", "+-3", "-", "x", "99999999999999999999"}) {
    EXPECT_FALSE(ParseInteger(bad).has_value()) << bad;
  }
}

TEST(DeckFieldValueTest, Logicals) {
  for (const char* yes : {"T", "t", "TRUE", "true", ".TRUE.", ".true.", "1"}) {
    EXPECT_EQ(ParseLogical(yes), std::optional<bool>(true)) << yes;
  }
  for (const char* no : {"F", "f", "FALSE", "False", ".FALSE.", "0"}) {
    EXPECT_EQ(ParseLogical(no), std::optional<bool>(false)) << no;
  }
  for (const char* bad : {"", "YES", "2", ".T", "TR"}) {
    EXPECT_FALSE(ParseLogical(bad).has_value()) << bad;
  }
}

TEST(DeckFieldValueTest, Messages) {
  EXPECT_EQ(TypeMismatchMessage(FieldType::kReal, "abc"), "expected a real number, got 'abc'");
  // Spelled as a real but not a double: say why.
  EXPECT_FALSE(ParseReal("1e400"));
  EXPECT_EQ(TypeMismatchMessage(FieldType::kReal, "1e400"),
            "expected a real number, got '1e400' (outside the range of a double, 4.9e-324 to "
            "1.8e+308 in magnitude)");
  EXPECT_FALSE(ParseReal("-1D-400"));
  EXPECT_NE(TypeMismatchMessage(FieldType::kReal, "-1D-400").find("outside the range"),
            std::string::npos);
  EXPECT_EQ(TypeMismatchMessage(FieldType::kInteger, "2.5"), "expected an integer, got '2.5'");
  EXPECT_EQ(FormatNumber(0.1), "0.1");
  EXPECT_EQ(FormatNumber(-5.0), "-5");
  EXPECT_EQ(FormatNumber(2.5e4), "25000");
}

}  // namespace
}  // namespace railfreq::deck
