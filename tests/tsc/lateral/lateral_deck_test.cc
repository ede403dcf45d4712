// LATERAL decks (Tables 6-1, 6-3, 6-4, Figure 6-2): SI values computed by hand from the unit
// definitions (pound-mass 0.45359237 kg, standard gravity 9.80665 m/s², inch 0.0254 m, mile
// 1609.344 m), FORMAT FIXED equivalence, each validation error class of the LATERAL cards,
// the profile-contact cards (WPROF RPROF ..., with the small two-column profiles of
// tests/tsc/lateral/data) and the example decks of inputs/lateral.
#include "support/deck_error.h"
#include "railfreq/tsc/lateral/lateral_deck.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "railfreq/contact/profile_io.h"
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
constexpr double kLbPerIn = kLbf / kInch;      // N/m in 1 lb/in; N·s/m in 1 lb·s/in
constexpr double kInLb = kLbf * kInch;         // N·m in 1 in·lb; also kg·m² in 1 in·lb·s²
constexpr double kDeckG = 386.0;               // in/s², the reference deck's G

// Mass of a weight `lb` under g in in/s²: W/g in lb·s²/in, and 1 lb·s²/in = 1 lbf/(in/s²).
double Mass(double lb, double g_in_per_s2 = kDeckG) { return lb / g_in_per_s2 * kLbf / kInch; }

template <typename F>
std::string ErrorOf(F&& parse) {
  return testing::DeckErrorOf(std::forward<F>(parse));
}

// The free-field reference deck (Figure 6-2's vehicle, some values changed so that every
// card differs); the line numbers are those of the comments.
const std::vector<std::string> kLateralLines = {
    "TITLE Lateral test car",                   //  1
    "IOPT 2",                                   //  2
    "V 50",                                     //  3
    "G 386",                                    //  4
    "$ axle",                                   //  5
    "MWG 5220",                                 //  6
    "C1 116",                                   //  7
    "C2 220600",                                //  8
    "K1 27860",                                 //  9
    "K2 440",                                   // 10
    "2HL 8.5",                                  // 11
    "IW 8129",                                  // 12
    "$ truck",                                  // 13
    "MTG 12610",                                // 14
    "C3 173",                                   // 15
    "C4 28000",                                 // 16
    "K3 3385",                                  // 17
    "K4 2.8E8",                                 // 18
    "IT 55000",                                 // 19
    "$ car body",                               // 20
    "MBG 127600",                               // 21
    "K6 3900",                                  // 22
    "IBY 2.878E7",                              // 23
    "IBR 655200",                               // 24
    "LL 85",                                    // 25
    "2L 4.83",                                  // 26
    "D 12.75",                                  // 27
    "W 59.5",                                   // 28
    "E 2.1",                                    // 29
    "E2 -1.9",                                  // 30
    "2B 3.65",                                  // 31
    "C6 57.54",                                 // 32
    "$ wheel",                                  // 33
    "KA 58000",                                 // 34
    "KG 38200",                                 // 35
    "FSUBL 1.2E6",                              // 36
    "FT 1.0E6",                                 // 37
    "ALPHA 0.052",                              // 38
    "RO 1.5",                                   // 39
    "IZERO 150",                                // 40
    "$ frequencies, output",                    // 41
    "NDF 2",                                    // 42
    "IFREQ 1",                                  // 43
    "DF 3 5",                                   // 44
    "FL 0.5 1 3",                               // 45
    "DTAG 2 2 2 0 0 0 2 0 2 0 0 2 0 0 0",       // 46
    "ATAG 0 0 0 0 0 0 1 0 1 0 0 0 0 0 0",       // 47
    "PRINT T",                                  // 48
};

// The reference deck with the lines of the cards in `replace` replaced (line numbers kept;
// "$" drops a card), plus `extra` lines at the end (line 49 on).
std::string LateralDeck(const std::map<std::string, std::string>& replace = {},
                        const std::string& extra = "") {
  std::string text;
  for (const std::string& line : kLateralLines) {
    const auto found = replace.find(line.substr(0, line.find(' ')));
    text += (found != replace.end() ? found->second : line) + "\n";
  }
  return text + extra;
}

std::string LateralError(const std::string& text) {
  return ErrorOf([&] { ParseLateralDeck(text, "d"); });
}

std::string Rjust(const std::string& text, size_t width) {
  return std::string(width - text.size(), ' ') + text;
}

std::string Record(const std::vector<const char*>& values, size_t width = 10) {
  std::string record;
  for (const char* value : values) record += Rjust(value, width);
  return record + "\n";
}

// The reference deck in FORMAT FIXED (the records of lateral_deck.cc), some fields with
// implied decimals, blank fields for zeros, E-format values as Figure 6-2 prints them.
std::string FixedLateralDeck() {
  std::string text = "TITLE Lateral test car\n$ fixed-column records follow\nFORMAT FIXED\n";
  text += Record({"2", "50.", "386.0"});                                     // 4: I10,2E10.4
  text += Record({"52200000", "116.", "0.2206E+06", "27860.", "440.", "8.5",  // 5: MWG 5220.0000
                  "8129."});
  text += Record({"12610.", "173.", "28000.", "3385.", "0.2800E+09", "55000."});  // 6
  text += Record({"127600.", "3900.", "0.2878E+08", "655200.", "85.", "4.83", "12.75",
                  "59.5"});                                                   // 7
  text += Record({"2.1", "-1.9", "3.65", "57.54"});                           // 8
  text += Record({"58000.", "38200.", "0.1200E+07", "1.0E6", "520", "1.5",    // 9: ALPHA .0520
                  "150."});
  text += " 2 1\n";                                                           // 10: 2I2
  text += "   3   5\n";                                                       // 11: 10I4
  text += Record({"0.5", "1.0", "30000"});                                    // 12: FL(3) 3.0000
  text += " 2 2 2 0 0 0 2 0 2 0 0 2 0 0 0\n";                                 // 13: 15I2
  text += "             1   1\n";                                             // 14: blanks = 0
  text += "PRINT T\n";                                                        // 15: free field
  return text;
}

