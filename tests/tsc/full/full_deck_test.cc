// FULL decks (Tables 4-1, 4-2): SI values computed by hand from the unit definitions
// (pound-mass 0.45359237 kg, standard gravity 9.80665 m/s², inch 0.0254 m, mile
// 1609.344 m), FORMAT FIXED equivalence, and each validation error.
#include "support/deck_error.h"
#include "railfreq/tsc/full/full_deck.h"

#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "railfreq/deck/deck_error.h"
#include "support/compare_matrices.h"

namespace railfreq::tsc {
namespace {

using railfreq::testing::CompareRelative;
using railfreq::testing::kRoundoffTol;

constexpr double kLbf = 0.45359237 * 9.80665;   // N
constexpr double kLbPerIn = kLbf / 0.0254;       // N/m in 1 lb/in; also kg in 1 lb·s²/in
constexpr double kFoot = 12 * 0.0254;            // m
constexpr double kMph = 1609.344 / 3600.0;       // m/s
constexpr double kTscG = 386.4;                  // in/s², the TSC programs' g

template <typename F>
std::string ErrorOf(F&& parse) {
  return testing::DeckErrorOf(std::forward<F>(parse));
}

// The free-field reference deck; the line numbers are those of the comments.
const std::vector<std::string> kFullLines = {
    "TITLE Test car",           //  1
    "$ Table 4-1",              //  2
    "V 80",                     //  3
    "L 8.5",                    //  4
    "A2 59.5",                  //  5
    "W1 7000",                  //  6
    "W2 60000",                 //  7
    "K1 20000",                 //  8
    "K2 15000",                 //  9
    "BETA 0.1 0.25 0.5",        // 10
    "RHO 18",                   // 11
    "$ Table 4-2",              // 12
    "NDF 2",                    // 13
    "IFREQ 2",                  // 14
    "DF 3 5",                   // 15
    "FL 0.5 1 20",              // 16
    "N1 3",                     // 17
    "OPT1 T",                   // 18
    "OPT2 F",                   // 19
    "OPT3 T",                   // 20
    "PRINT T",                  // 21
};

// The reference deck with the lines of the cards in `replace` replaced (line numbers kept;
// "$" drops a card), plus `extra` lines at the end (line 22 on).
std::string FullDeck(const std::map<std::string, std::string>& replace = {},
                     const std::string& extra = "") {
  std::string text;
  for (const std::string& line : kFullLines) {
    const auto found = replace.find(line.substr(0, line.find(' ')));
    text += (found != replace.end() ? found->second : line) + "\n";
  }
  return text + extra;
}

std::string FullError(const std::string& text) {
  return ErrorOf([&] { ParseFullDeck(text, "d"); });
}

std::string Rjust(const std::string& text, size_t width) {
  return std::string(width - text.size(), ' ') + text;
}

// The reference deck in FORMAT FIXED, some fields with implied decimals.
std::string FixedFullDeck() {
  std::string text = "TITLE Test car\n$ fixed-column records follow\nFORMAT FIXED\n";
  text += " 2 2 3\n";                                                       // 3I2
  text += "   3   5\n";                                                     // 7I4
  text += Rjust("0.5", 10) + Rjust("1.0", 10) + Rjust("200000", 10) + "\n";  // 8F10.4: 20.0000
  text += Rjust("80000", 7) + Rjust("8.5", 7) + Rjust("59500", 7) + "\n";   // 3F7.3
  text += Rjust("7000.", 12) + Rjust("600000000", 12) + Rjust("20000.0", 12) +
          Rjust("1.5E4", 12) + Rjust("18.", 12) + "\n";  // 5F12.4: W2 60000.0000
  text += Rjust("1000", 10) + Rjust("0.25", 10) + Rjust(".5", 10) + "\n";  // 7F10.4: 0.1
  text += Rjust("T", 6) + Rjust(".F.", 6) + Rjust(".TRUE.", 6) + Rjust("t", 6) + "\n";  // 4L6
  return text;
}

void ExpectReferenceValues(const FullInputs& in) {
  EXPECT_EQ(in.title, "Test car");
  EXPECT_TRUE(in.constant_speed);
  EXPECT_TRUE(CompareRelative(in.speed_mps, 80 * kMph, kRoundoffTol));
  EXPECT_TRUE(CompareRelative(in.truck_wheelbase_m, 8.5 * kFoot, kRoundoffTol));
  EXPECT_TRUE(CompareRelative(in.vehicle_wheelbase_m, 59.5 * kFoot, kRoundoffTol));
  // m = W/g: 7000 lb / 386.4 in/s² in lb·s²/in, times the kg in one lb·s²/in.
  EXPECT_TRUE(CompareRelative(in.truck_mass_kg, 7000 / kTscG * kLbPerIn, kRoundoffTol));
  EXPECT_TRUE(CompareRelative(in.body_mass_kg, 60000 / kTscG * kLbPerIn, kRoundoffTol));
  EXPECT_NEAR(in.body_mass_kg, 27193.6, 0.1);  // 60000 lb mass is 27215 kg; g differs a bit
  EXPECT_TRUE(CompareRelative(in.primary_stiffness_n_per_m, 20000 * kLbPerIn, kRoundoffTol));
  EXPECT_TRUE(CompareRelative(in.secondary_stiffness_n_per_m, 15000 * kLbPerIn, kRoundoffTol));
  EXPECT_EQ(in.damping_ratios, (std::vector<double>{0.1, 0.25, 0.5}));
  EXPECT_TRUE(CompareRelative(in.body_radius_of_gyration_m, 18 * kFoot, kRoundoffTol));
  EXPECT_TRUE(CompareRelative(in.gravity_mps2, kTscG * 0.0254, kRoundoffTol));
  EXPECT_FALSE(in.truck_pitch_inertia_given);
  const double m1 = 7000 / kTscG * kLbPerIn;
  EXPECT_TRUE(CompareRelative(in.truck_pitch_inertia_kg_m2, m1 * std::pow(8.5 * kFoot, 2) / 12,
                              kRoundoffTol));
  // IFREQ 2: logarithmic; 3 points over [0.5, 1], 5 over [1, 20], 1 Hz shared.
  const double r = std::pow(20.0, 0.25);
  const std::vector<double> expected = {0.5, 0.5 * std::sqrt(2.0), 1.0, r, r * r, r * r * r, 20};
  ASSERT_EQ(in.frequencies_hz.size(), expected.size());
  for (size_t k = 0; k < expected.size(); ++k) {
    EXPECT_TRUE(CompareRelative(in.frequencies_hz[k], expected[k], kRoundoffTol)) << k;
  }
  EXPECT_TRUE(in.plot_displacement);
  EXPECT_FALSE(in.plot_acceleration);
  EXPECT_TRUE(in.plot_spectra);
  EXPECT_TRUE(in.print);
}

TEST(FullDeckTest, CompleteDeckGivesSiValues) {
  const FullInputs in = ParseFullDeck(FullDeck(), "d");
  EXPECT_EQ(in.deck_file, "d");
  ExpectReferenceValues(in);
}

TEST(FullDeckTest, FixedFormatDeckEqualsFreeFieldDeck) {
  const FullInputs fixed = ParseFullDeck(FixedFullDeck(), "f");
  ExpectReferenceValues(fixed);
  const FullInputs free = ParseFullDeck(FullDeck(), "d");
  EXPECT_EQ(fixed.speed_mps, free.speed_mps);
  EXPECT_EQ(fixed.truck_wheelbase_m, free.truck_wheelbase_m);
  EXPECT_EQ(fixed.vehicle_wheelbase_m, free.vehicle_wheelbase_m);
  EXPECT_EQ(fixed.truck_mass_kg, free.truck_mass_kg);
  EXPECT_EQ(fixed.body_mass_kg, free.body_mass_kg);
  EXPECT_EQ(fixed.primary_stiffness_n_per_m, free.primary_stiffness_n_per_m);
  EXPECT_EQ(fixed.secondary_stiffness_n_per_m, free.secondary_stiffness_n_per_m);
  EXPECT_EQ(fixed.damping_ratios, free.damping_ratios);
  EXPECT_EQ(fixed.body_radius_of_gyration_m, free.body_radius_of_gyration_m);
  EXPECT_EQ(fixed.truck_pitch_inertia_kg_m2, free.truck_pitch_inertia_kg_m2);
  EXPECT_EQ(fixed.gravity_mps2, free.gravity_mps2);
  EXPECT_EQ(fixed.frequencies_hz, free.frequencies_hz);
  EXPECT_EQ(fixed.plot_displacement, free.plot_displacement);
  EXPECT_EQ(fixed.plot_acceleration, free.plot_acceleration);
  EXPECT_EQ(fixed.plot_spectra, free.plot_spectra);
  EXPECT_EQ(fixed.print, free.print);
  // Same cards echoed with the same values; locations point into the fixed records.
  ASSERT_EQ(fixed.echo.values.size(), free.echo.values.size());
  for (const deck::InputValue& value : free.echo.values) {
    const deck::InputValue* other = fixed.echo.Find(value.card);
    ASSERT_NE(other, nullptr) << value.card;
    EXPECT_EQ(other->values_si, value.values_si) << value.card;
  }
  EXPECT_EQ(fixed.echo.Find("W2")->where.ToString(), "f:8:16");
  EXPECT_EQ(fixed.echo.Find("FL")->where.ToString(), "f:6:8");
}

TEST(FullDeckTest, FixedFormatErrorsAreLocatedAtTheField) {
  std::string text = FixedFullDeck();
  text.replace(text.find(" 2 2 3"), 6, " 9 2 3");
  EXPECT_EQ(FullError(text), "d:4:2: error: NDF value: must be in [1, 7], got 9");
  text = FixedFullDeck();
  text.replace(text.find("  7000."), 7, "    abc");
  EXPECT_EQ(FullError(text), "d:8:10: error: W1 value: expected a real number, got 'abc'");
  text = FixedFullDeck();
  text.replace(text.find(" 2 2 3"), 6, " 2 2 0");
  EXPECT_EQ(FullError(text), "d:4:6: error: N1 value: must be in [1, 7], got 0");
  text = FixedFullDeck();
  text.erase(text.rfind("     T"));  // drop the last record
  EXPECT_EQ(FullError(text),
            "d:9:1: error: OPT1: end of file while reading fixed-format record OPT1 OPT2 OPT3 "
            "PRINT (format 4L6)");
}

TEST(FullDeckTest, FixedFormatCanBeFollowedByFreeFieldCards) {
  const FullInputs in = ParseFullDeck(FixedFullDeck() + "I1 5000\nG 32.174\n", "d");
  EXPECT_TRUE(in.truck_pitch_inertia_given);
  EXPECT_TRUE(CompareRelative(in.truck_pitch_inertia_kg_m2, 5000 * kLbf * 0.0254, kRoundoffTol));
  EXPECT_TRUE(CompareRelative(in.gravity_mps2, 32.174 * kFoot, kRoundoffTol));
}

TEST(FullDeckTest, EchoHasDeckAndSiValuesAndDefaults) {
  const FullInputs in = ParseFullDeck(FullDeck(), "d");
  const deck::InputValue* k1 = in.echo.Find("K1");
  ASSERT_NE(k1, nullptr);
  EXPECT_EQ(k1->description, "Equalizer spring constant");
  EXPECT_EQ(k1->values_deck, std::vector<double>{20000});
  EXPECT_EQ(k1->unit_deck, "lb/in");
  EXPECT_EQ(k1->unit_si, "N/m");
  EXPECT_TRUE(CompareRelative(k1->values_si.at(0), 20000 * kLbPerIn, kRoundoffTol));
  EXPECT_EQ(k1->where.ToString(), "d:8:1");
  EXPECT_EQ(in.echo.Find("W1")->unit_si, "kg");
  EXPECT_EQ(in.echo.Find("BETA")->values_si.size(), 3u);
  EXPECT_EQ(in.echo.Find("V")->unit_deck, "mph");
  // Defaults applied: G and I1, without a location.
  const deck::InputValue* g = in.echo.Find("G");
  ASSERT_NE(g, nullptr);
  EXPECT_TRUE(g->where.file.empty());
  EXPECT_TRUE(CompareRelative(g->values_deck.at(0), 32.2, kRoundoffTol));
  EXPECT_EQ(g->unit_deck, "ft/s^2");
  EXPECT_TRUE(CompareRelative(g->values_si.at(0), 9.81456, kRoundoffTol));
  const deck::InputValue* i1 = in.echo.Find("I1");
  ASSERT_NE(i1, nullptr);
  EXPECT_TRUE(i1->where.file.empty());
  EXPECT_TRUE(CompareRelative(i1->values_si.at(0), in.truck_pitch_inertia_kg_m2, kRoundoffTol));
  // Control defaults when the cards are absent.
  const FullInputs bare = ParseFullDeck(FullDeck({{"N1", "$"}}), "d");
  EXPECT_EQ(bare.echo.Find("N1")->values_deck, std::vector<double>{3});
  EXPECT_TRUE(bare.echo.Find("N1")->where.file.empty());
}

TEST(FullDeckTest, OptionDefaults) {
  const FullInputs in = ParseFullDeck(
      FullDeck({{"OPT1", "$"}, {"OPT2", "$"}, {"OPT3", "$"}, {"PRINT", "$"}}), "d");
  EXPECT_TRUE(in.plot_displacement);
  EXPECT_TRUE(in.plot_acceleration);
  EXPECT_TRUE(in.plot_spectra);
  EXPECT_FALSE(in.print);
  EXPECT_EQ(in.echo.Find("PRINT")->values_deck, std::vector<double>{0});
  EXPECT_TRUE(in.echo.Find("OPT2")->where.file.empty());
}

TEST(FullDeckTest, ConstantWavelengthRun) {
  const FullInputs in = ParseFullDeck(FullDeck({{"V", "LAMBDA 600"}}), "d");
  EXPECT_FALSE(in.constant_speed);
  EXPECT_TRUE(CompareRelative(in.wavelength_m, 600 * 0.0254, kRoundoffTol));
  EXPECT_EQ(in.speed_mps, 0.0);
}

TEST(FullDeckTest, GivenGravityAndTruckInertia) {
  const FullInputs in = ParseFullDeck(FullDeck({}, "G 32.174\nI1 12000\n"), "d");
  const double g = 32.174 * kFoot;
  EXPECT_TRUE(CompareRelative(in.gravity_mps2, g, kRoundoffTol));
  EXPECT_TRUE(CompareRelative(in.truck_mass_kg, 7000 * kLbf / g, kRoundoffTol));
  EXPECT_TRUE(in.truck_pitch_inertia_given);
  EXPECT_TRUE(CompareRelative(in.truck_pitch_inertia_kg_m2, 12000 * kLbf * 0.0254, kRoundoffTol));
}

TEST(FullDeckTest, SiDeckTakesMassesInKilograms) {
  const FullInputs in = ParseFullDeck(
      "UNITS SI\nV 30\nL 2.6\nA2 18\nW1 3000\nW2 27000\nK1 3.5e6\nK2 2.6e6\nBETA 0.2\n"
      "RHO 5.5\nFREQ 0.1 10 3\n",
      "d");
  EXPECT_EQ(in.speed_mps, 30.0);
  EXPECT_EQ(in.truck_mass_kg, 3000.0);
  EXPECT_EQ(in.body_mass_kg, 27000.0);
  EXPECT_EQ(in.primary_stiffness_n_per_m, 3.5e6);
  EXPECT_EQ(in.body_radius_of_gyration_m, 5.5);
  EXPECT_EQ(in.gravity_mps2, 9.80665);
  EXPECT_TRUE(CompareRelative(in.truck_pitch_inertia_kg_m2, 3000 * 2.6 * 2.6 / 12, kRoundoffTol));
  EXPECT_EQ(in.frequencies_hz.size(), 3u);
  EXPECT_TRUE(CompareRelative(in.frequencies_hz[1], 1.0, kRoundoffTol));
  EXPECT_EQ(in.echo.Find("W1")->unit_deck, "kg");
  EXPECT_EQ(in.echo.Find("G")->values_deck, std::vector<double>{9.80665});
}

TEST(FullDeckTest, ReadFromFileWithInclude) {
  const std::filesystem::path dir =
      std::filesystem::path(RAILFREQ_SOURCE_DIR) / "tests" / "deck" / "data";
  const FullInputs in = ReadFullDeck(dir / "full_reference.deck");
  ExpectReferenceValues(in);
  EXPECT_EQ(in.deck_file, (dir / "full_reference.deck").string());
}

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  for (size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) {
    text.replace(at, from.size(), to);
  }
  return text;
}

TEST(FullDeckTest, CrAndCrLfLineEndsInFreeAndFixedDecks) {
  // robustness #27: CR alone made the whole deck one line.
  for (const std::string end : {"\r", "\r\n"}) {
    ExpectReferenceValues(ParseFullDeck(Replace(FullDeck(), "\n", end), "d"));
    const FullInputs fixed = ParseFullDeck(Replace(FixedFullDeck(), "\n", end), "f");
    ExpectReferenceValues(fixed);
    EXPECT_EQ(fixed.echo.Find("W2")->where.ToString(), "f:8:16");
  }
}

const std::filesystem::path kFullData =
    std::filesystem::path(RAILFREQ_SOURCE_DIR) / "tests" / "tsc" / "full" / "data";

TEST(FullDeckTest, ByteOrderMarkIsSkipped) {
  // robustness #27: "deck:1:1: error: \uFEFFTITLE: not a card name".
  const FullInputs in = ReadFullDeck(kFullData / "full_utf8_bom_rejected.deck");
  EXPECT_EQ(in.title, "probe");
  EXPECT_EQ(in.echo.Find("L")->where.line, 3);
}

TEST(FullDeckTest, ValuesThatOverflowInSiAreLocatedErrors) {
  // robustness #22: W2 1e308 lb is inf kg (exit 1, "mass must be > 0, got inf", no location).
  const std::string w2 = (kFullData / "full_W2_1e308_rc1_no_location.deck").string();
  EXPECT_EQ(ErrorOf([&] { ReadFullDeck(w2); }),
            w2 + ":6:4: error: W2 value: magnitude above the limit of 1e+100 for any deck "
                 "value, got 1e+308");
  EXPECT_EQ(FullError(FullDeck({{"K1", "K1 1e308"}})),
            "d:8:4: error: K1 value: magnitude above the limit of 1e+100 for any deck value, "
            "got 1e+308");
  // Within the deck-unit limit, beyond it in SI: 1e99 lb/in is 1.75e101 N/m.
  const std::string k1 = FullError(FullDeck({{"K1", "K1 1e99"}}));
  EXPECT_EQ(k1.substr(0, 38), "d:8:4: error: K1 value: 1e+99 lb/in is") << k1;
  EXPECT_NE(k1.find(" N/m in SI, beyond the limit of 1e+100"), std::string::npos) << k1;
  EXPECT_EQ(FullError(FullDeck({{"K2", "K2 1e101"}})),
            "d:9:4: error: K2 value: magnitude above the limit of 1e+100 for any deck value, "
            "got 1e+101");
  EXPECT_EQ(FullError(FullDeck({{"RHO", "RHO 1e-320"}})),  // a denormal passing "> 0"
            "d:11:5: error: RHO value: magnitude below the limit of 1e-100 for a deck value "
            "other than 0, got 1e-320");
}

TEST(FullDeckTest, DenormalFrequencyIsALocatedError) {
  // robustness #23: FREQ 1e-320 1 5 failed in the solver, "singular at f = inf Hz" (exit 3).
  const std::string path = (kFullData / "full_freq_denormal_inf_hz.deck").string();
  EXPECT_EQ(ErrorOf([&] { ReadFullDeck(path); }),
            path + ":13:6: error: FREQ value 1: magnitude below the limit of 1e-100 for a deck "
                   "value other than 0, got 1e-320");
}

TEST(FullDeckTest, PlausibilityWarnings) {
  EXPECT_TRUE(ParseFullDeck(FullDeck(), "d").warnings.empty());
  // 1e6 lb / 386.4 in/s^2 = 2588 lb s^2/in = 453.2 t: above the 200 t of any car body.
  const FullInputs heavy = ParseFullDeck(FullDeck({{"W2", "W2 1e6"}}), "d");
  ASSERT_EQ(heavy.warnings.size(), 1u);
  EXPECT_EQ(heavy.warnings[0],
            "d:7:4: W2 = 1000000 lb: a car body of 453.2 t, outside the usual 1 t to 200 t (from "
            "below any car body to above the heaviest vehicles in service); check the value and "
            "its unit");
  // 1000 lb is 0.45 t: below.
  EXPECT_EQ(ParseFullDeck(FullDeck({{"W2", "W2 1000"}}), "d").warnings.size(), 1u);
  // L = 60 ft = 18.29 m against A2 = 59.5 ft = 18.14 m: the trucks would overlap.
  const FullInputs overlap = ParseFullDeck(FullDeck({{"L", "L 60"}}), "d");
  ASSERT_EQ(overlap.warnings.size(), 1u);
  EXPECT_EQ(overlap.warnings[0],
            "d:4:3: L = 60 ft: the truck wheelbase, 18.29 m, is not shorter than the truck "
            "spacing A2 = 18.14 m: the wheels of the two trucks overlap");
}

TEST(FullDeckTest, SpeedOrWavelength) {
  EXPECT_EQ(FullError(FullDeck({}, "LAMBDA 600\n")),
            "d:22:1: error: LAMBDA: cannot be combined with V (given at d:3:1)");
  EXPECT_EQ(FullError(FullDeck({{"V", "$"}})),
            "d:21:1: error: V: missing required card (Vehicle velocity, mph): give V (constant "
            "speed) or LAMBDA (constant wavelength)");
}

TEST(FullDeckTest, DampingRatioCountMustMatchN1) {
  EXPECT_EQ(FullError(FullDeck({{"N1", "N1 2"}})),
            "d:17:4: error: N1 value: must equal the number of BETA values, 3, got 2");
}

TEST(FullDeckTest, RangeErrors) {
  EXPECT_EQ(FullError(FullDeck({{"W1", "W1 -7000"}})), "d:6:4: error: W1 value: must be > 0, got -7000");
  EXPECT_EQ(FullError(FullDeck({{"K2", "K2 -1"}})), "d:9:4: error: K2 value: must be > 0, got -1");
  EXPECT_EQ(FullError(FullDeck({{"BETA", "BETA 0.1 -0.25"}})),
            "d:10:10: error: BETA value 2: must be >= 0, got -0.25");
  EXPECT_EQ(FullError(FullDeck({{"FL", "FL 0.5 1 0.8"}})),
            "d:16:10: error: FL value 3: must be greater than the previous value 1, got 0.8");
  EXPECT_EQ(FullError(FullDeck({{"DF", "DF 3 0"}})), "d:15:6: error: DF value 2: must be in [2, 100000], got 0");
  EXPECT_EQ(FullError(FullDeck({{"L", "L 0"}})), "d:4:3: error: L value: must be > 0, got 0");
  EXPECT_EQ(FullError(FullDeck({}, "G -32.2\n")),
            "d:22:3: error: G value: must be > 0, got -32.2");
}

TEST(FullDeckTest, SchemaErrors) {
  EXPECT_EQ(FullError(FullDeck({{"K1", "$"}})),
            "d:21:1: error: K1: missing required card (Equalizer spring constant, lb/in)");
  EXPECT_EQ(FullError(FullDeck({{"BETA", "BETTA 0.1"}})),
            "d:10:1: error: BETTA: unknown card (did you mean BETA?)");
  EXPECT_EQ(FullError(FullDeck({{"RHO", "RHO 18ft"}})),
            "d:11:5: error: RHO value: expected a real number, got '18ft'");
  EXPECT_EQ(FullError(FullDeck({}, "K2 1\n")),
            "d:22:1: error: K2: duplicate card (first given at d:9:1)");
  EXPECT_EQ(FullError(FullDeck({{"OPT2", "OPT2 maybe"}})),
            "d:19:6: error: OPT2 value: expected a logical (T, F, TRUE, FALSE, .TRUE., .FALSE., "
            "1, 0), got 'maybe'");
  EXPECT_EQ(FullError(FullDeck({{"BETA", "BETA 0 0 0 0 0 0 0 0"}})),
            "d:10:20: error: BETA value 8: expected 1 to 7 values, got 8");
  EXPECT_EQ(FullError(FullDeck({{"NDF", "NDF 8"}})), "d:13:5: error: NDF value: must be in [1, 7], got 8");
}

TEST(FullDeckTest, FrequencySpecificationErrors) {
  EXPECT_EQ(FullError(FullDeck({}, "FREQ 1 10 5\n")),
            "d:22:1: error: FREQ: cannot be combined with NDF (given at d:13:1)");
  EXPECT_EQ(FullError(FullDeck({{"DF", "DF 3"}})), "d:15:1: error: DF: expected NDF = 2 values, got 1");
}

TEST(FullDeckTest, FreqInsteadOfControlCards) {
  const FullInputs in = ParseFullDeck(
      FullDeck({{"NDF", "$"}, {"IFREQ", "$"}, {"DF", "$"}, {"FL", "$"}}, "FREQ 0.5 1 3 1 20 5\n"),
      "d");
  const FullInputs reference = ParseFullDeck(FullDeck(), "d");
  ASSERT_EQ(in.frequencies_hz.size(), reference.frequencies_hz.size());
  for (size_t k = 0; k < in.frequencies_hz.size(); ++k) {
    EXPECT_TRUE(CompareRelative(in.frequencies_hz[k], reference.frequencies_hz[k], kRoundoffTol));
  }
}

}  // namespace
}  // namespace railfreq::tsc
