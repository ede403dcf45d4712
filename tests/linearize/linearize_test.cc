#include "railfreq/linearize/linearize.h"

#include <gtest/gtest.h>

#include "railfreq/tsc/flex/flex_program.h"
#include "railfreq/tsc/full/full_program.h"
#include "support/compare_matrices.h"

namespace railfreq::linearize {
namespace {

using testing::CompareMatrices;
using testing::kFiniteDifferenceTol;

tsc::FlexInputs FlexCase() {
  tsc::FlexInputs in;
  in.body_length_m = 25.9;
  in.body_cg_position_m = 12.0;
  in.truck_inset_m = 3.35;
  in.half_wheelbase_m = (25.9 - 2 * 3.35) / 2;
  in.truck_wheelbase_m = 2.59;
  in.hanging_mass_position_m = 9.0;
  in.truck_mass_kg = 5000.0;
  in.body_mass_kg = 38000.0;
  in.hanging_mass_kg = 4500.0;
  in.primary_stiffness_n_per_m = 5.0e6;
  in.secondary_stiffness_n_per_m = 8.0e5;
  in.secondary_damping_ratio = 0.15;
  in.hanging_stiffness_n_per_m = 1.2e7;
  in.hanging_damping_ratio = 0.1;
  in.speed_mps = 40.0;
  in.gravity_mps2 = 9.80665;
  in.incode = 1;
  in.bending_frequency_hz = 9.0;
  in.frequencies_hz = {1.0};
  return in;
}

// The whole-vehicle linearisation through analytic element Jacobians equals the
// one through central differences of the element forces (FULL and FLEX models).
TEST(LinearizeTest, AnalyticAndFiniteDifferenceRoutesAgree) {
  tsc::FullInputs full;
  full.speed_mps = 30.0;
  full.truck_wheelbase_m = 2.59;
  full.vehicle_wheelbase_m = 18.1;
  full.truck_mass_kg = 3200.0;
  full.body_mass_kg = 37000.0;
  full.primary_stiffness_n_per_m = 6.3e6;
  full.secondary_stiffness_n_per_m = 7.4e5;
  full.body_radius_of_gyration_m = 7.5;
  const model::Vehicle vehicles[2] = {tsc::BuildFullModel(full, 0.2).vehicle,
                                      tsc::BuildFlexModel(FlexCase()).vehicle};
  for (const model::Vehicle& v : vehicles) {
    LinearizeOptions analytic;
    LinearizeOptions fd;
    fd.finite_difference_only = true;
    const auto a = Linearize(v, analytic);
    const auto b = Linearize(v, fd);
    EXPECT_TRUE(CompareMatrices(a.K, b.K, kFiniteDifferenceTol));
    EXPECT_TRUE(CompareMatrices(a.C, b.C, kFiniteDifferenceTol));
    EXPECT_TRUE(CompareMatrices(a.Ku, b.Ku, kFiniteDifferenceTol));
    EXPECT_TRUE(CompareMatrices(a.Cu, b.Cu, kFiniteDifferenceTol));
    // And the whole-vehicle force Jacobian at a perturbed state (elements + modal forces).
    const Eigen::VectorXd q = Eigen::VectorXd::Random(v.num_dofs()) * 1e-2;
    const Eigen::VectorXd qd = Eigen::VectorXd::Random(v.num_dofs()) * 1e-1;
    const Eigen::VectorXd u = Eigen::VectorXd::Random(v.num_inputs()) * 1e-2;
    const Eigen::VectorXd ud = Eigen::VectorXd::Random(v.num_inputs()) * 1e-1;
    const auto j = FiniteDifferenceJacobians(v, nullptr, {q, qd, u, ud, 30.0});
    EXPECT_TRUE(CompareMatrices(-j.dq, a.K, kFiniteDifferenceTol));
    EXPECT_TRUE(CompareMatrices(-j.dqd, a.C, kFiniteDifferenceTol));
  }
}

}  // namespace
}  // namespace railfreq::linearize
