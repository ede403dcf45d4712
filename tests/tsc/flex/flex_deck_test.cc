// FLEX decks (Tables 5-1, 5-2, 5-4, 5-5): SI values computed by hand from the unit
// definitions (pound-mass 0.45359237 kg, standard gravity 9.80665 m/s², inch 0.0254 m,
// mile 1609.344 m), the INCODE and ECCEN variants, FORMAT FIXED equivalence, and each
// validation error.
#include "support/deck_error.h"
#include "railfreq/tsc/flex/flex_deck.h"

#include <cmath>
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

constexpr double kLbf = 0.45359237 * 9.80665;  // N
constexpr double kInch = 0.0254;               // m
constexpr double kFoot = 12 * kInch;           // m
constexpr double kMph = 1609.344 / 3600.0;     // m/s
constexpr double kG = 32.2 * kFoot;            // the deck's G, m/s²
constexpr double kPi = 3.14159265358979323846;

template <typename F>
std::string ErrorOf(F&& parse) {
  return testing::DeckErrorOf(std::forward<F>(parse));
}

// The free-field reference deck (INCODE 1, no eccentricity); line numbers in comments.
const std::vector<std::string> kFlexLines = {
    "TITLE Flex car",  //  1
    "B 30",            //  2
    "XBAR 40",         //  3
    "LL 85",           //  4
    "D 8",             //  5
    "L 8.5",           //  6
    "A 34.5",          //  7
    "W1 14000",        //  8
    "W2 70000",        //  9
    "WT 5000",         // 10
    "K1 60000",        // 11
    "K2 25000",        // 12
    "BETA2 0.2",       // 13
    "KT 10000",        // 14
    "BETAT 0.05",      // 15
    "VORLAM 100",      // 16
    "G 32.2",          // 17
    "PRINT 0",         // 18
    "DISP 1",          // 19
    "ACC 1",           // 20
    "SPEC 0",          // 21
    "ECCEN 0",         // 22
    "VLTEST 1",        // 23
    "NDF 1",           // 24
    "IFREQ 1",         // 25
    "DF 5",            // 26
    "FL 1 5",          // 27
    "INCODE 1",        // 28
    "FB 9",            // 29
};

// The reference deck with the lines of the cards in `replace` replaced (line numbers kept;
// "$" drops a card), plus `extra` lines at the end (line 30 on).
std::string FlexDeck(const std::map<std::string, std::string>& replace = {},
                     const std::string& extra = "") {
  std::string text;
  for (const std::string& line : kFlexLines) {
    const auto found = replace.find(line.substr(0, line.find(' ')));
    text += (found != replace.end() ? found->second : line) + "\n";
  }
  return text + extra;
}

std::string FlexError(const std::string& text) {
  return ErrorOf([&] { ParseFlexDeck(text, "d"); });
}

std::string Rjust(const std::string& text, size_t width) {
  return std::string(width - text.size(), ' ') + text;
}

double Mass(double weight_lb) { return weight_lb * kLbf / kG; }

const char kIncode2Cards[] =
    "INTDIM 5\n"                  // 30
    "INTDEL 21.25\n"              // 31
    "M 800 820 840 820 800\n"     // 32
    "W 1 -0.5 -1 -0.5 1\n";       // 33

const char kEccentricityCards[] =
    "R 1.375\nEPS1 0.1\nEPS2 0.2\nEPS3 0.3\nEPS4 0.4\n"
    "THETA1 0\nTHETA2 90\nTHETA3 180\nTHETA4 270\n";

