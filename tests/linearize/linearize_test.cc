#include "railfreq/linearize/linearize.h"

#include <gtest/gtest.h>

#include "support/compare_matrices.h"
#include "support/standard_vehicles.h"

namespace railfreq::linearize {
namespace {

using testing::CompareMatrices;
using testing::kFiniteDifferenceTol;

// The whole-vehicle linearisation through analytic element Jacobians equals the
// one through central differences of the element forces (FULL and FLEX models).
TEST(LinearizeTest, AnalyticAndFiniteDifferenceRoutesAgree) {
  const model::Vehicle vehicles[2] = {testing::FullTestVehicle(), testing::FlexTestVehicle()};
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
