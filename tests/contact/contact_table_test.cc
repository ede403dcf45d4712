// ContactLookupTable (S1002 on UIC60 1:40, 1435/1360, the Manchester Vehicle 1 contact)
// against the direct ContactGeometry solve at off-grid points, its nodes, symmetry, the edge
// clamp and the Hertz load scaling of the creep coefficients.
#include "railfreq/contact/contact_table.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <filesystem>
#include <iostream>

#include <gtest/gtest.h>

#include "support/compare_matrices.h"
#include "support/manchester_profiles.h"

namespace railfreq::contact {
namespace {

using testing::CompareRelative;

using testing::S1002OnUic60;

class ContactTableTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    geometry_ = new ContactGeometry(S1002OnUic60());
    table_ = new ContactLookupTable(ContactLookupTable::Compute(*geometry_));
  }
  static void TearDownTestSuite() {
    delete table_;
    delete geometry_;
  }
  static ContactGeometry* geometry_;
  static ContactLookupTable* table_;
};
ContactGeometry* ContactTableTest::geometry_ = nullptr;
ContactLookupTable* ContactTableTest::table_ = nullptr;

TEST_F(ContactTableTest, ReproducesTheNodes) {
  constexpr double kTol = 1e-13;   // Hermite basis at t = 0 or 1: exact up to round-off
  for (double y : {-0.0117, -0.0071, -0.003, 0.0, 0.0042, 0.0069, 0.0105}) {
    const ContactState d = geometry_->Solve(y);
    const ContactTableSample t = table_->Evaluate(y);
    ASSERT_TRUE(t.inside);
    EXPECT_NEAR(t.roll_rad, d.roll_rad, kTol) << y;
    for (int s = 0; s < 2; ++s) {
      EXPECT_NEAR(t.wheel[s].rolling_radius_m, d.wheel[s].primary.rolling_radius_m, kTol) << y;
      EXPECT_NEAR(t.wheel[s].contact_angle_rad, d.wheel[s].primary.contact_angle_rad, kTol) << y;
    }
  }
}