void ExpectReferenceValues(const LateralInputs& in) {
  EXPECT_EQ(in.title, "Lateral test car");
  EXPECT_EQ(in.iopt, 2);
  EXPECT_TRUE(CompareRelative(in.speed_mps, 50 * kMph, kRoundoffTol));
  EXPECT_TRUE(CompareRelative(in.gravity_mps2, 386 * kInch, kRoundoffTol));
  // Axle.
  EXPECT_TRUE(CompareRelative(in.wheelset_mass_kg, Mass(5220), kRoundoffTol));
  EXPECT_NEAR(in.wheelset_mass_kg, 2368.3, 0.1);  // 2367.75 kg (5220 lbm) × 386.0885/386
  EXPECT_TRUE(CompareRelative(in.axle_lateral_damping, 116 * kLbPerIn, kRoundoffTol));
  EXPECT_TRUE(CompareRelative(in.axle_yaw_damping, 220600 * kInLb, kRoundoffTol));
  EXPECT_TRUE(CompareRelative(in.axle_lateral_stiffness, 27860 * kLbPerIn, kRoundoffTol));
  EXPECT_TRUE(CompareRelative(in.axle_yaw_stiffness, 440 * kInLb, kRoundoffTol));
  EXPECT_TRUE(CompareRelative(in.axle_spacing_m, 8.5 * kFoot, kRoundoffTol));
  EXPECT_TRUE(CompareRelative(in.wheelset_yaw_inertia, 8129 * kInLb, kRoundoffTol));
  // Truck.
  EXPECT_TRUE(CompareRelative(in.truck_mass_kg, Mass(12610), kRoundoffTol));
  EXPECT_TRUE(CompareRelative(in.truck_lateral_damping, 173 * kLbPerIn, kRoundoffTol));
  EXPECT_TRUE(CompareRelative(in.truck_yaw_damping, 28000 * kInLb, kRoundoffTol));
  EXPECT_TRUE(CompareRelative(in.truck_lateral_stiffness, 3385 * kLbPerIn, kRoundoffTol));
  EXPECT_TRUE(CompareRelative(in.truck_yaw_stiffness, 2.8e8 * kInLb, kRoundoffTol));
  EXPECT_TRUE(CompareRelative(in.truck_yaw_inertia, 55000 * kInLb, kRoundoffTol));
  // Car body.
  EXPECT_TRUE(CompareRelative(in.body_mass_kg, Mass(127600), kRoundoffTol));
  EXPECT_TRUE(CompareRelative(in.secondary_vertical_stiffness, 3900 * kLbPerIn, kRoundoffTol));
  EXPECT_TRUE(CompareRelative(in.body_yaw_inertia, 2.878e7 * kInLb, kRoundoffTol));
  EXPECT_NEAR(in.body_yaw_inertia, 3.2517e6, 1e2);  // 1 lbf·in·s² = 0.1129848 kg·m²
  EXPECT_TRUE(CompareRelative(in.body_roll_inertia, 655200 * kInLb, kRoundoffTol));
  EXPECT_TRUE(CompareRelative(in.body_length_m, 85 * kFoot, kRoundoffTol));
  EXPECT_TRUE(CompareRelative(in.gauge_m, 4.83 * kFoot, kRoundoffTol));
  EXPECT_TRUE(CompareRelative(in.truck_inset_m, 12.75 * kFoot, kRoundoffTol));
  EXPECT_TRUE(CompareRelative(in.truck_centres_m, 59.5 * kFoot, kRoundoffTol));
  EXPECT_TRUE(CompareRelative(in.body_cg_above_secondary_m, 2.1 * kFoot, kRoundoffTol));
  EXPECT_TRUE(CompareRelative(in.secondary_above_truck_cg_m, -1.9 * kFoot, kRoundoffTol));
  EXPECT_TRUE(CompareRelative(in.secondary_spacing_m, 3.65 * kFoot, kRoundoffTol));
  EXPECT_TRUE(CompareRelative(in.secondary_vertical_damping, 57.54 * kLbPerIn, kRoundoffTol));
  // Wheel.
  EXPECT_TRUE(CompareRelative(in.gravitational_yaw_stiffness, 58000 * kInLb, kRoundoffTol));
  EXPECT_TRUE(CompareRelative(in.gravitational_stiffness, 38200 * kLbPerIn, kRoundoffTol));
  EXPECT_TRUE(CompareRelative(in.lateral_creep_coefficient_n, 1.2e6 * kLbf, kRoundoffTol));
  EXPECT_TRUE(CompareRelative(in.longitudinal_creep_coefficient_n, 1.0e6 * kLbf, kRoundoffTol));
  EXPECT_EQ(in.conicity, 0.052);  // radians in the deck already
  EXPECT_TRUE(CompareRelative(in.rolling_radius_m, 1.5 * kFoot, kRoundoffTol));
  EXPECT_TRUE(CompareRelative(in.spin_inertia, 150 * kInLb, kRoundoffTol));
  // IFREQ 1: linear; 3 points over [0.5, 1], 5 over [1, 3], 1 Hz shared.
  const std::vector<double> expected = {0.5, 0.75, 1.0, 1.5, 2.0, 2.5, 3.0};
  ASSERT_EQ(in.frequencies_hz.size(), expected.size());
  for (size_t k = 0; k < expected.size(); ++k) {
    EXPECT_TRUE(CompareRelative(in.frequencies_hz[k], expected[k], kRoundoffTol)) << k;
  }
  EXPECT_EQ(in.dtag, (std::array<int, 15>{2, 2, 2, 0, 0, 0, 2, 0, 2, 0, 0, 2, 0, 0, 0}));
  EXPECT_EQ(in.atag, (std::array<int, 15>{0, 0, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0, 0, 0}));
  EXPECT_TRUE(in.print);
}

TEST(LateralDeckTest, CompleteDeckGivesSiValues) {
  const LateralInputs in = ParseLateralDeck(LateralDeck(), "d");
  EXPECT_EQ(in.deck_file, "d");
  ExpectReferenceValues(in);
}

TEST(LateralDeckTest, FixedFormatDeckEqualsFreeFieldDeck) {
  const LateralInputs fixed = ParseLateralDeck(FixedLateralDeck(), "f");
  ExpectReferenceValues(fixed);
  const LateralInputs free = ParseLateralDeck(LateralDeck(), "d");
  EXPECT_EQ(fixed.iopt, free.iopt);
  EXPECT_EQ(fixed.speed_mps, free.speed_mps);
  EXPECT_EQ(fixed.gravity_mps2, free.gravity_mps2);
  EXPECT_EQ(fixed.wheelset_mass_kg, free.wheelset_mass_kg);
  EXPECT_EQ(fixed.axle_yaw_damping, free.axle_yaw_damping);
  EXPECT_EQ(fixed.axle_spacing_m, free.axle_spacing_m);
  EXPECT_EQ(fixed.truck_yaw_stiffness, free.truck_yaw_stiffness);
  EXPECT_EQ(fixed.body_yaw_inertia, free.body_yaw_inertia);
  EXPECT_EQ(fixed.truck_inset_m, free.truck_inset_m);
  EXPECT_EQ(fixed.secondary_above_truck_cg_m, free.secondary_above_truck_cg_m);
  EXPECT_EQ(fixed.conicity, free.conicity);
  EXPECT_EQ(fixed.spin_inertia, free.spin_inertia);
  EXPECT_EQ(fixed.frequencies_hz, free.frequencies_hz);
  EXPECT_EQ(fixed.dtag, free.dtag);
  EXPECT_EQ(fixed.atag, free.atag);
  EXPECT_EQ(fixed.print, free.print);
  // Same cards echoed with the same values (every SI field of LateralInputs comes from one
  // card); locations point into the fixed records.
  ASSERT_EQ(fixed.echo.values.size(), free.echo.values.size());
  for (const deck::InputValue& value : free.echo.values) {
    const deck::InputValue* other = fixed.echo.Find(value.card);
    ASSERT_NE(other, nullptr) << value.card;
    EXPECT_EQ(other->values_si, value.values_si) << value.card;
    EXPECT_EQ(other->values_deck, value.values_deck) << value.card;
  }
  EXPECT_EQ(fixed.echo.Find("MWG")->where.ToString(), "f:5:3");
  EXPECT_EQ(fixed.echo.Find("2HL")->where.ToString(), "f:5:58");
  EXPECT_EQ(fixed.echo.Find("C6")->where.ToString(), "f:8:36");
  EXPECT_EQ(fixed.echo.Find("FL")->where.ToString(), "f:12:8");
  EXPECT_EQ(fixed.echo.Find("PRINT")->where.ToString(), "f:15:1");
}

TEST(LateralDeckTest, FixedFormatErrorsAreLocatedAtTheField) {
  std::string text = FixedLateralDeck();
  text.replace(text.find("         2       50."), 10, "         3");
  EXPECT_EQ(LateralError(text), "d:4:10: error: IOPT value: must be one of {1, 2}, got 3");
  text = FixedLateralDeck();
  text.replace(text.find(" 2 1\n"), 4, "11 1");
  EXPECT_EQ(LateralError(text), "d:10:1: error: NDF value: must be in [1, 10], got 11");
  text = FixedLateralDeck();
  text.replace(text.find(" 2 2 2 0"), 2, " 3");
  EXPECT_EQ(LateralError(text), "d:13:2: error: DTAG value 1: must be one of {0, 1, 2}, got 3");
  text = FixedLateralDeck();
  text.replace(text.find("     386.0"), 10, "          ");  // blank G reads 0
  EXPECT_EQ(LateralError(text), "d:4:21: error: G value: must be > 0, got 0");
  text = FixedLateralDeck();
  text.replace(text.find("      4.83"), 10, "     4.83x");
  EXPECT_EQ(LateralError(text), "d:7:56: error: 2L value: expected a real number, got '4.83x'");
  text = FixedLateralDeck();
  text.erase(text.find("             1   1\n"));  // ATAG and PRINT missing
  EXPECT_EQ(LateralError(text),
            "d:13:1: error: ATAG: end of file while reading fixed-format record ATAG(1..15) "
            "(format 15I2)");
}

TEST(LateralDeckTest, PlausibilityWarnings) {
  EXPECT_TRUE(ParseLateralDeck(LateralDeck(), "d").warnings.empty());
  // A conicity of 1e6 rad computes but is no wheel tread (issue 15 item 8).
  const LateralInputs cone = ParseLateralDeck(LateralDeck({{"ALPHA", "ALPHA 1e6"}}), "d");
  ASSERT_EQ(cone.warnings.size(), 1u);
  EXPECT_EQ(cone.warnings[0],
            "d:38:7: ALPHA = 1000000 rad: a wheel conicity above 1 (a 45 degree cone is a "
            "flange, not a tread; treads are 0.025 to 0.5); check the value and its unit");
  // 2HL 60 ft against W 59.5 ft; MBG 1e7 lb is 4.5e3 t.
  const LateralInputs odd =
      ParseLateralDeck(LateralDeck({{"2HL", "2HL 60"}, {"MBG", "MBG 1e7"}}), "d");
  ASSERT_EQ(odd.warnings.size(), 2u);
  EXPECT_EQ(odd.warnings[0].substr(0, 42), "d:21:5: MBG = 10000000 lb: a car body of 4");
  EXPECT_EQ(odd.warnings[1].substr(0, 67),
            "d:11:5: 2HL = 60 ft: the truck wheelbase, 18.29 m, is not shorter t");
}

