// Oracles for the modal assurance criterion (exact values for parallel, orthogonal and
// complex-scaled shapes) and for MatchModes (identity of two modes through a crossing of
// their frequencies in a weakly coupled 2-DOF system, where the frequency order swaps).
#include "railfreq/analysis/mode_tracking.h"

#include <cmath>
#include <complex>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "railfreq/analysis/complex_modes.h"
#include "railfreq/linearize/linear_system.h"
#include "support/compare_matrices.h"

namespace railfreq::analysis {
namespace {

using testing::kRoundoffTol;
using Complex = std::complex<double>;

Mode ModeWith(Complex eigenvalue, const Eigen::VectorXcd& shape) {
  Mode m;
  m.eigenvalue = eigenvalue;
  m.shape = shape;
  return m;
}

TEST(ModeTrackingTest, MacOfAVectorWithItselfIsOne) {
  Eigen::VectorXcd a(3);
  a << Complex(1.0, 2.0), Complex(-0.5, 0.1), Complex(0.0, -3.0);
  EXPECT_NEAR(ModalAssuranceCriterion(a, a), 1.0, kRoundoffTol);
}

TEST(ModeTrackingTest, MacOfOrthogonalVectorsIsZero) {
  Eigen::VectorXcd a(2), b(2);
  // a = (1, i), b = (i, 1): aᴴ b = 1·i + (−i)·1 = 0 (though aᵀ b = 2i ≠ 0).
  a << Complex(1.0, 0.0), Complex(0.0, 1.0);
  b << Complex(0.0, 1.0), Complex(1.0, 0.0);
  EXPECT_NEAR(ModalAssuranceCriterion(a, b), 0.0, kRoundoffTol);
  Eigen::VectorXcd e0 = Eigen::VectorXcd::Unit(3, 0), e2 = Eigen::VectorXcd::Unit(3, 2);
  EXPECT_EQ(ModalAssuranceCriterion(e0, e2), 0.0);
}

TEST(ModeTrackingTest, MacIsInvariantToComplexScaling) {
  Eigen::VectorXcd a(3), b(3);
  a << Complex(1.0, 2.0), Complex(-0.5, 0.1), Complex(0.0, -3.0);
  b << Complex(0.3, 0.0), Complex(1.0, -1.0), Complex(2.0, 0.5);
  const double mac = ModalAssuranceCriterion(a, b);
  EXPECT_GT(mac, 0.0);
  EXPECT_LT(mac, 1.0);
  const Complex s(-2.5, 7.0), t(0.0, -0.01);
  EXPECT_NEAR(ModalAssuranceCriterion(s * a, t * b), mac, kRoundoffTol);
  EXPECT_NEAR(ModalAssuranceCriterion(s * a, a), 1.0, kRoundoffTol);
  // Independent route: |aᴴb|² / (|a|²|b|²) written out component-wise.
  Complex ab(0.0, 0.0);
  double aa = 0.0, bb = 0.0;
  for (int k = 0; k < 3; ++k) {
    ab += std::conj(a(k)) * b(k);
    aa += std::norm(a(k));
    bb += std::norm(b(k));
  }
  EXPECT_NEAR(mac, std::norm(ab) / (aa * bb), kRoundoffTol);
}

TEST(ModeTrackingTest, MacRejectsDifferentLengthsAndIsZeroForZeroShape) {
  EXPECT_THROW(ModalAssuranceCriterion(Eigen::VectorXcd::Ones(2), Eigen::VectorXcd::Ones(3)),
               std::invalid_argument);
  EXPECT_EQ(ModalAssuranceCriterion(Eigen::VectorXcd::Zero(2), Eigen::VectorXcd::Ones(2)), 0.0);
}

TEST(ModeTrackingTest, MatchesByShapeNotByOrder) {
  const Eigen::VectorXcd e0 = Eigen::VectorXcd::Unit(2, 0), e1 = Eigen::VectorXcd::Unit(2, 1);
  const std::vector<Mode> previous = {ModeWith({-0.1, 5.0}, e0), ModeWith({-0.1, 6.0}, e1)};
  const std::vector<Mode> next = {ModeWith({-0.1, 5.5}, e1), ModeWith({-0.1, 5.6}, e0)};
  EXPECT_EQ(MatchModes(previous, next), (std::vector<int>{1, 0}));
}

TEST(ModeTrackingTest, EqualMacIsBrokenByEigenvalueDistance) {
  const Eigen::VectorXcd e0 = Eigen::VectorXcd::Unit(2, 0);
  const std::vector<Mode> previous = {ModeWith({-0.1, 10.0}, e0), ModeWith({-0.1, 2.0}, e0)};
  const std::vector<Mode> next = {ModeWith({-0.1, 2.1}, e0), ModeWith({-0.1, 9.8}, e0)};
  EXPECT_EQ(MatchModes(previous, next), (std::vector<int>{1, 0}));
}

TEST(ModeTrackingTest, UnmatchedPreviousModesGetMinusOne) {
  const Eigen::VectorXcd e0 = Eigen::VectorXcd::Unit(2, 0), e1 = Eigen::VectorXcd::Unit(2, 1);
  const std::vector<Mode> previous = {ModeWith({-0.1, 5.0}, e0), ModeWith({-0.1, 6.0}, e1)};
  const std::vector<Mode> next = {ModeWith({-0.1, 6.1}, e1)};
  EXPECT_EQ(MatchModes(previous, next), (std::vector<int>{-1, 0}));
  EXPECT_EQ(MatchModes({}, next), std::vector<int>{});
  EXPECT_EQ(MatchModes(previous, {}), (std::vector<int>{-1, -1}));
}

// Two lightly damped oscillators, DOF 0 fixed at 1 Hz and DOF 1 swept from 0.775 Hz to
// 1.225 Hz, coupled by a weak spring kc = 1e-3·k0. The frequency order of the two modes
// swaps as f1 passes 1 Hz; the grid never lands in the narrow veering zone (width ~ kc), so
// the physical identity (which DOF moves) is unambiguous at every step: the oracle.
linearize::LinearSystem CoupledPair(double f1_hz) {
  const double k0 = std::pow(2 * M_PI * 1.0, 2), k1 = std::pow(2 * M_PI * f1_hz, 2);
  const double kc = 1e-3 * k0;
  linearize::LinearSystem s;
  s.M = Eigen::MatrixXd::Identity(2, 2);
  s.K.resize(2, 2);
  s.K << k0 + kc, -kc, -kc, k1 + kc;
  s.C = 0.02 * Eigen::MatrixXd::Identity(2, 2);
  s.Ku = Eigen::MatrixXd::Zero(2, 0);
  s.Cu = Eigen::MatrixXd::Zero(2, 0);
  s.dof_names = {"x0", "x1"};
  return s;
}

TEST(ModeTrackingTest, ModesKeepIdentityThroughFrequencyCrossing) {
  ModesResult first = ComputeModes(CoupledPair(0.775));
  ASSERT_TRUE(first.ok()) << first.message;
  ASSERT_EQ(first.modes.size(), 2u);
  // At f1 = 0.775 Hz the x0 mode (1 Hz) is the higher one: index 1 in frequency order.
  ASSERT_GT(std::abs(first.modes[1].shape(0)), std::abs(first.modes[1].shape(1)));
  std::vector<Mode> previous = first.modes;
  int x0_index = 1;  // index of the tracked x0 mode in the current frequency order
  bool order_swapped = false;
  for (int step = 1; step <= 9; ++step) {
    const double f1 = 0.775 + 0.05 * step;
    ModesResult next = ComputeModes(CoupledPair(f1));
    ASSERT_TRUE(next.ok()) << next.message;
    const std::vector<int> match = MatchModes(previous, next.modes);
    ASSERT_EQ(match.size(), 2u);
    x0_index = match[x0_index];
    ASSERT_GE(x0_index, 0);
    const Mode& tracked = next.modes[x0_index];
    // The tracked mode is still the x0 oscillator: x0 dominates and it stays near 1 Hz.
    EXPECT_GT(std::abs(tracked.shape(0)), 10 * std::abs(tracked.shape(1))) << "f1 = " << f1;
    EXPECT_NEAR(tracked.natural_frequency_hz, 1.0, 5e-3) << "f1 = " << f1;
    EXPECT_NE(match[0], match[1]);
    if (x0_index == 0) order_swapped = true;
    previous = next.modes;
  }
  // At f1 = 1.225 Hz the x0 mode is the lower one: the eigen-order did swap.
  EXPECT_TRUE(order_swapped);
  EXPECT_EQ(x0_index, 0);
}

}  // namespace
}  // namespace railfreq::analysis
