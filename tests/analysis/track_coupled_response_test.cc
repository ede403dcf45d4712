#include "railfreq/analysis/track_coupled_response.h"

#include <cmath>
#include <complex>
#include <memory>

#include <gtest/gtest.h>

#include "railfreq/linearize/linearize.h"
#include "railfreq/model/linear_spring_damper.h"
#include "railfreq/model/vehicle.h"
#include "support/compare_matrices.h"

namespace railfreq::analysis {
namespace {

using Complex = std::complex<double>;
using model::Attachment;
using model::Axis;

constexpr double kMass = 1500.0, kBody = 8000.0, kSpring = 1.2e6, kDamper = 2.0e4;

// A body on a spring–damper over a wheel mass: the wheel is the contact DOF.
linearize::LinearSystem WheelAndBody() {
  model::Vehicle v;
  const int body = v.AddRigidBody("body", kBody, {1, 1, 1}, {0, 0, 1}, {Axis::kZ});
  const int wheel = v.AddRigidBody("wheel", kMass, {1, 1, 1}, {0, 0, 0}, {Axis::kZ});
  v.AddElement(std::make_shared<model::LinearSpringDamper>(model::LinearSpringDamper::Vertical(
      "susp", Attachment::BodyPoint(wheel, {0, 0, 0}), Attachment::BodyPoint(body, {0, 0, 0}),
      kSpring, kDamper)));
  return linearize::Linearize(v, linearize::LinearizeOptions::AtSpeed(1.0));
}

TrackCoupling Coupling(const linearize::LinearSystem& s, std::function<Eigen::MatrixXcd(double)> g) {
  TrackCoupling c;
  c.wheel_displacement = Eigen::MatrixXd::Zero(1, s.num_dofs());
  c.wheel_displacement(0, 1) = 1.0;
  c.compliance = std::move(g);
  return c;
}

const IrregularityAmplitudes kUnit = [](double) { return Eigen::VectorXcd::Ones(1); };

// Track as a spring–damper k_t, c_t: G = 1/(k_t + iωc_t). The same system written as an
// ordinary element from the wheel to a track input must give the same wheel, body and
// force responses (F = (k_t + iωc_t)(v − z)).
TEST(TrackCoupledResponseTest, ComplianceEqualsAnExplicitTrackSpring) {
  const double kt = 5e7, ct = 3e4;
  const linearize::LinearSystem s = WheelAndBody();
  const std::vector<double> f = {0.5, 3.0, 12.0, 40.0, 90.0, 300.0};
  const CoupledFrequencyResponse r = SolveCoupledFrequencyResponse(
      s, Coupling(s, [&](double w) { return Eigen::MatrixXcd::Constant(1, 1, 1.0 / Complex(kt, w * ct)); }),
      f, kUnit);
  ASSERT_TRUE(r.ok()) << r.vehicle.message;
  // Explicit: wheel on the track spring to an input.
  model::Vehicle v;
  const int body = v.AddRigidBody("body", kBody, {1, 1, 1}, {0, 0, 1}, {Axis::kZ});
  const int wheel = v.AddRigidBody("wheel", kMass, {1, 1, 1}, {0, 0, 0}, {Axis::kZ});
  const int rail = v.AddTrackInput("rail", 0.0, Axis::kZ);
  v.AddElement(std::make_shared<model::LinearSpringDamper>(model::LinearSpringDamper::Vertical(
      "susp", Attachment::BodyPoint(wheel, {0, 0, 0}), Attachment::BodyPoint(body, {0, 0, 0}),
      kSpring, kDamper)));
  v.AddElement(std::make_shared<model::LinearSpringDamper>(model::LinearSpringDamper::Vertical(
      "track", Attachment::TrackInput(rail), Attachment::BodyPoint(wheel, {0, 0, 0}), kt, ct)));
  const linearize::LinearSystem e = linearize::Linearize(v, linearize::LinearizeOptions::AtSpeed(1.0));
  const FrequencyResponse x = SolveFrequencyResponse(e, f, [](double) { return Eigen::VectorXcd::Ones(1); });
  ASSERT_TRUE(x.ok());
  EXPECT_TRUE(testing::CompareMatrices(r.vehicle.q, x.q, testing::kTightTol));
  for (size_t k = 0; k < f.size(); ++k) {
    const double w = 2 * M_PI * f[k];
    const Complex force = Complex(kt, w * ct) * (1.0 - x.q(1, k));
    EXPECT_LT(std::abs(r.force(0, k) - force), testing::kTightTol * std::abs(force)) << f[k];
    EXPECT_LT(std::abs(r.deflection(0, k) - (1.0 - x.q(1, k))), 1e-9) << f[k];
  }
}

// Rigid track (G = 0): the wheel follows the rail exactly and the contact force is the
// inertia of the vehicle, F = −ω² (m z + M y) (vertical equilibrium, an independent route).
TEST(TrackCoupledResponseTest, RigidTrackEnforcesTheContactAndBalancesInertia) {
  const linearize::LinearSystem s = WheelAndBody();
  const std::vector<double> f = {0.7, 2.0, 9.0};
  const CoupledFrequencyResponse r = SolveCoupledFrequencyResponse(
      s, Coupling(s, [](double) { return Eigen::MatrixXcd::Zero(1, 1); }), f, kUnit);
  ASSERT_TRUE(r.ok()) << r.vehicle.message;
  for (size_t k = 0; k < f.size(); ++k) {
    const double w = 2 * M_PI * f[k];
    EXPECT_LT(std::abs(r.vehicle.q(1, k) - 1.0), 1e-12);
    // Body on the suspension over a prescribed wheel: y/v = (k + iωc)/(k + iωc − ω²M).
    const Complex kc(kSpring, w * kDamper);
    const Complex y = kc / (kc - w * w * kBody);
    EXPECT_LT(std::abs(r.vehicle.q(0, k) - y), 1e-9 * std::abs(y));
    const Complex inertia = -w * w * (kMass * 1.0 + kBody * y);
    EXPECT_LT(std::abs(r.force(0, k) - inertia), 1e-9 * std::abs(inertia));
  }
}

TEST(TrackCoupledResponseTest, DenseAndSparseAgreeAndBadInputIsAStatus) {
  const linearize::LinearSystem s = WheelAndBody();
  const auto g = [](double w) { return Eigen::MatrixXcd::Constant(1, 1, 1.0 / Complex(4e7, 1e3 * w)); };
  const std::vector<double> f = {1.0, 10.0, 100.0};
  FrequencyResponseOptions sparse;
  sparse.backend = SolverBackend::kSparse;
  const auto a = SolveCoupledFrequencyResponse(s, Coupling(s, g), f, kUnit);
  const auto b = SolveCoupledFrequencyResponse(s, Coupling(s, g), f, kUnit, {}, sparse);
  ASSERT_TRUE(a.ok());
  ASSERT_TRUE(b.ok()) << b.vehicle.message;
  EXPECT_TRUE(testing::CompareMatrices(a.vehicle.q, b.vehicle.q, 1e-10));
  EXPECT_TRUE(testing::CompareMatrices(a.force, b.force, 1e-10));
  const auto bad = SolveCoupledFrequencyResponse(
      s, Coupling(s, [](double) { return Eigen::MatrixXcd::Constant(1, 1, Complex(std::nan(""), 0)); }), f,
      kUnit);
  EXPECT_FALSE(bad.ok());
  EXPECT_EQ(bad.vehicle.status, core::SolveStatus::kInvalidInput);
}

}  // namespace
}  // namespace railfreq::analysis