// Off-grid points (the midpoints y_i + h/2, every fifth interval over ±12 mm) against the
// direct solve. Where the contact point moves smoothly the cubic Hermite interpolant with
// central-difference slopes is O(h³) accurate; where it JUMPS across the wheel between two
// nodes (S1002/UIC60 has such jumps, and the flange) no interpolation follows it, the
// table is only bounded by the node values, and the node slopes next to a jump are
// one-sided. An interval is "smooth" when on it and on both neighbours the wheel contact
// points move by less than 1 mm (10× the wheelset's 0.1 mm step). Tolerance on smooth
// intervals: 10 % of the change of the quantity across the interval (a cubic with O(h)
// slope errors; a nearest-node or shifted table gives ≥ 50 %) plus a floor (Δr 0.1 µm,
// δ 10 µrad, φ 0.1 µrad: the search tolerances; δ 1 mrad on the flange, δ > 0.3 rad,
// where the direct δ wiggles by up to 0.8 mrad between nodes at y = 7.15 mm on the scale
// of the profile's point spacing); every interval stays between its node values.
TEST_F(ContactTableTest, AgreesWithTheDirectSolveOffGrid) {
  const std::vector<double>& y = table_->y();
  const double h = table_->step_m();
  auto moves = [&](std::size_t i) {   // contact point jump between nodes i and i + 1
    if (i + 1 >= y.size()) return false;
    const ContactState a = geometry_->Solve(y[i]), b = geometry_->Solve(y[i + 1]);
    for (int s = 0; s < 2; ++s) {
      if (std::abs(a.wheel[s].primary.wheel_y_m - b.wheel[s].primary.wheel_y_m) > 1e-3) return true;
    }
    return false;
  };
  double worst_ratio = 0.0, worst_tread_dr = 0.0, worst_tread_delta = 0.0;
  int smooth = 0, skipped = 0;
  for (std::size_t i = 1; i + 2 < y.size(); i += 5) {
    const double ym = y[i] + 0.5 * h;
    const ContactState d = geometry_->Solve(ym);
    ASSERT_EQ(d.status, core::SolveStatus::kSuccess) << ym;
    const ContactTableSample t = table_->Evaluate(ym);
    const ContactTableSample a = table_->Evaluate(y[i]), b = table_->Evaluate(y[i + 1]);
    for (int s = 0; s < 2; ++s) {
      const double v = t.wheel[s].contact_angle_rad;
      const double lo = std::min(a.wheel[s].contact_angle_rad, b.wheel[s].contact_angle_rad);
      const double hi = std::max(a.wheel[s].contact_angle_rad, b.wheel[s].contact_angle_rad);
      EXPECT_GE(v, lo - 1e-12) << ym;
      EXPECT_LE(v, hi + 1e-12) << ym;
    }
    if (moves(i - 1) || moves(i) || moves(i + 1)) {
      ++skipped;
      continue;
    }
    ++smooth;
    auto check = [&](double interp, double direct, double fa, double fb, double floor,
                     const char* what) {
      const double allowed = 0.1 * std::abs(fb - fa) + floor;
      const double e = std::abs(interp - direct);
      worst_ratio = std::max(worst_ratio, e / allowed);
      EXPECT_LE(e, allowed) << what << " at y = " << ym;
      return e;
    };
    const double e_dr = check(t.DeltaR(), d.DeltaR(), a.DeltaR(), b.DeltaR(), 1e-7, "Δr");
    check(t.roll_rad, d.roll_rad, a.roll_rad, b.roll_rad, 1e-7, "roll");
    for (int s = 0; s < 2; ++s) {
      const double e = check(t.wheel[s].contact_angle_rad, d.wheel[s].primary.contact_angle_rad,
                             a.wheel[s].contact_angle_rad, b.wheel[s].contact_angle_rad,
                             t.wheel[s].contact_angle_rad > 0.3 ? 1e-3 : 1e-5, "δ");
      if (std::abs(ym) < 5e-3) worst_tread_delta = std::max(worst_tread_delta, e);
    }
    if (std::abs(ym) < 5e-3) worst_tread_dr = std::max(worst_tread_dr, e_dr);
  }
  std::cout << "off-grid: " << smooth << " smooth intervals (" << skipped
            << " at contact jumps skipped): worst error / allowed = " << worst_ratio
            << "; tread |y| < 5 mm: max |ΔΔr| = " << worst_tread_dr * 1e6
            << " µm, max |Δδ| = " << worst_tread_delta * 1e3 << " mrad\n";
  EXPECT_GT(smooth, 30);
}

TEST_F(ContactTableTest, SymmetricProfilesGiveMirroredFunctions) {
  constexpr double kTol = 1e-9;   // the mirrored solves agree to the search tolerances
  for (double y : {0.00137, 0.0043, 0.0071, 0.0099}) {
    const ContactTableSample p = table_->Evaluate(y), m = table_->Evaluate(-y);
    EXPECT_NEAR(p.roll_rad, -m.roll_rad, kTol);
    EXPECT_NEAR(p.wheel[0].rolling_radius_m, m.wheel[1].rolling_radius_m, kTol);
    EXPECT_NEAR(p.wheel[0].contact_angle_rad, m.wheel[1].contact_angle_rad, 1e-6);
    EXPECT_NEAR(p.wheel[0].d_rolling_radius_dy, -m.wheel[1].d_rolling_radius_dy, 1e-5);
  }
  EXPECT_NEAR(table_->Evaluate(0.0).DeltaR(), 0.0, 1e-12);
}

TEST_F(ContactTableTest, FlangeIsInsideTheTableAndOutsideIsClamped) {
  // Tread contact angles near the centre are a few hundredths; the flange of S1002 is 70°.
  EXPECT_LT(table_->Evaluate(0.0).wheel[0].contact_angle_rad, 0.1);
  double max_delta = 0.0;
  for (double y = 0.0; y <= 0.012; y += 1e-4) {
    max_delta = std::max(max_delta, table_->Evaluate(y).wheel[0].contact_angle_rad);
  }
  EXPECT_GT(max_delta, 1.0);   // displaced to the left, the left flange touches within 12 mm
  const ContactTableSample edge = table_->Evaluate(0.012), out = table_->Evaluate(0.015);
  EXPECT_FALSE(out.inside);
  EXPECT_TRUE(edge.inside);
  EXPECT_EQ(out.wheel[0].contact_angle_rad, edge.wheel[0].contact_angle_rad);
  EXPECT_EQ(out.wheel[0].d_contact_angle_dy, 0.0);
  EXPECT_NEAR(out.axle_y_m - edge.axle_y_m, 0.003, 1e-15);
}