TEST(FlexDeckTest, CompleteDeckGivesSiValues) {
  const FlexInputs in = ParseFlexDeck(FlexDeck(), "d");
  EXPECT_EQ(in.title, "Flex car");
  EXPECT_EQ(in.deck_file, "d");
  EXPECT_TRUE(CompareRelative(in.hanging_mass_position_m, 30 * kFoot, kRoundoffTol));
  EXPECT_TRUE(CompareRelative(in.body_cg_position_m, 40 * kFoot, kRoundoffTol));
  EXPECT_TRUE(CompareRelative(in.body_length_m, 85 * kFoot, kRoundoffTol));
  EXPECT_TRUE(CompareRelative(in.truck_inset_m, 8 * kFoot, kRoundoffTol));
  EXPECT_TRUE(CompareRelative(in.truck_wheelbase_m, 8.5 * kFoot, kRoundoffTol));
  EXPECT_TRUE(CompareRelative(in.half_wheelbase_m, 34.5 * kFoot, kRoundoffTol));
  EXPECT_TRUE(CompareRelative(in.gravity_mps2, 9.81456, kRoundoffTol));
  // 14000 lb with G = 32.2 ft/s²: 14000/386.4 lb·s²/in of 175.1268 kg each.
  EXPECT_TRUE(CompareRelative(in.truck_mass_kg, Mass(14000), kRoundoffTol));
  EXPECT_NEAR(in.truck_mass_kg, 14000 / 386.4 * 175.126835, 1e-3);
  EXPECT_TRUE(CompareRelative(in.body_mass_kg, Mass(70000), kRoundoffTol));
  EXPECT_TRUE(CompareRelative(in.hanging_mass_kg, Mass(5000), kRoundoffTol));
  EXPECT_TRUE(CompareRelative(in.primary_stiffness_n_per_m, 60000 * kLbf / kInch, kRoundoffTol));
  EXPECT_TRUE(CompareRelative(in.secondary_stiffness_n_per_m, 25000 * kLbf / kInch, kRoundoffTol));
  EXPECT_TRUE(CompareRelative(in.hanging_stiffness_n_per_m, 10000 * kLbf / kInch, kRoundoffTol));
  EXPECT_EQ(in.secondary_damping_ratio, 0.2);
  EXPECT_EQ(in.hanging_damping_ratio, 0.05);
  EXPECT_EQ(in.vltest, 1);
  EXPECT_TRUE(CompareRelative(in.speed_mps, 100 * kMph, kRoundoffTol));
  EXPECT_EQ(in.wavelength_m, 0.0);
  EXPECT_EQ(in.incode, 1);
  EXPECT_EQ(in.bending_frequency_hz, 9.0);
  EXPECT_EQ(in.intdim, 0);
  EXPECT_TRUE(in.mass_per_length_kg_per_m.empty());
  EXPECT_FALSE(in.eccentricity);
  EXPECT_FALSE(in.print);
  EXPECT_TRUE(in.displacement);
  EXPECT_TRUE(in.acceleration);
  EXPECT_FALSE(in.spectra);
  EXPECT_EQ(in.frequencies_hz, (std::vector<double>{1, 2, 3, 4, 5}));  // IFREQ 1: linear
}

TEST(FlexDeckTest, Incode2TabulatedMassAndMode) {
  const FlexInputs in = ParseFlexDeck(FlexDeck({{"INCODE", "INCODE 2"}}, kIncode2Cards), "d");
  EXPECT_EQ(in.incode, 2);
  EXPECT_EQ(in.bending_frequency_hz, 9.0);
  EXPECT_EQ(in.intdim, 5);
  EXPECT_TRUE(CompareRelative(in.intdel_m, 21.25 * kFoot, kRoundoffTol));
  ASSERT_EQ(in.mass_per_length_kg_per_m.size(), 5u);
  // 840 lb per foot of weight: 840 lbf / g per 0.3048 m.
  EXPECT_TRUE(CompareRelative(in.mass_per_length_kg_per_m[2], 840 * kLbf / kG / kFoot,
                              kRoundoffTol));
  EXPECT_EQ(in.mode_shape, (std::vector<double>{1, -0.5, -1, -0.5, 1}));
  EXPECT_TRUE(in.area_inertia_table_m4.empty());
}

TEST(FlexDeckTest, Incode3UniformBeam) {
  const FlexInputs in = ParseFlexDeck(
      FlexDeck({{"INCODE", "INCODE 3"}, {"FB", "E 3.0E7"}}, std::string(kIncode2Cards) +
                                                                "ICONST 80000\n"),
      "d");
  EXPECT_EQ(in.incode, 3);
  EXPECT_TRUE(CompareRelative(in.youngs_modulus_pa, 3.0e7 * kLbf / (kInch * kInch), kRoundoffTol));
  EXPECT_TRUE(CompareRelative(in.area_inertia_m4, 80000 * std::pow(kInch, 4), kRoundoffTol));
  EXPECT_EQ(in.bending_frequency_hz, 0.0);
  EXPECT_EQ(in.mode_shape.size(), 5u);
}

