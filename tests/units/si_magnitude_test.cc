// The accepted magnitudes of a value in SI (units/si_magnitude.h) and the wording of a refusal.
#include "railfreq/units/si_magnitude.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace railfreq::units {
namespace {

TEST(SiMagnitudeTest, ZeroAndTheClosedIntervalAreAccepted) {
  EXPECT_TRUE(AcceptedSiMagnitude(0.0));
  EXPECT_TRUE(AcceptedSiMagnitude(-0.0));
  EXPECT_TRUE(AcceptedSiMagnitude(1e100));
  EXPECT_TRUE(AcceptedSiMagnitude(-1e100));
  EXPECT_TRUE(AcceptedSiMagnitude(1e-100));
  EXPECT_TRUE(AcceptedSiMagnitude(2.1e11));  // steel's Young's modulus, Pa
}

TEST(SiMagnitudeTest, OverflowDenormalsAndTheOutsideAreRefused) {
  EXPECT_FALSE(AcceptedSiMagnitude(std::nextafter(1e100, 1e101)));
  EXPECT_FALSE(AcceptedSiMagnitude(std::nextafter(1e-100, 0.0)));
  EXPECT_FALSE(AcceptedSiMagnitude(std::numeric_limits<double>::infinity()));
  EXPECT_FALSE(AcceptedSiMagnitude(-std::numeric_limits<double>::infinity()));
  EXPECT_FALSE(AcceptedSiMagnitude(std::numeric_limits<double>::quiet_NaN()));
  EXPECT_FALSE(AcceptedSiMagnitude(std::numeric_limits<double>::denorm_min()));
  EXPECT_FALSE(AcceptedSiMagnitude(1e-320));
}

TEST(SiMagnitudeTest, ProblemNamesTheDeckAndTheSiValue) {
  const double inf = std::numeric_limits<double>::infinity();
  // W2 1e308 lb: 1e308 x 4.448 N overflows before the division by g (robustness #22).
  EXPECT_EQ(SiMagnitudeProblem(Quantity::kWeight, UnitSystem::kUs, 1e308, inf),
            "1e+308 lb is inf kg in SI, beyond the limit of 1e+100 on the magnitude of a value "
            "in SI");
  // Same unit in the deck and in SI: the value once.
  EXPECT_EQ(SiMagnitudeProblem(Quantity::kStiffness, UnitSystem::kSi, 1e200, 1e200),
            "1e+200 N/m is beyond the limit of 1e+100 on the magnitude of a value in SI");
  EXPECT_EQ(SiMagnitudeProblem(Quantity::kFrequency, UnitSystem::kUs, 1e-320, 1e-320),
            "1e-320 Hz is below the limit of 1e-100 on the magnitude of a value in SI (other "
            "than 0)");
  EXPECT_EQ(SiMagnitudeProblem(Quantity::kDimensionless, UnitSystem::kUs, -1e101, -1e101),
            "-1e+101 is beyond the limit of 1e+100 on the magnitude of a value in SI");
  EXPECT_EQ(SiMagnitudeProblem(Quantity::kStiffness, UnitSystem::kUs, 1.0, 175.1), "");
}

}  // namespace
}  // namespace railfreq::units