TEST(LateralDeckTest, DefaultsAndTheirEcho) {
  const LateralInputs in = ParseLateralDeck(
      LateralDeck({{"G", "$"}, {"IZERO", "$"}, {"DTAG", "$"}, {"ATAG", "$"}, {"PRINT", "$"}}),
      "d");
  // G defaults to the TSC programs' 386.4 in/s²; the weights use it.
  EXPECT_TRUE(CompareRelative(in.gravity_mps2, 386.4 * kInch, kRoundoffTol));
  EXPECT_TRUE(CompareRelative(in.body_mass_kg, Mass(127600, 386.4), kRoundoffTol));
  EXPECT_EQ(in.spin_inertia, 0.0);
  EXPECT_EQ(in.dtag, (std::array<int, 15>{2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2}));
  EXPECT_EQ(in.atag, (std::array<int, 15>{}));
  EXPECT_FALSE(in.print);
  const deck::InputValue* g = in.echo.Find("G");
  ASSERT_NE(g, nullptr);
  EXPECT_TRUE(g->where.file.empty());
  EXPECT_TRUE(CompareRelative(g->values_deck.at(0), 386.4, kRoundoffTol));
  EXPECT_EQ(g->unit_deck, "in/s^2");
  EXPECT_EQ(g->unit_si, "m/s^2");
  EXPECT_TRUE(CompareRelative(g->values_si.at(0), 9.81456, kRoundoffTol));
  for (const char* name : {"IZERO", "DTAG", "ATAG", "PRINT"}) {
    const deck::InputValue* value = in.echo.Find(name);
    ASSERT_NE(value, nullptr) << name;
    EXPECT_TRUE(value->where.file.empty()) << name;
  }
  EXPECT_EQ(in.echo.Find("DTAG")->values_deck, std::vector<double>(15, 2.0));
  EXPECT_EQ(in.echo.Find("ATAG")->values_deck, std::vector<double>(15, 0.0));
  EXPECT_EQ(in.echo.Find("IZERO")->values_si, std::vector<double>{0.0});
}

TEST(LateralDeckTest, EchoHasDeckAndSiUnits) {
  const LateralInputs in = ParseLateralDeck(LateralDeck(), "d");
  const deck::InputValue* c2 = in.echo.Find("C2");
  ASSERT_NE(c2, nullptr);
  EXPECT_EQ(c2->description, "Axle torsional yaw damping");
  EXPECT_EQ(c2->values_deck, std::vector<double>{220600});
  EXPECT_EQ(c2->unit_deck, "in-lb-s/rad");
  EXPECT_EQ(c2->unit_si, "N-m-s/rad");
  EXPECT_EQ(c2->where.ToString(), "d:8:1");
  EXPECT_EQ(in.echo.Find("2HL")->unit_deck, "ft");
  EXPECT_EQ(in.echo.Find("2HL")->where.ToString(), "d:11:1");
  EXPECT_EQ(in.echo.Find("MBG")->unit_deck, "lb");
  EXPECT_EQ(in.echo.Find("MBG")->unit_si, "kg");
  EXPECT_EQ(in.echo.Find("G")->unit_deck, "in/s^2");
  EXPECT_EQ(in.echo.Find("K4")->unit_deck, "in-lb/rad");
  EXPECT_EQ(in.echo.Find("IBY")->unit_deck, "lb-in-s^2");
  EXPECT_EQ(in.echo.Find("ALPHA")->unit_deck, "rad");
  EXPECT_EQ(in.echo.Find("ALPHA")->unit_si, "rad");
  EXPECT_EQ(in.echo.Find("FSUBL")->unit_si, "N");
  EXPECT_EQ(in.echo.Find("DTAG")->values_deck.size(), 15u);
  EXPECT_EQ(in.echo.Find("V")->unit_deck, "mph");
}

TEST(LateralDeckTest, GivenGravityScalesTheMasses) {
  // 32.174 ft/s² written in in/s².
  const LateralInputs in = ParseLateralDeck(LateralDeck({{"G", "G 386.088"}}), "d");
  EXPECT_TRUE(CompareRelative(in.gravity_mps2, 386.088 * kInch, kRoundoffTol));
  EXPECT_TRUE(CompareRelative(in.truck_mass_kg, 12610 * kLbf / (386.088 * kInch), kRoundoffTol));
  // Inertias are given as such: G does not enter.
  EXPECT_TRUE(CompareRelative(in.truck_yaw_inertia, 55000 * kInLb, kRoundoffTol));
}

TEST(LateralDeckTest, SiDeckTakesMassesInKilograms) {
  const LateralInputs in = ParseLateralDeck(
      "UNITS SI\nIOPT 1\nV 22.35\nMWG 2370\nC1 2.0e4\nC2 2.5e4\nK1 4.9e6\nK2 50\n2HL 2.59\n"
      "IW 918\nMTG 5720\nC3 3.0e4\nC4 3.2e3\nK3 5.9e5\nK4 3.2e7\nIT 6214\nMBG 57900\n"
      "K6 6.8e5\nIBY 3.25e6\nIBR 7.4e4\nLL 25.9\n2L 1.47\nD 3.89\nW 18.1\nE 0.64\nE2 0.58\n"
      "2B 1.11\nC6 1.0e4\nKA 6.5e3\nKG 6.7e6\nFSUBL 5.3e6\nFT 4.4e6\nALPHA 0.05\nRO 0.457\n"
      "FREQ 0.1 10 5\n",
      "d");
  EXPECT_EQ(in.iopt, 1);
  EXPECT_EQ(in.speed_mps, 22.35);
  EXPECT_EQ(in.gravity_mps2, 9.80665);
  EXPECT_EQ(in.wheelset_mass_kg, 2370.0);
  EXPECT_EQ(in.body_mass_kg, 57900.0);
  EXPECT_EQ(in.axle_yaw_damping, 2.5e4);
  EXPECT_EQ(in.body_yaw_inertia, 3.25e6);
  EXPECT_EQ(in.gauge_m, 1.47);
  EXPECT_EQ(in.lateral_creep_coefficient_n, 5.3e6);
  EXPECT_EQ(in.conicity, 0.05);
  EXPECT_EQ(in.frequencies_hz.size(), 5u);
  EXPECT_TRUE(CompareRelative(in.frequencies_hz[2], 1.0, kRoundoffTol));
  EXPECT_EQ(in.echo.Find("MWG")->unit_deck, "kg");
  EXPECT_EQ(in.echo.Find("C2")->unit_deck, "N-m-s/rad");
  EXPECT_EQ(in.echo.Find("G")->values_deck, std::vector<double>{9.80665});
  EXPECT_EQ(in.echo.Find("G")->unit_deck, "m/s^2");
}

TEST(LateralDeckTest, IoptMustBeOneOrTwo) {
  EXPECT_EQ(LateralError(LateralDeck({{"IOPT", "IOPT 3"}})),
            "d:2:6: error: IOPT value: must be one of {1, 2}, got 3");
  EXPECT_EQ(LateralError(LateralDeck({{"IOPT", "IOPT 0"}})),
            "d:2:6: error: IOPT value: must be one of {1, 2}, got 0");
  EXPECT_EQ(LateralError(LateralDeck({{"IOPT", "IOPT 1.5"}})),
            "d:2:6: error: IOPT value: expected an integer, got '1.5'");
  EXPECT_EQ(LateralError(LateralDeck({{"IOPT", "$"}})),
            "d:48:1: error: IOPT: missing required card (Track perturbation option (1 "
            "alignment, 2 crosslevel))");
  EXPECT_EQ(ParseLateralDeck(LateralDeck({{"IOPT", "IOPT 1"}}), "d").iopt, 1);
}

TEST(LateralDeckTest, DtagAndAtagHoldFifteenCodes) {
  EXPECT_EQ(LateralError(LateralDeck({{"DTAG", "DTAG 2 2 2"}})),
            "d:46:1: error: DTAG: expected 15 values, got 3");
  EXPECT_EQ(LateralError(LateralDeck({{"DTAG", "DTAG 2 2 2 0 0 0 2 0 2 0 0 2 0 0 0 1"}})),
            "d:46:36: error: DTAG value 16: expected 15 values, got 16");
  EXPECT_EQ(LateralError(LateralDeck({{"DTAG", "DTAG 2 2 2 0 0 0 2 0 3 0 0 2 0 0 0"}})),
            "d:46:22: error: DTAG value 9: must be one of {0, 1, 2}, got 3");
  EXPECT_EQ(LateralError(LateralDeck({{"ATAG", "ATAG 0 0 0 0 0 0 1 0 1 0 0 0 0 0 -1"}})),
            "d:47:34: error: ATAG value 15: must be one of {0, 1, 2}, got -1");
  EXPECT_EQ(LateralError(LateralDeck({{"ATAG", "ATAG 0 0 0 0 0 0 1 0 1 0 0 0 0 0 T"}})),
            "d:47:34: error: ATAG value 15: expected an integer, got 'T'");
  EXPECT_EQ(LateralError(LateralDeck({}, "DTAG 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0\n")),
            "d:49:1: error: DTAG: duplicate card (first given at d:46:1)");
}