TEST(FlexDeckTest, Incode4TabulatedInertia) {
  const FlexInputs in = ParseFlexDeck(
      FlexDeck({{"INCODE", "INCODE 4"}, {"FB", "E 3.0E7"}},
               std::string(kIncode2Cards) + "I 5e4 6e4 7e4 6e4 5e4\n"),
      "d");
  EXPECT_EQ(in.incode, 4);
  ASSERT_EQ(in.area_inertia_table_m4.size(), 5u);
  EXPECT_TRUE(CompareRelative(in.area_inertia_table_m4[2], 7e4 * std::pow(kInch, 4), kRoundoffTol));
  EXPECT_EQ(in.area_inertia_m4, 0.0);
}

TEST(FlexDeckTest, Eccentricity) {
  const FlexInputs in =
      ParseFlexDeck(FlexDeck({{"ECCEN", "ECCEN 1"}}, kEccentricityCards), "d");
  EXPECT_TRUE(in.eccentricity);
  EXPECT_TRUE(CompareRelative(in.wheel_radius_m, 1.375 * kFoot, kRoundoffTol));
  EXPECT_EQ(in.eccentricity_ratio[3], 0.4);
  EXPECT_TRUE(CompareRelative(in.eccentricity_phase_rad[1], kPi / 2, kRoundoffTol));
  EXPECT_TRUE(CompareRelative(in.eccentricity_phase_rad[3], 1.5 * kPi, kRoundoffTol));
  EXPECT_EQ(in.eccentricity_phase_rad[0], 0.0);
}

TEST(FlexDeckTest, WavelengthInput) {
  const FlexInputs in =
      ParseFlexDeck(FlexDeck({{"VLTEST", "VLTEST 2"}, {"VORLAM", "VORLAM 1200"}}), "d");
  EXPECT_EQ(in.vltest, 2);
  EXPECT_EQ(in.speed_mps, 0.0);
  EXPECT_TRUE(CompareRelative(in.wavelength_m, 1200 * kInch, kRoundoffTol));
  EXPECT_EQ(in.echo.Find("VORLAM")->unit_deck, "in");
  EXPECT_EQ(in.echo.Find("VORLAM")->unit_si, "m");
}

TEST(FlexDeckTest, EchoAndDefaults) {
  const FlexInputs in = ParseFlexDeck(
      FlexDeck({{"PRINT", "$"}, {"DISP", "$"}, {"ACC", "$"}, {"SPEC", "$"}, {"ECCEN", "$"}}),
      "d");
  EXPECT_FALSE(in.print);
  EXPECT_TRUE(in.displacement);
  EXPECT_TRUE(in.acceleration);
  EXPECT_TRUE(in.spectra);
  EXPECT_FALSE(in.eccentricity);
  const deck::InputValue* vorlam = in.echo.Find("VORLAM");
  ASSERT_NE(vorlam, nullptr);
  EXPECT_EQ(vorlam->unit_deck, "mph");
  EXPECT_TRUE(CompareRelative(vorlam->values_si.at(0), 100 * kMph, kRoundoffTol));
  EXPECT_EQ(vorlam->where.ToString(), "d:16:1");
  const deck::InputValue* w2 = in.echo.Find("W2");
  EXPECT_EQ(w2->description, "Weight of car");
  EXPECT_EQ(w2->unit_deck, "lb");
  EXPECT_EQ(w2->unit_si, "kg");
  EXPECT_TRUE(CompareRelative(w2->values_si.at(0), Mass(70000), kRoundoffTol));
  const deck::InputValue* spec = in.echo.Find("SPEC");
  ASSERT_NE(spec, nullptr);
  EXPECT_TRUE(spec->where.file.empty());
  EXPECT_EQ(spec->values_deck, std::vector<double>{1});
  EXPECT_EQ(in.echo.Find("PRINT")->values_deck, std::vector<double>{0});
}

TEST(FlexDeckTest, SiDeck) {
  std::string text = "UNITS SI\n";
  text +=
      "B 9\nXBAR 12\nLL 26\nD 2.4\nL 2.6\nA 10.6\nW1 6350\nW2 31750\nWT 2270\nK1 1.05e7\n"
      "K2 4.4e6\nBETA2 0.2\nKT 1.75e6\nBETAT 0.05\nVORLAM 44.7\nG 9.81\nVLTEST 1\n"
      "FREQ 0.5 20 10\nINCODE 2\nFB 9\nINTDIM 3\nINTDEL 13\nM 1200 1300 1200\nW 1 -1 1\n";
  const FlexInputs in = ParseFlexDeck(text, "d");
  EXPECT_EQ(in.truck_mass_kg, 6350.0);
  EXPECT_EQ(in.hanging_mass_kg, 2270.0);
  EXPECT_EQ(in.speed_mps, 44.7);
  EXPECT_EQ(in.gravity_mps2, 9.81);
  EXPECT_EQ(in.mass_per_length_kg_per_m, (std::vector<double>{1200, 1300, 1200}));
  EXPECT_EQ(in.intdel_m, 13.0);
  EXPECT_EQ(in.frequencies_hz.size(), 10u);
  EXPECT_EQ(in.echo.Find("M")->unit_deck, "kg/m");
}

