#include "railfreq/analysis/random_response.h"

#include <cmath>
#include <complex>
#include <memory>

#include <gtest/gtest.h>

#include "railfreq/linearize/linearize.h"
#include "railfreq/model/linear_spring_damper.h"
#include "railfreq/model/vehicle.h"

namespace railfreq::analysis {
namespace {

using Complex = std::complex<double>;
using model::Attachment;
using model::Axis;

constexpr double kMass = 1000.0, kK = 4.0e5, kC = 3.0e3, kWheelbase = 2.5, kSpeed = 30.0;

// A mass on a spring–damper over the mean of two wheels (equal springs to two inputs at
// x = ±L/2), so that H to each input is half the single-input transmissibility.
linearize::LinearSystem TwoWheelMass() {
  model::Vehicle v;
  const int b = v.AddRigidBody("b", kMass, {1, 1, 1}, {0, 0, 1}, {Axis::kZ});
  for (double x : {0.5 * kWheelbase, -0.5 * kWheelbase}) {
    const int in = v.AddTrackInput(x > 0 ? "front" : "rear", x, Axis::kZ);
    v.AddElement(std::make_shared<model::LinearSpringDamper>(model::LinearSpringDamper::Vertical(
        x > 0 ? "kf" : "kr", Attachment::TrackInput(in), Attachment::BodyPoint(b, {x, 0, 0}), 0.5 * kK,
        0.5 * kC)));
  }
  return linearize::Linearize(v, linearize::LinearizeOptions::AtSpeed(1.0));
}

double WhitePsd(double) { return 2.0e-6; }

// By hand: S_y/S = |T|² |(1 + e^{−iωτ})/2|² = |T|² cos²(ωτ/2), T = (k + iωc)/(k − mω² + iωc),
// τ = L/V (wheelbase filtering); the acceleration adds ω⁴.
TEST(RandomResponseTest, WheelbaseFilterAndTransmissibilityByHand) {
  const linearize::LinearSystem s = TwoWheelMass();
  RandomOutput disp{{"z", Eigen::RowVectorXd::Ones(1), Eigen::RowVectorXd()}, 0};
  RandomOutput acc = disp;
  acc.derivative = 2;
  RandomOutput mean_input{{"mean input", Eigen::RowVectorXd::Zero(1), Eigen::RowVectorXd::Constant(2, 0.5)}, 0};
  const std::vector<double> f = {0.3, 1.0, 3.0, 6.0, 11.0, 25.0};
  const RandomResponse r = SolveRandomResponse(
      s, {disp, acc, mean_input}, f, {{"vertical", Eigen::VectorXd::Ones(2), WhitePsd}}, kSpeed);
  ASSERT_TRUE(r.ok()) << r.message;
  for (size_t k = 0; k < f.size(); ++k) {
    const double w = 2 * M_PI * f[k];
    const Complex t = Complex(kK, w * kC) / Complex(kK - kMass * w * w, w * kC);
    const double filter = std::pow(std::cos(w * kWheelbase / kSpeed / 2.0), 2);
    const double unfiltered = std::norm(t) * WhitePsd(f[k]);   // the scale of round-off (6 Hz is a filter zero)
    const double expected = unfiltered * filter;
    EXPECT_NEAR(r.psd(0, k), expected, 1e-10 * unfiltered) << f[k];
    EXPECT_NEAR(r.psd(1, k), expected * std::pow(w, 4), 1e-10 * unfiltered * std::pow(w, 4)) << f[k];
    EXPECT_NEAR(r.psd(2, k), filter * WhitePsd(f[k]), 1e-12 * WhitePsd(f[k])) << f[k];
  }
}

// Uncorrelated components add their spectra: one on the front wheel, one on the rear.
TEST(RandomResponseTest, UncorrelatedComponentsAdd) {
  const linearize::LinearSystem s = TwoWheelMass();
  const RandomOutput disp{{"z", Eigen::RowVectorXd::Ones(1), Eigen::RowVectorXd()}, 0};
  const std::vector<double> f = {0.5, 2.0, 8.0};
  const auto front = [](double) { return 1e-6; };
  const auto rear = [](double) { return 3e-6; };
  const RandomResponse both = SolveRandomResponse(
      s, {disp}, f, {{"a", Eigen::Vector2d(1, 0), front}, {"b", Eigen::Vector2d(0, 1), rear}}, kSpeed);
  ASSERT_TRUE(both.ok());
  for (size_t k = 0; k < f.size(); ++k) {
    const double w = 2 * M_PI * f[k];
    const double t2 = std::norm(Complex(kK, w * kC) / Complex(kK - kMass * w * w, w * kC));
    // Each wheel carries half the transmissibility: |T/2|² per unit input.
    EXPECT_NEAR(both.psd(0, k), 0.25 * t2 * (1e-6 + 3e-6), 1e-10 * t2 * 1e-6) << f[k];
  }
}

TEST(RandomResponseTest, BadInputIsAStatus) {
  const linearize::LinearSystem s = TwoWheelMass();
  const RandomOutput disp{{"z", Eigen::RowVectorXd::Ones(1), Eigen::RowVectorXd()}, 0};
  EXPECT_FALSE(SolveRandomResponse(s, {disp}, {1.0}, {{"v", Eigen::VectorXd::Ones(3), WhitePsd}}, kSpeed).ok());
  EXPECT_FALSE(SolveRandomResponse(s, {disp}, {1.0}, {{"v", Eigen::VectorXd::Ones(2), WhitePsd}}, 0.0).ok());
  const auto negative = [](double) { return -1.0; };
  EXPECT_FALSE(SolveRandomResponse(s, {disp}, {1.0}, {{"v", Eigen::VectorXd::Ones(2), negative}}, kSpeed).ok());
}

}  // namespace
}  // namespace railfreq::analysis