TEST(LateralDeckTest, DigitLeadingCardNames) {
  // Case-insensitive, and a misspelling is answered with the nearest card.
  const LateralInputs lower = ParseLateralDeck(LateralDeck({{"2HL", "2hl 8.5"}}), "d");
  EXPECT_TRUE(CompareRelative(lower.axle_spacing_m, 8.5 * kFoot, kRoundoffTol));
  EXPECT_EQ(LateralError(LateralDeck({{"2HL", "2HK 8.5"}})),
            "d:11:1: error: 2HK: unknown card (did you mean 2HL?)");
  EXPECT_EQ(LateralError(LateralDeck({{"2HL", "H2L 8.5"}})),
            "d:11:1: error: H2L: unknown card (did you mean 2HL?)");
  EXPECT_EQ(LateralError(LateralDeck({{"2B", "2BB 3.65"}})),
            "d:31:1: error: 2BB: unknown card (did you mean 2B?)");
  EXPECT_EQ(LateralError(LateralDeck({{"2L", "2L 4.83ft"}})),
            "d:26:4: error: 2L value: expected a real number, got '4.83ft'");
  EXPECT_EQ(LateralError(LateralDeck({{"2HL", "$"}})),
            "d:48:1: error: 2HL: missing required card (Axle spacing, ft)");
  // A number where a card name belongs is still not a card name.
  EXPECT_EQ(LateralError(LateralDeck({{"2HL", "2E1 8.5"}})),
            "d:11:1: error: 2E1: not a card name (a card name begins with a letter, or with "
            "digits and a letter as 2HL, followed by letters, digits or '_')");
}

TEST(LateralDeckTest, RangeErrors) {
  EXPECT_EQ(LateralError(LateralDeck({{"MWG", "MWG 0"}})),
            "d:6:5: error: MWG value: must be > 0, got 0");
  EXPECT_EQ(LateralError(LateralDeck({{"C2", "C2 -1"}})),
            "d:8:4: error: C2 value: must be >= 0, got -1");
  EXPECT_EQ(LateralError(LateralDeck({{"K4", "K4 -2.8E8"}})),
            "d:18:4: error: K4 value: must be >= 0, got -280000000");
  EXPECT_EQ(LateralError(LateralDeck({{"IT", "IT 0"}})), "d:19:4: error: IT value: must be > 0, got 0");
  EXPECT_EQ(LateralError(LateralDeck({{"IBR", "IBR -655200"}})),
            "d:24:5: error: IBR value: must be > 0, got -655200");
  EXPECT_EQ(LateralError(LateralDeck({{"D", "D -1"}})), "d:27:3: error: D value: must be >= 0, got -1");
  EXPECT_EQ(LateralError(LateralDeck({{"2B", "2B 0"}})), "d:31:4: error: 2B value: must be > 0, got 0");
  EXPECT_EQ(LateralError(LateralDeck({{"KG", "KG -1"}})), "d:35:4: error: KG value: must be >= 0, got -1");
  EXPECT_EQ(LateralError(LateralDeck({{"FT", "FT -1E6"}})),
            "d:37:4: error: FT value: must be >= 0, got -1000000");
  EXPECT_EQ(LateralError(LateralDeck({{"ALPHA", "ALPHA -0.05"}})),
            "d:38:7: error: ALPHA value: must be >= 0, got -0.05");
  EXPECT_EQ(LateralError(LateralDeck({{"RO", "RO 0"}})), "d:39:4: error: RO value: must be > 0, got 0");
  EXPECT_EQ(LateralError(LateralDeck({{"IZERO", "IZERO -1"}})),
            "d:40:7: error: IZERO value: must be >= 0, got -1");
  EXPECT_EQ(LateralError(LateralDeck({{"V", "V 0"}})), "d:3:3: error: V value: must be > 0, got 0");
  EXPECT_EQ(LateralError(LateralDeck({{"G", "G 0"}})), "d:4:3: error: G value: must be > 0, got 0");
  // Zero stiffness and damping, zero inset, zero spin inertia and heights of either sign
  // are accepted (LL - 2D = W is the preset's check, not the reader's).
  const LateralInputs in = ParseLateralDeck(
      LateralDeck({{"C1", "C1 0"}, {"K2", "K2 0"}, {"D", "D 0"}, {"E", "E -2.1"},
                   {"IZERO", "IZERO 0"}, {"W", "W 70"}}),
      "d");
  EXPECT_EQ(in.axle_lateral_damping, 0.0);
  EXPECT_EQ(in.truck_inset_m, 0.0);
  EXPECT_TRUE(CompareRelative(in.body_cg_above_secondary_m, -2.1 * kFoot, kRoundoffTol));
}

TEST(LateralDeckTest, FrequencyCardsAllowTenRanges) {
  const LateralInputs in = ParseLateralDeck(
      LateralDeck({{"NDF", "NDF 10"}, {"DF", "DF 2 2 2 2 2 2 2 2 2 2"},
                   {"FL", "FL 1 2 3 4 5 6 7 8 9 10 11"}}),
      "d");
  ASSERT_EQ(in.frequencies_hz.size(), 11u);
  EXPECT_EQ(in.frequencies_hz.back(), 11.0);
  EXPECT_EQ(LateralError(LateralDeck({{"NDF", "NDF 11"}})),
            "d:42:5: error: NDF value: must be in [1, 10], got 11");
  EXPECT_EQ(LateralError(LateralDeck({{"DF", "DF 3"}})),
            "d:44:1: error: DF: expected NDF = 2 values, got 1");
  const LateralInputs freq = ParseLateralDeck(
      LateralDeck({{"NDF", "$"}, {"IFREQ", "$"}, {"DF", "$"}, {"FL", "$"}}, "FREQ 0.1 10 3\n"),
      "d");
  EXPECT_EQ(freq.frequencies_hz.size(), 3u);
  EXPECT_EQ(LateralError(LateralDeck({}, "FREQ 0.1 10 3\n")),
            "d:49:1: error: FREQ: cannot be combined with NDF (given at d:42:1)");
}

// The example decks of inputs/lateral: both parse; the sample of Figure 6-2 reads as the
// deck header states.
TEST(LateralDeckTest, ExampleDecksParse) {
  const std::filesystem::path dir = std::filesystem::path(RAILFREQ_SOURCE_DIR) / "inputs" / "lateral";
  const LateralInputs crosslevel = ReadLateralDeck(dir / "tsc_sample_iopt2.deck");
  const LateralInputs alignment = ReadLateralDeck(dir / "tsc_sample_iopt1.deck");
  EXPECT_EQ(crosslevel.iopt, 2);
  EXPECT_EQ(alignment.iopt, 1);
  EXPECT_TRUE(CompareRelative(crosslevel.speed_mps, 50 * kMph, kRoundoffTol));
  EXPECT_TRUE(CompareRelative(crosslevel.gravity_mps2, 386.4 * kInch, kRoundoffTol));
  EXPECT_TRUE(CompareRelative(crosslevel.wheelset_mass_kg, Mass(5220, 386.4), kRoundoffTol));
  EXPECT_TRUE(CompareRelative(crosslevel.axle_lateral_damping, 116 * kLbPerIn, kRoundoffTol));
  EXPECT_TRUE(CompareRelative(crosslevel.truck_yaw_stiffness, 2.8e8 * kInLb, kRoundoffTol));
  EXPECT_TRUE(CompareRelative(crosslevel.truck_yaw_inertia, 55000 * kInLb, kRoundoffTol));
  EXPECT_TRUE(CompareRelative(crosslevel.secondary_vertical_damping, 57.54 * kLbPerIn,
                              kRoundoffTol));
  // D read so that LL - 2D = W (85 - 2 * 12.75 = 59.5 ft).
  EXPECT_TRUE(CompareRelative(crosslevel.body_length_m - 2 * crosslevel.truck_inset_m,
                              crosslevel.truck_centres_m, kRoundoffTol));
  EXPECT_EQ(crosslevel.spin_inertia, 0.0);
  // NDF 1, IFREQ 1, DF 75, FL 0.1 10: linear steps of 9.9/74 Hz.
  ASSERT_EQ(crosslevel.frequencies_hz.size(), 75u);
  EXPECT_EQ(crosslevel.frequencies_hz.front(), 0.1);
  EXPECT_EQ(crosslevel.frequencies_hz.back(), 10.0);
  EXPECT_TRUE(CompareRelative(crosslevel.frequencies_hz[1], 0.1 + 9.9 / 74, kRoundoffTol));
  // Figure 6-2's REQUESTED OUTPUT: print and plot coordinates 1, 2, 3, 7, 9 and 12.
  EXPECT_EQ(crosslevel.dtag, (std::array<int, 15>{2, 2, 2, 0, 0, 0, 2, 0, 2, 0, 0, 2, 0, 0, 0}));
  EXPECT_EQ(crosslevel.atag, (std::array<int, 15>{}));
  // The same vehicle in both decks.
  for (const deck::InputValue& value : crosslevel.echo.values) {
    if (value.card == "IOPT" || value.card == "ATAG") continue;
    const deck::InputValue* other = alignment.echo.Find(value.card);
    ASSERT_NE(other, nullptr) << value.card;
    EXPECT_EQ(other->values_si, value.values_si) << value.card;
  }
  EXPECT_EQ(alignment.echo.values.size(), crosslevel.echo.values.size());
}

