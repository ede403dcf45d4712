// Rigid contact geometry: cones on knife-edge rails (Δr = 2λy exactly without roll; the
// roll relation tan φ = Δr / (2 a_w + s_L + s_R) with roll), circle on circle by hand,
// symmetry, tangency at the contact, two-point contact at a jump, the EN 15302 reference
// Δr functions, and errors.
#include "railfreq/contact/contact_geometry.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "railfreq/contact/profile_io.h"
#include "support/compare_matrices.h"

namespace railfreq::contact {
namespace {

using testing::kRoundoffTol;
using testing::kTightTol;

const std::filesystem::path kEn15302 =
    std::filesystem::path(RAILFREQ_SOURCE_DIR) / ".." / "shared" / "data" / "en15302";

// A wheel cone z_w = λ·s (radius r0 − λ s, decreasing towards the field side).
Profile Cone(double lambda) {
  std::vector<double> y, z;
  for (double s = -0.07; s <= 0.06 + 1e-12; s += 0.01) {
    y.push_back(s);
    z.push_back(lambda * s);
  }
  return Profile(y, z, ProfileInterpolation::kLinear, "cone");
}

// A knife-edge rail: apex at q = 0, flanks of slope ∓0.5.
Profile KnifeEdge() {
  return Profile({-0.04, 0.0, 0.04}, {-0.02, 0.0, -0.02}, ProfileInterpolation::kLinear, "knife");
}

// Cones on knife-edge rails placed so that a_r = a_w = 0.75 m: the gauge point lies 14 mm
// below the apex on a flank of slope 0.5, at q = −0.028 m, so G = 2 (0.75 − 0.028).
ContactGeometry ConesOnKnifeEdges(double lambda) {
  WheelsetTrackSetup s;
  s.wheel_left = s.wheel_right = Cone(lambda);
  s.rail_left = s.rail_right = KnifeEdge();
  s.track_gauge_m = 2.0 * (0.75 - 0.028);
  s.back_to_back_m = 1.36;  // flange back at the cone's y_min = −0.07 m: a_w = 0.68 + 0.07
  return ContactGeometry(s);
}

TEST(ContactGeometryTest, PlacementOfConesOnKnifeEdges) {
  const ContactGeometry g = ConesOnKnifeEdges(0.05);
  for (Side side : {Side::kLeft, Side::kRight}) {
    EXPECT_NEAR(g.gauge_point_y_m(side), -0.028, 1e-12);
    EXPECT_NEAR(g.rail_offset_m(side), 0.75, 1e-12);
    EXPECT_NEAR(g.wheel_offset_m(side), 0.75, kRoundoffTol);
    EXPECT_NEAR(g.rail_top_z_m(side), 0.0, 0.0);
  }
  EXPECT_NEAR(g.HalfNominalContactDistance(), 0.75, kRoundoffTol);
}

TEST(ContactGeometryTest, ConesWithoutRollGiveDeltaRTwoLambdaY) {
  // Each wheel touches its rail's apex: s_L = −y, s_R = +y, so r_L − r_R = 2λy exactly and
  // the contact angle is the cone angle.
  const double lambda = 0.05;
  const ContactGeometry g = ConesOnKnifeEdges(lambda);
  ContactSearchOptions o;
  o.roll = RollTreatment::kIgnore;
  for (double y : {-0.009, -0.004, -0.0001, 0.0, 0.0023, 0.008}) {
    const ContactState s = g.Solve(y, o);
    ASSERT_EQ(s.status, core::SolveStatus::kSuccess) << s.message;
    EXPECT_NEAR(s.DeltaR(), 2.0 * lambda * y, 1e-12) << y;
    EXPECT_NEAR(s.left().primary.wheel_y_m, -y, 1e-10);
    EXPECT_NEAR(s.right().primary.wheel_y_m, y, 1e-10);
    EXPECT_NEAR(s.left().primary.rail_y_m, 0.0, 1e-10);
    EXPECT_EQ(s.roll_rad, 0.0);
    EXPECT_FALSE(s.TwoPoint());
  }
}

TEST(ContactGeometryTest, ConesWithRollSatisfyTheRollRelation) {
  // With roll both contacts stay on the apexes (z = 0), so the wheelset is a rigid body
  // resting on two points at equal height:
  //   tan φ = Δr / D,  D = 2 a_w + s_L + s_R,  Δr = −λ (s_L − s_R),
  // and, the rail-level point of the wheelset being at y:
  //   s_L (cos φ − λ sin φ) = −y + a_w (1 − cos φ),
  //   s_R (cos φ + λ sin φ) =  y + a_w (1 − cos φ).
  // Solved here by fixed-point iteration, independently of the library.
  const double lambda = 0.05, aw = 0.75;
  const ContactGeometry g = ConesOnKnifeEdges(lambda);
  for (double y : {-0.006, 0.001, 0.005}) {
    double phi = 0.0, sl = 0.0, sr = 0.0;
    for (int it = 0; it < 100; ++it) {
      sl = (-y + aw * (1.0 - std::cos(phi))) / (std::cos(phi) - lambda * std::sin(phi));
      sr = (y + aw * (1.0 - std::cos(phi))) / (std::cos(phi) + lambda * std::sin(phi));
      phi = std::atan(-lambda * (sl - sr) / (2.0 * aw + sl + sr));
    }
    const ContactState s = g.Solve(y);
    ASSERT_EQ(s.status, core::SolveStatus::kSuccess) << s.message;
    EXPECT_NEAR(s.roll_rad, phi, 1e-12) << y;
    EXPECT_NEAR(s.left().primary.wheel_y_m, sl, 1e-10);
    EXPECT_NEAR(s.right().primary.wheel_y_m, sr, 1e-10);
    EXPECT_NEAR(s.DeltaR(), -lambda * (sl - sr), 1e-11);
    // Within O(φ²) of 2λy: the knife edges make roll nearly harmless.
    EXPECT_NEAR(s.DeltaR(), 2.0 * lambda * y, 1e-9);
    EXPECT_NEAR(s.axle_y_m, y - 0.46 * std::sin(phi), kRoundoffTol);
    EXPECT_GT(s.roll_rad * y, 0.0);  // positive roll (left wheel up) for y to the left
  }
}

// The circle-on-circle case: rail crowns of radius Rr centred at q = 0 (top z = 0) and
// wheel treads that are circles of radius Rw through the profile origin, centred at
// s = cw (< 0, so the radius decreases outwards). Placement a_r = a_w = 0.75 m.
struct CircleCase {
  double rr = 0.3, rw = 0.5, cw = -0.02, r0 = 0.46;
  double hw() const { return std::sqrt(rw * rw - cw * cw); }
  ContactGeometry Make() const {
    std::vector<double> q, zr, s, zw;
    for (double v = -0.04; v <= 0.04 + 1e-12; v += 5e-5) {
      q.push_back(v);
      zr.push_back(std::sqrt(rr * rr - v * v) - rr);
    }
    for (double v = -0.07; v <= 0.05 + 1e-12; v += 5e-5) {
      s.push_back(v);
      zw.push_back(hw() - std::sqrt(rw * rw - (v - cw) * (v - cw)));
    }
    WheelsetTrackSetup st;
    st.wheel_left = st.wheel_right = Profile(s, zw);
    st.rail_left = st.rail_right = Profile(q, zr);
    st.gauge_measuring_depth_m = 0.002;
    const double qg = -std::sqrt(rr * rr - (rr - 0.002) * (rr - 0.002));
    st.track_gauge_m = 2.0 * (0.75 + qg);
    st.back_to_back_m = 1.36;
    st.flange_back_left_y_m = st.flange_back_right_y_m = -0.07;
    st.nominal_radius_left_m = st.nominal_radius_right_m = r0;
    return ContactGeometry(st);
  }
};

TEST(ContactGeometryTest, CircleOnCircleByHand) {
  // Without roll each wheel circle (centre offset d from the crown's centre, laterally)
  // touches the crown on the line of centres: sin β = d/(Rw + Rr), with d = cw + y on the
  // left and cw − y on the right (the left wheel moves outwards with y). Contact on the
  // rail q = Rr sin β, on the wheel s = cw − Rw sin β; rolling radius r0 − hw + Rw cos β;
  // contact angle δ = −β (the common tangent falls towards the field side for β > 0).
  const CircleCase c;
  const ContactGeometry g = c.Make();
  EXPECT_NEAR(g.rail_offset_m(Side::kLeft), 0.75, 1e-10);
  ContactSearchOptions o;
  o.roll = RollTreatment::kIgnore;
  for (double y : {-0.008, -0.003, 0.0, 0.0015, 0.006}) {
    const ContactState st = g.Solve(y, o);
    ASSERT_EQ(st.status, core::SolveStatus::kSuccess) << st.message;
    double r[2];
    for (int i = 0; i < 2; ++i) {
      const double d = c.cw + (i == 0 ? y : -y);
      const double beta = std::asin(d / (c.rw + c.rr));
      const ContactPoint& p = st.wheel[i].primary;
      r[i] = c.r0 - c.hw() + c.rw * std::cos(beta);
      EXPECT_NEAR(p.rail_y_m, c.rr * std::sin(beta), 2e-8) << y << " side " << i;
      EXPECT_NEAR(p.wheel_y_m, c.cw - c.rw * std::sin(beta), 2e-8) << y << " side " << i;
      // The profiles are circles sampled every 0.05 mm: the cubic's height error is
      // O(h³ z''') ≈ 1e-10 m, so that is the agreement to expect.
      EXPECT_NEAR(p.rolling_radius_m, r[i], 2e-10) << y << " side " << i;
      EXPECT_NEAR(p.contact_angle_rad, -beta, 1e-7) << y << " side " << i;
      // Curvatures of the two circles (convex wheel: +1/Rw; crown: −1/Rr).
      EXPECT_NEAR(p.wheel_curvature_per_m, 1.0 / c.rw, 2e-3);
      EXPECT_NEAR(p.rail_curvature_per_m, -1.0 / c.rr, 2e-3);
    }
    EXPECT_NEAR(st.DeltaR(), r[0] - r[1], 4e-10) << y;
  }
  // Centred: β = asin(cw/(Rw + Rr)) = asin(−0.025), so δ = +asin(0.025) on both sides.
  const ContactState c0 = g.Solve(0.0, o);
  EXPECT_NEAR(c0.left().primary.contact_angle_rad, std::asin(0.025), 1e-7);
}

TEST(ContactGeometryTest, RollSolvedWheelsetTouchesBothRailsAndIsTangent) {
  // With roll the gap must vanish on both sides (z is common), and at a smooth contact the
  // wheel's slope in the track frame equals the rail's: δσ = atan(z_w'(s)) + sσ·φ.
  const CircleCase c;
  const ContactGeometry g = c.Make();
  for (double y : {-0.007, 0.002, 0.0065}) {
    const ContactState st = g.Solve(y);
    ASSERT_EQ(st.status, core::SolveStatus::kSuccess) << st.message;
    for (Side side : {Side::kLeft, Side::kRight}) {
      const ContactPoint& p = st.wheel[static_cast<int>(side)].primary;
      const auto loc = g.Locate(side, p.wheel_y_m, st.axle_y_m, st.z_m, st.roll_rad);
      ASSERT_TRUE(loc.has_value());
      EXPECT_NEAR(loc->wheel_z_m - loc->rail_z_m, 0.0, 1e-12);
      const double sign = side == Side::kLeft ? 1.0 : -1.0;
      EXPECT_NEAR(p.contact_angle_rad,
                  std::atan(g.wheel(side).Slope(p.wheel_y_m)) + sign * st.roll_rad, 1e-7);
    }
    // Nowhere does the wheel penetrate the rail.
    for (Side side : {Side::kLeft, Side::kRight}) {
      for (double s = -0.069; s < 0.05; s += 0.0007) {
        const auto loc = g.Locate(side, s, st.axle_y_m, st.z_m, st.roll_rad);
        if (loc) {
          EXPECT_GE(loc->wheel_z_m - loc->rail_z_m, -1e-12) << s;
        }
      }
    }
  }
}

Profile En(const std::string& file, ProfileKind kind) { return ReadProfile(kEn15302 / file, kind); }

// EN 15302 Annex E: wheels R-UIC519-X on rails S-UIC519-A (drawn canted 1:20), r0 = 460 mm,
// back-to-back 1360 mm with the flange back at y = −70 mm, G = 1435.16 mm measured 14 mm
// below the rail profile's origin (contact_geometry.h, gauge_reference_z_m).
ContactGeometry En15302Case(const std::string& wheel) {
  WheelsetTrackSetup s;
  s.wheel_left = s.wheel_right = En("RUIC519" + wheel + ".dat", ProfileKind::kWheel);
  s.rail_left = s.rail_right = En("SUIC519A.dat", ProfileKind::kRail);
  s.track_gauge_m = 1.43516;
  s.gauge_reference_z_m = 0.0;
  s.back_to_back_m = 1.360;
  return ContactGeometry(s);
}

TEST(ContactGeometryTest, SymmetricWheelsetIsAntisymmetricInY) {
  const ContactGeometry g = En15302Case("A");
  EXPECT_NEAR(g.gauge_point_y_m(Side::kLeft), -0.0325, 1e-12);  // the file's first point
  EXPECT_NEAR(g.rail_offset_m(Side::kLeft), 0.75008, 1e-12);
  for (double y : {0.0007, 0.0031, 0.0055}) {
    const ContactState p = g.Solve(y), m = g.Solve(-y);
    EXPECT_NEAR(p.DeltaR(), -m.DeltaR(), 1e-12);
    EXPECT_NEAR(p.roll_rad, -m.roll_rad, 1e-14);
    EXPECT_NEAR(p.left().primary.wheel_y_m, m.right().primary.wheel_y_m, 1e-9);
    EXPECT_NEAR(p.left().primary.contact_angle_rad, m.right().primary.contact_angle_rad, 1e-8);
  }
  const ContactState c = g.Solve(0.0);
  EXPECT_EQ(c.DeltaR(), 0.0);
  EXPECT_EQ(c.roll_rad, 0.0);
}

TEST(ContactGeometryTest, TwoPointContactAtTheJumpOfCaseE2) {
  // EN 15302's Δr of case E2 jumps from 0.145 to 1.950 mm between y = 2.9 and 3.0 mm (ours
  // just after 3.0 mm, within the table's 0.1 mm step): the left contact moves from the
  // tread to the flange root. At the switching displacement
  // both contacts must have zero gap (the minimum of the gap is continuous in y while its
  // location jumps), so bisecting on the jump must end with a secondary contact whose gap
  // vanishes and which is the other side's primary.
  const ContactGeometry g = En15302Case("B");
  ContactSearchOptions o;
  o.roll = RollTreatment::kIgnore;  // the Standard's Δr is computed without roll (see below)
  double a = 0.0029, b = 0.0031;
  ContactState sa = g.Solve(a, o), sb = g.Solve(b, o);
  ASSERT_LT(sa.DeltaR(), 0.5e-3);
  ASSERT_GT(sb.DeltaR(), 1.5e-3);
  for (int it = 0; it < 60 && b - a > 1e-12; ++it) {
    const double m = 0.5 * (a + b);
    const ContactState sm = g.Solve(m, o);
    (sm.DeltaR() < 1e-3 ? a : b) = m;
    (sm.DeltaR() < 1e-3 ? sa : sb) = sm;
  }
  ASSERT_TRUE(sa.left().secondary.has_value());
  ASSERT_TRUE(sb.left().secondary.has_value());
  EXPECT_LT(sa.left().secondary->gap_m, 1e-8);
  EXPECT_LT(sb.left().secondary->gap_m, 1e-8);
  EXPECT_NEAR(sa.left().secondary->wheel_y_m, sb.left().primary.wheel_y_m, 1e-5);
  EXPECT_NEAR(sb.left().secondary->wheel_y_m, sa.left().primary.wheel_y_m, 1e-5);
  EXPECT_LT(sb.left().primary.wheel_y_m, sa.left().primary.wheel_y_m - 0.005);  // flange side
  // Far from the jump there is one contact per wheel.
  EXPECT_FALSE(g.Solve(0.001, o).TwoPoint());
}

std::vector<double> ReadColumn(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::vector<double> v;
  double x;
  while (in >> x) v.push_back(x * 1e-3);
  return v;
}

// Δr computed from the reference profiles against the Standard's Δr (dr_ce_En.dat).
// Comparison "within a tube": at each y the computed Δr must lie within kDeltaRTol of the
// reference's values over [y − kLateralTol, y + kLateralTol] (linear interpolation,
// extrapolated by the end slopes). Pointwise comparison is meaningless at the jumps and in
// the flange, where Δr rises by up to 20 mm per mm of y: one grid step in y moves it by
// millimetres, so a 0.1 mm lateral tolerance (the table's own step) is the fair one.
// kDeltaRTol: the tread parts of R-UIC519-A carry a waviness of period ≈ 2.7 mm (its second
// differences oscillate between −0.5 and −5 1/m), which makes the nearly conformal
// contact jump by 2–3 mm along the wheel; the Standard's Δr is smooth. That costs up to
// 0.115 mm in case E1 (0.07 mm in E4, 0.012 mm in E2, 0 in E3).
constexpr double kLateralTol = 1e-4;   // m
constexpr double kDeltaRTol = 0.12e-3; // m

::testing::AssertionResult WithinTube(const std::vector<double>& y,
                                      const std::vector<double>& ours,
                                      const std::vector<double>& ref, double* worst) {
  const std::size_t n = ref.size();
  const double h = y[1] - y[0];
  auto ref_at = [&](double v) {
    const double x = (v - y[0]) / h;
    const std::size_t k = std::min<std::size_t>(
        n - 2, static_cast<std::size_t>(std::max(0.0, std::floor(x))));
    return ref[k] + (x - k) * (ref[k + 1] - ref[k]);
  };
  *worst = 0.0;
  std::size_t at = 0;
  for (std::size_t i = 0; i < n; ++i) {
    double lo = 1e9, hi = -1e9;
    for (int k = 0; k <= 40; ++k) {
      const double r = ref_at(y[i] - kLateralTol + 2.0 * kLateralTol * k / 40.0);
      lo = std::min(lo, r);
      hi = std::max(hi, r);
    }
    const double e = ours[i] < lo ? lo - ours[i] : ours[i] > hi ? ours[i] - hi : 0.0;
    if (e > *worst) {
      *worst = e;
      at = i;
    }
  }
  if (*worst <= kDeltaRTol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "Δr at y = " << y[at] * 1e3 << " mm: " << ours[at] * 1e3 << " mm vs reference "
         << ref[at] * 1e3 << " mm, " << *worst * 1e3 << " mm outside the tube";
}

TEST(ContactGeometryTest, En15302ReferenceDeltaRFunctions) {
  // The Standard's Δr is computed without wheelset roll: for case E2 (a 1:40 cone on the
  // 1:20 canted crown) its tread part is exactly 0.05·y, which is what a cone gives
  // without roll (ConesWithoutRollGiveDeltaRTwoLambdaY); with roll the slope is 1 % higher.
  const char* wheels[] = {"A", "B", "H", "I"};
  for (int c = 1; c <= 4; ++c) {
    SCOPED_TRACE("case E" + std::to_string(c));
    const std::vector<double> ref = ReadColumn(kEn15302 / ("dr_ce_E" + std::to_string(c) + ".dat"));
    const double y_max = c == 4 ? 7.1e-3 : 6.8e-3;
    const std::vector<double> y = SymmetricGrid(y_max, 1e-4);
    ASSERT_EQ(y.size(), ref.size());
    const ContactGeometry g = En15302Case(wheels[c - 1]);
    for (RollTreatment roll : {RollTreatment::kIgnore, RollTreatment::kSolve}) {
      ContactSearchOptions o;
      o.roll = roll;
      const ContactTable t = ComputeContactTable(g, y, o);
      ASSERT_EQ(t.status, core::SolveStatus::kSuccess) << t.message;
      double worst = 0.0;
      EXPECT_TRUE(WithinTube(y, t.DeltaR(), ref, &worst))
          << (roll == RollTreatment::kIgnore ? "roll ignored" : "roll solved");
      std::cout << "E" << c << (roll == RollTreatment::kIgnore ? " roll ignored" : " roll solved")
                << ": Δr within " << worst * 1e3 << " mm of the tube (±0.1 mm in y)\n";
    }
    if (c == 2) {
      ContactSearchOptions o;
      o.roll = RollTreatment::kIgnore;
      for (double v : {0.0005, 0.0015, 0.0025}) {
        EXPECT_NEAR(g.Solve(v, o).DeltaR(), 0.05 * v, 1e-9);
      }
    }
  }
}

TEST(ContactGeometryTest, ErrorsAndFailures) {
  WheelsetTrackSetup s;
  EXPECT_THROW(ContactGeometry{s}, std::invalid_argument);  // no profiles
  s.wheel_left = s.wheel_right = Cone(0.05);
  s.rail_left = s.rail_right = KnifeEdge();
  s.track_gauge_m = 3.0;
  std::string why;
  EXPECT_FALSE(s.IsValid(&why));
  EXPECT_NE(why.find("track gauge"), std::string::npos) << why;
  s.track_gauge_m = 1.435;
  s.gauge_measuring_depth_m = 0.03;  // deeper than the knife edge reaches (20 mm)
  try {
    ContactGeometry g(s);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("does not reach"), std::string::npos) << e.what();
  }
  s.gauge_measuring_depth_m = 0.014;
  const ContactGeometry g(s);
  const ContactState far = g.Solve(0.2);
  EXPECT_EQ(far.status, core::SolveStatus::kNoConvergence);
  EXPECT_NE(far.message.find("does not lie over its rail"), std::string::npos) << far.message;
  ContactSearchOptions bad;
  bad.sample_step_m = 0.0;
  EXPECT_THROW(g.Solve(0.0, bad), std::invalid_argument);
  // The cone spans 130 mm: 2601 samples every 0.05 mm; a step of 1e-10 m would need 1.3e9
  // (std::bad_alloc before the limit).
  EXPECT_EQ(WheelSampleCount(s, 5e-5), 2601.0);
  bad.sample_step_m = 1e-10;
  EXPECT_GT(WheelSampleCount(s, bad.sample_step_m), kMaxWheelSamples);
  try {
    g.Solve(0.0, bad);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("more than the limit 100000"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(SymmetricGrid(0.01, 0.003), std::invalid_argument);
  EXPECT_EQ(SymmetricGrid(0.01, 0.001).size(), 21u);
  const ContactTable t = ComputeContactTable(g, {0.0, 0.2}, {});
  EXPECT_EQ(t.status, core::SolveStatus::kNoConvergence);
  EXPECT_EQ(t.states.size(), 1u);
  // On several threads: the same first failure and the states below it.
  const ContactTable t3 = ComputeContactTable(g, {-0.001, 0.0, 0.001, 0.2, 0.3}, {}, 3);
  EXPECT_EQ(t3.status, core::SolveStatus::kNoConvergence);
  EXPECT_EQ(t3.states.size(), 3u);
}

TEST(ComputeContactTableTest, AnyThreadCountGivesTheSequentialTableBitForBit) {
  const ContactGeometry g = En15302Case("A");
  const std::vector<double> y = SymmetricGrid(8e-3, 1e-4);
  const ContactTable one = ComputeContactTable(g, y, {}, 1);
  ASSERT_EQ(one.status, core::SolveStatus::kSuccess) << one.message;
  for (int threads : {2, 3, 7}) {
    const ContactTable many = ComputeContactTable(g, y, {}, threads);
    ASSERT_EQ(many.status, core::SolveStatus::kSuccess) << many.message;
    ASSERT_EQ(many.states.size(), one.states.size());
    EXPECT_EQ(many.DeltaR(), one.DeltaR()) << threads;
    EXPECT_EQ(many.ContactAngle(Side::kLeft), one.ContactAngle(Side::kLeft)) << threads;
    for (size_t i = 0; i < y.size(); ++i) EXPECT_EQ(many.states[i].roll_rad, one.states[i].roll_rad);
  }
  EXPECT_THROW(ComputeContactTable(g, {0.0, -1e-3}, {}, 2), std::invalid_argument);
}

}  // namespace
}  // namespace railfreq::contact
