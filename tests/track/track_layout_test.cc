// Track layouts (track/track_layout.h): the clothoid's heading and position against their
// closed forms (Fresnel series), the rounding's moving average at a kink by hand, the cant's
// roll and its derivatives against central differences, the rails' shapes, the CSV files.
#include "railfreq/track/track_layout.h"

#include <cmath>
#include <fstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "railfreq/track/track_layout_io.h"
#include "support/compare_matrices.h"
#include "support/scratch_files.h"

namespace railfreq::track {
namespace {

using testing::CompareMatrices;
using testing::kFiniteDifferenceTol;
using testing::kRoundoffTol;
using testing::kTightTol;

// A clothoid from straight (s = 0) to κ1 at s = L, then the curve.
TrackLayout Clothoid(double k1, double l, double cant, double rounding) {
  return TrackLayout({{0.0, 0.0, 0.0}, {l, k1, cant}, {l + 100.0, k1, cant}}, rounding);
}

TEST(TrackLayoutTest, StraightByDefault) {
  const TrackLayout t;
  EXPECT_FALSE(t.HasCentreLine());
  const CentreLinePoint p = t.At(12.0);
  EXPECT_EQ(p.curvature_1_per_m, 0.0);
  EXPECT_EQ(p.roll_rad, 0.0);
  EXPECT_TRUE(CompareMatrices(t.RelativePosition(3.0, -7.0), Eigen::Vector2d(-10.0, 0.0), kRoundoffTol));
}

TEST(TrackLayoutTest, ClothoidHeadingAndPositionAreTheFresnelSeries) {
  const double k1 = 1.0 / 150.0, l = 30.0;
  const TrackLayout t = Clothoid(k1, l, 0.0, 0.0);
  // κ = k1 s/L, ψ = k1 s²/(2L) on the transition; beyond it ψ = k1 L/2 + k1 (s − L).
  EXPECT_NEAR(t.At(12.0).curvature_1_per_m, k1 * 12.0 / l, 1e-15);
  EXPECT_NEAR(t.At(12.0).curvature_slope, k1 / l, 1e-15);
  EXPECT_NEAR(t.At(12.0).heading_rad, k1 * 144.0 / (2.0 * l), 1e-14);
  EXPECT_NEAR(t.At(50.0).heading_rad, k1 * l / 2.0 + k1 * 20.0, 1e-14);
  EXPECT_NEAR(t.At(-5.0).heading_rad, 0.0, 1e-15);
  // (x, y) = ∫ (cos aσ², sin aσ²), a = k1/(2L): x = L − a²L⁵/10 + a⁴L⁹/216 − a⁶L¹³/9360,
  // y = aL³/3 − a³L⁷/42 + a⁵L¹¹/1320 − a⁷L¹⁵/75600 (the next terms are below 1e-13 m here).
  const double a = k1 / (2.0 * l);
  const Eigen::Vector2d expected(l - a * a * std::pow(l, 5) / 10.0 + std::pow(a, 4) * std::pow(l, 9) / 216.0 -
                                     std::pow(a, 6) * std::pow(l, 13) / 9360.0,
                                 a * std::pow(l, 3) / 3.0 - std::pow(a, 3) * std::pow(l, 7) / 42.0 +
                                     std::pow(a, 5) * std::pow(l, 11) / 1320.0 -
                                     std::pow(a, 7) * std::pow(l, 15) / 75600.0);
  EXPECT_TRUE(CompareMatrices(t.RelativePosition(0.0, l), expected, 1e-11));
  // A circular arc from s0: (sin κΔ/κ, (1 − cos κΔ)/κ).
  const double d = 40.0;
  EXPECT_TRUE(CompareMatrices(t.RelativePosition(50.0, 50.0 + d),
                              Eigen::Vector2d(std::sin(k1 * d) / k1, (1.0 - std::cos(k1 * d)) / k1), 1e-12));
}

TEST(TrackLayoutTest, RoundingIsTheMovingAverageAtTheKinks) {
  const double k1 = 1.0 / 150.0, l = 30.0, r = 4.0;
  const TrackLayout sharp = Clothoid(k1, l, 0.0, 0.0), round = Clothoid(k1, l, 0.0, r);
  // At the kink s = 0: (1/r) ∫_0^{r/2} k1 s/L ds = k1 r/(8L); slope (κ(r/2) − 0)/r = k1/(2L).
  EXPECT_NEAR(round.At(0.0).curvature_1_per_m, k1 * r / (8.0 * l), 1e-16);
  EXPECT_NEAR(round.At(0.0).curvature_slope, k1 / (2.0 * l), 1e-15);
  EXPECT_NEAR(round.At(0.0).cant_m, 0.0, 1e-16);
  // Away from the kinks by more than r/2: unchanged; the heading differences are kept.
  for (double s : {-10.0, 10.0, 20.0, 40.0, 90.0}) {
    EXPECT_NEAR(round.At(s).curvature_1_per_m, sharp.At(s).curvature_1_per_m, 1e-16) << s;
  }
  EXPECT_NEAR(round.At(90.0).heading_rad - round.At(40.0).heading_rad,
              sharp.At(90.0).heading_rad - sharp.At(40.0).heading_rad, 1e-14);
  // Inside the rounding: κ̄' is the central difference of κ̄, κ̄ that of the heading.
  const double s = l + 0.7, h = 1e-4;
  EXPECT_NEAR(round.At(s).curvature_slope,
              (round.At(s + h).curvature_1_per_m - round.At(s - h).curvature_1_per_m) / (2 * h), 1e-9);
  EXPECT_NEAR(round.At(s).curvature_1_per_m, (round.At(s + h).heading_rad - round.At(s - h).heading_rad) / (2 * h),
              1e-10);
}

TEST(TrackLayoutTest, CantRollAndItsDerivatives) {
  const double l = 30.0, c1 = -0.1, r = 3.0;   // a left curve's 100 mm cant raises the right rail
  const TrackLayout t = Clothoid(1.0 / 150.0, l, c1, r);
  EXPECT_NEAR(t.At(60.0).roll_rad, std::asin(c1 / 1.5), 1e-15);
  EXPECT_NEAR(t.At(15.0).roll_rad, std::asin(c1 / 2 / 1.5), 1e-15);
  for (double s : {0.3, 15.0, l - 0.5, l + 1.2}) {
    const double h = 1e-4;
    const CentreLinePoint p = t.At(s), pp = t.At(s + h), pm = t.At(s - h);
    EXPECT_NEAR(p.roll_slope, (pp.roll_rad - pm.roll_rad) / (2 * h), 1e-10) << s;
    EXPECT_NEAR(p.roll_curvature, (pp.roll_slope - pm.roll_slope) / (2 * h), 1e-8) << s;
  }
  // At the start's kink, by hand: c̄ = c1 r/(8L), c̄' = c1/(2L), c̄'' = c1/(L r); u = c̄/2b,
  // θ = asin u, θ' = u'/cos θ, θ'' = (u'' + u θ'²)/cos θ.
  const double u = c1 * r / (8 * l) / 1.5, u1 = c1 / (2 * l) / 1.5, u2 = c1 / (l * r) / 1.5;
  const double th = std::asin(u), th1 = u1 / std::cos(th);
  EXPECT_NEAR(t.At(0.0).cant_m, c1 * r / (8 * l), 1e-17);
  EXPECT_NEAR(t.At(0.0).roll_slope, th1, 1e-15);
  EXPECT_NEAR(t.At(0.0).roll_curvature, (u2 + u * th1 * th1) / std::cos(th), 1e-15);
}

TEST(TrackLayoutTest, RailShapes) {
  TrackLayout t;
  RailIrregularity dip;
  dip.rail = RailSide::kRight;
  dip.direction = RailDirection::kVertical;
  dip.shape = IrregularityShape::kDip;
  dip.amplitude_m = -0.02;
  dip.start_m = 10.0;
  dip.length_m = 4.0;
  t.AddIrregularity(dip);
  RailIrregularity gauge;
  gauge.rail = RailSide::kGauge;
  gauge.shape = IrregularityShape::kRamp;
  gauge.amplitude_m = 0.0254;
  gauge.start_m = 0.0;
  gauge.length_m = 5.0;
  t.AddIrregularity(gauge);
  RailIrregularity sine;
  sine.rail = RailSide::kBoth;
  sine.shape = IrregularityShape::kSine;
  sine.amplitude_m = 0.01;
  sine.wavelength_m = 20.0;
  sine.start_m = 50.0;
  sine.length_m = 40.0;
  t.AddIrregularity(sine);
  const RailOffsets at_dip = t.Rails(12.0);
  EXPECT_NEAR(at_dip.value[3], -0.02, 1e-16);                       // the bottom of the dip
  EXPECT_NEAR(t.Rails(11.0).value[3], -0.01, 1e-16);
  EXPECT_NEAR(t.Rails(11.0).slope[3], -0.01, 1e-16);                // 2a/L down, then up
  EXPECT_NEAR(t.Rails(13.0).slope[3], 0.01, 1e-16);
  EXPECT_EQ(t.Rails(15.0).value[3], 0.0);
  EXPECT_NEAR(at_dip.gauge_widening(), 0.0254, 1e-15);              // full width beyond the ramp
  EXPECT_NEAR(t.Rails(2.5).value[0], 0.0254 / 4.0, 1e-16);          // left +w/2 half-way up the ramp
  EXPECT_NEAR(t.Rails(2.5).value[2], -0.0254 / 4.0, 1e-16);
  // Both rails move with the sine: the alignment; the gauge alone moves them apart.
  EXPECT_NEAR(t.Rails(55.0).alignment(), 0.01, 1e-15);
  EXPECT_NEAR(t.Rails(55.0).gauge_widening(), 0.0254, 1e-15);
  EXPECT_NEAR(t.Rails(55.0).slope[0], 0.0, 1e-15);   // the crest
  EXPECT_NEAR(t.Rails(50.0).slope[0], 0.01 * 2 * M_PI / 20.0, 1e-15);
  EXPECT_NEAR(t.Rails(95.0).alignment(), 0.0, 1e-16);
}

// The gauge widening bounds against the widening sampled every 1 mm of s: sound, and exact
// for shapes that do not overlap; the rail file's rows count, BOTH does not.
TEST(TrackLayoutTest, GaugeWideningBoundsHoldTheSampledRange) {
  TrackLayout t({{0.0, 0.0, 0.0}}, 0.0);
  double lo = 1.0, hi = -1.0;
  t.GaugeWideningBounds(&lo, &hi);
  EXPECT_EQ(lo, 0.0);
  EXPECT_EQ(hi, 0.0);
  auto add = [&](RailSide side, IrregularityShape shape, double a, double s0) {
    RailIrregularity r;
    r.rail = side;
    r.shape = shape;
    r.amplitude_m = a;
    r.start_m = s0;
    r.length_m = 10.0;
    r.wavelength_m = 5.0;
    t.AddIrregularity(r);
  };
  add(RailSide::kGauge, IrregularityShape::kCosineRamp, 0.0254, 0.0);
  add(RailSide::kBoth, IrregularityShape::kSine, 0.01, 20.0);     // moves both rails: no widening
  add(RailSide::kLeft, IrregularityShape::kSine, 0.003, 40.0);    // ±3 mm
  add(RailSide::kRight, IrregularityShape::kDip, 0.004, 60.0);    // the right rail out: −4 mm
  RailTable file;
  file.s_m = {80.0, 85.0, 90.0};
  file.offsets_m = {Eigen::Vector4d::Zero(), Eigen::Vector4d(0.001, 0.0, -0.002, 0.0), Eigen::Vector4d::Zero()};
  t.SetRailTable(file);
  t.GaugeWideningBounds(&lo, &hi);
  double sampled_lo = 0.0, sampled_hi = 0.0;
  for (double s = -5.0; s <= 100.0; s += 1e-3) {
    sampled_lo = std::min(sampled_lo, t.Rails(s).gauge_widening());
    sampled_hi = std::max(sampled_hi, t.Rails(s).gauge_widening());
  }
  EXPECT_LE(lo, sampled_lo);
  EXPECT_GE(hi, sampled_hi);
  EXPECT_NEAR(sampled_hi, 0.0254 + 0.003, 1e-9);   // the left sine's crest on the widened gauge
  EXPECT_NEAR(hi, 0.0254 + 0.003 + 0.003, 1e-15);  // the bound adds the file's 3 mm (not overlapping)
  EXPECT_NEAR(lo, -0.003 - 0.004, 1e-15);          // the sine's trough and the dip: a sound bound
  EXPECT_NEAR(sampled_lo, 0.0, 1e-12);             // (they lie on the widened gauge)
}

TEST(TrackLayoutTest, BadValuesAreRejected) {
  EXPECT_THROW(TrackLayout({}, 1.0), std::invalid_argument);
  EXPECT_THROW(TrackLayout({{0, 0, 0}, {0, 0.01, 0}}, 1.0), std::invalid_argument);   // s repeats
  EXPECT_THROW(TrackLayout({{0, 2.0, 0}}, 1.0), std::invalid_argument);              // R < 1 m
  EXPECT_THROW(TrackLayout({{0, 0, 0.8}}, 1.0), std::invalid_argument);              // cant ≥ b
  EXPECT_THROW(TrackLayout({{0, 0, 0}}, -1.0), std::invalid_argument);
  EXPECT_THROW(TrackLayout({{0, NAN, 0}}, 1.0), std::invalid_argument);
  TrackLayout t;
  RailIrregularity r;
  r.length_m = 0.0;
  EXPECT_THROW(t.AddIrregularity(r), std::invalid_argument);
  r.length_m = 1.0;
  r.wavelength_m = 0.0;
  EXPECT_THROW(t.AddIrregularity(r), std::invalid_argument);   // a sine without a wavelength
}

TEST(TrackLayoutIoTest, ReadsAndLocatesErrors) {
  testing::ScratchDirectory dir("layout_io");
  const std::string good = (dir.path() / "l.csv").string(), bad = (dir.path() / "b.csv").string();
  std::ofstream(good) << "# a transition\ns_m,curvature_1_per_m,crosslevel_m\n0,0,0\n30, 0.006667, -0.1\n";
  const std::vector<LayoutPoint> p = ReadLayoutPoints(good);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[1].s_m, 30.0);
  EXPECT_EQ(p[1].cant_m, -0.1);
  std::ofstream(bad) << "s_m,curvature_1_per_m,crosslevel_m\n0,0,0\n30,x1,0\n";
  try {
    ReadLayoutPoints(bad);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), bad + ":3:4: curvature_1_per_m: expected a finite number, got 'x1'");
  }
  std::ofstream(bad) << "s,curvature_1_per_m,crosslevel_m\n0,0,0\n";
  EXPECT_THROW(ReadLayoutPoints(bad), std::invalid_argument);
  std::ofstream(bad) << "s_m,y_left_m,z_left_m,y_right_m,z_right_m\n0,0,0,0,0\n1,0.001,0,0,0\n1,0,0,0,0\n";
  EXPECT_THROW(ReadRailTable(bad), std::invalid_argument);   // s does not increase
  EXPECT_THROW(ReadRailTable((dir.path() / "none.csv").string()), std::invalid_argument);
}

}  // namespace
}  // namespace railfreq::track