// INCODE 2 with INTDIM 10 (M continues on a second record) and eccentricity, as FIXED.
std::string FixedFlexDeck() {
  std::string text = "TITLE Flex car\nFORMAT FIXED\n";
  text += " 0 1 1 0112\n";                           // 4I2,3I1 (line 3)
  text += " 1 1\n";                                  // 2I2
  text += "   5\n";                                  // 7I4
  text += Rjust("1.", 10) + Rjust("50000", 10) + "\n";  // 8F10.4: 5.0000 implied (line 6)
  for (const char* v : {"3000000", "40.", "85.", "8.", "8.5", "34.5", "14000.", "70000."}) {
    text += Rjust(v, 10);                            // 8F10.5: B = 30.00000 implied
  }
  text += "\n";
  for (const char* v : {"5000.", "60000.", "25000.", "0.2", "1.E4", ".05"}) text += Rjust(v, 10);
  text += Rjust("10000", 9) + Rjust("32.2", 10) + "\n";  // VORLAM F9.2: 100.00 implied (line 8)
  text += Rjust("9.", 10) + Rjust("10", 10) + Rjust("850", 10) + "\n";  // INTDEL F10.2: 8.50
  for (const char* v : {"800.", "810.", "820.", "830.", "840.", "830.", "820.", "810."}) {
    text += Rjust(v, 10);
  }
  text += "\n" + Rjust("800.", 10) + Rjust("790.", 10) + "\n";  // M(9), M(10) (line 11)
  for (const char* v : {"1.", "0.5", "0.", "-0.5", "-1.", "-1.", "-0.5", "0."}) {
    text += Rjust(v, 10);
  }
  text += "\n" + Rjust("0.5", 10) + Rjust("1.", 10) + "\n";
  for (const char* v : {"1.375", "0.1", "0.2", "0.3", "0.4"}) text += Rjust(v, 10);
  text += "\n";
  for (const char* v : {"0.", "90.", "180.", "270."}) text += Rjust(v, 10);
  return text + "\n";
}

const char kFreeEquivalentOfFixed[] =
    "TITLE Flex car\n"
    "PRINT 0\nDISP 1\nACC 1\nSPEC 0\nECCEN 1\nVLTEST 1\nINCODE 2\n"
    "NDF 1\nIFREQ 1\nDF 5\nFL 1 5\n"
    "B 30\nXBAR 40\nLL 85\nD 8\nL 8.5\nA 34.5\nW1 14000\nW2 70000\n"
    "WT 5000\nK1 60000\nK2 25000\nBETA2 0.2\nKT 10000\nBETAT 0.05\nVORLAM 100\nG 32.2\n"
    "FB 9\nINTDIM 10\nINTDEL 8.5\n"
    "M 800 810 820 830 840 830 820 810 &\n  800 790\n"
    "W 1 0.5 0 -0.5 -1 -1 -0.5 0 0.5 1\n"
    "R 1.375\nEPS1 0.1\nEPS2 0.2\nEPS3 0.3\nEPS4 0.4\n"
    "THETA1 0\nTHETA2 90\nTHETA3 180\nTHETA4 270\n";

