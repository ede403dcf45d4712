#include "railfreq/analysis/speed_dependence.h"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "support/compare_matrices.h"

namespace railfreq::analysis {
namespace {

// A 2-DOF system with every term of the basis: C = C₋₁/V + C₁ V, K = K₀ + K₂ V², plus an
// optional V³ term that the basis cannot represent.
LinearSystemBuilder Builder(double cubic = 0.0, int* calls = nullptr) {
  return [cubic, calls](double v) {
    if (calls) ++*calls;
    linearize::LinearSystem s;
    s.M = Eigen::Vector2d(3.0, 2.0).asDiagonal();
    s.C.resize(2, 2);
    s.C << 4e5 / v, 0.3 * v, -0.3 * v, 2.5e5 / v;
    s.K.resize(2, 2);
    s.K << 1e6 + 2.0 * v * v, -1e5, -1e5, 2e6 + cubic * v * v * v;
    s.Ku = Eigen::MatrixXd::Zero(2, 1);
    s.Ku(0, 0) = 1e6 + 7e5 / v;
    s.Cu = Eigen::MatrixXd::Zero(2, 1);
    s.dof_names = {"y", "psi"};
    s.input_names = {"ya"};
    s.input_x_m = {1.25};
    s.speed_mps = v;
    return s;
  };
}

TEST(SpeedDependenceTest, ReproducesTheBasisAtAnySpeedAndKeepsConstantsExact) {
  int calls = 0;
  const LinearSystemBuilder direct = Builder(0.0, &calls);
  const std::optional<SpeedDependence> fit = SpeedDependence::Fit(direct, 2.0, 150.0);
  ASSERT_TRUE(fit.has_value());
  EXPECT_EQ(calls, 5);   // four fit speeds and the check
  for (double v : {2.0, 3.7, 41.0, 99.9, 150.0, 180.0}) {
    const linearize::LinearSystem a = direct(v), b = fit->At(v);
    EXPECT_TRUE(testing::CompareMatrices(b.C, a.C, testing::kTightTol)) << v;
    EXPECT_TRUE(testing::CompareMatrices(b.K, a.K, testing::kTightTol)) << v;
    EXPECT_TRUE(testing::CompareMatrices(b.Ku, a.Ku, testing::kTightTol)) << v;
    EXPECT_EQ(b.M, a.M);   // equal at every build: kept exactly
    EXPECT_EQ(b.dof_names, a.dof_names);
    EXPECT_EQ(b.input_x_m, a.input_x_m);
    EXPECT_EQ(b.speed_mps, v);
  }
}

TEST(SpeedDependenceTest, RefusesATermOutsideTheBasisAndABadRange) {
  std::string why;
  // A V³ term of 1e-6 of K's scale at 150 m/s: far above the check's 1e-10.
  EXPECT_FALSE(SpeedDependence::Fit(Builder(1e-6 * 2e6 / std::pow(150.0, 3)), 2.0, 150.0, &why));
  EXPECT_NE(why.find("K(1, 1)"), std::string::npos) << why;
  EXPECT_FALSE(SpeedDependence::Fit(Builder(), 0.0, 150.0, &why));
  EXPECT_NE(why.find("0 < v_lo < v_hi"), std::string::npos) << why;
  EXPECT_FALSE(SpeedDependence::Fit(Builder(), 20.0, 20.0, &why));
}

}  // namespace
}  // namespace railfreq::analysis