// --- Profile contact (railfreq extension: WPROF RPROF WPROFL RPROFL GAUGE CANT B2B
// LINEARISE YHAT KALKER) ---

namespace fs = std::filesystem;

const fs::path kTestData = fs::path(RAILFREQ_SOURCE_DIR) / "tests" / "tsc" / "lateral" / "data";

// The reference deck without the five cards the profiles replace (lines kept, so 2L is
// line 26, KG..ALPHA 35..38), with the profile cards (and `extra`) from line 49 on.
std::string ProfileDeck(const std::string& extra = "",
                        const std::string& profiles = "WPROF lateral_cone20_wheel.txt\n"
                                                      "RPROF lateral_crown_rail.txt\n") {
  return LateralDeck({{"2L", "$"}, {"KG", "$"}, {"FSUBL", "$"}, {"FT", "$"}, {"ALPHA", "$"}},
                     profiles + extra);
}

LateralInputs ParseProfileDeck(const std::string& text) {
  return ParseLateralDeck(text, "d", kTestData);
}

std::string ProfileError(const std::string& text) {
  return ErrorOf([&] { ParseProfileDeck(text); });
}

std::string DataPath(const std::string& name) {
  return (kTestData / name).lexically_normal().string();
}

// Same knots as the profile read directly from the file.
::testing::AssertionResult SameProfile(const contact::Profile& got, const std::string& file,
                                       contact::ProfileKind kind) {
  const contact::Profile expected = contact::ReadProfile(kTestData / file, kind);
  if (got.y() != expected.y() || got.z() != expected.z()) {
    return ::testing::AssertionFailure() << "profile differs from " << file;
  }
  return ::testing::AssertionSuccess();
}

TEST(LateralDeckTest, ProfileCardsFillTheProfileContact) {
  const LateralInputs in = ParseProfileDeck(ProfileDeck(
      "GAUGE 56.5\nCANT 20\nB2B 53.5\nLINEARISE regression\nYHAT 0.2\nKALKER 0.8\n"));
  ASSERT_TRUE(in.profile_contact.has_value());
  const linearize::ProfileContactSettings& pc = *in.profile_contact;
  // Right and left: the same files (no WPROFL / RPROFL).
  EXPECT_TRUE(SameProfile(pc.setup.wheel_right, "lateral_cone20_wheel.txt",
                          contact::ProfileKind::kWheel));
  EXPECT_TRUE(SameProfile(pc.setup.wheel_left, "lateral_cone20_wheel.txt",
                          contact::ProfileKind::kWheel));
  EXPECT_TRUE(SameProfile(pc.setup.rail_right, "lateral_crown_rail.txt",
                          contact::ProfileKind::kRail));
  EXPECT_TRUE(SameProfile(pc.setup.rail_left, "lateral_crown_rail.txt",
                          contact::ProfileKind::kRail));
  EXPECT_EQ(pc.setup.wheel_right.y_min(), -0.070);  // mm → m
  EXPECT_TRUE(CompareRelative(pc.setup.track_gauge_m, 56.5 * kInch, kRoundoffTol));
  EXPECT_TRUE(CompareRelative(pc.setup.back_to_back_m, 53.5 * kInch, kRoundoffTol));
  EXPECT_TRUE(CompareRelative(pc.setup.rail_inclination_rad, std::atan(1.0 / 20), kRoundoffTol));
  // RO is the nominal radius of both wheels at the profile origin.
  EXPECT_TRUE(CompareRelative(pc.setup.nominal_radius_left_m, 1.5 * kFoot, kRoundoffTol));
  EXPECT_TRUE(CompareRelative(pc.setup.nominal_radius_right_m, 1.5 * kFoot, kRoundoffTol));
  EXPECT_TRUE(CompareRelative(in.rolling_radius_m, 1.5 * kFoot, kRoundoffTol));
  EXPECT_EQ(pc.method, linearize::ContactLinearisation::kRegressionConicity);
  EXPECT_TRUE(CompareRelative(pc.amplitude_m, 0.2 * kInch, kRoundoffTol));
  EXPECT_EQ(pc.kalker_factor, 0.8);
  // The derived coefficients are not read (the preset linearises); KA and IZERO are.
  EXPECT_EQ(in.conicity, 0.0);
  EXPECT_EQ(in.gauge_m, 0.0);
  EXPECT_EQ(in.gravitational_stiffness, 0.0);
  EXPECT_EQ(in.lateral_creep_coefficient_n, 0.0);
  EXPECT_EQ(in.longitudinal_creep_coefficient_n, 0.0);
  EXPECT_TRUE(CompareRelative(in.gravitational_yaw_stiffness, 58000 * kInLb, kRoundoffTol));
  EXPECT_TRUE(CompareRelative(in.spin_inertia, 150 * kInLb, kRoundoffTol));
  // The rest of the deck reads as without profiles.
  EXPECT_TRUE(CompareRelative(in.body_mass_kg, Mass(127600), kRoundoffTol));
  EXPECT_EQ(in.frequencies_hz.size(), 7u);
}

TEST(LateralDeckTest, ProfileCardsEcho) {
  const LateralInputs in = ParseProfileDeck(ProfileDeck("GAUGE 56.5\nLINEARISE TANGENT\n"));
  // Numbers only: GAUGE as given, in deck and SI units, at its card.
  const deck::InputValue* gauge = in.echo.Find("GAUGE");
  ASSERT_NE(gauge, nullptr);
  EXPECT_EQ(gauge->values_deck, std::vector<double>{56.5});
  EXPECT_EQ(gauge->unit_deck, "in");
  EXPECT_EQ(gauge->unit_si, "m");
  EXPECT_TRUE(CompareRelative(gauge->values_si.at(0), 56.5 * kInch, kRoundoffTol));
  EXPECT_EQ(gauge->where.ToString(), "d:51:1");
  // The profile cards: the path in the description, the y range of the profile as values.
  const deck::InputValue* wheel = in.echo.Find("WPROF");
  ASSERT_NE(wheel, nullptr);
  EXPECT_EQ(wheel->description, "Wheel profile lateral_cone20_wheel.txt");
  EXPECT_EQ(wheel->values_si, (std::vector<double>{-0.070, 0.060}));
  ASSERT_EQ(wheel->values_deck.size(), 2u);
  EXPECT_TRUE(CompareRelative(wheel->values_deck[0], -70.0 / 25.4, kRoundoffTol));
  EXPECT_EQ(wheel->where.ToString(), "d:49:1");
  const deck::InputValue* rail = in.echo.Find("RPROF");
  ASSERT_NE(rail, nullptr);
  EXPECT_EQ(rail->description, "Rail profile lateral_crown_rail.txt");
  ASSERT_EQ(rail->values_si.size(), 2u);
  EXPECT_TRUE(CompareRelative(rail->values_si[0], -0.036, kRoundoffTol));
  EXPECT_TRUE(CompareRelative(rail->values_si[1], 0.036, kRoundoffTol));
  // LINEARISE as its code, the name in the description.
  const deck::InputValue* method = in.echo.Find("LINEARISE");
  ASSERT_NE(method, nullptr);
  EXPECT_EQ(method->values_deck, std::vector<double>{1.0});
  EXPECT_EQ(method->description, "Contact linearisation 1 = TANGENT");
  EXPECT_EQ(method->where.ToString(), "d:52:1");
  // Defaults, without location; no YHAT with TANGENT; the derived cards are not echoed.
  const deck::InputValue* cant = in.echo.Find("CANT");
  ASSERT_NE(cant, nullptr);
  EXPECT_TRUE(cant->where.file.empty());
  EXPECT_EQ(cant->values_deck, std::vector<double>{40.0});
  const deck::InputValue* b2b = in.echo.Find("B2B");
  ASSERT_NE(b2b, nullptr);
  EXPECT_EQ(b2b->values_si, std::vector<double>{1.360});
  EXPECT_TRUE(CompareRelative(b2b->values_deck.at(0), 1360 / 25.4, kRoundoffTol));
  EXPECT_EQ(in.echo.Find("KALKER")->values_deck, std::vector<double>{1.0});
  EXPECT_EQ(in.echo.Find("YHAT"), nullptr);
  for (const char* name : {"2L", "KG", "FSUBL", "FT", "ALPHA"}) {
    EXPECT_EQ(in.echo.Find(name), nullptr) << name;
  }
  // Deck order: WPROF and RPROF after IZERO, GAUGE and LINEARISE after them (the extra
  // lines of this deck), then the defaults.
  std::vector<std::string> order;
  for (const deck::InputValue& value : in.echo.values) order.push_back(value.card);
  const auto at = [&](const char* name) {
    return std::find(order.begin(), order.end(), name) - order.begin();
  };
  EXPECT_LT(at("IZERO"), at("WPROF"));
  EXPECT_LT(at("WPROF"), at("RPROF"));
  EXPECT_LT(at("RPROF"), at("GAUGE"));
  EXPECT_LT(at("GAUGE"), at("LINEARISE"));
  EXPECT_LT(at("IZERO"), at("NDF"));
  EXPECT_LT(at("NDF"), at("GAUGE"));
  EXPECT_LT(at("LINEARISE"), at("CANT"));
}

