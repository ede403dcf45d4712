// SpeedProfile against an independent integration of ds/dt = V(s) (classical Runge–Kutta on
// the linear interpolant of the points, 1 ms steps), and its own consistency: the speed is
// V at the position, the acceleration the derivative of the speed, t(s(t)) = t, the path the
// integral of the speed.
#include "railfreq/track/speed_profile.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

namespace railfreq::track {
namespace {

// s(T) from s(0) = 0 by RK4 on ds/dt = V(s) (the interpolant, independent of the closed form).
double IntegratePath(const SpeedProfile& p, double t_end) {
  const int n = static_cast<int>(std::round(t_end / 1e-3));
  const double h = t_end / n;
  double s = 0.0;
  for (int i = 0; i < n; ++i) {
    const double k1 = p.SpeedAt(s), k2 = p.SpeedAt(s + 0.5 * h * k1), k3 = p.SpeedAt(s + 0.5 * h * k2),
                 k4 = p.SpeedAt(s + h * k3);
    s += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  return s;
}

TEST(SpeedProfileTest, PathIsTheSolutionOfDsDtEqualsVOfS) {
  // Braking from 25 m/s at s = 20 m to 4.4 m/s at s = 120 m, holding, then accelerating;
  // the first point behind the start (the run starts at 25 m/s).
  const SpeedProfile p({-10.0, 20.0, 120.0, 150.0, 200.0}, {25.0, 25.0, 4.4, 4.4, 12.0});
  EXPECT_EQ(p.Speed(0.0), 25.0);
  EXPECT_NEAR(p.TimeAt(20.0), 20.0 / 25.0, 1e-15);
  // On the braking piece k = −0.206 1/s: t(120) − t(20) = ln(4.4/25)/k.
  EXPECT_NEAR(p.TimeAt(120.0) - p.TimeAt(20.0), std::log(4.4 / 25.0) / ((4.4 - 25.0) / 100.0), 1e-12);
  for (double t : {0.3, 0.8, 2.0, 5.0, 9.0, 15.0, 22.0, 30.0}) {
    const double s = p.Path(t);
    // RK4's error at 1 ms is O(h^4); across the kinks of V(s) O(h^2) per kink: 1e-6 m bounds both.
    EXPECT_NEAR(s, IntegratePath(p, t), 1e-6) << t;
    EXPECT_NEAR(p.Speed(t), p.SpeedAt(s), 1e-12 * p.Speed(t)) << t;
    EXPECT_NEAR(p.TimeAt(s), t, 1e-12 * t) << t;
    const double h = 1e-6;
    if (std::abs(p.Speed(t + h) - 2.0 * p.Speed(t) + p.Speed(t - h)) < 1e-9) {   // not at a kink
      EXPECT_NEAR(p.Acceleration(t), (p.Speed(t + h) - p.Speed(t - h)) / (2.0 * h), 1e-6) << t;
    }
  }
  EXPECT_LT(p.Acceleration(3.0), -1.0);                  // braking at k V
  EXPECT_EQ(p.Acceleration(p.TimeAt(130.0)), 0.0);       // holding 4.4 m/s
  EXPECT_EQ(p.Speed(1e4), 12.0);                         // beyond the last point
  EXPECT_EQ(p.min_speed_mps(), 4.4);
  EXPECT_EQ(p.max_speed_mps(), 25.0);
}

TEST(SpeedProfileTest, StartBetweenPointsAndAConstantProfile) {
  const SpeedProfile p({-50.0, 50.0}, {10.0, 20.0});
  EXPECT_NEAR(p.Speed(0.0), 15.0, 1e-14);
  EXPECT_NEAR(p.Path(1.0), IntegratePath(p, 1.0), 1e-9);
  EXPECT_NEAR(p.Path(-1.0), -(15.0 / 0.1) * (1.0 - std::exp(-0.1)), 1e-12);   // behind the start
  const SpeedProfile one({5.0}, {7.0});
  EXPECT_EQ(one.Path(2.0), 14.0);
  EXPECT_EQ(one.Acceleration(2.0), 0.0);
}

TEST(SpeedProfileTest, BadPointsAreRefused) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(SpeedProfile({}, {}), std::invalid_argument);
  EXPECT_THROW(SpeedProfile({0.0, 1.0}, {1.0}), std::invalid_argument);
  EXPECT_THROW(SpeedProfile({0.0, 0.0}, {1.0, 2.0}), std::invalid_argument);
  EXPECT_THROW(SpeedProfile({0.0, nan}, {1.0, 2.0}), std::invalid_argument);
  EXPECT_THROW(SpeedProfile({0.0, 1.0}, {1.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(SpeedProfile({0.0, 1.0}, {1.0, std::numeric_limits<double>::infinity()}), std::invalid_argument);
  try {
    SpeedProfile({0.0, 10.0, 5.0}, {1.0, 2.0, 3.0});
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("point 3"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace railfreq::track
