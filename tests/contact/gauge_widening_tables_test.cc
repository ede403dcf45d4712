// The widened-gauge contact tables (S1002 on UIC60 1:40, 1435/1360): which widenings are
// tabulated and with what range, and the geometry: a gauge widened by w moves each rail out
// by w/2, so the tread → flange root jump (δ passing 0.2 rad, 5.4 mm on the nominal gauge) and
// the root → flank jump (δ passing 0.8 rad, 7.0 mm) of the left wheel move out by w/2, node for
// node (the right wheel is then on its tread, the pose's roll changes by < 1e-4 rad).
#include "railfreq/contact/gauge_widening_tables.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

#include "support/manchester_profiles.h"

namespace railfreq::contact {
namespace {

using testing::S1002OnUic60;

// The first node y ≥ 0 where the left wheel's contact angle exceeds `angle` (m).
double FirstNodeAbove(const ContactLookupTable& t, double angle) {
  for (double y : t.y()) {
    if (y >= 0.0 && t.Evaluate(y).wheel[0].contact_angle_rad > angle) return y;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

TEST(GaugeWideningTablesTest, TablesCoverTheRangeAtTheStepWithTheirOwnRange) {
  const WheelsetTrackSetup s = S1002OnUic60();
  EXPECT_TRUE(ComputeGaugeWideningTables(s, 0.0, 0.0).empty());
  // [−3, 1] mm rounds out to −4 … 2 mm; the nominal 0 is the caller's.
  const std::vector<GaugeWideningTable> t = ComputeGaugeWideningTables(s, -0.003, 0.001);
  ASSERT_EQ(t.size(), 3u);
  EXPECT_NEAR(t[0].widening_m, -0.004, 1e-15);
  EXPECT_NEAR(t[1].widening_m, -0.002, 1e-15);
  EXPECT_NEAR(t[2].widening_m, 0.002, 1e-15);
  // Half range y_max + w/2: 10, 11 and 13 mm (the default 12 mm, step 0.1 mm).
  EXPECT_NEAR(t[0].table->half_range_m(), 0.010, 1e-12);
  EXPECT_NEAR(t[1].table->half_range_m(), 0.011, 1e-12);
  EXPECT_NEAR(t[2].table->half_range_m(), 0.013, 1e-12);
  // A bound on a node is that node, not the next.
  EXPECT_EQ(ComputeGaugeWideningTables(s, 0.0, 0.004).size(), 2u);
}

TEST(GaugeWideningTablesTest, FlangeJumpsMoveOutByHalfTheWidening) {
  const WheelsetTrackSetup s = S1002OnUic60();
  const ContactLookupTable nominal = ContactLookupTable::Compute(ContactGeometry(s));
  const double root = FirstNodeAbove(nominal, 0.2), flank = FirstNodeAbove(nominal, 0.8);
  EXPECT_NEAR(root, 0.0054, 1e-9);
  EXPECT_NEAR(flank, 0.0070, 1e-9);
  const std::vector<GaugeWideningTable> t = ComputeGaugeWideningTables(s, 0.024, 0.026);
  ASSERT_EQ(t.size(), 2u);
  for (const GaugeWideningTable& g : t) {
    EXPECT_NEAR(FirstNodeAbove(*g.table, 0.2) - root, 0.5 * g.widening_m, 1e-9) << g.widening_m;
    EXPECT_NEAR(FirstNodeAbove(*g.table, 0.8) - flank, 0.5 * g.widening_m, 1e-9) << g.widening_m;
    // The centred wheelset's contacts move out to the field side: smaller radii.
    EXPECT_LT(g.table->CentredRollingRadius(), nominal.CentredRollingRadius() - 1e-4);
    EXPECT_EQ(g.table->num_patches(0), 2);   // the tread → flange root cut is found again
  }
}

TEST(GaugeWideningTablesTest, BadRangesAreRefused) {
  const WheelsetTrackSetup s = S1002OnUic60();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(ComputeGaugeWideningTables(s, nan, 0.01), std::invalid_argument);
  EXPECT_THROW(ComputeGaugeWideningTables(s, 0.0, std::numeric_limits<double>::infinity()), std::invalid_argument);
  EXPECT_THROW(ComputeGaugeWideningTables(s, 0.01, 0.0), std::invalid_argument);
  EXPECT_THROW(ComputeGaugeWideningTables(s, 0.0, kMaxGaugeWideningM + 1e-3), std::invalid_argument);
  EXPECT_THROW(ComputeGaugeWideningTables(s, -kMaxGaugeNarrowingM - 1e-3, 0.0), std::invalid_argument);
  try {
    ComputeGaugeWideningTables(s, 0.0, 0.1);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("100 mm"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace railfreq::contact
