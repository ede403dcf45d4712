// The general vehicle's nonlinear dampers in the studies: the linear programs carry the
// linearisation notes as warnings; the yaw-damper example deck
// (inputs/timesim/bogie_yaw_dampers.deck) linearised, its modes, and integrated.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "railfreq/analysis/complex_modes.h"
#include "railfreq/general_vehicle/general_vehicle.h"
#include "railfreq/general_vehicle/vehicle_deck.h"
#include "railfreq/general_vehicle/vehicle_system.h"
#include "railfreq/linearize/linearize.h"
#include "railfreq/studies/stability_study.h"
#include "railfreq/studies/timesim_study.h"
#include "support/compare_matrices.h"

namespace railfreq::studies {
namespace {

using general_vehicle::BuildGeneralVehicle;
using general_vehicle::GeneralVehicle;
using general_vehicle::ParseVehicleDeck;
using testing::CompareMatrices;
using testing::kRoundoffTol;

TEST(GeneralVehicleDampersTest, StabilityRunPassesTheLinearisationNotesOnAsWarnings) {
  const std::string nonlinear =
      "UNITS SI\nBODY car MASS=1000 IXX=500 IYY=800 IZZ=900 Z=1 DOF=y+z+roll+yaw\n"
      "SPRING base A=GROUND B=car KY=1e5 KZ=2e5 KROLL=1e4 KYAW=1e4\n"
      "FRICTION f A=GROUND B=car Y=0.8 Z=1.2 AXIS=z F0=400 V0=0.002 K=3e4\n"
      "DAMPER d A=GROUND B=car X=2 Y=0.5 Z=1 AXIS=y -0.2 -100 0 0 0.2 300\n";
  const GeneralVehicle gn = BuildGeneralVehicle(ParseVehicleDeck(nonlinear, "n.deck"));
  ASSERT_EQ(gn.linearisation_notes.size(), 2u);
  // railfreq-stability passes them on as warnings.
  const StabilityRun run = RunStability(ParseVehicleDeck(nonlinear, "n.deck"), {});
  ASSERT_GE(run.warnings.size(), 2u);
  EXPECT_EQ(run.warnings[0], gn.linearisation_notes[0]);
  EXPECT_EQ(run.warnings[1], gn.linearisation_notes[1]);
}

// inputs/timesim/bogie_yaw_dampers.deck with its DAMPER card replaced by `replacement`.
std::string YawDamperDeck(const std::string& replacement) {
  std::ifstream file(std::string(RAILFREQ_SOURCE_DIR) + "/inputs/timesim/bogie_yaw_dampers.deck");
  std::stringstream text;
  text << file.rdbuf();
  std::string deck = text.str();
  if (replacement.empty()) return deck;
  const size_t at = deck.find("DAMPER yaw");
  // The card ends with '&': its table is on the next line.
  const size_t end = deck.find('\n', deck.find('\n', deck.find('&', at)) + 1);
  EXPECT_NE(at, std::string::npos);
  return deck.replace(at, end - at, replacement);
}

double MaxRealPart(const std::string& deck, double speed_mps) {
  const GeneralVehicle g = BuildGeneralVehicle(ParseVehicleDeck(deck, "y.deck"));
  const analysis::ModesResult modes = analysis::ComputeModes(general_vehicle::LinearSystemAt(g, speed_mps));
  EXPECT_TRUE(modes.ok());
  double worst = -1e300;
  for (const analysis::Mode& m : modes.modes) worst = std::max(worst, m.eigenvalue.real());
  return worst;
}

// Largest |WS1.y| (m) over the last 0.5 s, and the largest yaw-damper velocity 1.3 m × |ψ̇|
// of the frame (m/s, from the 2 ms samples).
struct YawDamperRun {
  double final_amplitude_m = 0.0, max_damper_velocity_mps = 0.0;
};
YawDamperRun RunYawDamperDeck(const TimesimOptions& o) {
  const TimesimRun run = RunTimesim(ParseVehicleDeck(YawDamperDeck(""), "y.deck"), o);
  const auto row = [&](const std::string& name) {
    const auto it = std::find(run.dof_names.begin(), run.dof_names.end(), name);
    EXPECT_NE(it, run.dof_names.end()) << name;
    return static_cast<int>(it - run.dof_names.begin());
  };
  const int ws = row("WS1.y"), yaw = row("FRAME.yaw");
  YawDamperRun r;
  const size_t n = run.times_s.size();
  for (size_t i = 0; i + 1 < n; ++i) {
    const double rate = (run.q(yaw, i + 1) - run.q(yaw, i)) / (run.times_s[i + 1] - run.times_s[i]);
    r.max_damper_velocity_mps = std::max(r.max_damper_velocity_mps, 1.3 * std::abs(rate));
    if (run.times_s[i] >= run.times_s.back() - 0.5) {
      r.final_amplitude_m = std::max(r.final_amplitude_m, std::abs(run.q(ws, i)));
    }
  }
  return r;
}

TEST(GeneralVehicleDampersTest, YawDamperExampleLinearisesAtTheSlopeAtRest) {
  // The table's slope below the 10 mm/s blow-off is 500 kN s/m: the same deck with linear
  // viscous yaw dampers of that value has the same C.
  const std::string table = YawDamperDeck("");
  const std::string viscous =
      YawDamperDeck("SPRING yaw A=frame B=GROUND X=0 Y=1.3 Z=0.6 CX=5e5 MIRROR=Y");
  const auto at70 = linearize::LinearizeOptions::AtSpeed(70.0);
  const GeneralVehicle gt = BuildGeneralVehicle(ParseVehicleDeck(table, "t.deck"));
  const GeneralVehicle gv = BuildGeneralVehicle(ParseVehicleDeck(viscous, "v.deck"));
  const auto st = linearize::Linearize(gt.vehicle, at70), sv = linearize::Linearize(gv.vehicle, at70);
  EXPECT_TRUE(CompareMatrices(st.C, sv.C, kRoundoffTol));
  EXPECT_TRUE(CompareMatrices(st.K, sv.K, kRoundoffTol));
}

TEST(GeneralVehicleDampersTest, YawDamperExampleRunsAndBlowOffDestabilisesLargeMotions) {
  // The linear model at 85 m/s is stable with the dampers' slope at rest (500 kN s/m) and
  // unstable with the blow-off slope (20 kN s/m): an offset small enough to keep the dampers
  // below the 10 mm/s blow-off must decay; a large one drives them into blow-off, where
  // the damping falls towards 20 kN s/m, and must grow.
  EXPECT_LT(MaxRealPart(YawDamperDeck(""), 85.0), 0.0);
  EXPECT_GT(MaxRealPart(YawDamperDeck("SPRING yaw A=frame B=GROUND X=0 Y=1.3 Z=0.6 CX=2e4 "
                                      "MIRROR=Y"),
                        85.0),
            0.0);
  // The deck as given (70 m/s, 5 mm): decays although the dampers blow off.
  const YawDamperRun given = RunYawDamperDeck({});
  EXPECT_GT(given.max_damper_velocity_mps, 0.01);
  EXPECT_LT(given.final_amplitude_m, 0.2 * 0.005);
  TimesimOptions o;
  o.speed_mps = 85.0;
  o.initial["WS1.y"] = 0.0005;
  const YawDamperRun small = RunYawDamperDeck(o);
  EXPECT_LT(small.max_damper_velocity_mps, 0.01);
  EXPECT_LT(small.final_amplitude_m, 0.5 * 0.0005);
  o.initial["WS1.y"] = 0.005;
  const YawDamperRun large = RunYawDamperDeck(o);
  EXPECT_GT(large.max_damper_velocity_mps, 0.01);
  EXPECT_GT(large.final_amplitude_m, 2 * 0.005);
}

}  // namespace
}  // namespace railfreq::studies
