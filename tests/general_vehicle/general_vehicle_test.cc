// The general vehicle's nonlinear dampers: DAMPER and FRICTION cards become the model
// elements, and their linearisation equals the linear SPRING the notes describe (an
// independent deck). The programs' side (warnings, the yaw-damper example deck run):
// tests/studies/general_vehicle_dampers_test.cc.
#include "railfreq/general_vehicle/general_vehicle.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "railfreq/linearize/linearize.h"
#include "railfreq/general_vehicle/vehicle_deck.h"
#include "railfreq/general_vehicle/vehicle_system.h"
#include "railfreq/model/profile_wheelset_contact.h"
#include "support/compare_matrices.h"
#include "support/deck_error.h"

namespace railfreq::general_vehicle {
namespace {

using testing::CompareMatrices;
using testing::kRoundoffTol;

constexpr const char* kBody =
    "UNITS SI\nBODY car MASS=1000 IXX=500 IYY=800 IZZ=900 Z=1 DOF=y+z+roll+yaw\n"
    "SPRING base A=GROUND B=car KY=1e5 KZ=2e5 KROLL=1e4 KYAW=1e4\n";

TEST(GeneralVehicleTest, DamperAndFrictionLineariseAsTheViscousSpringTheyDescribe) {
  // FRICTION: c = F0/v0 = 400/0.002 = 2e5 N s/m with k = 3e4 in parallel; DAMPER: the slope
  // above v = 0, 1500 N s/m (compression 500 N s/m).
  const std::string nonlinear = std::string(kBody) +
                                "FRICTION f A=GROUND B=car Y=0.8 Z=1.2 AXIS=z F0=400 V0=0.002 "
                                "K=3e4\n"
                                "DAMPER d A=GROUND B=car X=2 Y=0.5 Z=1 AXIS=y -0.2 -100 0 0 0.2 "
                                "300\n";
  const std::string linear = std::string(kBody) +
                             "SPRING f A=GROUND B=car Y=0.8 Z=1.2 KZ=3e4 CZ=2e5\n"
                             "SPRING d A=GROUND B=car X=2 Y=0.5 Z=1 CY=1500\n";
  const GeneralVehicle gn = BuildGeneralVehicle(ParseVehicleDeck(nonlinear, "n.deck"));
  const GeneralVehicle gl = BuildGeneralVehicle(ParseVehicleDeck(linear, "l.deck"));
  const auto sn = linearize::Linearize(gn.vehicle, {}), sl = linearize::Linearize(gl.vehicle, {});
  EXPECT_TRUE(CompareMatrices(sn.C, sl.C, kRoundoffTol));
  EXPECT_TRUE(CompareMatrices(sn.K, sl.K, kRoundoffTol));
  ASSERT_EQ(gn.linearisation_notes.size(), 2u);
  EXPECT_EQ(gn.linearisation_notes[0],
            "FRICTION F: the linear analyses see the regularised friction F0 tanh(v/v0) as a "
            "viscous damper c = F0/v0 = 200000 N s/m (F0 = 400 N, v0 = 0.002 m/s), a stuck "
            "(near-rigid) element, not a slipping one; railfreq-timesim integrates the friction "
            "itself");
  EXPECT_EQ(gn.linearisation_notes[1],
            "DAMPER D: the table's slope changes at v = 0 (500 N s/m below, 1500 N s/m above); "
            "the linear analyses use the slope above (extension)");
  EXPECT_TRUE(gl.linearisation_notes.empty());
}

TEST(GeneralVehicleTest, ASymmetricDamperTableGivesNoNote) {
  const GeneralVehicle g = BuildGeneralVehicle(ParseVehicleDeck(
      std::string(kBody) + "DAMPER d A=GROUND B=car AXIS=y -0.2 -300 0 0 0.2 300\n", "s.deck"));
  EXPECT_TRUE(g.linearisation_notes.empty());
}

// Robustness #2: a BLOCK that removes the last DOF is refused at that card (an empty system
// crashed Eigen's eigensolver and CVODE in every program).
TEST(GeneralVehicleTest, BlockingEveryDofIsALocatedErrorAtTheLastBlock) {
  const std::string deck =
      "UNITS SI\n"
      "CONTACT cone TYPE=CONICAL LAMBDA=0.2 R0=0.46 L=0.75 F11=7.0e6 F22=6.0e6\n"
      "WHEELSET ws MASS=1813 IXX=800 IYY=100 IZZ=1120 CONTACT=cone SPIN=0 DOF=y+yaw\n"
      "SPRING ky A=GROUND B=ws KY=2.0e6 KYAW=4.0e6\n"
      "BLOCK ws y\n"
      "BLOCK ws yaw\n";
  const VehicleInputs in = ParseVehicleDeck(deck, "blocked.deck");
  const std::string error = testing::DeckErrorOf([&] { BuildGeneralVehicle(in); });
  EXPECT_NE(error.find("blocked.deck:6:1: error: BLOCK: this BLOCK removes the last of the "
                       "model's 2 DOFs"),
            std::string::npos)
      << error;
  // One DOF left: builds, and the analysed system has that DOF.
  const GeneralVehicle one = BuildGeneralVehicle(ParseVehicleDeck(
      deck.substr(0, deck.rfind("BLOCK ws yaw")), "one.deck"));
  EXPECT_EQ(LinearSystemAt(one, 30.0).num_dofs(), 1);
  // A one-DOF model: "the model's only DOF", not "the last of the model's 1 DOFs".
  const std::string single = "UNITS SI\nBODY car MASS=1000 IXX=1 IYY=1 IZZ=1 DOF=y\n"
                             "SPRING k A=GROUND B=car KY=1e5\nBLOCK car y\n";
  const std::string only =
      testing::DeckErrorOf([&] { BuildGeneralVehicle(ParseVehicleDeck(single, "s.deck")); });
  EXPECT_NE(only.find("s.deck:4:1: error: BLOCK: this BLOCK removes the model's only DOF: nothing is left"),
            std::string::npos)
      << only;
}

// Robustness #1: --block-wheelsets on a vehicle of wheelsets only leaves no DOF.
TEST(GeneralVehicleTest, BlockingTheWheelsetsOfAWheelsetOnlyModelIsAUsageError) {
  const GeneralVehicle gv = BuildGeneralVehicle(ParseVehicleDeck(
      "UNITS SI\n"
      "CONTACT cone TYPE=CONICAL LAMBDA=0.2 R0=0.46 L=0.75 F11=7.0e6 F22=6.0e6\n"
      "WHEELSET ws MASS=1813 IXX=800 IYY=100 IZZ=1120 CONTACT=cone SPIN=0 DOF=y+yaw\n"
      "SPRING ky A=GROUND B=ws KY=2.0e6 KYAW=4.0e6\n",
      "ws.deck"));
  SystemReduction blocked;
  blocked.block_wheelsets = true;
  try {
    LinearSystemAt(gv, 30.0, blocked);
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--block-wheelsets: every one of the model's 2 DOFs"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace railfreq::general_vehicle

namespace railfreq::general_vehicle {
namespace {

// A gauge widening range gives every nonlinear profile contact the widened-gauge tables of
// that range (one set shared by the wheelsets of a CONTACT), and none without it.
TEST(GeneralVehicleTest, GaugeWideningRangeGivesTheProfileContactsTheirTables) {
  const VehicleInputs in =
      ReadVehicleDeck(std::string(RAILFREQ_SOURCE_DIR) + "/inputs/stability/manchester_vehicle1.deck");
  GeneralVehicleOptions o;
  o.nonlinear_profile_contact = true;
  o.min_gauge_widening_m = 0.0;
  o.max_gauge_widening_m = 0.003;   // tables at 2 and 4 mm
  const GeneralVehicle gv = BuildGeneralVehicle(in, o);
  int contacts = 0;
  const std::vector<contact::GaugeWideningTable>* first = nullptr;
  for (const auto& e : gv.vehicle.elements()) {
    const auto* c = dynamic_cast<const model::ProfileWheelsetContact*>(e.get());
    if (!c) continue;
    ++contacts;
    ASSERT_EQ(c->gauge_widening_tables().size(), 2u);
    EXPECT_NEAR(c->gauge_widening_tables()[1].widening_m, 0.004, 1e-15);
    if (!first) first = &c->gauge_widening_tables();
    EXPECT_EQ(c->gauge_widening_tables()[0].table, (*first)[0].table);   // shared, computed once
  }
  EXPECT_EQ(contacts, 4);
  // The FASTSIM grid reaches every profile contact (--fastsim-grid).
  o.max_gauge_widening_m = 0.0;
  o.creep_law = contact::CreepLaw::kFastsim;
  o.fastsim_grid = 7;
  const GeneralVehicle fastsim = BuildGeneralVehicle(in, o);
  for (const auto& e : fastsim.vehicle.elements()) {
    if (const auto* c = dynamic_cast<const model::ProfileWheelsetContact*>(e.get())) {
      EXPECT_EQ(c->parameters().fastsim_grid, 7);
      EXPECT_EQ(c->parameters().law, contact::CreepLaw::kFastsim);
    }
  }
  o.creep_law = contact::CreepLaw::kShenHedrickElkins;
  const GeneralVehicle plain = BuildGeneralVehicle(in, o);
  for (const auto& e : plain.vehicle.elements()) {
    if (const auto* c = dynamic_cast<const model::ProfileWheelsetContact*>(e.get())) {
      EXPECT_TRUE(c->gauge_widening_tables().empty());
    }
  }
}

}  // namespace
}  // namespace railfreq::general_vehicle
