// general_vehicle::LinearSystemAt against the route it replaces, spelled out by hand here:
// linearize::Linearize of the whole vehicle, then the named DOFs deleted (held at rest) and,
// for remove_damping, the massless series node condensed statically.
#include "railfreq/general_vehicle/vehicle_system.h"

#include <algorithm>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "railfreq/general_vehicle/general_vehicle.h"
#include "railfreq/general_vehicle/vehicle_deck.h"
#include "railfreq/linearize/linearize.h"
#include "support/compare_matrices.h"

namespace railfreq::general_vehicle {
namespace {

using testing::CompareMatrices;
using testing::kRoundoffTol;

// A body on a wheelset: the wheelset on linear creep (y, yaw), the body (y, z, yaw) on a
// lateral spring, a yaw spring and a vertical series damper; BLOCK removes the body's z.
constexpr const char* kDeck = R"(TITLE BODY ON A WHEELSET
UNITS SI
SPEED 30
CONTACT cone TYPE=CONICAL LAMBDA=0.2 R0=0.46 L=0.75 F11=7.0e6 F22=6.0e6
WHEELSET ws MASS=1813 IXX=800 IYY=100 IZZ=1120 CONTACT=cone SPIN=0 DOF=y+yaw
BODY car MASS=8000 IXX=4000 IYY=20000 IZZ=20000 Z=1.0 DOF=y+z+yaw
SPRING lat A=ws B=car KY=1.0e6 CY=2.0e4
SPRING yaw A=ws B=car KYAW=3.0e6
SERIES vdamp A=GROUND B=car AXIS=z C=1.0e4 K=5.0e5
SPRING vert A=GROUND B=car KZ=8.0e5
BLOCK car z
)";

GeneralVehicle Build() { return BuildGeneralVehicle(ParseVehicleDeck(kDeck, "test.deck")); }

// Indices of the DOFs of `full` whose names are not in `removed`.
std::vector<int> Kept(const linearize::LinearSystem& full, const std::vector<std::string>& removed) {
  std::vector<int> kept;
  for (int i = 0; i < full.num_dofs(); ++i) {
    if (std::find(removed.begin(), removed.end(), full.dof_names[i]) == removed.end()) {
      kept.push_back(i);
    }
  }
  return kept;
}

TEST(VehicleSystemTest, BlockDofsAreAlwaysEliminated) {
  const GeneralVehicle g = Build();
  ASSERT_EQ(g.blocked_dofs.size(), 1u);
  const linearize::LinearSystem full =
      linearize::Linearize(g.vehicle, linearize::LinearizeOptions::AtSpeed(30.0));
  const std::string blocked = full.dof_names.at(g.blocked_dofs[0]);
  const linearize::LinearSystem s = LinearSystemAt(g, 30.0);
  const std::vector<int> kept = Kept(full, {blocked});
  ASSERT_EQ(s.num_dofs(), static_cast<int>(kept.size()));
  EXPECT_EQ(std::count(s.dof_names.begin(), s.dof_names.end(), blocked), 0);
  EXPECT_TRUE(CompareMatrices(s.K, full.K(kept, kept), kRoundoffTol));
  EXPECT_TRUE(CompareMatrices(s.C, full.C(kept, kept), kRoundoffTol));
  EXPECT_TRUE(CompareMatrices(s.M, full.M(kept, kept), kRoundoffTol));
  EXPECT_DOUBLE_EQ(s.speed_mps, 30.0);
}

TEST(VehicleSystemTest, BlockWheelsetsRemovesEveryWheelsetDof) {
  const GeneralVehicle g = Build();
  const linearize::LinearSystem full =
      linearize::Linearize(g.vehicle, linearize::LinearizeOptions::AtSpeed(30.0));
  std::vector<std::string> removed = {full.dof_names.at(g.blocked_dofs[0])};
  for (int i : g.wheelset_dofs) removed.push_back(full.dof_names.at(i));
  ASSERT_EQ(g.wheelset_dofs.size(), 2u);   // y and yaw of ws
  SystemReduction r;
  r.block_wheelsets = true;
  const linearize::LinearSystem s = LinearSystemAt(g, 30.0, r);
  const std::vector<int> kept = Kept(full, removed);
  ASSERT_EQ(s.num_dofs(), static_cast<int>(kept.size()));
  EXPECT_TRUE(CompareMatrices(s.K, full.K(kept, kept), kRoundoffTol));
  for (const std::string& name : s.dof_names) EXPECT_EQ(name.rfind("ws.", 0), std::string::npos) << name;
}

TEST(VehicleSystemTest, RemoveDampingZeroesCAndCondensesTheSeriesNode) {
  const GeneralVehicle g = Build();
  SystemReduction r;
  r.remove_damping = true;
  const linearize::LinearSystem damped = LinearSystemAt(g, 30.0);
  const linearize::LinearSystem s = LinearSystemAt(g, 30.0, r);
  EXPECT_TRUE(s.C.isZero(0.0));
  EXPECT_TRUE(s.Cu.isZero(0.0));
  // The series node acts on car z, which BLOCK removed: the node is held by K = 5e5 to the
  // blocked body only, so condensing it leaves the remaining stiffness unchanged.
  std::vector<int> mass_dofs;
  for (int i = 0; i < damped.num_dofs(); ++i) {
    if (damped.M.row(i).cwiseAbs().maxCoeff() > 0.0) mass_dofs.push_back(i);
  }
  ASSERT_EQ(s.num_dofs(), static_cast<int>(mass_dofs.size()));
  EXPECT_LT(s.num_dofs(), damped.num_dofs());   // the node is gone
  EXPECT_TRUE(CompareMatrices(s.K, damped.K(mass_dofs, mass_dofs), kRoundoffTol));
}

}  // namespace
}  // namespace railfreq::general_vehicle
