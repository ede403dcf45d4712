// Profiles: interpolation, derivatives, curvature, rotation, the visible part, and the
// two-column and SIMPACK readers (conventions checked against the reference files).
#include "railfreq/contact/profile.h"

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "railfreq/contact/profile_io.h"
#include "support/compare_matrices.h"

namespace railfreq::contact {
namespace {

using testing::CompareRelative;
using testing::kRoundoffTol;
using testing::kTightTol;

const std::filesystem::path kShared = std::filesystem::path(RAILFREQ_SOURCE_DIR) / ".." / "shared";
const std::filesystem::path kEn15302 = kShared / "data" / "en15302";
const std::filesystem::path kProfiles = kShared / "data" / "profiles";

// A circle arc z = zc ± √(R² − y²) sampled every `step` over |y| ≤ half_width.
Profile Arc(double radius, double half_width, double step, bool crown,
            ProfileInterpolation interp = ProfileInterpolation::kMonotoneCubic) {
  std::vector<double> y, z;
  for (double v = -half_width; v <= half_width + 1e-12; v += step) {
    y.push_back(v);
    const double h = std::sqrt(radius * radius - v * v);
    z.push_back(crown ? h - radius : radius - h);
  }
  return Profile(y, z, interp, "arc");
}

TEST(ProfileTest, LinearInterpolationIsTheChord) {
  const Profile p({0.0, 1.0, 3.0}, {0.0, 2.0, 1.0}, ProfileInterpolation::kLinear);
  EXPECT_DOUBLE_EQ(p.Height(0.5), 1.0);
  EXPECT_DOUBLE_EQ(p.Slope(0.5), 2.0);
  EXPECT_DOUBLE_EQ(p.Height(2.0), 1.5);
  EXPECT_DOUBLE_EQ(p.Slope(2.0), -0.5);
  EXPECT_DOUBLE_EQ(p.Evaluate(2.0).second_derivative, 0.0);
  EXPECT_DOUBLE_EQ(p.Height(3.0), 1.0);  // the last knot belongs to the last interval
}

TEST(ProfileTest, MonotoneCubicReproducesAStraightLineExactly) {
  // Equal chord slopes: the weighted harmonic means and the end formula all give the
  // chord slope, so the Hermite cubic is the line itself.
  std::vector<double> y{-0.07, -0.05, -0.02, 0.0, 0.013, 0.04};
  std::vector<double> z;
  for (double v : y) z.push_back(0.025 * v - 0.001);
  const Profile p(y, z);
  for (double v = -0.07; v <= 0.04; v += 0.0011) {
    EXPECT_NEAR(p.Height(v), 0.025 * v - 0.001, 1e-17);
    EXPECT_NEAR(p.Slope(v), 0.025, 1e-15);
    EXPECT_NEAR(p.Evaluate(v).second_derivative, 0.0, 1e-11);
  }
}

TEST(ProfileTest, MonotoneCubicDoesNotOvershootAndIsC1) {
  // Step-like data: a natural spline would overshoot; pchip stays within each interval's
  // knot values (Fritsch–Carlson) and has a continuous slope at the knots.
  const std::vector<double> y{0.0, 1.0, 2.0, 2.2, 4.0, 5.0};
  const std::vector<double> z{0.0, 0.0, 1.0, 1.0, 1.05, 3.0};
  const Profile p(y, z);
  for (std::size_t k = 0; k + 1 < y.size(); ++k) {
    const double lo = std::min(z[k], z[k + 1]), hi = std::max(z[k], z[k + 1]);
    for (int i = 0; i <= 100; ++i) {
      const double v = y[k] + (y[k + 1] - y[k]) * i / 100.0;
      EXPECT_GE(p.Height(v), lo - 1e-15) << v;
      EXPECT_LE(p.Height(v), hi + 1e-15) << v;
    }
  }
  for (std::size_t k = 1; k + 1 < y.size(); ++k) {
    const double h = 1e-9;
    EXPECT_NEAR(p.Slope(y[k] - h), p.Slope(y[k] + h), 1e-6) << "knot " << k;
    EXPECT_NEAR(p.Height(y[k]), z[k], 1e-15);
  }
}

TEST(ProfileTest, CurvatureOfACircleAndItsSign) {
  // κ = z''/(1 + z'²)^{3/2} = ∓1/R for a crown / a valley of radius R, at any slope.
  const double r = 0.3;
  const Profile crown = Arc(r, 0.05, 1e-4, true);
  const Profile valley = Arc(r, 0.05, 1e-4, false);
  for (double v : {-0.04, -0.01, 0.0, 0.023, 0.045}) {
    EXPECT_TRUE(CompareRelative(crown.Curvature(v), -1.0 / r, 5e-4)) << v;
    EXPECT_TRUE(CompareRelative(valley.Curvature(v), 1.0 / r, 5e-4)) << v;
    EXPECT_NEAR(crown.Slope(v), -v / std::sqrt(r * r - v * v), 1e-6);
  }
}

TEST(ProfileTest, RejectsBadKnotsAndOutOfRange) {
  EXPECT_THROW(Profile({0.0}, {0.0}), std::invalid_argument);
  EXPECT_THROW(Profile({0.0, 1.0}, {0.0}), std::invalid_argument);
  EXPECT_THROW(Profile({0.0, 0.0, 1.0}, {0.0, 1.0, 2.0}), std::invalid_argument);
  EXPECT_THROW(Profile({0.0, NAN}, {0.0, 1.0}), std::invalid_argument);
  // Knots closer than kMinProfileStepM: the chord slope 1/4e-307 overflows (the fuzz find
  // fuzz/regressions/profile/profile_nan_height_denormal_y gave a NaN height from it).
  EXPECT_THROW(Profile({-4.37e-307, 0.0, 0.01}, {0.0, 1e-3, 2e-3}), std::invalid_argument);
  EXPECT_THROW(Profile({0.0, 0.5e-10, 0.01}, {0.0, 0.0, 1e-3}), std::invalid_argument);
  EXPECT_NO_THROW(Profile({0.0, 1e-9, 0.01}, {0.0, 1e-6, 1e-3}));  // 1 nm: a file's resolution
  const Profile p({0.0, 1.0}, {0.0, 1.0});
  EXPECT_THROW(p.Height(1.0 + 1e-12), std::out_of_range);
  EXPECT_THROW(p.Height(-1e-12), std::out_of_range);
}

TEST(ProfileTest, RotationCantsASlopeAndKeepsCurvature) {
  // A flat rail canted by α = atan(1/40) has slope +1/40 (the head leans inwards, its
  // field side rises); a crown keeps its radius.
  const double alpha = std::atan(1.0 / 40.0);
  const Profile flat({-0.03, 0.0, 0.03}, {0.0, 0.0, 0.0}, ProfileInterpolation::kLinear);
  const Profile canted = RotateProfile(flat, alpha, true);
  EXPECT_NEAR(canted.Slope(0.01), 1.0 / 40.0, kRoundoffTol);
  EXPECT_NEAR(canted.Height(0.0), 0.0, 1e-18);
  const Profile crown = RotateProfile(Arc(0.3, 0.03, 1e-4, true), alpha, true);
  EXPECT_TRUE(CompareRelative(crown.Curvature(0.0075), -1.0 / 0.3, 5e-4));
  // The top of the canted crown moves R·sin α to the field side.
  EXPECT_NEAR(crown.Slope(0.3 * std::sin(alpha)), 0.0, 1e-4);
}

TEST(ProfileTest, VisiblePartDropsHiddenVerticalSidesAndRejectsOverhangs) {
  // A rail head with vertical sides (as uic60_true.prr): the sides are hidden below the
  // kept top.
  const std::vector<double> y{-0.03, -0.03, -0.03, -0.02, 0.0, 0.02, 0.03, 0.03};
  const std::vector<double> z{-0.03, -0.02, -0.01, -0.002, 0.0, -0.002, -0.01, -0.02};
  const VisiblePart part = VisibleProfilePart(y, z, /*rail=*/true);
  EXPECT_EQ(part.y_m.size(), 5u);
  EXPECT_EQ(part.dropped_before, 2);
  EXPECT_EQ(part.dropped_after, 1);
  EXPECT_DOUBLE_EQ(part.z_m.front(), -0.01);
  // The same points read in descending order give the same part.
  const VisiblePart reversed =
      VisibleProfilePart(std::vector<double>(y.rbegin(), y.rend()),
                         std::vector<double>(z.rbegin(), z.rend()), true);
  EXPECT_EQ(reversed.y_m, part.y_m);
  // A point folding back above the kept part is an error naming it.
  const std::vector<double> y2{-0.02, 0.0, 0.02, 0.01};
  const std::vector<double> z2{-0.002, 0.0, -0.002, -0.0005};
  try {
    VisibleProfilePart(y2, z2, true);
    FAIL() << "no exception";
  } catch (const ProfileShapeError& e) {
    EXPECT_EQ(e.point_index(), 3);
    EXPECT_EQ(e.fold_index(), 2);
  }
  // A wheel keeps the part visible from below (lowest point: the flange tip).
  const VisiblePart wheel =
      VisibleProfilePart({-0.07, -0.0699, -0.055, 0.0, 0.06}, {-0.009, -0.012, -0.028, 0.0, 0.003},
                         /*rail=*/false);
  EXPECT_EQ(wheel.y_m.size(), 5u);
}

TEST(ProfileTest, TwoColumnParserAndLocatedErrors) {
  const ProfilePoints p =
      ParseTwoColumnProfile("# y z\n-1.0  2.0\n\n 0.5\t-0.25\n1,3\n", "w.dat");
  ASSERT_EQ(p.y_m.size(), 3u);
  EXPECT_DOUBLE_EQ(p.y_m[0], -1e-3);
  EXPECT_DOUBLE_EQ(p.z_m[1], -0.25e-3);
  EXPECT_EQ(p.line[1], 4);
  auto message = [](const std::string& text) {
    try {
      ParseTwoColumnProfile(text, "w.dat");
    } catch (const ProfileError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("1 2\n3 x4\n"), "w.dat:2:3: error: z value \"x4\" is not a finite number");
  EXPECT_EQ(message("1 2\n3 4 5\n"), "w.dat:2: error: expected 2 numbers \"y z\" (mm), found 3 fields");
  EXPECT_EQ(message("1 2\n"), "w.dat: error: a profile needs at least 2 points \"y z\", found 1");
  EXPECT_EQ(message("1 2\n3 inf\n"), "w.dat:2:3: error: z value \"inf\" is not a finite number");
  // Mirroring options.
  const ProfilePoints m = ParseTwoColumnProfile("1 2\n3 4\n", "m.dat", {true, true});
  EXPECT_DOUBLE_EQ(m.y_m[0], -1e-3);
  EXPECT_DOUBLE_EQ(m.z_m[1], -4e-3);
}

TEST(ProfileTest, MissingFileIsAnError) {
  try {
    ReadProfile("/nonexistent/dir/wheel.dat", ProfileKind::kWheel);
    FAIL();
  } catch (const ProfileError& e) {
    EXPECT_EQ(e.line(), 0);
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/wheel.dat: error: cannot open"),
              std::string::npos)
        << e.what();
  }
}

const char* const kSimpackRail = R"(! a rail
header.begin
  version = 1
  type    = 0   ! rail
header.end
spline.begin
  type        = 1   ! of the original data: ignored
  shift.y     = +1.0
  shift.z     = -2.0
  mirror.y    = 1
  mirror.z    = 0
  units.len.f = 1000.
  units.ang.f = 1.
  point.begin
  ! y z
  -10.0   3.0
!  -5.0   9.0
    0.0   2.0  1.0
   10.0   3.0
  point.end
spline.end
)";

TEST(ProfileTest, SimpackParserAppliesTheHeader) {
  const ProfilePoints p = ParseSimpackProfile(kSimpackRail, "r.prr");
  ASSERT_TRUE(p.kind.has_value());
  EXPECT_EQ(*p.kind, ProfileKind::kRail);
  ASSERT_EQ(p.y_m.size(), 3u);  // the commented point is skipped
  // shift, mirror y, mm -> m, z down -> up:  y = −(y + 1), z = −(z − 2).
  EXPECT_DOUBLE_EQ(p.y_m[0], 9e-3);
  EXPECT_DOUBLE_EQ(p.z_m[0], -1e-3);
  EXPECT_DOUBLE_EQ(p.y_m[1], -1e-3);
  EXPECT_DOUBLE_EQ(p.z_m[1], 0.0);
  EXPECT_EQ(p.line[2], 19);
  const Profile prof = MakeProfile(p, ProfileKind::kRail);
  EXPECT_DOUBLE_EQ(prof.y_min(), -11e-3);
  EXPECT_THROW(MakeProfile(p, ProfileKind::kWheel), ProfileError);
}

TEST(ProfileTest, SimpackParserErrorsAreLocated) {
  auto message = [](std::string text) {
    try {
      ParseSimpackProfile(text, "x.prw");
    } catch (const ProfileError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  std::string t = kSimpackRail;
  EXPECT_EQ(message(std::string(t).replace(t.find("shift.z     = -2.0"), 18, "rotate = 0.01")),
            "x.prw:9: error: rotate != 0 is not supported (give the rail inclination instead)");
  EXPECT_EQ(message(std::string(t).replace(t.find("   10.0   3.0"), 13, "   10.0  3.0.1")),
            "x.prw:19:10: error: z value \"3.0.1\" is not a finite number");
  EXPECT_EQ(message(std::string(t).replace(t.find("  point.end"), 11, "")),
            "x.prw:14: error: 'point.begin' is not closed before 'spline.end' (line 21)");
  EXPECT_EQ(message(std::string(t).substr(0, t.find("  point.end"))),
            "x.prw:14: error: 'point.begin' is not closed before the end of the file");
  EXPECT_EQ(message(std::string(t).replace(t.find("type    = 0"), 11, "type    = 3")),
            "x.prw:4: error: type must be 0 (rail) or 1 (wheel), got 3");
  EXPECT_EQ(message("header.begin\nheader.end\n"),
            "x.prw: error: no 'spline.begin' … 'point.begin' … 'point.end' block");
  EXPECT_EQ(message(std::string(t).replace(t.find("  -10.0   3.0"), 13, "  -10.0")),
            "x.prw:16: error: expected a point \"y z [weight]\", found 1 fields");
}

TEST(ProfileTest, En15302WheelFileConventions) {
  // R-UIC519-A: flange back at y = −70 mm (z = −9.519 mm), the tape circle at y = 0, z = 0,
  // the flange tip (lowest point) 28 mm below it at y ≈ −55 mm.
  const Profile a = ReadProfile(kEn15302 / "RUIC519A.dat", ProfileKind::kWheel);
  EXPECT_EQ(a.y().size(), 1001u);
  EXPECT_DOUBLE_EQ(a.y_min(), -0.070);
  EXPECT_NEAR(a.Height(-0.070), -9.519e-3, 1e-12);
  EXPECT_NEAR(a.Height(0.0), 0.0, 1e-8);
  EXPECT_NEAR(a.Height(-0.055015), -0.028, 1e-8);
}

TEST(ProfileTest, SimpackS1002MatchesTheEn15302FlangeAfterMirroring) {
  // MBench_S1002_v3.prw lists the flange at +y with z down and sets mirror.y = 1. Read
  // with SIMPACK's conventions it must have the same flange as R-UIC519-A (an S1002 flange
  // in the EN file's frame): an independent check of mirror.y and of z_up = −z_SIMPACK.
  std::vector<std::string> notes;
  const Profile s1002 =
      ReadProfile(kProfiles / "MBench_S1002_v3.prw", ProfileKind::kWheel,
                  ProfileInterpolation::kMonotoneCubic, &notes);
  const Profile a = ReadProfile(kEn15302 / "RUIC519A.dat", ProfileKind::kWheel);
  EXPECT_NEAR(s1002.y_min(), -0.069612628, 1e-12);  // the point at −70 mm is commented out
  // The flange (flange back at −70 mm to the throat at −41 mm) agrees to the files'
  // precision; below −66 mm the flange back is so steep (slope > 3) that the two samplings
  // differ more in z.
  double worst = 0.0;
  for (double y = -0.066; y <= -0.041; y += 0.00025) {
    worst = std::max(worst, std::abs(s1002.Height(y) - a.Height(y)));
  }
  EXPECT_LT(worst, 2e-6);
  EXPECT_NEAR(s1002.Height(0.0), 0.0, 1e-8);
}

TEST(ProfileTest, SimpackRailWithVerticalSidesKeepsTheHead) {
  std::vector<std::string> notes;
  const Profile u = ReadProfile(kProfiles / "uic60_true.prr", ProfileKind::kRail,
                                ProfileInterpolation::kMonotoneCubic, &notes);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("dropped"), std::string::npos);
  // Top at the origin, symmetric head, sides at ±40.44 mm.
  EXPECT_NEAR(u.Height(0.0), 0.0, 1e-9);
  EXPECT_NEAR(u.Height(-0.02), u.Height(0.02), 2e-6);
  EXPECT_NEAR(u.y_min(), -0.040435889, 1e-9);
  EXPECT_NEAR(u.y_max(), 0.040435889, 1e-9);
}

}  // namespace
}  // namespace railfreq::contact