TEST(FlexDeckTest, FixedFormatDeckEqualsFreeFieldDeck) {
  const FlexInputs fixed = ParseFlexDeck(FixedFlexDeck(), "f");
  const FlexInputs free = ParseFlexDeck(kFreeEquivalentOfFixed, "d");
  EXPECT_EQ(fixed.title, free.title);
  EXPECT_TRUE(CompareRelative(fixed.hanging_mass_position_m, 30 * kFoot, kRoundoffTol));
  EXPECT_TRUE(CompareRelative(fixed.speed_mps, 100 * kMph, kRoundoffTol));
  EXPECT_TRUE(CompareRelative(fixed.intdel_m, 8.5 * kFoot, kRoundoffTol));
  EXPECT_EQ(fixed.hanging_mass_position_m, free.hanging_mass_position_m);
  EXPECT_EQ(fixed.body_cg_position_m, free.body_cg_position_m);
  EXPECT_EQ(fixed.body_length_m, free.body_length_m);
  EXPECT_EQ(fixed.truck_inset_m, free.truck_inset_m);
  EXPECT_EQ(fixed.truck_wheelbase_m, free.truck_wheelbase_m);
  EXPECT_EQ(fixed.half_wheelbase_m, free.half_wheelbase_m);
  EXPECT_EQ(fixed.truck_mass_kg, free.truck_mass_kg);
  EXPECT_EQ(fixed.body_mass_kg, free.body_mass_kg);
  EXPECT_EQ(fixed.hanging_mass_kg, free.hanging_mass_kg);
  EXPECT_EQ(fixed.primary_stiffness_n_per_m, free.primary_stiffness_n_per_m);
  EXPECT_EQ(fixed.secondary_stiffness_n_per_m, free.secondary_stiffness_n_per_m);
  EXPECT_EQ(fixed.secondary_damping_ratio, free.secondary_damping_ratio);
  EXPECT_EQ(fixed.hanging_stiffness_n_per_m, free.hanging_stiffness_n_per_m);
  EXPECT_EQ(fixed.hanging_damping_ratio, free.hanging_damping_ratio);
  EXPECT_EQ(fixed.vltest, free.vltest);
  EXPECT_EQ(fixed.speed_mps, free.speed_mps);
  EXPECT_EQ(fixed.gravity_mps2, free.gravity_mps2);
  EXPECT_EQ(fixed.incode, free.incode);
  EXPECT_EQ(fixed.bending_frequency_hz, free.bending_frequency_hz);
  EXPECT_EQ(fixed.intdim, free.intdim);
  EXPECT_EQ(fixed.intdel_m, free.intdel_m);
  EXPECT_EQ(fixed.mass_per_length_kg_per_m, free.mass_per_length_kg_per_m);
  EXPECT_EQ(fixed.mode_shape, free.mode_shape);
  EXPECT_EQ(fixed.eccentricity, free.eccentricity);
  EXPECT_EQ(fixed.wheel_radius_m, free.wheel_radius_m);
  EXPECT_EQ(fixed.eccentricity_ratio, free.eccentricity_ratio);
  EXPECT_EQ(fixed.eccentricity_phase_rad, free.eccentricity_phase_rad);
  EXPECT_EQ(fixed.print, free.print);
  EXPECT_EQ(fixed.displacement, free.displacement);
  EXPECT_EQ(fixed.acceleration, free.acceleration);
  EXPECT_EQ(fixed.spectra, free.spectra);
  EXPECT_EQ(fixed.frequencies_hz, free.frequencies_hz);
  EXPECT_EQ(fixed.frequencies_hz, (std::vector<double>{1, 2, 3, 4, 5}));
  ASSERT_EQ(fixed.mass_per_length_kg_per_m.size(), 10u);
  EXPECT_EQ(fixed.echo.values.size(), free.echo.values.size());
  EXPECT_EQ(fixed.echo.Find("VORLAM")->where.ToString(), "f:8:65");
  EXPECT_EQ(fixed.echo.Find("INCODE")->where.ToString(), "f:3:11");
}

TEST(FlexDeckTest, FixedFormatErrorsAreLocated) {
  std::string text = FixedFlexDeck();
  text.replace(text.find(" 0 1 1 0112"), 11, " 0 1 1 0115");
  EXPECT_EQ(FlexError(text), "d:3:11: error: INCODE value: must be in [1, 4], got 5");
  text = FixedFlexDeck();
  text.replace(text.find(Rjust("10", 10) + Rjust("850", 10)), 20, Rjust("2", 10) + Rjust("850", 10));
  EXPECT_EQ(FlexError(text), "d:9:20: error: INTDIM value: must be in [3, 100000], got 2");
  // INTDIM 9 leaves M(10) on the second M record: stray text.
  text = FixedFlexDeck();
  text.replace(text.find(Rjust("10", 10) + Rjust("850", 10)), 20, Rjust("9", 10) + Rjust("850", 10));
  EXPECT_EQ(FlexError(text),
            "d:11:17: error: M: unexpected text '790.' after column 10 of a fixed-format record "
            "(format 8F10.5)");
}