TEST_F(ContactTableTest, CreepCoefficientsScaleAsHertz) {
  // At y = 0 (a node) the scaled coefficients equal a direct Hertz + Kalker solve at N.
  const ContactState d = geometry_->Solve(0.0);
  const ContactPoint& p = d.wheel[0].primary;
  constexpr double kN = 57e3;
  RelativeCurvatures c;
  c.a_per_m = 0.5 * std::cos(p.contact_angle_rad) / p.rolling_radius_m;
  c.b_per_m = 0.5 * (p.wheel_curvature_per_m - p.rail_curvature_per_m);
  const CreepCoefficients direct = KalkerCreepCoefficients(SolveHertz(c, kN));
  const CreepCoefficients scaled = table_->CreepCoefficientsAt(table_->Evaluate(0.0).wheel[0], kN);
  constexpr double kTol = 1e-9;   // the ellipse's eccentricity is solved to ~1e-12
  EXPECT_TRUE(CompareRelative(scaled.f11_n, direct.f11_n, kTol));
  EXPECT_TRUE(CompareRelative(scaled.f22_n, direct.f22_n, kTol));
  EXPECT_TRUE(CompareRelative(scaled.f23_nm, direct.f23_nm, kTol));
  EXPECT_TRUE(CompareRelative(scaled.f33_nm2, direct.f33_nm2, kTol));
  std::cout << "clamped lateral curvatures at " << table_->num_clamped_curvatures()
            << " of " << 2 * table_->y().size() << " wheel nodes; two-point nodes "
            << table_->num_two_point_nodes() << "\n";
}

// Two-point patches. S1002/UIC60's primary contact jumps from the tread to the flange root
// between two nodes on each wheel (the left wheel for y > 0): the table splits each wheel
// there. At every node the patch whose part of the profile holds the rigid contact is the
// primary contact (gap 0, same r and δ); the other patch, where its part has a valley of the
// gap, is a local minimum of the vertical gap, here by brute force (every 2 µm along the wheel
// through ContactGeometry::Locate at the solved pose, independent of the search's sampling and
// refinement; 2 µm sampling misses a minimum by ≤ (1 µm)² g''/2 ≈ 1e-10 m for g'' ≤ 200 1/m).
// The gaps below 1 mm are Lipschitz in y (|dg/dy| ≤ tan δ_flange + tan δ_tread < 3), where
// the primary contact point jumps. A part of the profile off the rail gets an open gap.
constexpr double kOpenGapForTest = 0.01;   // contact_table.h: the depth and gap cap

