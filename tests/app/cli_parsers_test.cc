// The command-line parsers of the study programs (moved here with the parsers from the
// studies' tests: stability --speeds/--critical, psd --speed, timesim --initial,
// --speed-ramp and --ramp-speeds).
#include "app/cli_parsers.h"

#include <optional>
#include <stdexcept>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "support/compare_matrices.h"

namespace railfreq::app {
namespace {

using testing::CompareRelative;

TEST(CliParsersTest, ParseSpeedRangeChecksItsText) {
  const studies::SpeedRange r = ParseSpeedRange("10:120:2.5", true, "--speeds");
  EXPECT_EQ(r.min_mps, 10.0);
  EXPECT_EQ(r.max_mps, 120.0);
  EXPECT_EQ(r.step_mps, 2.5);
  EXPECT_EQ(ParseSpeedRange("10:20", false, "--critical").step_mps, 1.0);
  EXPECT_THROW(ParseSpeedRange("10:20", true, "--speeds"), std::invalid_argument);
  EXPECT_THROW(ParseSpeedRange("20:10:1", true, "--speeds"), std::invalid_argument);
  EXPECT_THROW(ParseSpeedRange("0:10:1", true, "--speeds"), std::invalid_argument);
  EXPECT_THROW(ParseSpeedRange("a:10:1", true, "--speeds"), std::invalid_argument);
}

TEST(CliParsersTest, SpeedWithUnits) {
  EXPECT_TRUE(CompareRelative(ParseSpeedWithUnit("200km/h", "--speed"), 200 / 3.6, 1e-15));
  EXPECT_TRUE(CompareRelative(ParseSpeedWithUnit("125mph", "--speed"), 125 * 0.44704, 1e-15));
  EXPECT_EQ(ParseSpeedWithUnit("55", "--speed"), 55.0);
  EXPECT_EQ(ParseSpeedWithUnit("55m/s", "--speed"), 55.0);
  EXPECT_THROW(ParseSpeedWithUnit("fast", "--speed"), std::invalid_argument);
  EXPECT_THROW(ParseSpeedWithUnit("55knots", "--speed"), std::invalid_argument);
  EXPECT_THROW(ParseSpeedWithUnit("-3", "--speed"), std::invalid_argument);
}

TEST(CliParsersTest, InitialAndSpeedRampAreClearErrors) {
  EXPECT_THROW(ParseInitial("WS.y"), std::invalid_argument);
  EXPECT_THROW(ParseInitial("WS.y=abc"), std::invalid_argument);
  EXPECT_EQ(ParseInitial("WS.y=0.002").second, 0.002);
  // 1 m or rad is the limit (timesim/run_limits.h): 1e300 used to reach the integrator.
  EXPECT_EQ(ParseInitial("WS.y=-1").second, -1.0);
  EXPECT_THAT([] { ParseInitial("WS.y=1e300"); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr("plausibility limit of 1 m or rad")));
  EXPECT_THROW(ParseSpeedRamp("40"), std::invalid_argument);
  EXPECT_EQ(ParseSpeedRamp("36km/h:20").first, 10.0);
  std::optional<double> t;
  EXPECT_EQ(ParseSpeedRamp("30:60:15", &t).second, 60.0);
  ASSERT_TRUE(t.has_value());
  EXPECT_EQ(*t, 15.0);
  EXPECT_THROW(ParseSpeedRamp("30:60:-1", &t), std::invalid_argument);
  EXPECT_THROW(ParseSpeedRamp("30:60:x", &t), std::invalid_argument);
}

TEST(CliParsersTest, RampSpeedsNeedThreeFields) {
  studies::CriticalRampOptions o;
  o.v_max_mps = 50.0;
  o.v_min_mps = 60.0;
  EXPECT_THROW(ParseRampSpeeds("40:90", &o), std::invalid_argument);
  ParseRampSpeeds("40:90:120", &o);
  EXPECT_DOUBLE_EQ(*o.v_up_start_mps, 90.0);
}

}  // namespace
}  // namespace railfreq::app