TEST(LateralDeckTest, ProfileContactDefaults) {
  const LateralInputs in = ParseProfileDeck(ProfileDeck());
  ASSERT_TRUE(in.profile_contact.has_value());
  const linearize::ProfileContactSettings& pc = *in.profile_contact;
  EXPECT_EQ(pc.setup.track_gauge_m, 1.435);      // exactly, not 56.5 in
  EXPECT_EQ(pc.setup.back_to_back_m, 1.360);
  EXPECT_EQ(pc.setup.rail_inclination_rad, std::atan(1.0 / 40));
  EXPECT_EQ(pc.method, linearize::ContactLinearisation::kKinematicConicity);
  EXPECT_EQ(pc.amplitude_m, 3e-3);
  EXPECT_EQ(pc.kalker_factor, 1.0);
  EXPECT_FALSE(pc.setup.flange_back_left_y_m.has_value());  // the profile's smallest y
  EXPECT_FALSE(pc.setup.gauge_reference_z_m.has_value());   // the rail top
  // Echoed as defaults, in deck units: 1.435 m = 56.496 in, 3 mm = 0.11811 in.
  for (const char* name : {"GAUGE", "CANT", "B2B", "LINEARISE", "YHAT", "KALKER"}) {
    const deck::InputValue* value = in.echo.Find(name);
    ASSERT_NE(value, nullptr) << name;
    EXPECT_TRUE(value->where.file.empty()) << name;
  }
  EXPECT_TRUE(CompareRelative(in.echo.Find("GAUGE")->values_deck.at(0), 1435 / 25.4,
                              kRoundoffTol));
  EXPECT_EQ(in.echo.Find("GAUGE")->values_si, std::vector<double>{1.435});
  EXPECT_TRUE(CompareRelative(in.echo.Find("YHAT")->values_deck.at(0), 3 / 25.4, kRoundoffTol));
  EXPECT_EQ(in.echo.Find("YHAT")->values_si, std::vector<double>{3e-3});
  EXPECT_EQ(in.echo.Find("LINEARISE")->values_deck, std::vector<double>{2.0});
  EXPECT_EQ(in.echo.Find("LINEARISE")->description, "Contact linearisation 2 = KINEMATIC");
  // CANT 0: the rail profile is taken as inclined already.
  EXPECT_EQ(ParseProfileDeck(ProfileDeck("CANT 0\n")).profile_contact->setup.rail_inclination_rad,
            0.0);
}

TEST(LateralDeckTest, ProfileLengthsInSiDecks) {
  const std::string si_deck =
      "UNITS SI\nIOPT 1\nV 22.35\nMWG 2370\nC1 2.0e4\nC2 2.5e4\nK1 4.9e6\nK2 50\n2HL 2.59\n"
      "IW 918\nMTG 5720\nC3 3.0e4\nC4 3.2e3\nK3 5.9e5\nK4 3.2e7\nIT 6214\nMBG 57900\n"
      "K6 6.8e5\nIBY 3.25e6\nIBR 7.4e4\nLL 25.9\nD 3.89\nW 18.1\nE 0.64\nE2 0.58\n"
      "2B 1.11\nC6 1.0e4\nKA 6.5e3\nRO 0.46\nFREQ 0.1 10 5\n"
      "WPROF lateral_cone20_wheel.txt\nRPROF lateral_crown_rail.txt\n";
  const LateralInputs in =
      ParseProfileDeck(si_deck + "GAUGE 1.4351\nB2B 1.3605\nYHAT 0.004\n");
  const linearize::ProfileContactSettings& pc = in.profile_contact.value();
  EXPECT_EQ(pc.setup.track_gauge_m, 1.4351);
  EXPECT_EQ(pc.setup.back_to_back_m, 1.3605);
  EXPECT_EQ(pc.amplitude_m, 0.004);
  EXPECT_EQ(pc.setup.nominal_radius_right_m, 0.46);
  EXPECT_EQ(in.echo.Find("GAUGE")->unit_deck, "m");
  EXPECT_EQ(in.echo.Find("YHAT")->unit_deck, "m");
  EXPECT_EQ(in.echo.Find("WPROF")->unit_deck, "m");
  EXPECT_EQ(in.echo.Find("WPROF")->values_deck, (std::vector<double>{-0.070, 0.060}));
  // SI defaults are the same lengths, echoed in metres.
  const LateralInputs defaults = ParseProfileDeck(si_deck);
  EXPECT_EQ(defaults.profile_contact->setup.track_gauge_m, 1.435);
  EXPECT_EQ(defaults.echo.Find("GAUGE")->values_deck, std::vector<double>{1.435});
  EXPECT_EQ(defaults.echo.Find("B2B")->values_deck, std::vector<double>{1.360});
  EXPECT_EQ(defaults.echo.Find("YHAT")->values_deck, std::vector<double>{3e-3});
  // US: the same gauge in inches.
  const LateralInputs us = ParseProfileDeck(ProfileDeck("GAUGE 56.5\nB2B 53.5\nYHAT 0.125\n"));
  EXPECT_TRUE(CompareRelative(us.profile_contact->setup.track_gauge_m, 1.4351, kRoundoffTol));
  EXPECT_TRUE(CompareRelative(us.profile_contact->setup.back_to_back_m, 1.3589, kRoundoffTol));
  EXPECT_TRUE(CompareRelative(us.profile_contact->amplitude_m, 3.175e-3, kRoundoffTol));
}

TEST(LateralDeckTest, LeftProfilesMayDiffer) {
  const LateralInputs in = ParseProfileDeck(ProfileDeck(
      "WPROFL lateral_cone40_wheel.txt\nRPROFL lateral_crown_rail.txt\n"));
  const linearize::ProfileContactSettings& pc = in.profile_contact.value();
  EXPECT_TRUE(SameProfile(pc.setup.wheel_right, "lateral_cone20_wheel.txt",
                          contact::ProfileKind::kWheel));
  EXPECT_TRUE(SameProfile(pc.setup.wheel_left, "lateral_cone40_wheel.txt",
                          contact::ProfileKind::kWheel));
  EXPECT_TRUE(SameProfile(pc.setup.rail_left, "lateral_crown_rail.txt",
                          contact::ProfileKind::kRail));
  EXPECT_EQ(in.echo.Find("WPROFL")->description, "Wheel profile lateral_cone40_wheel.txt");
  EXPECT_EQ(in.echo.Find("RPROFL")->description, "Rail profile lateral_crown_rail.txt");
}

TEST(LateralDeckTest, ProfilePathsAreRelativeToTheFileHoldingTheCard) {
  // From the top-level deck: its base directory (tests/tsc/lateral/data here).
  EXPECT_TRUE(ParseProfileDeck(ProfileDeck()).profile_contact.has_value());
  // From an included file in data/sub: "../lateral_cone20_wheel.txt" is relative to sub/.
  const LateralInputs included = ParseLateralDeck(
      ProfileDeck("", "INCLUDE data/sub/lateral_profiles.inc\n"), "d", kTestData.parent_path());
  ASSERT_TRUE(included.profile_contact.has_value());
  EXPECT_TRUE(SameProfile(included.profile_contact->setup.wheel_right,
                          "lateral_cone20_wheel.txt", contact::ProfileKind::kWheel));
  EXPECT_EQ(included.echo.Find("WPROF")->description, "Wheel profile ../lateral_cone20_wheel.txt");
  // The same path in the top-level deck is relative to the deck's own directory.
  EXPECT_EQ(ErrorOf([&] {
              ParseLateralDeck(ProfileDeck("", "WPROF ../lateral_cone20_wheel.txt\n"
                                               "RPROF lateral_crown_rail.txt\n"),
                               "d", kTestData);
            }),
            "d:49:7: error: WPROF path: cannot read the wheel profile: " +
                (kTestData / ".." / "lateral_cone20_wheel.txt").lexically_normal().string() +
                ": cannot open: No such file or directory");
  // An absolute path is taken as it is; a file read by path (ReadLateralDeck) resolves
  // against its own directory.
  EXPECT_TRUE(ParseLateralDeck(ProfileDeck("", "WPROF " + DataPath("lateral_cone20_wheel.txt") +
                                                   "\nRPROF " +
                                                   DataPath("lateral_crown_rail.txt") + "\n"),
                               "d", "/nonexistent")
                  .profile_contact.has_value());
}