TEST(FlexDeckTest, PositionsWithinTheCar) {
  EXPECT_EQ(FlexError(FlexDeck({{"B", "B 90"}})),
            "d:2:3: error: B value: must be in [0, LL] = [0, 85], got 90");
  EXPECT_EQ(FlexError(FlexDeck({{"B", "B -1"}})), "d:2:3: error: B value: must be >= 0, got -1");
  EXPECT_EQ(FlexError(FlexDeck({{"XBAR", "XBAR 85"}})),
            "d:3:6: error: XBAR value: must be in (0, LL) = (0, 85), got 85");
  EXPECT_EQ(FlexError(FlexDeck({{"XBAR", "XBAR 0"}})),
            "d:3:6: error: XBAR value: must be > 0, got 0");
  EXPECT_EQ(FlexError(FlexDeck({{"D", "D 42.5"}})),
            "d:5:3: error: D value: must be in [0, LL/2) = [0, 42.5), got 42.5");
  EXPECT_EQ(ParseFlexDeck(FlexDeck({{"D", "D 0"}, {"B", "B 85"}}), "d").truck_inset_m, 0.0);
}

TEST(FlexDeckTest, MassesStiffnessesAndDamping) {
  EXPECT_EQ(FlexError(FlexDeck({{"W2", "W2 -70000"}})),
            "d:9:4: error: W2 value: must be > 0, got -70000");
  EXPECT_EQ(FlexError(FlexDeck({{"WT", "WT -1"}})), "d:10:4: error: WT value: must be >= 0, got -1");
  EXPECT_EQ(FlexError(FlexDeck({{"K1", "K1 0"}})), "d:11:4: error: K1 value: must be > 0, got 0");
  EXPECT_EQ(FlexError(FlexDeck({{"BETA2", "BETA2 -0.1"}})),
            "d:13:7: error: BETA2 value: must be >= 0, got -0.1");
  EXPECT_EQ(FlexError(FlexDeck({{"KT", "KT 0"}})),
            "d:14:4: error: KT value: must be > 0 when WT > 0 (a hanging mass needs a spring), "
            "got 0");
  // No hanging mass: KT may be 0.
  EXPECT_EQ(ParseFlexDeck(FlexDeck({{"WT", "WT 0"}, {"KT", "KT 0"}}), "d").hanging_mass_kg, 0.0);
  EXPECT_EQ(FlexError(FlexDeck({{"G", "G 0"}})), "d:17:3: error: G value: must be > 0, got 0");
}

TEST(FlexDeckTest, ControlVariables) {
  EXPECT_EQ(FlexError(FlexDeck({{"VLTEST", "VLTEST 3"}})),
            "d:23:8: error: VLTEST value: must be one of {1, 2}, got 3");
  EXPECT_EQ(FlexError(FlexDeck({{"INCODE", "INCODE 5"}})),
            "d:28:8: error: INCODE value: must be in [1, 4], got 5");
  EXPECT_EQ(FlexError(FlexDeck({{"PRINT", "PRINT 2"}})),
            "d:18:7: error: PRINT value: must be one of {0, 1}, got 2");
  EXPECT_EQ(FlexError(FlexDeck({{"DISP", "DISP T"}})),
            "d:19:6: error: DISP value: expected an integer, got 'T'");
  EXPECT_EQ(FlexError(FlexDeck({{"VLTEST", "$"}})),
            "d:29:1: error: VLTEST: missing required card (Velocity (1) or wavelength (2) input in "
            "VORLAM)");
  EXPECT_EQ(FlexError(FlexDeck({{"G", "$"}})),
            "d:29:1: error: G: missing required card (Acceleration of gravity, ft/s^2)");
}

