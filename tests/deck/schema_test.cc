// Generic validation against card declarations: one test per error class, with the exact
// message and location, plus the validated values and their echo.
#include "support/deck_error.h"
#include "railfreq/deck/schema.h"

#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "railfreq/deck/deck_error.h"
#include "railfreq/deck/reader.h"
#include "support/compare_matrices.h"

namespace railfreq::deck {
namespace {

using railfreq::testing::CompareRelative;
using railfreq::testing::kRoundoffTol;
using units::Quantity;

template <typename F>
std::string ErrorOf(F&& parse) {
  return testing::DeckErrorOf(std::forward<F>(parse));
}

const Schema& TestSchema() {
  static const Schema schema = [] {
    Schema s;
    s.Add("K1", "Spring", FieldType::kReal, Quantity::kStiffness)
        .Constrain(Constraint::Positive());
    s.Add("BETA", "Damping ratio", FieldType::kReal).Count(1, 7).Constrain(
        Constraint::NonNegative());
    s.Add("NDF", "Ranges", FieldType::kInteger).Constrain(Constraint::InRange(1, 7)).Optional();
    s.Add("IFREQ", "Spacing", FieldType::kInteger).Constrain(Constraint::OneOf({1, 2})).Optional();
    s.Add("FL", "Limits", FieldType::kReal, Quantity::kFrequency)
        .Count(2, 8)
        .Constrain(Constraint::Positive().StrictlyIncreasing())
        .Optional();
    s.Add("OPT", "Options", FieldType::kLogical)
        .Count(3, 3)
        .Named({"OPT1", "OPT2", "OPT3"})
        .Optional();
    s.Add("FREQ", "Ranges", FieldType::kReal).Count(3, CardSpec::kUnbounded).Groups(3).Optional();
    s.Add("NAME", "A name", FieldType::kText).Optional();
    s.Add("W1", "Truck weight", FieldType::kReal, Quantity::kWeight).Optional();
    return s;
  }();
  return schema;
}

ValidatedDeck Validate(const std::string& text) {
  return TestSchema().Validate(ParseDeck(text, "d"));
}

std::string ValidateError(const std::string& text) {
  return ErrorOf([&] { Validate(text); });
}

const char kMinimal[] = "K1 1\nBETA 0\n";

TEST(DeckSchemaTest, ValidDeckGivesTypedValues) {
  const ValidatedDeck v = Validate(
      "K1 2.5e3\nBETA 0.1, .2 3.\nNDF 3\nIFREQ 2\nFL 1 2 4.5\nOPT T .FALSE. 1\nNAME Car_1\n");
  EXPECT_EQ(v.Real("K1"), 2500.0);
  EXPECT_EQ(v.Reals("BETA"), (std::vector<double>{0.1, 0.2, 3.0}));
  EXPECT_EQ(v.Integer("NDF"), 3);
  EXPECT_EQ(v.Integers("FL").size(), 3u);
  EXPECT_EQ(v.Get("OPT").numbers, (std::vector<double>{1, 0, 1}));
  EXPECT_EQ(v.Get("NAME").texts[0], "Car_1");
  EXPECT_FALSE(v.Has("W1"));
  EXPECT_EQ(v.Get("BETA").labels, (std::vector<std::string>{"value 1", "value 2", "value 3"}));
  EXPECT_EQ(v.Get("OPT").labels, (std::vector<std::string>{"OPT1", "OPT2", "OPT3"}));
  EXPECT_EQ(v.Get("FL").value_where[2].ToString(), "d:5:8");
}

TEST(DeckSchemaTest, UnknownCardSuggestsTheNearestName) {
  EXPECT_EQ(ValidateError("K1 1\nBETTA 0.1\n"),
            "d:2:1: error: BETTA: unknown card (did you mean BETA?)");
  EXPECT_EQ(ValidateError("K3 1\n"), "d:1:1: error: K3: unknown card (did you mean K1?)");
  EXPECT_EQ(ValidateError("INCLUD x\n"),
            "d:1:1: error: INCLUD: unknown card (did you mean INCLUDE?)");
  EXPECT_EQ(ValidateError("XYZZY 1\n"), "d:1:1: error: XYZZY: unknown card");
  EXPECT_EQ(ValidateError("X 1\n"), "d:1:1: error: X: unknown card");  // 1 letter: no guess
}

TEST(DeckSchemaTest, DuplicateCardSaysWhereTheFirstWas) {
  EXPECT_EQ(ValidateError("K1 1\nBETA 0\nk1 2\n"),
            "d:3:1: error: K1: duplicate card (first given at d:1:1)");
}

TEST(DeckSchemaTest, WrongType) {
  EXPECT_EQ(ValidateError("K1 abc\nBETA 0\n"),
            "d:1:4: error: K1 value: expected a real number, got 'abc'");
  EXPECT_EQ(ValidateError("K1 1\nBETA 0 0.1x\n"),
            "d:2:8: error: BETA value 2: expected a real number, got '0.1x'");
  EXPECT_EQ(ValidateError("NDF 2.5\n"), "d:1:5: error: NDF value: expected an integer, got '2.5'");
  EXPECT_EQ(ValidateError("OPT T X F\n"),
            "d:1:7: error: OPT OPT2: expected a logical (T, F, TRUE, FALSE, .TRUE., .FALSE., 1, "
            "0), got 'X'");
}

TEST(DeckSchemaTest, LogicalSpellings) {
  EXPECT_EQ(Validate(std::string(kMinimal) + "OPT t TRUE .true.\n").Get("OPT").numbers,
            (std::vector<double>{1, 1, 1}));
  EXPECT_EQ(Validate(std::string(kMinimal) + "OPT f false .FALSE.\n").Get("OPT").numbers,
            (std::vector<double>{0, 0, 0}));
  EXPECT_EQ(Validate(std::string(kMinimal) + "OPT 1 0 F\n").Get("OPT").numbers,
            (std::vector<double>{1, 0, 0}));
}

TEST(DeckSchemaTest, ValueOutOfRange) {
  EXPECT_EQ(ValidateError("K1 -5\n"), "d:1:4: error: K1 value: must be > 0, got -5");
  EXPECT_EQ(ValidateError("K1 0\n"), "d:1:4: error: K1 value: must be > 0, got 0");
  EXPECT_EQ(ValidateError("K1 1\nBETA 0.1 -0.2\n"),
            "d:2:10: error: BETA value 2: must be >= 0, got -0.2");
  EXPECT_EQ(ValidateError("NDF 9\n"), "d:1:5: error: NDF value: must be in [1, 7], got 9");
  EXPECT_EQ(ValidateError("IFREQ 3\n"), "d:1:7: error: IFREQ value: must be one of {1, 2}, got 3");
}

TEST(DeckSchemaTest, ValuesNotIncreasing) {
  EXPECT_EQ(ValidateError("FL 1 5 4\n"),
            "d:1:8: error: FL value 3: must be greater than the previous value 5, got 4");
  EXPECT_EQ(ValidateError("FL 1 1\n"),
            "d:1:6: error: FL value 2: must be greater than the previous value 1, got 1");
}

TEST(DeckSchemaTest, TooManyOrTooFewValues) {
  EXPECT_EQ(ValidateError("K1 1 2\n"), "d:1:6: error: K1 value 2: expected 1 value, got 2");
  EXPECT_EQ(ValidateError("K1\n"), "d:1:1: error: K1: expected 1 value, got 0");
  EXPECT_EQ(ValidateError("K1 1\nBETA\n"), "d:2:1: error: BETA: expected 1 to 7 values, got 0");
  EXPECT_EQ(ValidateError("K1 1\nBETA 0 0 0 0 0 0 0 0.5\n"),
            "d:2:20: error: BETA value 8: expected 1 to 7 values, got 8");
  EXPECT_EQ(ValidateError("OPT T\n"), "d:1:1: error: OPT: expected 3 values, got 1");
  EXPECT_EQ(ValidateError("FREQ 1 2\n"), "d:1:1: error: FREQ: expected at least 3 values, got 2");
  EXPECT_EQ(ValidateError("FREQ 1 2 3 4\n"),
            "d:1:1: error: FREQ: expected values in groups of 3, got 4");
}

TEST(DeckSchemaTest, NamedFields) {
  EXPECT_EQ(Validate(std::string(kMinimal) + "OPT OPT3=F OPT1=T OPT2=T\n").Get("OPT").numbers,
            (std::vector<double>{1, 1, 0}));
  // Positional fields fill the positions in order, named ones go to their name.
  EXPECT_EQ(Validate(std::string(kMinimal) + "OPT T OPT3=F F\n").Get("OPT").numbers,
            (std::vector<double>{1, 0, 0}));
  EXPECT_EQ(ValidateError("OPT OPT4=T\n"),
            "d:1:5: error: OPT OPT4: unknown field name 'OPT4' (expected one of OPT1, OPT2, "
            "OPT3)");
  EXPECT_EQ(ValidateError("K1 VALUE=3\n"),
            "d:1:4: error: K1 VALUE: unknown field name 'VALUE' (this card takes positional "
            "values only)");
  EXPECT_EQ(ValidateError("OPT T OPT1=F F\n"),
            "d:1:7: error: OPT OPT1: value given twice (first at d:1:5)");
  EXPECT_EQ(ValidateError("OPT OPT3=T\n"), "d:1:1: error: OPT: no value for OPT1");
}

TEST(DeckSchemaTest, MissingRequiredCardIsReportedAtTheDeckEnd) {
  EXPECT_EQ(ValidateError("K1 1\n$ comment\n\n"),
            "d:3:1: error: BETA: missing required card (Damping ratio)");
  EXPECT_EQ(ValidateError("BETA 0\n"), "d:1:1: error: K1: missing required card (Spring, lb/in)");
  EXPECT_EQ(ValidateError("UNITS SI\nBETA 0\n"),
            "d:2:1: error: K1: missing required card (Spring, N/m)");
  EXPECT_EQ(ValidateError(""), "d:1:1: error: K1: missing required card (Spring, lb/in)");
}

TEST(DeckSchemaTest, CheckValidatesOneCard) {
  Card ndf;
  ndf.name = "NDF";
  ndf.where = {"d", 1, 1};
  Field field;
  field.text = "9";
  field.where = {"d", 1, 5};
  ndf.fields.push_back(field);
  EXPECT_EQ(ErrorOf([&] { TestSchema().Check(ndf); }),
            "d:1:5: error: NDF value: must be in [1, 7], got 9");
  ndf.fields[0].text = "3";
  EXPECT_EQ(TestSchema().Check(ndf).numbers, std::vector<double>{3});
  Card unknown;
  unknown.name = "NFD";
  unknown.where = {"d", 2, 1};
  EXPECT_EQ(ErrorOf([&] { TestSchema().Check(unknown); }),
            "d:2:1: error: NFD: unknown card (did you mean NDF?)");
}

TEST(DeckSchemaTest, SiValuesAndEcho) {
  const double g = 9.81456;  // 386.4 in/s²
  const ValidatedDeck v = Validate("K1 2\nBETA 0.1 0.2\nW1 386.4\nNAME x\n");
  const double lb_per_in = 0.45359237 * 9.80665 / 0.0254;  // N/m
  EXPECT_TRUE(CompareRelative(v.Si("K1", g), 2.0 * lb_per_in, kRoundoffTol));
  EXPECT_TRUE(CompareRelative(v.Si("W1", g), lb_per_in, kRoundoffTol));  // 1 lb·s²/in
  const InputEcho echo = v.Echo(g);
  ASSERT_EQ(echo.values.size(), 3u);  // text cards are not echoed
  const InputValue* k1 = echo.Find("K1");
  ASSERT_NE(k1, nullptr);
  EXPECT_EQ(k1->description, "Spring");
  EXPECT_EQ(k1->values_deck, std::vector<double>{2.0});
  EXPECT_EQ(k1->unit_deck, "lb/in");
  EXPECT_EQ(k1->unit_si, "N/m");
  EXPECT_EQ(k1->where.ToString(), "d:1:1");
  ASSERT_EQ(k1->values_si.size(), 1u);
  EXPECT_TRUE(CompareRelative(k1->values_si[0], 2.0 * lb_per_in, kRoundoffTol));
  EXPECT_EQ(echo.Find("BETA")->values_si, (std::vector<double>{0.1, 0.2}));
  EXPECT_EQ(echo.Find("W1")->unit_si, "kg");
  EXPECT_EQ(echo.Find("NAME"), nullptr);
  EXPECT_EQ(echo.values[2].card, "W1");  // deck order
}

TEST(DeckSchemaTest, SiDeckEcho) {
  const InputEcho echo = Validate("UNITS SI\nK1 2\nBETA 0\nW1 1500\n").Echo(9.80665);
  EXPECT_EQ(echo.Find("K1")->values_si, std::vector<double>{2.0});
  EXPECT_EQ(echo.Find("K1")->unit_deck, "N/m");
  EXPECT_EQ(echo.Find("W1")->values_si, std::vector<double>{1500.0});  // mass in kg
  EXPECT_EQ(echo.Find("W1")->unit_deck, "kg");
}

TEST(DeckValidatedDeckTest, ErrorsForCrossCardChecks) {
  const ValidatedDeck v = Validate("K1 1\nBETA 0 0.5\nNDF 2\nFL 1 2 3\n");
  EXPECT_STREQ(v.ValueError("BETA", 1, "too large").what(),
               "d:2:8: error: BETA value 2: too large");
  EXPECT_STREQ(v.CardError("NDF", "bad").what(), "d:3:1: error: NDF: bad");
  EXPECT_STREQ(v.MissingCard("IFREQ", "required with NDF").what(),
               "d:4:1: error: IFREQ: missing required card (Spacing): required with NDF");
  EXPECT_STREQ(v.UnusedCard("FL", "with INCODE=1").what(),
               "d:4:1: error: FL: card not used with INCODE=1");
  // Reported at whichever card comes later.
  EXPECT_STREQ(v.ConflictError("NDF", "K1").what(),
               "d:3:1: error: NDF: cannot be combined with K1 (given at d:1:1)");
  EXPECT_STREQ(v.ConflictError("K1", "NDF").what(),
               "d:3:1: error: NDF: cannot be combined with K1 (given at d:1:1)");
  EXPECT_TRUE(v.Before("K1", "NDF"));
  EXPECT_FALSE(v.Before("NDF", "K1"));
  EXPECT_EQ(ErrorOf([&] { v.ExpectCount("FL", 2, "NDF"); }),
            "d:4:8: error: FL value 3: expected NDF = 2 values, got 3");
  EXPECT_EQ(ErrorOf([&] { v.ExpectCount("FL", 5, "NDF+1"); }),
            "d:4:1: error: FL: expected NDF+1 = 5 values, got 3");
  EXPECT_EQ(ErrorOf([&] { v.ExpectCount("FL", 3, "NDF+1"); }), "<no error>");
  EXPECT_THROW(v.Get("W1"), std::out_of_range);
}

TEST(DeckValidatedDeckTest, DefaultValueHasNoLocation) {
  const ValidatedDeck v = Validate(kMinimal);
  const InputValue w1 = v.DefaultValue("W1", {386.4}, 9.81456);
  EXPECT_TRUE(w1.where.file.empty());
  EXPECT_EQ(w1.description, "Truck weight");
  EXPECT_EQ(w1.unit_deck, "lb");
  EXPECT_TRUE(CompareRelative(w1.values_si.at(0), 175.126835, 1e-8));
}

TEST(DeckValidatedDeckTest, SetQuantityChangesTheConversion) {
  ValidatedDeck v = Validate("K1 1\nBETA 0\nW1 10\n");
  v.SetQuantity("W1", Quantity::kLengthFeet);
  EXPECT_TRUE(CompareRelative(v.Si("W1", 1.0), 3.048, kRoundoffTol));
  EXPECT_EQ(v.Echo(1.0).Find("W1")->unit_deck, "ft");
}

TEST(DeckSchemaTest, MagnitudeBeyondTheLimitOfAnyDeckValue) {
  // Values read without conversion (ValidatedDeck::Real) are held to the SI limits too.
  EXPECT_EQ(ValidateError("K1 1\nBETA 1e101\n"),
            "d:2:6: error: BETA value: magnitude above the limit of 1e+100 for any deck value, "
            "got 1e+101");
  EXPECT_EQ(ValidateError("K1 1e-320\nBETA 0\n"),  // a denormal passing "> 0" before
            "d:1:4: error: K1 value: magnitude below the limit of 1e-100 for a deck value "
            "other than 0, got 1e-320");
  EXPECT_EQ(ValidateError("K1 1e100\nBETA 0 1e-100\n"), "<no error>");
}

TEST(DeckValidatedDeckTest, SiValueBeyondTheLimitIsALocatedError) {
  // 1e100 lb/in passes the deck-unit check; in N/m it is 1.75e102 (robustness #22, #23).
  const ValidatedDeck v = Validate("K1 1e100\nBETA 0\nW1 1e100\n");
  const std::string k1 = ErrorOf([&] { v.Si("K1", 9.81); });
  EXPECT_EQ(k1.substr(0, 39), "d:1:4: error: K1 value: 1e+100 lb/in is") << k1;
  EXPECT_NE(k1.find("N/m in SI, beyond the limit of 1e+100 on the magnitude of a value in SI"),
            std::string::npos)
      << k1;
  EXPECT_NE(ErrorOf([&] { v.SiValues("K1", 9.81); }).find("d:1:4: error: K1 value: 1e+100 lb"),
            std::string::npos);
  EXPECT_LT(v.Si("W1", 9.81), 1e100);  // 1e100 lb weighs 4.5e99 kg: accepted
  EXPECT_NE(ErrorOf([&] { v.Echo(9.81); }).find("d:1:4: error: K1 value"), std::string::npos);
  // In SI the deck value is the SI value.
  EXPECT_EQ(Validate("UNITS SI\nK1 1e100\nBETA 0\n").Si("K1", 9.81), 1e100);
}

TEST(DeckInputEchoTest, FindByCardName) {
  InputEcho echo;
  echo.values.push_back({"K1", "Spring", {1.0}, "N/m", {1.0}, "N/m", {}});
  echo.values.push_back({"K2", "Bolster", {2.0}, "N/m", {2.0}, "N/m", {}});
  ASSERT_NE(echo.Find("K2"), nullptr);
  EXPECT_EQ(echo.Find("K2")->description, "Bolster");
  EXPECT_EQ(echo.Find("K3"), nullptr);
}

}  // namespace
}  // namespace railfreq::deck
