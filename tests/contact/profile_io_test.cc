// Profile readers on implausible files (robustness, issue 15 #4, #8, #11): extents beyond
// kMaxProfileExtentM (a profile in µm or scaled ×1e6), single outliers, values that are not
// finite numbers (with their column), and that real profiles and coarse synthetic ones pass.
#include "railfreq/contact/profile_io.h"

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

namespace railfreq::contact {
namespace {

const std::filesystem::path kInputs = std::filesystem::path(RAILFREQ_SOURCE_DIR) / "inputs";

// A wheel-like two-column file in mm: 1001 points from y = −70 to 65 mm (0.135 mm apart,
// as R-UIC519-A), z a smooth tread with a flange, scaled by `scale`; line i + 1 holds
// point i. `replace` (if ≥ 0) puts `y_replaced` on that point instead.
std::string WheelText(double scale, int replace = -1, double y_replaced = 0.0) {
  std::string text;
  for (int i = 0; i <= 1000; ++i) {
    const double y = -70.0 + 0.135 * i;
    const double z = y < -40.0 ? -2.0 - 0.01 * (y + 40.0) * (y + 40.0) : 0.05 * y;
    text += fmt::format("{} {}\n", i == replace ? y_replaced : y * scale, z * scale);
  }
  return text;
}

std::string ErrorOf(const std::string& text, const std::string& name = "w.dat") {
  try {
    ParseTwoColumnProfile(text, name);
  } catch (const ProfileError& e) {
    return e.what();
  }
  return "no error";
}

int LineOf(const std::string& text) {
  try {
    ParseTwoColumnProfile(text, "w.dat");
  } catch (const ProfileError& e) {
    return e.line();
  }
  return -1;
}

bool Contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

TEST(ProfileIoTest, PlausibleProfilesPass) {
  EXPECT_NO_THROW(ParseTwoColumnProfile(WheelText(1.0), "w.dat"));
  for (const char* f : {"contact/RUIC519A.dat", "contact/SUIC519A.dat",
                        "contact/MBench_S1002_v3.prw", "contact/MBench_UIC60_v3.prr"}) {
    EXPECT_NO_THROW(ReadProfilePoints(kInputs / f)) << f;
  }
  // A cone given by its two ends (130 mm apart): the outlier rule needs a median spacing
  // to compare with, and one gap is its own median.
  EXPECT_NO_THROW(ParseTwoColumnProfile("-70 3.5\n60 -3\n", "cone.dat"));
}

TEST(ProfileIoTest, MicrometreFileIsRefusedAtOnceWithTheUnit) {
  // The wheel in µm read as mm spans 135 m: the contact search sampled it for minutes.
  const std::string m = ErrorOf(WheelText(1000.0));
  EXPECT_TRUE(Contains(m, "w.dat:1: error: the profile spans 135000 mm in y")) << m;
  EXPECT_TRUE(Contains(m, "more than the limit 500 mm")) << m;
  EXPECT_TRUE(Contains(m, "is the file in mm?")) << m;
  EXPECT_TRUE(Contains(m, "read as micrometres it would span 135 mm")) << m;
  // ×1e6 (23.6 GB before): the same error, without the µm hint.
  const std::string big = ErrorOf(WheelText(1e6));
  EXPECT_TRUE(Contains(big, "the profile spans 1.35e+08 mm in y")) << big;
  EXPECT_FALSE(Contains(big, "micrometres")) << big;
  // A tall profile: z is limited the same way.
  EXPECT_TRUE(Contains(ErrorOf("0 0\n1 0\n2 600\n3 1200\n"), "in z")) << ErrorOf("0 0\n1 0\n2 600\n3 1200\n");
}

TEST(ProfileIoTest, OutlierIsLocatedAtItsLine) {
  // One point at y = 123456789 mm (std::bad_alloc before) and at 100000 mm (27–60 s).
  const std::string a = WheelText(1.0, 851, 123456789.0);
  EXPECT_EQ(LineOf(a), 852);
  const std::string m = ErrorOf(a);
  EXPECT_TRUE(Contains(m, "w.dat:852: error: the point y = 1.23457e+08 mm")) << m;
  EXPECT_TRUE(Contains(m, "an outlier")) << m;
  EXPECT_TRUE(Contains(m, "is the file in mm?")) << m;
  EXPECT_EQ(LineOf(WheelText(1.0, 917, 100000.0)), 918);
  // At the first point: reported there, not at its neighbour.
  EXPECT_EQ(LineOf(WheelText(1.0, 0, 400.0)), 1);
  // At the last point: an extent within the limit, but a gap of 335 mm.
  EXPECT_EQ(LineOf(WheelText(1.0, 1000, 400.0)), 1001);
}

TEST(ProfileIoTest, NonFiniteValuesAreLocatedWithTheirColumn) {
  EXPECT_EQ(ErrorOf("1 2\n 3   nan\n"), "w.dat:2:6: error: z value \"nan\" is not a finite number");
  EXPECT_EQ(ErrorOf("1 2\n-inf 4\n"), "w.dat:2:1: error: y value \"-inf\" is not a finite number");
  EXPECT_EQ(ErrorOf("1 2\n3 1e999\n"), "w.dat:2:3: error: z value \"1e999\" is not a finite number");
}

TEST(ProfileIoTest, StepBelowDoublePrecisionIsLocatedAtItsLine) {
  // The fuzz find profile_nan_height_denormal_y: y = -4.37e-307 m next to y = 0 gave a NaN
  // height (chord slope overflowing). Refused at the second point's line, with both values.
  const std::string text = "0 0\n-4.37e-304 0.001\n-1 0.05\n-2 0.1\n";
  const ProfilePoints points = ParseTwoColumnProfile(text, "w.dat");
  try {
    MakeProfile(points, ProfileKind::kWheel);
    ADD_FAILURE() << "no error";
  } catch (const ProfileError& e) {
    const std::string m = e.what();
    EXPECT_TRUE(Contains(m, "w.dat:")) << m;
    EXPECT_TRUE(e.line() == 1 || e.line() == 2) << m;  // one of the two points
    EXPECT_TRUE(Contains(m, "closer than 1e-07 mm")) << m;
    EXPECT_TRUE(Contains(m, "-4.37e-304 mm")) << m;
  }
  // 1e-6 mm (a file's last decimal) is a step, not an error.
  EXPECT_NO_THROW(MakeProfile(ParseTwoColumnProfile("-2 0.1\n-1 0.05\n0 0\n0.000001 0\n",
                                                    "w.dat"),
                              ProfileKind::kWheel));
}

// A SIMPACK wheel file with the given units.len.f and points.
std::string Simpack(const std::string& len_f, const std::string& points) {
  return "header.begin\n  version = 1\n  type = 1\nheader.end\nspline.begin\n  units.len.f = " +
         len_f + "\n  point.begin\n" + points + "  point.end\nspline.end\n";
}

TEST(ProfileIoTest, SimpackExtentNamesTheUnitKey) {
  std::string points;
  for (int i = 0; i <= 100; ++i) points += fmt::format("    {} {}\n", -70.0 + 1.3 * i, 0.02 * i);
  EXPECT_NO_THROW(ParseSimpackProfile(Simpack("1000", points), "w.prw"));
  // Millimetre values declared as metres (units.len.f = 1): 130 m wide.
  try {
    ParseSimpackProfile(Simpack("1", points), "w.prw");
    FAIL() << "accepted";
  } catch (const ProfileError& e) {
    // Both ends lie 65 mm from the median y; the last one also 1 mm from the median z.
    EXPECT_EQ(e.line(), 108) << e.what();
    EXPECT_TRUE(Contains(e.what(), "is units.len.f = 1 right (1000 for a file in mm)?"))
        << e.what();
  }
  // Every point shifted 1 km away (shift.y = 1e6 mm): narrow, but far from the origin.
  try {
    ParseSimpackProfile(Simpack("1000\n  shift.y = 1e6", points), "w.prw");
    FAIL() << "accepted";
  } catch (const ProfileError& e) {
    EXPECT_TRUE(Contains(e.what(), "lies more than 500 mm from the profile's origin")) << e.what();
  }
  try {
    ParseSimpackProfile(Simpack("1000", "    1 2\n    3 inf\n"), "w.prw");
    FAIL() << "accepted";
  } catch (const ProfileError& e) {
    EXPECT_STREQ(e.what(), "w.prw:9:7: error: z value \"inf\" is not a finite number");
  }
  try {
    ParseSimpackProfile(Simpack("nan", points), "w.prw");
    FAIL() << "accepted";
  } catch (const ProfileError& e) {
    EXPECT_STREQ(e.what(), "w.prw:6:17: error: units.len.f: value \"nan\" is not a finite number");
  }
}

}  // namespace
}  // namespace railfreq::contact
