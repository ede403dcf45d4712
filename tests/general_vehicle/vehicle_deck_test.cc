#include "railfreq/general_vehicle/vehicle_deck.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "railfreq/general_vehicle/elements/bumpstop.h"
#include "railfreq/general_vehicle/elements/damper.h"
#include "railfreq/general_vehicle/elements/friction.h"
#include "railfreq/general_vehicle/elements/spring.h"
#include "support/deck_error.h"

namespace railfreq::general_vehicle {
namespace {

using model::Axis;

const VehicleBodyInput* FindBody(const VehicleInputs& in, const std::string& name) {
  for (const auto& b : in.bodies) {
    if (b.name == name) return &b;
  }
  return nullptr;
}
const VehicleElementInput* FindElement(const VehicleInputs& in, const std::string& name) {
  for (const auto& e : in.elements) {
    if (e.name == name) return &e;
  }
  return nullptr;
}
// The parameters of element `name`, which must be a T.
template <class T>
const T& ParametersOf(const VehicleInputs& in, const std::string& name) {
  const VehicleElementInput* e = FindElement(in, name);
  if (e == nullptr || e->As<T>() == nullptr) throw std::logic_error("no such element: " + name);
  return *e->As<T>();
}

constexpr const char* kBogieDeck = R"(UNITS SI
SPEED 40
CRITICAL 10 80 2
CONTACT cone TYPE=CONICAL LAMBDA=0.2 R0=0.45 L=0.75 F11=1e7 F22=9e6
BODY car ROLE=CARBODY MASS=30000 IXX=5e4 IYY=1e6 IZZ=1e6 Z=1.8
ASSEMBLY bogie
  BODY frame ROLE=BOGIE MASS=2500 IXX=1700 IYY=1500 IZZ=3000 Z=0.6
  WHEELSET ws1 MASS=1800 IXX=1100 IYY=110 IZZ=1100 X=1.25 CONTACT=cone
  SPRING prim A=ws1 B=frame X=1.25 Y=1.0 Z=0.45 KX=3e7 KY=4e6 KZ=1.2e6 K26=5e3 MIRROR=Y
  SPRING air A=car B=frame Y=1 Z=0.8 KZ=4e5 KROLL=1e4
END
PLACE bogie AS b1 X=9.5
PLACE bogie AS b2 X=-9.5
)";

TEST(VehicleDeckTest, AssembliesArePlacedWithOffsetsAndPrefixedNames) {
  const VehicleInputs in = ParseVehicleDeck(kBogieDeck, "bogie.deck");
  EXPECT_EQ(in.units, units::UnitSystem::kSi);
  EXPECT_DOUBLE_EQ(in.design_speed_mps, 40.0);
  EXPECT_TRUE(in.has_critical_range);
  EXPECT_DOUBLE_EQ(in.critical_step_mps, 2.0);
  ASSERT_EQ(in.bodies.size(), 5u);
  const VehicleBodyInput* ws = FindBody(in, "B2.WS1");
  ASSERT_NE(ws, nullptr);
  EXPECT_DOUBLE_EQ(ws->position_m.x(), -9.5 + 1.25);
  EXPECT_TRUE(std::isnan(ws->position_m.z()));   // defaults to r0 when built
  EXPECT_EQ(ws->contact, "CONE");
  EXPECT_EQ(ws->instance, "B2");
  EXPECT_EQ(ws->dofs.size(), 6u);
  // 2 × (prim left/right + air, not mirrored).
  ASSERT_EQ(in.elements.size(), 6u);
  const VehicleElementInput* left = FindElement(in, "B1.PRIM.left");
  const VehicleElementInput* right = FindElement(in, "B1.PRIM.right");
  ASSERT_NE(left, nullptr);
  ASSERT_NE(right, nullptr);
  EXPECT_EQ(left->body_a, "B1.WS1");
  EXPECT_EQ(left->body_b, "B1.FRAME");
  EXPECT_DOUBLE_EQ(left->point_m.x(), 9.5 + 1.25);
  EXPECT_DOUBLE_EQ(left->point_m.y(), 1.0);
  EXPECT_DOUBLE_EQ(right->point_m.y(), -1.0);
  EXPECT_DOUBLE_EQ(ParametersOf<SpringParameters>(in, "B1.PRIM.left").stiffness(0, 0), 3e7);
  // K26 (y–yaw) couples an even number of {y, roll, yaw}: it keeps its sign in the mirror;
  // a K24 (y–roll) would too; x–y would flip.
  const auto& left_k = ParametersOf<SpringParameters>(in, "B1.PRIM.left").stiffness;
  EXPECT_DOUBLE_EQ(left_k(1, 5), 5e3);
  EXPECT_DOUBLE_EQ(left_k(5, 1), 5e3);
  EXPECT_DOUBLE_EQ(ParametersOf<SpringParameters>(in, "B1.PRIM.right").stiffness(1, 5), 5e3);
  // The car body is not in the assembly: A=car resolves outwards.
  const VehicleElementInput* air = FindElement(in, "B2.AIR");
  ASSERT_NE(air, nullptr);
  EXPECT_EQ(air->body_a, "CAR");
  EXPECT_DOUBLE_EQ(air->point_m.x(), -9.5);
}

TEST(VehicleDeckTest, MirrorFlipsTheCouplingsOfOddReflectionParity) {
  const VehicleInputs in = ParseVehicleDeck(
      "UNITS SI\nBODY a MASS=1 IXX=1 IYY=1 IZZ=1\n"
      "SPRING s A=GROUND B=a Y=0.5 KX=1 K12=7 K15=3 MIRROR=Y\n",
      "m.deck");
  const VehicleElementInput* l = FindElement(in, "S.left");
  const VehicleElementInput* r = FindElement(in, "S.right");
  ASSERT_NE(l, nullptr);
  ASSERT_NE(r, nullptr);
  EXPECT_DOUBLE_EQ(ParametersOf<SpringParameters>(in, "S.left").stiffness(0, 1), 7.0);
  const auto& r_k = ParametersOf<SpringParameters>(in, "S.right").stiffness;
  EXPECT_DOUBLE_EQ(r_k(0, 1), -7.0);   // x–y flips under y → −y
  EXPECT_DOUBLE_EQ(r_k(0, 4), 3.0);    // x–pitch keeps
}

TEST(VehicleDeckTest, ParamOverridesReachEveryField) {
  const std::string deck =
      "UNITS SI\nPARAM m 100\nBODY a MASS=&m IXX=1 IYY=1 IZZ=1\n";
  EXPECT_DOUBLE_EQ(ParseVehicleDeck(deck, "p.deck").bodies[0].mass_kg, 100.0);
  EXPECT_DOUBLE_EQ(ParseVehicleDeck(deck, "p.deck", ".", {{"M", "250"}}).bodies[0].mass_kg, 250.0);
}

TEST(VehicleDeckTest, UsUnitsConvertAtTheEdge) {
  // 386.4 lb weight with g = 32.2 ft/s² is 386.4 lb / g ≈ 175.3 kg; 10 in = 0.254 m.
  const VehicleInputs in = ParseVehicleDeck(
      "UNITS US\nGRAVITY 32.2\nBODY a MASS=386.4 IXX=1 IYY=1 IZZ=1 Z=10\n", "us.deck");
  EXPECT_NEAR(in.bodies[0].mass_kg, 386.4 * 4.4482216152605 / (32.2 * 0.3048), 1e-9);
  EXPECT_NEAR(in.bodies[0].position_m.z(), 0.254, 1e-12);
}

TEST(VehicleDeckTest, BumpstopTableAndBlocks) {
  const VehicleInputs in = ParseVehicleDeck(
      "UNITS SI\nBODY a MASS=1 IXX=1 IYY=1 IZZ=1\nBODY b MASS=1 IXX=1 IYY=1 IZZ=1\n"
      "BUMPSTOP s A=a B=b AXIS=y 0.025 0 0.03 600 0.035 1760\nBLOCK b x pitch\n",
      "b.deck");
  ASSERT_EQ(in.elements.size(), 1u);
  const BumpstopParameters& stop = ParametersOf<BumpstopParameters>(in, "S");
  EXPECT_EQ(stop.axis, Axis::kY);
  EXPECT_EQ(stop.table_deflection_m, (std::vector<double>{0.025, 0.03, 0.035}));
  EXPECT_EQ(stop.table_force_n, (std::vector<double>{0, 600, 1760}));
  ASSERT_EQ(in.blocks.size(), 1u);
  EXPECT_EQ(in.blocks[0].body, "B");
  EXPECT_EQ(in.blocks[0].axes, (std::vector<Axis>{Axis::kX, Axis::kPitch}));
}

// SPEEDPOINT cards: read in order (US units: ft and mph), located errors for a position that
// does not increase, a speed that is not > 0 or implausible, a stray value.
TEST(VehicleDeckTest, SpeedPointsAreReadInOrderAndChecked) {
  using testing::DeckErrorOf;
  const std::string body = "UNITS SI\nBODY a MASS=1 IXX=1 IYY=1 IZZ=1\n";
  const VehicleInputs in = ParseVehicleDeck(body + "SPEEDPOINT S=0 V=20\nSPEEDPOINT S=50 V=10\n", "e.deck");
  EXPECT_EQ(in.timesim.speed_profile_s_m, (std::vector<double>{0.0, 50.0}));
  EXPECT_EQ(in.timesim.speed_profile_v_mps, (std::vector<double>{20.0, 10.0}));
  EXPECT_EQ(in.timesim.speed_profile_where.line, 4);
  const VehicleInputs us = ParseVehicleDeck("UNITS US\nBODY a MASS=1 IXX=1 IYY=1 IZZ=1\nSPEEDPOINT S=100 V=60\n", "e.deck");
  EXPECT_NEAR(us.timesim.speed_profile_s_m[0], 30.48, 1e-12);
  EXPECT_NEAR(us.timesim.speed_profile_v_mps[0], 26.8224, 1e-12);
  EXPECT_EQ(DeckErrorOf([&] { ParseVehicleDeck(body + "SPEEDPOINT S=10 V=20\nSPEEDPOINT S=10 V=5\n", "e.deck"); }),
            "e.deck:4:12: error: SPEEDPOINT S: must exceed the previous SPEEDPOINT's S = 10 m (the points go "
            "along the track)");
  EXPECT_EQ(DeckErrorOf([&] { ParseVehicleDeck(body + "SPEEDPOINT S=0 V=0\n", "e.deck"); }),
            "e.deck:3:16: error: SPEEDPOINT V: must be > 0, got 0");
  EXPECT_EQ(DeckErrorOf([&] { ParseVehicleDeck(body + "SPEEDPOINT S=0 V=5000\n", "e.deck"); }).substr(0, 50),
            "e.deck:3:16: error: SPEEDPOINT V: 5000 is 5000 m/s");
  EXPECT_EQ(DeckErrorOf([&] { ParseVehicleDeck(body + "SPEEDPOINT 3 S=0 V=5\n", "e.deck"); }),
            "e.deck:3:12: error: SPEEDPOINT value 1: SPEEDPOINT takes S= V= only");
}

TEST(VehicleDeckTest, ErrorsNameFileLineColumnCardAndField) {
  using testing::DeckErrorOf;
  const std::string body = "UNITS SI\nBODY a MASS=1 IXX=1 IYY=1 IZZ=1\n";
  EXPECT_EQ(DeckErrorOf([&] { ParseVehicleDeck(body + "BODY b MAS=1\n", "e.deck"); }),
            "e.deck:3:8: error: BODY MAS: unknown field name 'MAS' (did you mean MASS? expected one "
            "of MASS, IXX, "
            "IYY, IZZ, IXY, IXZ, IYZ, X, Y, Z, DOF, LENGTH, WIDTH, ROLE)");
  EXPECT_EQ(DeckErrorOf([&] { ParseVehicleDeck(body + "SPRING s A=a B=nobody KX=1\n", "e.deck"); }),
            "e.deck:3:14: error: SPRING B: no body named 'NOBODY'");
  EXPECT_EQ(DeckErrorOf([&] { ParseVehicleDeck(body + "SPRING s A=a B=GROUND KX=-1\n", "e.deck"); }),
            "e.deck:3:23: error: SPRING KX: must be >= 0, got -1");
  EXPECT_EQ(DeckErrorOf([&] {
              ParseVehicleDeck(body + "SPRING s A=a B=GROUND KX=1 MIRROR=Y\n", "e.deck");
            }),
            "e.deck:3:28: error: SPRING MIRROR: MIRROR=Y needs a point off the centre line (Y ≠ 0)");
  EXPECT_EQ(DeckErrorOf([&] { ParseVehicleDeck("UNITS SI\nBODY a MASS=1 IXX=1 IYY=1\n", "e.deck"); }),
            "e.deck:2:1: error: BODY: missing field IZZ= (moment of inertia, kg-m^2)");
  EXPECT_EQ(DeckErrorOf([&] {
              ParseVehicleDeck("UNITS SI\nBODY a MASS=1 IXX=1 IYY=1 IZZ=1 DOF=y+twist\n", "e.deck");
            }),
            "e.deck:2:33: error: BODY DOF: unknown axis 'twist' (expected ALL, NONE or axes x y z "
            "roll pitch yaw joined by '+')");
  EXPECT_EQ(DeckErrorOf([&] { ParseVehicleDeck(body + "PLACE truck AS t1\n", "e.deck"); }),
            "e.deck:3:7: error: PLACE assembly: no ASSEMBLY named 'truck' (define it before use "
            "or anywhere in the deck)");
  EXPECT_EQ(DeckErrorOf([&] { ParseVehicleDeck(body + "END\n", "e.deck"); }),
            "e.deck:3:1: error: END: END without ASSEMBLY");
  EXPECT_EQ(DeckErrorOf([&] { ParseVehicleDeck(body + "ASSEMBLY x\nBODY c MASS=1\n", "e.deck"); }),
            "e.deck:3:1: error: ASSEMBLY: ASSEMBLY without END");
  EXPECT_EQ(DeckErrorOf([&] { ParseVehicleDeck(body + "BODY a MASS=1 IXX=1 IYY=1 IZZ=1\n", "e.deck"); }),
            "e.deck:3:6: error: BODY name: body 'A' defined twice (first at e.deck:2:1)");
  EXPECT_EQ(DeckErrorOf([&] { ParseVehicleDeck(body + "BOGIE x\n", "e.deck"); }).substr(0, 33),
            "e.deck:3:1: error: BOGIE: unknown");
  EXPECT_EQ(DeckErrorOf([&] {
              ParseVehicleDeck(body + "WHEELSET w MASS=1 IXX=1 IYY=1 IZZ=1 CONTACT=none\n",
                               "e.deck");
            }),
            "e.deck:3:37: error: WHEELSET CONTACT: no CONTACT named 'NONE'");
  EXPECT_EQ(DeckErrorOf([&] { ParseVehicleDeck(body + "CRITICAL 50 20\n", "e.deck"); }),
            "e.deck:3:13: error: CRITICAL value 2: the highest speed must be greater than the lowest");
}

TEST(VehicleDeckTest, UnknownCardsAndFieldsSuggestTheNearestName) {
  using testing::DeckErrorOf;
  const std::string body = "UNITS SI\nBODY a MASS=1 IXX=1 IYY=1 IZZ=1\n";
  auto error = [&](const std::string& card) {
    return DeckErrorOf([&] { ParseVehicleDeck(body + card + "\n", "e.deck"); });
  };
  // Cards: every element kind of the registry, the vehicle and the top-level cards.
  EXPECT_EQ(error("SPRNG s A=a B=GROUND KX=1"),
            "e.deck:3:1: error: SPRNG: unknown card (did you mean SPRING?)");
  EXPECT_EQ(error("DAMPR d A=a B=GROUND AXIS=x 0 0 1 1"),
            "e.deck:3:1: error: DAMPR: unknown card (did you mean DAMPER?)");
  EXPECT_EQ(error("FRICTON f A=a B=GROUND AXIS=x F0=1"),
            "e.deck:3:1: error: FRICTON: unknown card (did you mean FRICTION?)");
  EXPECT_EQ(error("WHELSET w MASS=1"),
            "e.deck:3:1: error: WHELSET: unknown card (did you mean WHEELSET?)");
  EXPECT_EQ(error("PSDFRQ 1 10"), "e.deck:3:1: error: PSDFRQ: unknown card (did you mean PSDFREQ?)");
  // Nothing near: the list of the cards.
  EXPECT_EQ(error("BOGIE x"),
            "e.deck:3:1: error: BOGIE: unknown card (expected BODY, WHEELSET, CONTACT, SPRING, "
            "ANTIROLL, SERIES, ROD, BUMPSTOP, DAMPER, FRICTION, BLOCK, ASSEMBLY, PLACE, GRAVITY, "
            "EQUILIBRIUM, SPEED, CRITICAL, THRESHOLD, TOLERANCE, FMAX, PSD, PSDFREQ, PSDBAND, OCTAVE, "
            "RIDEPOINT, DURATION, OUTPUTSTEP, INITIAL, SHIFT, SEED, RAMP, STATIC, CURVE, LAYOUT, SECTION, "
            "RAIL, SPEEDPOINT)");
  // NAME= fields: the nearest of the card's keys, then the list.
  EXPECT_EQ(error("ANTIROLL r A=a B=GROUND KK=1"),
            "e.deck:3:25: error: ANTIROLL KK: unknown field name 'KK' (did you mean K? expected "
            "one of A, B, K, C)");
  EXPECT_EQ(error("FRICTION f A=a B=GROUND AXIS=x FO=1"),
            "e.deck:3:32: error: FRICTION FO: unknown field name 'FO' (did you mean F0? expected "
            "one of A, B, X, Y, Z, XB, YB, ZB, AXIS, F0, V0, K, MIRROR)");
  EXPECT_EQ(error("SERIES s A=a B=GROUND AXIS=y C=1 K=1 MIROR=Y").substr(0, 82),
            "e.deck:3:38: error: SERIES MIROR: unknown field name 'MIROR' (did you mean MIRROR?");
  EXPECT_EQ(error("RAMP VMAXX=80").substr(0, 77),
            "e.deck:3:6: error: RAMP VMAXX: unknown field name 'VMAXX' (did you mean VMAX?");
  EXPECT_EQ(error("SPRING s A=a B=GROUND KX=1 QQQ=1").substr(0, 78),
            "e.deck:3:28: error: SPRING QQQ: unknown field name 'QQQ' (expected one of A, B");
}

// A CONTACT TYPE=PROFILE on the Manchester benchmark's S1002/UIC60 profiles.
std::string ProfileContactError(const std::string& fields) {
  return testing::DeckErrorOf([&] {
    ParseVehicleDeck("UNITS SI\nCONTACT c TYPE=PROFILE WPROF=MBench_S1002_v3.prw "
                     "RPROF=MBench_UIC60_v3.prr " + fields + "\n"
                     "BODY a MASS=1 IXX=1 IYY=1 IZZ=1\n",
                     "p.deck", std::string(RAILFREQ_SOURCE_DIR) + "/inputs/lateral/profiles");
  });
}

TEST(VehicleDeckTest, ProfileContactFieldsAreReadAsLateralsCards) {
  EXPECT_EQ(ProfileContactError(""), "<no error>");
  EXPECT_EQ(ProfileContactError("METHOD=secant"),
            "p.deck:2:76: error: CONTACT METHOD: expected TANGENT, KINEMATIC or REGRESSION, got "
            "'secant'");
  EXPECT_EQ(ProfileContactError("METHOD=tangent YHAT=0.002"),
            "p.deck:2:91: error: CONTACT YHAT: not used with METHOD=TANGENT (the tangent at y = 0)");
  EXPECT_EQ(ProfileContactError("YHAT=0.06"),
            "p.deck:2:76: error: CONTACT YHAT: must be < 0.05 m (50 mm), got 0.06");
  EXPECT_EQ(ProfileContactError("YHAT=0"), "p.deck:2:76: error: CONTACT YHAT: must be > 0, got 0");
  EXPECT_EQ(ProfileContactError("CANT=-40"), "p.deck:2:76: error: CONTACT CANT: must be >= 0, got -40");
  EXPECT_EQ(ProfileContactError("GAUGE=0.9144"),
            "p.deck:2:76: error: CONTACT GAUGE: track gauge must be in (1, 2) m, got 0.9144 m");
  EXPECT_EQ(ProfileContactError("WPROFL=none.prw").rfind(
                "p.deck:2:76: error: CONTACT WPROFL: cannot read the wheel profile: ", 0),
            0u);
  const VehicleInputs in = ParseVehicleDeck(
      "UNITS SI\nCONTACT c TYPE=PROFILE WPROF=MBench_S1002_v3.prw RPROF=MBench_UIC60_v3.prr "
      "CANT=20 GAUGE=1.4351 METHOD=Regression YHAT=0.004\nBODY a MASS=1 IXX=1 IYY=1 IZZ=1\n",
      "p.deck", std::string(RAILFREQ_SOURCE_DIR) + "/inputs/lateral/profiles");
  const linearize::ProfileContactSettings& pc = in.contacts.at(0).profile.value();
  EXPECT_EQ(pc.method, linearize::ContactLinearisation::kRegressionConicity);
  EXPECT_DOUBLE_EQ(pc.amplitude_m, 0.004);
  EXPECT_DOUBLE_EQ(pc.setup.track_gauge_m, 1.4351);
  EXPECT_DOUBLE_EQ(pc.setup.back_to_back_m, 1.360);
  EXPECT_DOUBLE_EQ(pc.setup.rail_inclination_rad, std::atan(1.0 / 20));
  EXPECT_DOUBLE_EQ(pc.setup.nominal_radius_left_m, 0.46);
  EXPECT_DOUBLE_EQ(pc.kalker_factor, 1.0);
  EXPECT_TRUE(in.contacts.at(0).contact_angle_spin);   // SPINCREEP defaults to ON
  EXPECT_EQ(ProfileContactError("SPINCREEP=maybe"),
            "p.deck:2:76: error: CONTACT SPINCREEP: expected ON or OFF");
  const VehicleInputs off = ParseVehicleDeck(
      "UNITS SI\nCONTACT c TYPE=PROFILE WPROF=MBench_S1002_v3.prw RPROF=MBench_UIC60_v3.prr "
      "SPINCREEP=off\nBODY a MASS=1 IXX=1 IYY=1 IZZ=1\n",
      "p.deck", std::string(RAILFREQ_SOURCE_DIR) + "/inputs/lateral/profiles");
  EXPECT_FALSE(off.contacts.at(0).contact_angle_spin);
}

TEST(VehicleDeckTest, DamperAndFrictionCards) {
  const VehicleInputs in = ParseVehicleDeck(
      "UNITS SI\nBODY a MASS=1 IXX=1 IYY=1 IZZ=1\n"
      "DAMPER yaw A=GROUND B=a X=0.5 Y=1.2 Z=0.3 AXIS=x -0.1 -11000 0 0 0.02 8000 MIRROR=Y\n"
      "DAMPER lat A=GROUND B=a Y=1 AXIS=y 0 0 0.1 1000 MIRROR=Y\n"
      "FRICTION wedge A=GROUND B=a AXIS=z F0=500 K=1e5\n"
      "FRICTION line A=GROUND B=a X=1 Y=0.5 Z=0.2 XB=4 ZB=4.2 F0=10 V0=0.002\n",
      "d.deck");
  ASSERT_EQ(in.elements.size(), 6u);
  const VehicleElementInput* left = FindElement(in, "YAW.left");
  const VehicleElementInput* right = FindElement(in, "YAW.right");
  ASSERT_NE(left, nullptr);
  ASSERT_NE(right, nullptr);
  ASSERT_NE(left->As<DamperParameters>(), nullptr);
  const DamperParameters& left_d = *left->As<DamperParameters>();
  EXPECT_EQ(left_d.table_velocity_mps, (std::vector<double>{-0.1, 0.0, 0.02}));
  EXPECT_EQ(left_d.table_force_n, (std::vector<double>{-11000, 0, 8000}));
  EXPECT_EQ(left_d.line.direction, Eigen::Vector3d::UnitX());
  // x is unchanged by y → −y
  EXPECT_EQ(ParametersOf<DamperParameters>(in, "YAW.right").line.direction, Eigen::Vector3d::UnitX());
  EXPECT_EQ(left_d.line.point_b_m, left->point_m);   // AXIS=: both ends at the point
  EXPECT_DOUBLE_EQ(right->point_m.y(), -1.2);
  // A lateral damper's mirror image acts along −y: its "extension" is the mirrored motion.
  EXPECT_EQ(ParametersOf<DamperParameters>(in, "LAT.left").line.direction, Eigen::Vector3d::UnitY());
  EXPECT_EQ(ParametersOf<DamperParameters>(in, "LAT.right").line.direction,
            -Eigen::Vector3d::UnitY());
  const VehicleElementInput* wedge = FindElement(in, "WEDGE");
  ASSERT_NE(wedge, nullptr);
  ASSERT_NE(wedge->As<FrictionParameters>(), nullptr);
  const FrictionParameters& wedge_f = *wedge->As<FrictionParameters>();
  EXPECT_DOUBLE_EQ(wedge_f.friction_force_n, 500.0);
  EXPECT_DOUBLE_EQ(wedge_f.regularisation_velocity_mps, 1e-3);   // the default, 1 mm/s
  EXPECT_DOUBLE_EQ(wedge_f.stiffness_n_per_m, 1e5);
  EXPECT_EQ(wedge_f.line.direction, Eigen::Vector3d::UnitZ());
  const VehicleElementInput* line = FindElement(in, "LINE");
  ASSERT_NE(line, nullptr);
  const FrictionParameters& line_f = ParametersOf<FrictionParameters>(in, "LINE");
  EXPECT_DOUBLE_EQ(line_f.regularisation_velocity_mps, 0.002);
  EXPECT_DOUBLE_EQ(line_f.line.point_b_m.y(), 0.5);   // YB defaults to Y
  EXPECT_NEAR((line_f.line.direction - Eigen::Vector3d(0.6, 0.0, 0.8)).norm(), 0.0, 1e-15);
}

TEST(VehicleDeckTest, DamperAndFrictionInUsUnits) {
  // Velocities in in/s (0.0254 m/s), forces in lb (4.4482216152605 N).
  const VehicleInputs in = ParseVehicleDeck(
      "UNITS US\nBODY a MASS=386.4 IXX=1 IYY=1 IZZ=1\n"
      "DAMPER d A=GROUND B=a AXIS=z 0 0 10 1000\n"
      "FRICTION f A=GROUND B=a AXIS=z F0=100 V0=0.04 K=1000\n",
      "us.deck");
  ASSERT_EQ(in.elements.size(), 2u);
  const DamperParameters& d = ParametersOf<DamperParameters>(in, "D");
  const FrictionParameters& f = ParametersOf<FrictionParameters>(in, "F");
  EXPECT_NEAR(d.table_velocity_mps[1], 0.254, 1e-15);
  EXPECT_NEAR(d.table_force_n[1], 4448.2216152605, 1e-9);
  EXPECT_NEAR(f.friction_force_n, 444.82216152605, 1e-10);
  EXPECT_NEAR(f.regularisation_velocity_mps, 0.04 * 0.0254, 1e-17);
  EXPECT_NEAR(f.stiffness_n_per_m, 1000 * 4.4482216152605 / 0.0254, 1e-6);
}

TEST(VehicleDeckTest, DamperAndFrictionErrorsAreLocated) {
  using testing::DeckErrorOf;
  const std::string body = "UNITS SI\nBODY a MASS=1 IXX=1 IYY=1 IZZ=1\n";
  auto error = [&](const std::string& card) {
    return DeckErrorOf([&] { ParseVehicleDeck(body + card + "\n", "e.deck"); });
  };
  EXPECT_EQ(error("DAMPER d A=a B=GROUND AXIS=x 0 0 0.1 100 0.05 200"),
            "e.deck:3:42: error: DAMPER value 6: velocities must be strictly increasing");
  EXPECT_EQ(error("DAMPER d A=a B=GROUND AXIS=x 0 0 0 10"),
            "e.deck:3:34: error: DAMPER value 4: velocities must be strictly increasing");
  EXPECT_EQ(error("DAMPER d A=a B=GROUND AXIS=x -0.1 10 0 0 0.1 100"),
            "e.deck:3:40: error: DAMPER value 5: forces must not decrease (a passive damper)");
  EXPECT_EQ(error("DAMPER d A=a B=GROUND AXIS=x 0 0"),
            "e.deck:3:1: error: DAMPER: expected the force-velocity table as pairs v1 F1 v2 F2 … "
            "(at least 2 pairs), got 2 values");
  EXPECT_EQ(error("DAMPER d A=a B=GROUND AXIS=x 0 0 0.1"),
            "e.deck:3:1: error: DAMPER: expected the force-velocity table as pairs v1 F1 v2 F2 … "
            "(at least 2 pairs), got 3 values");
  EXPECT_EQ(error("DAMPER d A=a B=GROUND AXIS=x 0.1 100 0.2 150"),
            "e.deck:3:1: error: DAMPER: the table must pass through F(0) = 0 (a point 0 0, or a "
            "segment through 0); it gives F(0) = 50 N");
  EXPECT_EQ(error("DAMPER d A=a B=GROUND AXIS=x -0.1 -90 0.1 110"),
            "e.deck:3:1: error: DAMPER: the table must pass through F(0) = 0 (a point 0 0, or a "
            "segment through 0); it gives F(0) = 10 N");
  EXPECT_EQ(error("DAMPER d A=a B=GROUND AXIS=x 0.1 100 0.2 200"), "<no error>");   // through 0
  EXPECT_EQ(error("DAMPER d A=a B=GROUND 0 0 1 1"),
            "e.deck:3:1: error: DAMPER: missing field AXIS= (x, y or z) or XB= YB= ZB= (the B "
            "point of a line)");
  EXPECT_EQ(error("DAMPER d A=a B=GROUND AXIS=y 0 0 fast 100").substr(0, 36),
            "e.deck:3:34: error: DAMPER value 4: ");
  EXPECT_EQ(error("FRICTION f A=a B=GROUND AXIS=x XB=1 F0=1"),
            "e.deck:3:32: error: FRICTION XB: give AXIS= or the B point XB= YB= ZB=, not both");
  EXPECT_EQ(error("FRICTION f A=a B=GROUND X=1 XB=1 F0=1"),
            "e.deck:3:29: error: FRICTION XB: the B point coincides with the A point X= Y= Z=");
  EXPECT_EQ(error("FRICTION f A=a B=GROUND AXIS=x F0=-5"),
            "e.deck:3:32: error: FRICTION F0: must be >= 0, got -5");
  EXPECT_EQ(error("FRICTION f A=a B=GROUND AXIS=x F0=5 V0=0"),
            "e.deck:3:37: error: FRICTION V0: must be > 0, got 0");
  EXPECT_EQ(error("FRICTION f A=a B=GROUND AXIS=z"),
            "e.deck:3:1: error: FRICTION: missing field F0= (sliding friction force, N)");
  EXPECT_EQ(error("FRICTION f A=a B=GROUND AXIS=roll F0=5"),
            "e.deck:3:25: error: FRICTION AXIS: expected x, y or z, got 'roll'");
  EXPECT_EQ(error("FRICTION f 5 A=a B=GROUND AXIS=x F0=5"),
            "e.deck:3:12: error: FRICTION value 2: unexpected value '5' (fields after the name "
            "are NAME=value)");
}

// Robustness (issue 15 item 8): a denormal stiffness passed "> 0", 1e308 reached the solver.
// Element coefficients are 0 or of a plausible magnitude (the located field is what
// matters: the deck layer may refuse a denormal number first, with its own words).
TEST(VehicleDeckTest, ImplausibleElementCoefficientsAreLocatedErrors) {
  const std::string head = "UNITS SI\nBODY a MASS=1 IXX=1 IYY=1 IZZ=1\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"SPRING s A=GROUND B=a KY=1e-320\n", "d.deck:3:23: error: SPRING KY: "},
      {"SPRING s A=GROUND B=a KY=1e308\n", "d.deck:3:23: error: SPRING KY: "},
      {"SPRING s A=GROUND B=a KY=1e5 K26=1e-310\n", "d.deck:3:30: error: SPRING K26: "},
      {"SERIES s A=GROUND B=a AXIS=y K=1e6 C=1e-300\n", "d.deck:3:36: error: SERIES C: "},
      {"ROD r A=GROUND B=a K=1e20\n", "d.deck:3:20: error: ROD K: "},
  };
  for (const auto& [card, message] : cases) {
    const std::string text = head + card;   // (a structured binding is not captured in C++17)
    const std::string error = testing::DeckErrorOf([&] { ParseVehicleDeck(text, "d.deck"); });
    EXPECT_EQ(error.rfind(message, 0), 0u) << card << error;
  }
  EXPECT_EQ(testing::DeckErrorOf([&] {
              ParseVehicleDeck(head + "SPRING s A=GROUND B=a KY=1e-6 KZ=1e12 KX=0\n", "d.deck");
            }),
            "<no error>");
}