TEST(LateralDeckTest, DerivedCardsMustNotBeGivenWithProfiles) {
  const std::map<std::string, std::string> derived = {
      {"2L", "d:26:1"}, {"KG", "d:35:1"}, {"FSUBL", "d:36:1"}, {"FT", "d:37:1"},
      {"ALPHA", "d:38:1"}};
  for (const auto& [name, where] : derived) {
    std::map<std::string, std::string> replace = {
        {"2L", "$"}, {"KG", "$"}, {"FSUBL", "$"}, {"FT", "$"}, {"ALPHA", "$"}};
    replace.erase(name);  // keep this one
    const std::string text =
        LateralDeck(replace, "WPROF lateral_cone20_wheel.txt\nRPROF lateral_crown_rail.txt\n");
    EXPECT_EQ(ProfileError(text), where + ": error: " + name +
                                      ": is derived from the profiles (WPROF/RPROF); remove it")
        << name;
  }
  // With all five (the whole reference deck) the first in deck order is reported.
  EXPECT_EQ(ProfileError(LateralDeck({}, "RPROF lateral_crown_rail.txt\n")),
            "d:26:1: error: 2L: is derived from the profiles (WPROF/RPROF); remove it");
  // Without profiles they stay required, with the missing-card error of the schema.
  EXPECT_EQ(LateralError(LateralDeck({{"ALPHA", "$"}})),
            "d:48:1: error: ALPHA: missing required card (Wheel conicity, rad)");
  EXPECT_EQ(LateralError(LateralDeck({{"2L", "$"}})),
            "d:48:1: error: 2L: missing required card (Gage, ft)");
}

TEST(LateralDeckTest, ProfileCardsNeedWprofAndRprof) {
  for (const char* card : {"GAUGE 56.5", "CANT 40", "B2B 53.5", "LINEARISE TANGENT",
                           "YHAT 0.1", "KALKER 1", "WPROFL lateral_cone20_wheel.txt",
                           "RPROFL lateral_crown_rail.txt"}) {
    const std::string name = std::string(card).substr(0, std::string(card).find(' '));
    EXPECT_EQ(LateralError(LateralDeck({}, std::string(card) + "\n")),
              "d:49:1: error: " + name + ": card used only with WPROF/RPROF (profile contact)")
        << card;
  }
  // Both profiles are needed (a missing card, reported as the schema does).
  EXPECT_EQ(ProfileError(ProfileDeck("", "WPROF lateral_cone20_wheel.txt\n")),
            "d:49:1: error: RPROF: missing required card (Rail profile file (right; left unless "
            "RPROFL)): WPROF (given at d:49:1) needs it: give both WPROF and RPROF");
  EXPECT_EQ(ProfileError(ProfileDeck("", "RPROF lateral_crown_rail.txt\n")),
            "d:49:1: error: WPROF: missing required card (Wheel profile file (right; left unless "
            "WPROFL)): RPROF (given at d:49:1) needs it: give both WPROF and RPROF");
  // WPROFL alone does not make a profile deck.
  EXPECT_EQ(LateralError(ProfileDeck("", "WPROFL lateral_cone20_wheel.txt\n")),
            "d:49:1: error: 2L: missing required card (Gage, ft)");
}

TEST(LateralDeckTest, UnreadableOrMalformedProfileIsLocatedAtItsCard) {
  EXPECT_EQ(ProfileError(ProfileDeck("", "WPROF no_such_wheel.txt\n"
                                         "RPROF lateral_crown_rail.txt\n")),
            "d:49:7: error: WPROF path: cannot read the wheel profile: " +
                DataPath("no_such_wheel.txt") + ": cannot open: No such file or directory");
  // A malformed file: the profile reader's message with the file, line and column (of "abc") inside it.
  const std::string bad = ProfileError(ProfileDeck("", "WPROF lateral_cone20_wheel.txt\n"
                                                       "RPROF   lateral_bad_profile.txt\n"));
  EXPECT_EQ(bad.rfind("d:50:9: error: RPROF path: cannot read the rail profile: " +
                          DataPath("lateral_bad_profile.txt") + ":3:5: ",
                      0),
            0u)
      << bad;
  // The left-side cards too.
  const std::string left = ProfileError(ProfileDeck("RPROFL lateral_bad_profile.txt\n"));
  EXPECT_EQ(left.rfind("d:51:8: error: RPROFL path: cannot read the rail profile: " +
                           DataPath("lateral_bad_profile.txt") + ":3:5: ",
                       0),
            0u)
      << left;
  // A rail profile on which the gauge point (14 mm below the top) cannot be located.
  const std::string flat = ProfileError(ProfileDeck("", "WPROF lateral_cone20_wheel.txt\n"
                                                        "RPROF lateral_flat_rail.txt\n"));
  EXPECT_EQ(flat.rfind("d:50:7: error: RPROF path: left rail ", 0), 0u) << flat;
  EXPECT_NE(flat.find("the track gauge cannot be located"), std::string::npos) << flat;
  const std::string flat_left = ProfileError(ProfileDeck("RPROFL lateral_flat_rail.txt\n"));
  EXPECT_EQ(flat_left.rfind("d:51:8: error: RPROFL path: left rail ", 0), 0u) << flat_left;
}

TEST(LateralDeckTest, ProfileSetupErrorsAreLocatedAtTheirCard) {
  EXPECT_EQ(ProfileError(ProfileDeck("CANT -40\n")),
            "d:51:6: error: CANT value: must be >= 0, got -40");
  // 1:2 is atan(0.5) = 0.46 rad: beyond WheelsetTrackSetup's 0.2 rad.
  EXPECT_EQ(ProfileError(ProfileDeck("CANT 2\n")),
            "d:51:6: error: CANT value: rail inclination must be below 0.2 rad in magnitude, got "
            "0.4636476090008061 rad");
  EXPECT_EQ(ProfileError(ProfileDeck("GAUGE 36\n")),
            "d:51:7: error: GAUGE value: track gauge must be in (1, 2) m, got 0.9144 m");
  EXPECT_EQ(ProfileError(ProfileDeck("GAUGE 0\n")),
            "d:51:7: error: GAUGE value: must be > 0, got 0");
  EXPECT_EQ(ProfileError(ProfileDeck("B2B 60\n")),
            "d:51:5: error: B2B value: back-to-back distance must be in (G/2, G) = (0.7175, "
            "1.435) m, got 1.524 m");
  // A gauge below the default back-to-back distance: the gauge card is to blame.
  EXPECT_EQ(ProfileError(ProfileDeck("GAUGE 50\n")),
            "d:51:7: error: GAUGE value: back-to-back distance must be in (G/2, G) = (0.635, "
            "1.27) m, got 1.36 m");
  // ... and with both given, the back-to-back distance.
  const std::string both = ProfileError(ProfileDeck("GAUGE 50\nB2B 51\n"));  // 1.2954 m
  EXPECT_EQ(both.rfind("d:52:5: error: B2B value: back-to-back distance must be in (G/2, G) = "
                       "(0.635, 1.27) m, got 1.295",
                       0),
            0u)
      << both;
  EXPECT_TRUE(ParseProfileDeck(ProfileDeck("GAUGE 50\nB2B 45\n")).profile_contact.has_value());
  // RO is the nominal radius of the profiles.
  EXPECT_EQ(ProfileError(LateralDeck({{"2L", "$"}, {"KG", "$"}, {"FSUBL", "$"}, {"FT", "$"},
                                      {"ALPHA", "$"}, {"RO", "RO 4"}},
                                     "WPROF lateral_cone20_wheel.txt\n"
                                     "RPROF lateral_crown_rail.txt\n")),
            "d:39:4: error: RO value: left nominal rolling radius must be in (0.1, 1) m, got "
            "1.2192 m");
}