// Multi-point patches. S1002/UIC60's primary contact jumps along the wheel onto the flange
// twice on each wheel (the left wheel for y > 0): tread → flange root between two valleys of
// the gap, and root → flank, one valley sweeping across; the table cuts the profile in the
// first only (and not in the tread jump at 0.55 mm, below 0.2 rad).
// At every node the patch whose part of the profile holds the rigid contact is the primary
// contact (gap 0, same r and δ); every other patch, where its part has a valley of the gap, is
// a local minimum of the vertical gap, here by brute force (every 2 µm along the wheel within
// ±60 µm, beyond the search's 50 µm samples, through ContactGeometry::Locate at the solved
// pose; 2 µm sampling misses a minimum by ≤ (1 µm)² g''/2 ≈ 1e-10 m for g'' ≤ 200 1/m), on its
// side of the cuts, no deeper than the brute-force ridge towards the contact. The gaps below
// 1 mm are Lipschitz in y (|dg/dy| ≤ tan δ_flange + tan δ_tread < 3) where the primary contact
// point jumps.
TEST_F(ContactTableTest, MultiPointPatchesAreTreadAndFlangeWithTheirGaps) {
  const std::vector<double>& y = table_->y();
  std::vector<ContactState> raw;
  for (double yi : y) raw.push_back(geometry_->Solve(yi));
  for (int side = 0; side < 2; ++side) {
    SCOPED_TRACE(side);
    ASSERT_EQ(table_->num_patches(side), 2);
    const Side sd = static_cast<Side>(side);
    const std::vector<double>& cuts = table_->patch_splits_m(side);
    ASSERT_EQ(cuts.size(), 1u);
    // Each cut lies inside a jump of the primary contact of more than kTwoPointJumpM onto an
    // angle above kFlangeSplitAngleRad, on the flange side (y > 4 mm for the left wheel).
    for (double cut : cuts) {
      bool found = false;
      for (std::size_t i = 0; i + 1 < y.size(); ++i) {
        const ContactPoint& a = raw[i].wheel[side].primary;
        const ContactPoint& b = raw[i + 1].wheel[side].primary;
        if (std::min(a.wheel_y_m, b.wheel_y_m) < cut && cut < std::max(a.wheel_y_m, b.wheel_y_m) &&
            std::abs(b.wheel_y_m - a.wheel_y_m) > kTwoPointJumpM) {
          found = true;
          EXPECT_GT((side == 0 ? 1.0 : -1.0) * y[i], 0.004);
          EXPECT_GT(std::max(a.contact_angle_rad, b.contact_angle_rad), kFlangeSplitAngleRad);
          std::cout << (side == 0 ? "left" : "right") << " wheel: cut at profile y = " << cut * 1e3
                    << " mm in the jump between y = " << y[i] * 1e3 << " and " << y[i + 1] * 1e3
                    << " mm (delta " << a.contact_angle_rad << " -> " << b.contact_angle_rad << ")\n";
        }
      }
      EXPECT_TRUE(found) << cut;
    }
    double max_gap_slope = 0.0;
    for (std::size_t i = 0; i < y.size(); ++i) {
      const ContactTableSample t = table_->Evaluate(y[i]);
      ASSERT_EQ(t.num_patches[side], 2);
      const ContactPoint& c = raw[i].wheel[side].primary;
      int holder = 0;
      while (holder < 1 && c.wheel_y_m < cuts[holder]) ++holder;
      EXPECT_NEAR(t.patch[side][holder].gap_m, 0.0, 1e-12) << y[i];
      EXPECT_NEAR(t.patch[side][holder].contact_angle_rad, c.contact_angle_rad, 1e-12) << y[i];
      EXPECT_NEAR(t.patch[side][holder].rolling_radius_m, c.rolling_radius_m, 1e-12) << y[i];
      if (i + 1 < y.size()) {
        const ContactTableSample nx = table_->Evaluate(y[i + 1]);
        for (int k = 0; k < 2; ++k) {   // gaps a wheel load can close (< 1 mm)
          if (std::max(nx.patch[side][k].gap_m, t.patch[side][k].gap_m) > 1e-3) continue;
          max_gap_slope = std::max(max_gap_slope, std::abs(nx.patch[side][k].gap_m - t.patch[side][k].gap_m) / (y[i + 1] - y[i]));
        }
      }
      const ContactState& st = raw[i];
      const ContactGeometry::ContactPatches two = geometry_->RegionContacts(sd, st, cuts, kTwoPointRidgeM);
      const Profile& w = geometry_->wheel(sd);
      for (int other = 0; other < 2; ++other) {
        if (other == holder) continue;
        EXPECT_GE(t.patch[side][other].gap_m, 0.0);
        if (!two.patch[other]) {   // no valley of its own: an open gap no load closes
          EXPECT_GE(t.patch[side][other].gap_m, 0.005) << y[i];
          EXPECT_EQ(t.patch[side][other].prominence_m, 0.0) << y[i];
          continue;
        }
        const double s0 = two.patch[other]->wheel_y_m;
        const double hi = other > 0 ? cuts[other - 1] : 1.0, lo = other < 1 ? cuts[other] : -1.0;
        EXPECT_TRUE(s0 >= lo && s0 < hi) << y[i];
        EXPECT_NEAR(t.patch[side][other].gap_m, two.patch[other]->gap_m, 1e-13) << y[i];
        double best = std::numeric_limits<double>::infinity(), at = s0;
        for (double s = std::max(w.y_min(), s0 - 6e-5); s <= std::min(w.y_max(), s0 + 6e-5); s += 2e-6) {
          const auto o = geometry_->Locate(sd, s, st.axle_y_m, st.z_m, st.roll_rad);
          if (o && o->wheel_z_m - o->rail_z_m < best) {
            best = o->wheel_z_m - o->rail_z_m;
            at = s;
          }
        }
        EXPECT_NEAR(two.patch[other]->gap_m, best, 2e-10) << y[i] << " mm";
        EXPECT_LT(std::abs(at - s0), 5.9e-5) << y[i];
        double ridge = 0.0;
        for (double s = std::min(s0, c.wheel_y_m); s <= std::max(s0, c.wheel_y_m); s += 2e-6) {
          const auto o = geometry_->Locate(sd, s, st.axle_y_m, st.z_m, st.roll_rad);
          if (o) ridge = std::max(ridge, o->wheel_z_m - o->rail_z_m);
        }
        EXPECT_LE(t.patch[side][other].prominence_m, ridge - two.patch[other]->gap_m + 1e-9) << y[i];
        EXPECT_NEAR(t.patch[side][other].prominence_m, std::min(two.depth_m[other], kOpenGapForTest), 1e-13);
      }
    }
    std::cout << "largest |dg/dy| of a patch below 1 mm: " << max_gap_slope << "\n";
    EXPECT_LT(max_gap_slope, 3.0);
  }
  // Without two_point no patches.
  ContactTableOptions o;
  o.two_point = false;
  const ContactLookupTable single = ContactLookupTable::Compute(*geometry_, o);
  EXPECT_EQ(single.num_patches(0), 0);
  EXPECT_EQ(single.Evaluate(0.007).num_patches[0], 0);
}