// Fuzzing (vehicle_deck, 2026-12-21): an assembly that PLACEs itself was expanded
// exponentially (two PLACEs per level) before the depth check, and took 100 s to refuse.
// Now a PLACE cycle is an error at once, and so is a PLACE tree of more than 10 000 instances.
TEST(VehicleDeckTest, PlaceCyclesAndExplodingPlaceTreesAreLocatedErrors) {
  const std::string head = "UNITS SI\nBODY car MASS=1 IXX=1 IYY=1 IZZ=1\n";
  const std::string cycle = head +
                            "ASSEMBLY a\nBODY b MASS=1 IXX=1 IYY=1 IZZ=1\nPLACE a AS x\nPLACE a AS y\nEND\n"
                            "PLACE a AS one\n";
  EXPECT_EQ(testing::DeckErrorOf([&] { ParseVehicleDeck(cycle, "c.deck"); }),
            "c.deck:5:7: error: PLACE assembly: assembly 'a' is placed within itself (A -> A)");
  // Indirect: a places b places a.
  const std::string indirect = head + "ASSEMBLY a\nPLACE b AS q\nEND\nASSEMBLY b\nPLACE a AS r\nEND\nPLACE a AS s\n";
  EXPECT_EQ(testing::DeckErrorOf([&] { ParseVehicleDeck(indirect, "c.deck"); }),
            "c.deck:7:7: error: PLACE assembly: assembly 'a' is placed within itself (A -> B -> A)");
  // 14 levels of two PLACEs each: 2^15 - 2 = 32 766 instances, no cycle.
  std::string tree = head + "ASSEMBLY l14\nBODY b MASS=1 IXX=1 IYY=1 IZZ=1\nEND\n";
  for (int level = 13; level >= 0; --level) {
    tree += "ASSEMBLY l" + std::to_string(level) + "\nPLACE l" + std::to_string(level + 1) + " AS p\nPLACE l" +
            std::to_string(level + 1) + " AS q\nEND\n";
  }
  tree += "PLACE l0 AS top\n";
  const std::string big = testing::DeckErrorOf([&] { ParseVehicleDeck(tree, "t.deck"); });
  EXPECT_NE(big.find("error: PLACE: the deck expands to more than 10000 assembly instances (the limit)"),
            std::string::npos)
      << big;
}

