// RefineEigenpair against independent routes: the closed-form roots of a damped oscillator,
// and every oscillatory mode of the Manchester vehicle (58 DOFs, 16 of them massless
// series-damper nodes) from ComputeModes (real Schur of the reduced state matrix), each
// started from a perturbed copy and converging back to it.
#include "railfreq/analysis/eigenpair_newton.h"

#include <cmath>
#include <complex>
#include <limits>

#include <gtest/gtest.h>

#include "railfreq/analysis/complex_modes.h"
#include "railfreq/analysis/mode_tracking.h"
#include "railfreq/linearize/linearize.h"
#include "support/standard_vehicles.h"

namespace railfreq::analysis {
namespace {

using Complex = std::complex<double>;

TEST(EigenpairNewtonTest, DampedOscillatorConvergesToTheClosedFormRoot) {
  // m ẍ + c ẋ + k x = 0: λ = −ζω ± iω√(1 − ζ²), ω = √(k/m), ζ = c / (2√(km)).
  linearize::LinearSystem s;
  const double m = 2.0, k = 800.0, c = 8.0;
  s.M = Eigen::MatrixXd::Constant(1, 1, m);
  s.C = Eigen::MatrixXd::Constant(1, 1, c);
  s.K = Eigen::MatrixXd::Constant(1, 1, k);
  const double w = std::sqrt(k / m), zeta = c / (2.0 * std::sqrt(k * m));
  const Complex exact(-zeta * w, w * std::sqrt(1.0 - zeta * zeta));
  const EigenpairNewtonResult r =
      RefineEigenpair(s, exact * Complex(1.1, 0.05), Eigen::VectorXcd::Ones(1));
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_NEAR(std::abs(r.mode.eigenvalue - exact), 0.0, 1e-12 * std::abs(exact));
  EXPECT_NEAR(r.mode.damping_ratio, zeta, 1e-13);
  EXPECT_LT(r.iterations, 10);
}

TEST(EigenpairNewtonTest, EveryOscillatoryModeOfTheManchesterVehicleIsRecovered) {
  const testing::GeneralVehicleModel v = testing::ManchesterVehicle1();
  const linearize::LinearSystem s =
      linearize::Linearize(v.vehicle, linearize::LinearizeOptions::AtSpeed(60.0));
  const ModesResult modes = ComputeModes(s);
  ASSERT_TRUE(modes.ok()) << modes.message;
  int checked = 0, isolated = 0;
  for (const Mode& m : modes.modes) {
    if (m.damped_frequency_hz < 0.1) continue;
    // 1e-3 off in λ and a shape disturbed by 1e-3 in every component.
    Eigen::VectorXcd start = m.shape;
    for (Eigen::Index i = 0; i < start.size(); ++i) start[i] += Complex(1e-3, -1e-3 * (i % 3));
    const EigenpairNewtonResult r = RefineEigenpair(s, m.eigenvalue * Complex(1.0 + 1e-3, 1e-3), start);
    ASSERT_TRUE(r.ok()) << r.message << " at " << m.damped_frequency_hz << " Hz";
    EXPECT_NEAR(std::abs(r.mode.eigenvalue - m.eigenvalue), 0.0, 1e-9 * std::abs(m.eigenvalue))
        << m.damped_frequency_hz << " Hz";
    // The shape is defined only for an isolated eigenvalue: the symmetric car has pairs of
    // (nearly) repeated roots (front and rear bogie), whose eigenspace is a plane.
    double gap = std::numeric_limits<double>::infinity();
    for (const Mode& o : modes.modes) {
      if (&o != &m) gap = std::min(gap, std::abs(o.eigenvalue - m.eigenvalue) / std::abs(m.eigenvalue));
    }
    if (gap > 1e-3) {
      EXPECT_GT(ModalAssuranceCriterion(r.mode.shape, m.shape), 1.0 - 1e-9) << m.damped_frequency_hz;
      ++isolated;
    }
    ++checked;
  }
  EXPECT_GT(checked, 20);
  EXPECT_GT(isolated, 5);
}

TEST(EigenpairNewtonTest, BadStartIsAStatusNotAnException) {
  linearize::LinearSystem s;
  s.M = Eigen::MatrixXd::Identity(2, 2);
  s.C = Eigen::MatrixXd::Zero(2, 2);
  s.K = Eigen::MatrixXd::Identity(2, 2);
  EXPECT_EQ(RefineEigenpair(s, Complex(0, 1), Eigen::VectorXcd::Ones(3)).status,
            core::SolveStatus::kInvalidInput);
  EXPECT_EQ(RefineEigenpair(s, Complex(0, 1), Eigen::VectorXcd::Zero(2)).status,
            core::SolveStatus::kInvalidInput);
  EXPECT_EQ(RefineEigenpair(s, Complex(NAN, 1), Eigen::VectorXcd::Ones(2)).status,
            core::SolveStatus::kInvalidInput);
  // One step allowed from far away: not converged, reported as such.
  EigenpairNewtonOptions one;
  one.max_iterations = 1;
  const EigenpairNewtonResult r = RefineEigenpair(s, Complex(3, 7), Eigen::VectorXcd::Ones(2), one);
  EXPECT_EQ(r.status, core::SolveStatus::kNoConvergence);
  EXPECT_NE(r.message.find("Newton steps"), std::string::npos) << r.message;
}

}  // namespace
}  // namespace railfreq::analysis