TEST(ContactTableOptionsTest, RejectsBadOptions) {
  ContactTableOptions o;
  o.step_m = 0.00007;   // 12 mm is not a multiple
  std::string why;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_THROW(ContactLookupTable::Compute(ContactGeometry(S1002OnUic60()), o),
               std::invalid_argument);
}

// The error rule (core/solve_status.h): a table whose contact search fails is returned with
// a status naming y, not thrown; evaluating it is a logic error. A cone 70 mm wide (from its
// flange back to its profile origin) on a crowned rail head 70 mm wide: shifted 50 mm to
// one side the two profiles no longer overlap laterally, so the ±50 mm grid cannot be solved.
TEST(ContactTableStatusTest, FailedSearchIsAReturnedStatus) {
  constexpr double kCrown = 0.3;
  std::vector<double> wy, wz, ry, rz;
  for (double y = -0.07; y <= 0.0000001; y += 0.001) {
    wy.push_back(y);
    wz.push_back(0.05 * y);
  }
  const double z30 = std::sqrt(kCrown * kCrown - 0.03 * 0.03) - kCrown;
  for (double y = -0.04; y <= 0.0300001; y += 0.0005) {
    ry.push_back(y);
    rz.push_back(y < -0.03 ? z30 - 2.0 * (-0.03 - y) : std::sqrt(kCrown * kCrown - y * y) - kCrown);
  }
  WheelsetTrackSetup s;
  s.wheel_left = s.wheel_right = Profile(wy, wz);
  s.rail_left = s.rail_right = Profile(ry, rz);
  s.back_to_back_m = 1.36;
  s.track_gauge_m = 2 * (0.75 - 0.03 - (0.014 + z30) / 2.0);
  ContactTableOptions o;
  o.half_range_m = 0.05;
  o.step_m = 1e-3;
  ContactLookupTable t;
  ASSERT_NO_THROW(t = ContactLookupTable::Compute(ContactGeometry(s), o));
  EXPECT_NE(t.status(), core::SolveStatus::kSuccess);
  EXPECT_NE(t.message().find("y = "), std::string::npos) << t.message();
  EXPECT_THROW(t.Evaluate(0.0), std::logic_error);
}

}  // namespace
}  // namespace railfreq::contact