// Every NAME=value and table value is checked after its conversion to SI (units/si_magnitude.h,
// robustness issue 15 item 4): "R0=1e-320" is a denormal that passes "> 0" and made the Hertz
// solution infinite (exit 1, no location); a mass of 1e308 lb is inf kg.
TEST(VehicleDeckTest, ValuesBeyondTheSiMagnitudeLimitsAreLocatedErrors) {
  const std::string head = "UNITS SI\nBODY a MASS=1 IXX=1 IYY=1 IZZ=1\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"CONTACT c TYPE=CONICAL LAMBDA=0.2 R0=1e-320 L=0.75 F11=7e6 F22=6e6\n",
       "d.deck:3:35: error: CONTACT R0: "},
      {"BODY b MASS=1e200 IXX=1 IYY=1 IZZ=1\n", "d.deck:3:8: error: BODY MASS: "},
      {"BUMPSTOP s A=GROUND B=a AXIS=y 0.025 0 0.03 1e-310\n", "d.deck:3:45: error: BUMPSTOP value 5: "},
  };
  for (const auto& [card, message] : cases) {
    const std::string text = head + card;   // (a structured binding is not captured in C++17)
    const std::string error = testing::DeckErrorOf([&] { ParseVehicleDeck(text, "d.deck"); });
    EXPECT_EQ(error.rfind(message, 0), 0u) << card << error;
    EXPECT_NE(error.find("limit of 1e"), std::string::npos) << error;
  }
  // A conicity of 1e6 (issue 15 item 8): above a 45° cone; 1 itself is accepted.
  EXPECT_EQ(testing::DeckErrorOf([&] {
              ParseVehicleDeck(head + "CONTACT c TYPE=CONICAL LAMBDA=1e6 R0=0.46 L=0.75\n", "d.deck");
            }),
            "d.deck:3:24: error: CONTACT LAMBDA: 1e6 is above 1 (a 45° cone is a flange, not a "
            "tread; worn treads reach about 0.5, EN 15302)");
  EXPECT_EQ(testing::DeckErrorOf([&] {
              ParseVehicleDeck(head + "CONTACT c TYPE=CONICAL LAMBDA=1 R0=0.46 L=0.75\n", "d.deck");
            }),
            "<no error>");
  const std::string us = testing::DeckErrorOf([&] {
    ParseVehicleDeck("UNITS US\nBODY a MASS=1 IXX=1 IYY=1 IZZ=1\nSPRING s A=GROUND B=a KY=1e99\n",
                     "d.deck");
  });  // 1e99 lb/in is 1.75e101 N/m: accepted in deck units, refused in SI
  EXPECT_EQ(us.rfind("d.deck:3:23: error: SPRING KY: ", 0), 0u) << us;
}

TEST(VehicleDeckTest, TheManchesterDeckReads) {
  const VehicleInputs in =
      ReadVehicleDeck(std::string(RAILFREQ_SOURCE_DIR) + "/inputs/stability/manchester_vehicle1.deck");
  EXPECT_EQ(in.bodies.size(), 7u);
  int wheelsets = 0;
  for (const auto& b : in.bodies) wheelsets += b.role == VehicleBodyRole::kWheelset;
  EXPECT_EQ(wheelsets, 4);
  ASSERT_EQ(in.contacts.size(), 1u);
  EXPECT_TRUE(in.contacts[0].profile.has_value());
  // Per bogie: 4 primary springs, 4 primary series dampers, 2 air springs, 2 vertical and
  // 2 lateral series dampers, 1 anti-roll bar, 1 traction rod, 1 bumpstop.
  EXPECT_EQ(in.elements.size(), 2u * 17u);
  const VehicleBodyInput* ws = FindBody(in, "BOGIE1.WS1");
  ASSERT_NE(ws, nullptr);
  EXPECT_DOUBLE_EQ(ws->position_m.x(), 9.5 + 1.28);
}

}  // namespace
}  // namespace railfreq::general_vehicle
