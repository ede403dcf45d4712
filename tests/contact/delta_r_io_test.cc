// Δr file reader on implausible files (robustness, issue 15): non-finite values with their
// column, |Δr| and y extents beyond the limits, and a one-column grid whose start (not its
// step) is not finite.
#include "railfreq/contact/delta_r_io.h"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

namespace railfreq::contact {
namespace {

std::string ErrorOf(const std::string& text, const DeltaRGrid& grid = {}) {
  try {
    ParseDeltaRTable(text, "d.dat", grid);
  } catch (const ProfileError& e) {
    return e.what();
  }
  return "no error";
}

bool Contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

TEST(DeltaRIoTest, NonFiniteValuesAreLocatedWithTheirColumn) {
  EXPECT_EQ(ErrorOf("-1 -0.1\n1  nan\n"), "d.dat:2:4: error: Δr value \"nan\" is not a finite number");
  EXPECT_EQ(ErrorOf("-1 -0.1\ninf 0.1\n"), "d.dat:2:1: error: y value \"inf\" is not a finite number");
}

TEST(DeltaRIoTest, ValuesAndExtentsBeyondTheLimits) {
  // Δr in µm read as mm: 150 mm is beyond any flange.
  const std::string dr = ErrorOf("-1 -0.1\n0 0\n1 150\n");
  EXPECT_TRUE(Contains(dr, "d.dat:3:3: error: |Δr| = 150 mm is more than the limit 100 mm")) << dr;
  EXPECT_TRUE(Contains(dr, "is the file in mm?")) << dr;
  // y in µm: −10000 … 10000 mm.
  const std::string y = ErrorOf("-10000 -0.1\n0 0\n10000 0.1\n");
  EXPECT_TRUE(Contains(y, "d.dat:3: error: the Δr function spans 20000 mm in y")) << y;
  EXPECT_TRUE(Contains(y, "more than the limit 200 mm")) << y;
  EXPECT_EQ(ErrorOf("-100 -0.1\n0 0\n100 0.1\n"), "no error");
  // A one-column grid that reaches 1 km: the step was meant in mm.
  const std::string g = ErrorOf("-0.1\n0\n0.1\n", {-1.0, 1000.0});
  EXPECT_TRUE(Contains(g, "d.dat: error: the grid (y start -1000 mm, y step 1e+06 mm, 3 values)"))
      << g;
}

TEST(DeltaRIoTest, NonFiniteGridStartIsNamedNotTheStep) {
  // Before: "the y step must be positive and finite, got 0.1 mm" for a NaN start.
  const std::string m = ErrorOf("-0.1\n0\n0.1\n", {std::nan(""), 1e-4});
  EXPECT_EQ(m, "d.dat: error: the y start must be finite, got nan mm");
  // A step below the start's round-off (the grid did not increase: std::invalid_argument,
  // exit 1 without a location before), or a denormal one (fuzz/regressions/delta_r: the
  // conicity's 2a³/3 underflowed to 0, tan γe NaN): below the 1 nm minimum.
  const std::string tiny = ErrorOf("-0.1\n0\n0.1\n", {0.1, 1e-30});
  EXPECT_EQ(tiny, "d.dat: error: the y step 1e-27 mm is below the minimum 1e-06 mm") << tiny;
  EXPECT_TRUE(Contains(ErrorOf("-0.1\n0\n", {1e-320, 1e-320}), "mm is below the minimum 1e-06 mm"));
  EXPECT_EQ(ErrorOf("-0.1\n0\n0.1\n", {-1e-4, 1e-9}), "no error");
  EXPECT_EQ(ErrorOf("0 -0.1\n1e-7 0\n"),
            "d.dat:2: error: y = 1e-07 mm is less than the minimum increment 1e-06 mm above the "
            "previous line's 0 mm");
  // A grid from -1e300 m (fuzz/regressions/delta_r/grid_1e300_first_moment_nan).
  EXPECT_TRUE(Contains(ErrorOf("-0.1\n0\n0.1\n", {-1e300, 1e300}), "|y start| and the span"));
  EXPECT_EQ(ErrorOf("-0.1\n0\n0.1\n", {-1e-4, std::nan("")}),
            "d.dat: error: the y step must be positive and finite, got nan mm");
}

}  // namespace
}  // namespace railfreq::contact