TEST(LateralDeckTest, LinearisationCards) {
  EXPECT_EQ(ParseProfileDeck(ProfileDeck("LINEARISE Tangent\n")).profile_contact->method,
            linearize::ContactLinearisation::kTangent);
  EXPECT_EQ(ParseProfileDeck(ProfileDeck("LINEARISE KINEMATIC\n")).profile_contact->method,
            linearize::ContactLinearisation::kKinematicConicity);
  EXPECT_EQ(ProfileError(ProfileDeck("LINEARISE SECANT\n")),
            "d:51:11: error: LINEARISE value: expected TANGENT, KINEMATIC or REGRESSION, got "
            "'SECANT'");
  EXPECT_EQ(ProfileError(ProfileDeck("LINEARIZE TANGENT\n")),
            "d:51:1: error: LINEARIZE: unknown card (did you mean LINEARISE?)");
  EXPECT_EQ(ProfileError(ProfileDeck("LINEARISE TANGENT\nYHAT 0.1\n")),
            "d:52:1: error: YHAT: card not used with LINEARISE TANGENT (the tangent at y = 0 has "
            "no amplitude)");
  EXPECT_EQ(ProfileError(ProfileDeck("YHAT 0\n")), "d:51:6: error: YHAT value: must be > 0, got 0");
  EXPECT_EQ(ProfileError(ProfileDeck("YHAT 2\n")),
            "d:51:6: error: YHAT value: must be < 1.9685 in (50 mm), got 2");
  EXPECT_EQ(ProfileError(ProfileDeck("KALKER 0\n")),
            "d:51:8: error: KALKER value: must be > 0, got 0");
  EXPECT_EQ(ProfileError(ProfileDeck("KALKER 0.5 1\n")),
            "d:51:12: error: KALKER value 2: expected 1 value, got 2");
}

TEST(LateralDeckTest, FixedFormatDeckWithProfilesLeavesTheDerivedFieldsBlank) {
  // Records 4 and 6 with the fields of 2L, KG, FSUBL, FT, ALPHA blank.
  std::string text = FixedLateralDeck();
  text.replace(text.find("      4.83"), 10, "          ");
  text.replace(text.find("    38200.0.1200E+07     1.0E6       520"), 40, std::string(40, ' '));
  const std::string profiles = "WPROF lateral_cone20_wheel.txt\nRPROF lateral_crown_rail.txt\n";
  const LateralInputs in = ParseProfileDeck(text + profiles);
  ASSERT_TRUE(in.profile_contact.has_value());
  EXPECT_EQ(in.conicity, 0.0);
  EXPECT_TRUE(CompareRelative(in.rolling_radius_m, 1.5 * kFoot, kRoundoffTol));
  EXPECT_TRUE(CompareRelative(in.gravitational_yaw_stiffness, 58000 * kInLb, kRoundoffTol));
  EXPECT_EQ(in.echo.Find("ALPHA"), nullptr);
  EXPECT_EQ(in.echo.Find("2L"), nullptr);
  EXPECT_EQ(in.echo.Find("WPROF")->where.ToString(), "d:16:1");
  // A value in such a field is an error at the field.
  EXPECT_EQ(ProfileError(FixedLateralDeck() + profiles),
            "d:7:57: error: 2L: is derived from the profiles (WPROF/RPROF); leave its FORMAT "
            "FIXED field blank");
}

// The example deck with the S1002 / UIC60 profiles: the vehicle of tsc_sample_iopt1.deck,
// card for card, with the contact from the profiles of inputs/lateral/profiles.
TEST(LateralDeckTest, S1002Uic60ExampleDeck) {
  const fs::path dir = fs::path(RAILFREQ_SOURCE_DIR) / "inputs" / "lateral";
  const LateralInputs profiles = ReadLateralDeck(dir / "s1002_uic60_iopt1.deck");
  const LateralInputs given = ReadLateralDeck(dir / "tsc_sample_iopt1.deck");
  ASSERT_TRUE(profiles.profile_contact.has_value());
  EXPECT_FALSE(given.profile_contact.has_value());
  const linearize::ProfileContactSettings& pc = *profiles.profile_contact;
  // The benchmark set-up, written in inches: 1435 and 1360 mm within 1 µm, ŷ = 3 mm.
  EXPECT_NEAR(pc.setup.track_gauge_m, 1.435, 1e-6);
  EXPECT_NEAR(pc.setup.back_to_back_m, 1.360, 1e-6);
  EXPECT_NEAR(pc.amplitude_m, 3e-3, 1e-8);
  EXPECT_EQ(pc.setup.rail_inclination_rad, 0.0);  // MBench_UIC60_v3 is drawn inclined 1:40
  EXPECT_EQ(pc.method, linearize::ContactLinearisation::kKinematicConicity);
  EXPECT_EQ(pc.kalker_factor, 1.0);
  // RO: the vehicle's 36 in wheel (1.5 ft), not the benchmark's 460 mm.
  EXPECT_TRUE(CompareRelative(pc.setup.nominal_radius_right_m, 1.5 * kFoot, kRoundoffTol));
  // The copied profiles: S1002 with its flange back at y = -70 mm (-69.6 mm after the
  // reader's visible part), UIC60 as read by contact::ReadProfile.
  const contact::Profile s1002 =
      contact::ReadProfile(dir / "profiles" / "MBench_S1002_v3.prw", contact::ProfileKind::kWheel);
  EXPECT_EQ(pc.setup.wheel_right.y(), s1002.y());
  EXPECT_EQ(pc.setup.wheel_left.z(), s1002.z());
  EXPECT_NEAR(pc.setup.wheel_right.y_min(), -0.070, 0.5e-3);
  const contact::Profile uic60 =
      contact::ReadProfile(dir / "profiles" / "MBench_UIC60_v3.prr", contact::ProfileKind::kRail);
  EXPECT_EQ(pc.setup.rail_left.y(), uic60.y());
  // The copies are the shared data set's files.
  const fs::path shared = fs::path(RAILFREQ_SOURCE_DIR) / ".." / "shared" / "data" / "profiles";
  if (fs::exists(shared / "MBench_S1002_v3.prw")) {
    EXPECT_EQ(contact::ReadTextFile(dir / "profiles" / "MBench_S1002_v3.prw"),
              contact::ReadTextFile(shared / "MBench_S1002_v3.prw"));
    EXPECT_EQ(contact::ReadTextFile(dir / "profiles" / "MBench_UIC60_v3.prr"),
              contact::ReadTextFile(shared / "MBench_UIC60_v3.prr"));
  }
  // Every other card as in tsc_sample_iopt1.deck.
  const std::vector<std::string> derived = {"2L", "KG", "FSUBL", "FT", "ALPHA"};
  size_t compared = 0;
  for (const deck::InputValue& value : given.echo.values) {
    const deck::InputValue* other = profiles.echo.Find(value.card);
    if (std::find(derived.begin(), derived.end(), value.card) != derived.end()) {
      EXPECT_EQ(other, nullptr) << value.card;
      continue;
    }
    ASSERT_NE(other, nullptr) << value.card;
    EXPECT_EQ(other->values_si, value.values_si) << value.card;
    ++compared;
  }
  EXPECT_EQ(compared + derived.size(), given.echo.values.size());
  EXPECT_EQ(profiles.frequencies_hz, given.frequencies_hz);
  EXPECT_EQ(profiles.dtag, given.dtag);
  EXPECT_EQ(profiles.atag, given.atag);
}

// tsc_sample_vehicle.inc = tsc_sample_vehicle_body.inc + the five cards profiles replace:
// the Figure 6-2 decks still read the printed values.
TEST(LateralDeckTest, SampleVehicleIncludeGivesTheFiveWheelRailCards) {
  const fs::path dir = fs::path(RAILFREQ_SOURCE_DIR) / "inputs" / "lateral";
  for (const char* deck_name : {"tsc_sample_iopt1.deck", "tsc_sample_iopt2.deck"}) {
    const LateralInputs in = ReadLateralDeck(dir / deck_name);
    EXPECT_EQ(in.conicity, 0.052) << deck_name;
    EXPECT_TRUE(CompareRelative(in.gauge_m, 4.83 * kFoot, kRoundoffTol)) << deck_name;
    EXPECT_TRUE(CompareRelative(in.gravitational_stiffness, 38200 * kLbPerIn, kRoundoffTol));
    EXPECT_TRUE(CompareRelative(in.lateral_creep_coefficient_n, 1.2e6 * kLbf, kRoundoffTol));
    EXPECT_TRUE(CompareRelative(in.longitudinal_creep_coefficient_n, 1.0e6 * kLbf,
                                kRoundoffTol));
    EXPECT_TRUE(CompareRelative(in.rolling_radius_m, 1.5 * kFoot, kRoundoffTol));
    EXPECT_TRUE(CompareRelative(in.gravitational_yaw_stiffness, 58000 * kInLb, kRoundoffTol));
    EXPECT_EQ(in.echo.Find("ALPHA")->where.file, (dir / "tsc_sample_vehicle.inc").string());
    EXPECT_EQ(in.echo.Find("MWG")->where.file, (dir / "tsc_sample_vehicle_body.inc").string());
  }
}

}  // namespace
}  // namespace railfreq::tsc