TEST(FlexDeckTest, BodyCardsFollowIncode) {
  EXPECT_EQ(FlexError(FlexDeck({}, "E 3e7\n")), "d:30:1: error: E: card not used with INCODE=1");
  EXPECT_EQ(FlexError(FlexDeck({{"INCODE", "INCODE 3"}}, kIncode2Cards)),
            "d:29:1: error: FB: card not used with INCODE=3");
  EXPECT_EQ(FlexError(FlexDeck({{"FB", "$"}})),
            "d:29:1: error: FB: missing required card (Fundamental bending frequency of car, Hz): "
            "required with INCODE=1");
  EXPECT_EQ(FlexError(FlexDeck({{"INCODE", "INCODE 2"}}, "INTDIM 5\nINTDEL 21.25\nW 1 2 3 2 1\n")),
            "d:32:1: error: M: missing required card (Tabular function of car weight per foot in "
            "each interval, lb/ft): required with INCODE=2");
  EXPECT_EQ(FlexError(FlexDeck({{"INCODE", "INCODE 4"}, {"FB", "E 3e7"}}, kIncode2Cards)),
            "d:33:1: error: I: missing required card (Tabular function of the car body "
            "cross-sectional moment of inertia, in^4): required with INCODE=4");
}

TEST(FlexDeckTest, TablesHaveIntdimValues) {
  EXPECT_EQ(FlexError(FlexDeck({{"INCODE", "INCODE 2"}},
                               "INTDIM 5\nINTDEL 21.25\nM 800 820 840 820\nW 1 -0.5 -1 -0.5 1\n")),
            "d:32:1: error: M: expected INTDIM = 5 values, got 4");
  EXPECT_EQ(FlexError(FlexDeck({{"INCODE", "INCODE 2"}},
                               "INTDIM 5\nINTDEL 21.25\nM 800 820 840 820 800\nW 1 0 -1 0 1 2\n")),
            "d:33:14: error: W value 6: expected INTDIM = 5 values, got 6");
  EXPECT_EQ(FlexError(FlexDeck({{"INCODE", "INCODE 2"}},
                               "INTDIM 2\nINTDEL 21.25\nM 800 820\nW 1 1\n")),
            "d:30:8: error: INTDIM value: must be in [3, 100000], got 2");
  EXPECT_EQ(FlexError(FlexDeck({{"INCODE", "INCODE 2"}},
                               "INTDIM 5\nINTDEL 0\nM 800 820 840 820 800\nW 1 -0.5 -1 -0.5 1\n")),
            "d:31:8: error: INTDEL value: must be > 0, got 0");
  EXPECT_EQ(FlexError(FlexDeck({{"INCODE", "INCODE 2"}},
                               "INTDIM 5\nINTDEL 21.25\nM 800 -820 840 820 800\nW 1 0 -1 0 1\n")),
            "d:32:7: error: M value 2: must be >= 0, got -820");
  EXPECT_EQ(FlexError(FlexDeck({{"FB", "FB 0"}})), "d:29:4: error: FB value: must be > 0, got 0");
  EXPECT_EQ(FlexError(FlexDeck({{"INCODE", "INCODE 3"}, {"FB", "E 0"}},
                               std::string(kIncode2Cards) + "ICONST 8e4\n")),
            "d:29:3: error: E value: must be > 0, got 0");
}

TEST(FlexDeckTest, EccentricityCardsFollowEccen) {
  EXPECT_EQ(FlexError(FlexDeck({}, "THETA1 30\n")),
            "d:30:1: error: THETA1: card not used with ECCEN=0");
  EXPECT_EQ(FlexError(FlexDeck({{"ECCEN", "ECCEN 1"}}, "EPS1 0.1\n")),
            "d:30:1: error: R: missing required card (Wheel radius, ft): required with ECCEN=1");
  EXPECT_EQ(FlexError(FlexDeck({{"ECCEN", "ECCEN 1"}}, "R 1.375\nEPS1 0.1\nEPS2 0.2\nEPS3 0.3\n"
                                                       "EPS4 -0.4\n")),
            "d:34:6: error: EPS4 value: must be >= 0, got -0.4");
}

TEST(FlexDeckTest, FrequencySpecification) {
  EXPECT_EQ(FlexError(FlexDeck({{"NDF", "$"}, {"IFREQ", "$"}, {"DF", "$"}, {"FL", "$"}})),
            "d:29:1: error: FREQ: missing frequency specification: give FREQ f_low f_high n "
            "[...], or the cards NDF, IFREQ, DF and FL");
  const FlexInputs in = ParseFlexDeck(
      FlexDeck({{"NDF", "$"}, {"IFREQ", "$"}, {"DF", "$"}, {"FL", "FREQ 1 100 3"}}), "d");
  ASSERT_EQ(in.frequencies_hz.size(), 3u);
  EXPECT_TRUE(CompareRelative(in.frequencies_hz[1], 10.0, kRoundoffTol));
}

}  // namespace
}  // namespace railfreq::tsc
