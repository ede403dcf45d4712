#include "railfreq/analysis/complex_modes.h"

#include <gtest/gtest.h>

#include "support/compare_matrices.h"

namespace railfreq::analysis {
namespace {

using testing::CompareRelative;
using testing::kTightTol;

linearize::LinearSystem Chain(int n) {
  linearize::LinearSystem s;
  s.M = Eigen::MatrixXd::Zero(n, n);
  s.K = Eigen::MatrixXd::Zero(n, n);
  s.C = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    s.M(i, i) = 10.0 + i;
    s.K(i, i) = 2e4;
    s.C(i, i) = 15.0;
    if (i + 1 < n) s.K(i, i + 1) = s.K(i + 1, i) = -1e4, s.C(i, i + 1) = s.C(i + 1, i) = -5.0;
  }
  s.Ku = Eigen::MatrixXd::Zero(n, 0);
  s.Cu = Eigen::MatrixXd::Zero(n, 0);
  for (int i = 0; i < n; ++i) s.dof_names.push_back("q" + std::to_string(i));
  return s;
}

TEST(ComplexModesTest, DampedOscillatorClosedForm) {
  const double m = 3.0, k = 1.2e4, zeta = 0.15;
  linearize::LinearSystem s = Chain(1);
  s.M(0, 0) = m;
  s.K(0, 0) = k;
  s.C(0, 0) = 2 * zeta * std::sqrt(k * m);
  for (auto method : {EigenMethod::kReduced, EigenMethod::kGeneralized}) {
    const auto r = ComputeModes(s, method);
    ASSERT_TRUE(r.ok()) << r.message;
    ASSERT_EQ(r.modes.size(), 1u);
    const double wn = std::sqrt(k / m);
    EXPECT_TRUE(CompareRelative(r.modes[0].natural_frequency_hz, wn / (2 * M_PI), kTightTol));
    EXPECT_TRUE(CompareRelative(r.modes[0].damped_frequency_hz,
                                wn * std::sqrt(1 - zeta * zeta) / (2 * M_PI), kTightTol));
    EXPECT_TRUE(CompareRelative(r.modes[0].damping_ratio, zeta, kTightTol));
  }
}

TEST(ComplexModesTest, ReducedAndGeneralizedRoutesAgree) {
  const linearize::LinearSystem s = Chain(8);
  const auto a = ComputeModes(s, EigenMethod::kReduced);
  const auto b = ComputeModes(s, EigenMethod::kGeneralized);
  ASSERT_TRUE(a.ok() && b.ok());
  ASSERT_EQ(a.modes.size(), 8u);
  ASSERT_EQ(b.modes.size(), 8u);
  for (size_t i = 0; i < a.modes.size(); ++i) {
    EXPECT_TRUE(CompareRelative(a.modes[i].natural_frequency_hz, b.modes[i].natural_frequency_hz,
                                1e-9));
    EXPECT_TRUE(CompareRelative(a.modes[i].damping_ratio, b.modes[i].damping_ratio, 1e-7));
    // Each is an eigenpair: (λ²M + λC + K)φ = 0.
    const auto& mode = a.modes[i];
    const std::complex<double> l = mode.eigenvalue;
    const Eigen::MatrixXcd q = l * l * s.M.cast<std::complex<double>>() +
                               l * s.C.cast<std::complex<double>>() + s.K.cast<std::complex<double>>();
    EXPECT_LT((q * mode.shape).norm() / (s.K.norm() * mode.shape.norm()), 1e-10);
  }
}

TEST(ComplexModesTest, UndampedEigenfrequenciesOfTwoMassChainByHand) {
  // m1 = 10, m2 = 11, K = [2e4 −1e4; −1e4 2e4]: det(K − ω²M) = 0.
  linearize::LinearSystem s = Chain(2);
  s.C.setZero();
  const auto r = ComputeModes(s);
  ASSERT_TRUE(r.ok());
  const double a = 10.0 * 11.0, b = -(2e4 * 11.0 + 2e4 * 10.0), c = 2e4 * 2e4 - 1e4 * 1e4;
  const double w1 = std::sqrt((-b - std::sqrt(b * b - 4 * a * c)) / (2 * a));
  const double w2 = std::sqrt((-b + std::sqrt(b * b - 4 * a * c)) / (2 * a));
  EXPECT_TRUE(CompareRelative(r.modes[0].natural_frequency_hz, w1 / (2 * M_PI), kTightTol));
  EXPECT_TRUE(CompareRelative(r.modes[1].natural_frequency_hz, w2 / (2 * M_PI), kTightTol));
  EXPECT_NEAR(r.modes[0].damping_ratio, 0.0, 1e-9);
}

// Robustness #1/#2: a system with no DOF (every DOF removed) is refused, not handed to
// Eigen's eigensolver (which crashed on the empty matrix).
TEST(ComplexModesTest, ASystemWithoutDofsIsInvalidInput) {
  linearize::LinearSystem empty;
  empty.M.resize(0, 0);
  empty.C.resize(0, 0);
  empty.K.resize(0, 0);
  for (EigenMethod method : {EigenMethod::kReduced, EigenMethod::kGeneralized}) {
    const ModesResult r = ComputeModes(empty, method);
    EXPECT_EQ(r.status, core::SolveStatus::kInvalidInput);
    EXPECT_NE(r.message.find("no DOF"), std::string::npos) << r.message;
    EXPECT_TRUE(r.modes.empty());
  }
}

}  // namespace
}  // namespace railfreq::analysis
