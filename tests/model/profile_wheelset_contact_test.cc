// Oracles for the nonlinear profile contact element (S1002 / UIC60 1:40, Manchester
// Vehicle 1): equilibrium and antisymmetry, its small-amplitude linearisation against the
// linear WheelsetContact built from the TANGENT quasi-linearisation (the independent route:
// λ, k_g and the creep coefficients there come from the raw contact table and a direct
// Hertz solve, not from this element's interpolation and resolution), friction saturation,
// flange growth and continuity at the table edge, and the finite-difference fallback.
#include "railfreq/model/profile_wheelset_contact.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "railfreq/contact/hertz.h"
#include "railfreq/contact/profile_io.h"
#include "railfreq/linearize/linearize.h"
#include "railfreq/linearize/quasi_linear_contact.h"
#include "railfreq/model/vehicle.h"
#include "railfreq/model/wheelset_contact.h"
#include "support/compare_matrices.h"
#include "support/manchester_profiles.h"

namespace railfreq::model {
namespace {

using testing::CompareMatrices;
using testing::CompareRelative;
using testing::kFiniteDifferenceTol;
using testing::kRoundoffTol;

// Manchester Vehicle 1: (32000 + 2·2615 + 4·1813) kg · 9.81 / 8 wheels.
constexpr double kWheelLoad = 44482.0 * 9.81 / 8.0;
constexpr double kSpeed = 30.0;
constexpr double kMu = 0.4;

using testing::S1002OnUic60;

std::shared_ptr<const contact::ContactLookupTable> SharedTable() {
  static const std::shared_ptr<const contact::ContactLookupTable> table =
      std::make_shared<const contact::ContactLookupTable>(
          contact::ContactLookupTable::Compute(contact::ContactGeometry(S1002OnUic60())));
  return table;
}

struct Rig {
  Vehicle v;
  int ws = -1, align = -1, cross = -1;
  const ForceElement* element = nullptr;
};

std::unique_ptr<Rig> MakeRig(const ProfileWheelsetContactParameters& p,
                             std::vector<Axis> dofs = {Axis::kY, Axis::kYaw},
                             std::vector<contact::GaugeWideningTable> gauge_tables = {},
                             std::shared_ptr<const contact::ContactLookupTable> table = SharedTable()) {
  auto r = std::make_unique<Rig>();
  r->ws = r->v.AddRigidBody("ws", 1813.0, {1120.0, 112.0, 1120.0}, {0, 0, 0.46}, dofs);
  r->align = r->v.AddTrackInput("align", 0.0, Axis::kY);
  r->cross = r->v.AddTrackInput("cross", 0.0, Axis::kRoll);
  auto e = std::make_shared<ProfileWheelsetContact>("contact", r->ws, r->align, r->cross,
                                                    std::move(table), p);
  if (!gauge_tables.empty()) e->SetGaugeWideningTables(std::move(gauge_tables));
  r->element = e.get();
  r->v.AddElement(e);
  return r;
}

ProfileWheelsetContactParameters Params(contact::CreepLaw law = contact::CreepLaw::kShenHedrickElkins) {
  ProfileWheelsetContactParameters p;
  p.wheel_load_n = kWheelLoad;
  p.friction_coefficient = kMu;
  p.law = law;
  return p;
}

Eigen::VectorXd Forces(const Rig& r, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                       double speed = kSpeed) {
  const Eigen::VectorXd u = Eigen::VectorXd::Zero(r.v.num_inputs());
  Eigen::VectorXd f = Eigen::VectorXd::Zero(r.v.num_dofs());
  r.element->AddForces(r.v, {q, qd, u, u, speed}, &f);
  return f;
}

// The element's analytic Jacobians against central differences of AddForces, kFiniteDifferenceTol
// of the largest entry of each matrix, step 1e-8 (AnalyticJacobiansMatchCentralDifferences says why).
void ExpectJacobiansMatchCentralDifferences(const Rig& r, const ElementState& s) {
  ForceJacobians an = ForceJacobians::Zero(r.v.num_dofs(), r.v.num_inputs());
  ASSERT_TRUE(r.element->AddJacobians(r.v, s, &an));
  const ForceJacobians fd = linearize::FiniteDifferenceJacobians(r.v, r.element, s, 1e-8);
  EXPECT_TRUE(CompareMatrices(an.dq, fd.dq, kFiniteDifferenceTol));
  EXPECT_TRUE(CompareMatrices(an.dqd, fd.dqd, kFiniteDifferenceTol));
  EXPECT_TRUE(CompareMatrices(an.du, fd.du, kFiniteDifferenceTol));
  EXPECT_TRUE(CompareMatrices(an.dud, fd.dud, kFiniteDifferenceTol));
}

Eigen::VectorXd Vec2(double a, double b) {
  Eigen::VectorXd x(2);
  x << a, b;
  return x;
}

TEST(ProfileWheelsetContactTest, CentredWheelsetAtRestHasNoNetForce) {
  const auto r = MakeRig(Params());
  const Eigen::VectorXd f = Forces(*r, Vec2(0, 0), Vec2(0, 0));
  // Each wheel carries −Q tan δ0 ≈ −1.1 kN laterally, and the contact-angle spin creep
  // force f23 sin δ0 cos δ0/r0 ≈ +0.9 kN: −245 N per wheel; the wheels cancel to the
  // round-off of the mirrored table.
  const auto* e = static_cast<const ProfileWheelsetContact*>(r->element);
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(2);
  const ProfileContactEvaluation ev = e->Evaluate(r->v, {z, z, z, z, kSpeed});
  EXPECT_GT(std::abs(ev.wheel[0].lateral_force_n), 100.0);
  std::cout << "centred: per-wheel lateral force " << ev.wheel[0].lateral_force_n << " N, net Q_y "
            << f[0] << " N, Q_psi " << f[1] << " N m\n";
  EXPECT_NEAR(f[0], 0.0, 1e-3);   // N; 1e-3 N ≪ 2 kN per wheel
  EXPECT_NEAR(f[1], 0.0, 1e-3);   // N·m
  // Also with the optional x, z, roll, pitch DOFs and contact springs.
  ProfileWheelsetContactParameters p = Params();
  p.normal_contact_stiffness_n_per_m = 1e9;
  p.spin_inertia_kg_m2 = 112.0;
  const auto r6 = MakeRig(p, {Axis::kX, Axis::kY, Axis::kZ, Axis::kRoll, Axis::kPitch, Axis::kYaw});
  const Eigen::VectorXd z6 = Eigen::VectorXd::Zero(6);
  Eigen::VectorXd f6 = Forces(*r6, z6, z6);
  // But for z: the two spin creep forces F_t = ±0.9 kN lean with the contact planes, and
  // their vertical components s F_t sin δ0 add up, 2 F_t sin δ0 (about 36 N upwards).
  const WheelsetDofs ix = ResolveWheelsetDofs(r6->v, r6->ws, "test");
  const ProfileContactEvaluation e6 =
      static_cast<const ProfileWheelsetContact*>(r6->element)->Evaluate(r6->v, {z6, z6, z6.head(2), z6.head(2), kSpeed});
  const double vertical = e6.wheel[0].ft_n * std::sin(e6.wheel[0].contact_angle_rad) -
                          e6.wheel[1].ft_n * std::sin(e6.wheel[1].contact_angle_rad);
  EXPECT_GT(std::abs(vertical), 10.0);
  EXPECT_NEAR(f6[ix.z], vertical, 1e-9 * std::abs(vertical));
  f6[ix.z] = 0.0;
  EXPECT_LT(f6.cwiseAbs().maxCoeff(), 1e-3);
}

TEST(ProfileWheelsetContactTest, SymmetricProfilesGiveAntisymmetricForces) {
  const auto r = MakeRig(Params());
  for (double y : {0.0013, 0.004, 0.0075, 0.011, 0.014}) {
    for (double psi : {0.0, 2e-3}) {
      const Eigen::VectorXd q = Vec2(y, psi), qd = Vec2(0.05, -0.02);
      const Eigen::VectorXd fp = Forces(*r, q, qd), fm = Forces(*r, -q, -qd);
      EXPECT_TRUE(CompareMatrices(fp, -fm, 1e-7)) << "y = " << y << ", psi = " << psi;
    }
  }
}

// The key independent check. Central differences of this element at y = ψ = 0 (linear
// creep law) against the linear WheelsetContact with the TANGENT quasi-linearisation's
// r0, λ, ℓ, f_ij, k_g (same table step 0.1 mm, same Hertz load Q/cos δ0) and the
// gravitational yaw stiffness k_a = 2 Q tan δ0 (ℓ − r0 tan δ0) (not derived by the
// quasi-linearisation). Contact-angle spin off (the linear element has none); the spin
// from the yaw rate, ψ̇ cos δ/V, carries cos² δ0 in the f23, f33 entries of C, which the
// reference applies. Tolerance 1e-3 per entry: the routes differ only in the Hertz
// load scaling (round-off) and in the central-difference truncation (h = 1e-6 m against
// a 0.1 mm table: relative O(1e-4) at most).
TEST(ProfileWheelsetContactTest, SmallAmplitudeLinearisationIsTheTangentLinearElement) {
  ProfileWheelsetContactParameters p = Params(contact::CreepLaw::kLinear);
  p.contact_angle_spin = false;
  const auto r = MakeRig(p);
  linearize::QuasiLinearContactOptions o;
  o.method = linearize::ContactLinearisation::kTangent;
  o.vertical_wheel_load_n = kWheelLoad;
  o.table_step_m = SharedTable()->step_m();
  const linearize::QuasiLinearContact ql =
      linearize::QuasiLineariseContact(contact::ContactGeometry(S1002OnUic60()), o);
  WheelsetContactParameters lp = ql.parameters;
  const double sigma = lp.contact_angle_spin_slope_per_m2;
  lp.contact_angle_spin_slope_per_m2 = 0.0;   // spin off on both sides first
  const double delta0 = SharedTable()->Evaluate(0.0).wheel[0].contact_angle_rad;
  const double t0 = std::tan(delta0), c2 = std::cos(delta0) * std::cos(delta0);
  lp.gravitational_yaw_stiffness_nm_per_rad =
      2 * kWheelLoad * t0 * (lp.contact_half_distance_m - lp.rolling_radius_m * t0);
  Vehicle lin;
  const int ws = lin.AddRigidBody("ws", 1813.0, {1120.0, 112.0, 1120.0}, {0, 0, 0.46},
                                  {Axis::kY, Axis::kYaw});
  const int al = lin.AddTrackInput("align", 0.0, Axis::kY);
  const int cr = lin.AddTrackInput("cross", 0.0, Axis::kRoll);
  auto le = std::make_shared<WheelsetContact>("lin", ws, al, cr, lp);
  lin.AddElement(le);

  const Eigen::VectorXd z2 = Eigen::VectorXd::Zero(2);
  const ElementState s{z2, z2, z2, z2, kSpeed};
  const ForceJacobians nl = linearize::FiniteDifferenceJacobians(r->v, r->element, s);
  ForceJacobians ref = ForceJacobians::Zero(2, 2);
  ASSERT_TRUE(le->AddJacobians(lin, s, &ref));
  ref.dqd(0, 1) *= c2;                                 // −2 f23 cos² δ0 / V
  ref.dqd(1, 1) += 2 * lp.f33_nm2 * (1 - c2) / kSpeed;  // −2 f11 ℓ²/V − 2 f33 cos² δ0 / V
  constexpr double kTol = 1e-3;
  double worst = 0.0;
  auto check = [&](const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const char* what) {
    for (int i = 0; i < a.rows(); ++i) {
      for (int j = 0; j < a.cols(); ++j) {
        if (b(i, j) == 0.0) {
          EXPECT_NEAR(a(i, j), 0.0, 1e-6 * b.cwiseAbs().maxCoeff()) << what << i << j;
          continue;
        }
        worst = std::max(worst, std::abs(a(i, j) / b(i, j) - 1.0));
        EXPECT_TRUE(CompareRelative(a(i, j), b(i, j), kTol)) << what << "(" << i << "," << j << ")";
      }
    }
  };
  check(nl.dq, ref.dq, "dq");
  check(nl.dqd, ref.dqd, "dqd");
  check(nl.du, ref.du, "du");
  check(nl.dud, ref.dud, "dud");
  std::cout << "tangent linearisation: k_g = " << lp.gravitational_stiffness_n_per_m
            << " N/m (element " << -nl.dq(0, 0) << "), λ = " << lp.conicity << ", k_a = "
            << lp.gravitational_yaw_stiffness_nm_per_rad << " N m/rad, f11 = " << lp.f11_n
            << ", f22 = " << lp.f22_n << ", f23 = " << lp.f23_nm << ", f33 = " << lp.f33_nm2
            << "; worst relative entry difference " << worst << "\n";

  // The contact-angle spin (default on) changes only the stiffness column of y.
  p.contact_angle_spin = true;
  const auto rs = MakeRig(p);
  const ForceJacobians spin = linearize::FiniteDifferenceJacobians(rs->v, rs->element, s);
  std::cout << "contact-angle spin: dQy/dy " << -nl.dq(0, 0) << " -> " << -spin.dq(0, 0)
            << " N/m (as stiffness), dQpsi/dy " << nl.dq(1, 0) << " -> " << spin.dq(1, 0)
            << "\n";
  EXPECT_GT(spin.dq(0, 0), nl.dq(0, 0));   // a negative lateral stiffness
  EXPECT_TRUE(CompareMatrices(spin.dqd, nl.dqd, 1e-6));
  // The linear element's spin σ from the same table: its stiffness terms −2 f23 σ, −2 f33 σ.
  std::cout << "linear element spin sigma = " << sigma << " 1/m2: dQy/dy " << -ref.dq(0, 0) << " -> "
            << -(ref.dq(0, 0) + 2 * lp.f23_nm * sigma) << ", dQpsi/dy " << ref.dq(1, 0) << " -> "
            << ref.dq(1, 0) + 2 * lp.f33_nm2 * sigma << "\n";
  // The lateral stiffness the spin removes: 2 f23 σ against the nonlinear element's (measured
  // 1.2 % apart, the static spin times the y-slope of each wheel's f23, which the linear
  // element leaves out); bound 2 %. (The yaw entry's spin part, 0.3 % of the entry, differs
  // by 30 % for the same reason and is not checked.)
  const double nonlinear_spin = spin.dq(0, 0) - nl.dq(0, 0);
  EXPECT_NEAR(2 * lp.f23_nm * sigma / nonlinear_spin, 1.0, 0.02) << nonlinear_spin;
}

TEST(ProfileWheelsetContactTest, ContactSpringRiseOfTheLinearElementIsTheTableRollSlope) {
  // Wheelset with y, z, roll, yaw and contact springs: the lateral–roll stiffness and the
  // cross-level input of the springs in the nonlinear element (lateral force −s Q_σ tan δ_σ,
  // penetrations against the table's rigid pose) against the linear element from the TANGENT
  // quasi-linearisation, whose rise slope ε = ℓ dφ0/dy comes from the raw contact table's
  // roll. Both are about 8 times smaller than they were with the conicity λ as the rise
  // (tan δ0 = 0.02 against λ(0) = 0.07 and λ(3 mm) = 0.17 for S1002/UIC60): the bug this
  // check found. Tolerance 1 %: ε = ℓ tan δ0/(ℓ − r0 tan δ0) differs from tan δ0 by 1.2 % (the
  // nonlinear element's force direction uses tan δ0).
  constexpr double kKn = 1.4e9;
  ProfileWheelsetContactParameters p = Params(contact::CreepLaw::kLinear);
  p.contact_angle_spin = false;
  p.normal_contact_stiffness_n_per_m = kKn;
  const auto r = MakeRig(p, {Axis::kY, Axis::kZ, Axis::kRoll, Axis::kYaw});
  linearize::QuasiLinearContactOptions o;
  o.method = linearize::ContactLinearisation::kTangent;
  o.vertical_wheel_load_n = kWheelLoad;
  o.table_step_m = SharedTable()->step_m();
  WheelsetContactParameters lp =
      linearize::QuasiLineariseContact(contact::ContactGeometry(S1002OnUic60()), o).parameters;
  lp.normal_contact_stiffness_n_per_m = kKn;
  lp.contact_angle_spin_slope_per_m2 = 0.0;   // the spin off on both sides
  ASSERT_TRUE(lp.rise_slope.has_value());
  const double tan0 = std::tan(SharedTable()->Evaluate(0.0).wheel[0].contact_angle_rad);
  EXPECT_NEAR(*lp.rise_slope, tan0, 0.02 * tan0) << "eps " << *lp.rise_slope << " lambda " << lp.conicity;
  EXPECT_LT(*lp.rise_slope, 0.5 * lp.conicity);
  Vehicle lin;
  const int ws = lin.AddRigidBody("ws", 1813.0, {1120.0, 112.0, 1120.0}, {0, 0, 0.46},
                                  {Axis::kY, Axis::kZ, Axis::kRoll, Axis::kYaw});
  const int al = lin.AddTrackInput("align", 0.0, Axis::kY);
  const int cr = lin.AddTrackInput("cross", 0.0, Axis::kRoll);
  auto le = std::make_shared<WheelsetContact>("lin", ws, al, cr, lp);
  lin.AddElement(le);
  const Eigen::VectorXd z4 = Eigen::VectorXd::Zero(4), z2 = Eigen::VectorXd::Zero(2);
  const ElementState s{z4, z4, z2, z2, kSpeed};
  const ForceJacobians nl = linearize::FiniteDifferenceJacobians(r->v, r->element, s);
  ForceJacobians ref = ForceJacobians::Zero(4, 2);
  ASSERT_TRUE(le->AddJacobians(lin, s, &ref));
  const int y = 0, roll = 2;
  EXPECT_TRUE(CompareRelative(nl.dq(y, roll), ref.dq(y, roll), 1e-2)) << nl.dq(y, roll) << " vs " << ref.dq(y, roll);
  EXPECT_TRUE(CompareRelative(nl.du(y, cr), ref.du(y, cr), 1e-2)) << nl.du(y, cr) << " vs " << ref.du(y, cr);
  // The roll row: the nonlinear element takes the moment of each wheel's force about the axle
  // centre, Σ [r_σ F_y,σ + (d_σ − s_σ ℓ) Q_σ] on top of ℓ Σ s_σ Q_σ, which the linear element
  // leaves out. By hand at the centre: the load increments' lever is ℓ − r0 tan δ0 (the normal's
  // line), and at constant Q the lateral normal components and the levers add
  //   Q Σ_σ [ −s_σ (r_σ' tan δ0 + r0 δ_σ' / cos² δ0) + d_σ' ],   ' = ∂/∂y.
  const contact::ContactTableSample c0 = SharedTable()->Evaluate(0.0);
  const double r0 = c0.wheel[0].rolling_radius_m, lc = le->parameters().contact_half_distance_m;
  const double lever = (lc - r0 * tan0) / lc;
  double constant_q = 0.0;
  for (int w = 0; w < 2; ++w) {
    const double side = w == 0 ? 1.0 : -1.0;
    const contact::WheelTableSample& t = c0.wheel[w];
    constant_q += -side * (t.d_rolling_radius_dy * tan0 + r0 * t.d_contact_angle_dy / std::pow(std::cos(t.contact_angle_rad), 2)) +
                  (t.d_track_y_dy - c0.d_axle_y_dy);
  }
  constant_q *= kWheelLoad;
  EXPECT_TRUE(CompareRelative(nl.dq(roll, y), ref.dq(roll, y) * lever + constant_q, 1e-2))
      << nl.dq(roll, y) << " vs " << ref.dq(roll, y) * lever + constant_q;
  EXPECT_TRUE(CompareRelative(nl.dq(roll, roll), ref.dq(roll, roll) * lever, 1e-2));
  EXPECT_TRUE(CompareRelative(nl.du(roll, cr), ref.du(roll, cr) * lever, 1e-2));

  // Contact damping c_n in both elements: the same structure on the rates.
  p.normal_contact_damping_n_s_per_m = 1e5;
  lp.normal_contact_damping_n_s_per_m = 1e5;
  const auto rd = MakeRig(p, {Axis::kY, Axis::kZ, Axis::kRoll, Axis::kYaw});
  Vehicle lind;
  const int wsd = lind.AddRigidBody("ws", 1813.0, {1120.0, 112.0, 1120.0}, {0, 0, 0.46},
                                    {Axis::kY, Axis::kZ, Axis::kRoll, Axis::kYaw});
  lind.AddTrackInput("align", 0.0, Axis::kY);
  lind.AddTrackInput("cross", 0.0, Axis::kRoll);
  auto led = std::make_shared<WheelsetContact>("lin", wsd, 0, 1, lp);
  lind.AddElement(led);
  const ForceJacobians nld = linearize::FiniteDifferenceJacobians(rd->v, rd->element, s);
  ForceJacobians refd = ForceJacobians::Zero(4, 2);
  ASSERT_TRUE(led->AddJacobians(lind, s, &refd));
  const int z = 1;
  EXPECT_TRUE(CompareRelative(nld.dqd(z, z), refd.dqd(z, z), 1e-2)) << nld.dqd(z, z) << " vs " << refd.dqd(z, z);
  EXPECT_NEAR(nld.dqd(z, z), -2e5, 2e3);
  // The roll row by hand, as above: the contact damping's moment with the normal's lever
  // ℓ − r0 tan δ0, the creep damping's (from the own roll rate, v = ẏ + r0 φ̇) with the lateral
  // creep force's lever r0 + ℓ tan δ0 (its lateral part at r0, its vertical part at ℓ).
  const double f22_term = refd.dqd(roll, roll) + 2 * 1e5 * lc * lc;   // −2 f22 r0² / V
  EXPECT_TRUE(CompareRelative(nld.dqd(roll, roll),
                              -2 * 1e5 * lc * (lc - r0 * tan0) + f22_term * (r0 + lc * tan0) / r0, 1e-2))
      << nld.dqd(roll, roll);
  EXPECT_TRUE(CompareRelative(nld.dqd(roll, y) - nl.dqd(roll, y), refd.dqd(roll, y) - ref.dqd(roll, y), 2e-2));
}

TEST(ProfileWheelsetContactTest, CreepForcesSaturateAtTheFrictionLimit) {
  const auto r = MakeRig(Params());
  const auto* e = static_cast<const ProfileWheelsetContact*>(r->element);
  const Eigen::VectorXd u = Eigen::VectorXd::Zero(2);
  double smallest_ratio_at_large = 1.0;
  for (double psi : {1e-4, 1e-3, 3e-3, 1e-2, 5e-2}) {
    for (double y : {0.0, 0.003, 0.0072, 0.01}) {
      for (double yd : {0.0, 0.3, -1.0}) {
        const Eigen::VectorXd q = Vec2(y, psi), qd = Vec2(yd, 0.1);
        const ProfileContactEvaluation ev = e->Evaluate(r->v, {q, qd, u, u, kSpeed});
        for (const ProfileWheelContactState& w : ev.wheel) {
          const double ratio = std::hypot(w.fx_n, w.ft_n) / (kMu * w.normal_force_n);
          EXPECT_LE(ratio, 1.0 + 1e-12) << y << " " << psi;
          if (psi >= 5e-2) smallest_ratio_at_large = std::min(smallest_ratio_at_large, ratio);
        }
      }
    }
  }
  // At 5 % creepage the linear resultant is > 3 μN: Shen–Hedrick–Elkins gives exactly μN.
  EXPECT_NEAR(smallest_ratio_at_large, 1.0, 1e-12);
}

TEST(ProfileWheelsetContactTest, FlangeForceGrowsSteeplyAndIsContinuousAtTheTableEdge) {
  const auto r = MakeRig(Params());
  auto fy = [&](double y) { return Forces(*r, Vec2(y, 0), Vec2(0, 0))[0]; };
  // Flange clearance: the first y where the restoring force exceeds Q (≈ 53 kN).
  double clearance = 0.0;
  for (double y = 0.0; y <= 0.012; y += 1e-5) {
    if (-fy(y) > kWheelLoad) {
      clearance = y;
      break;
    }
  }
  std::cout << "flange: F_y(3 mm) = " << fy(0.003) << " N, F_y(6 mm) = " << fy(0.006)
            << " N, |F_y| > Q from y = " << clearance * 1e3 << " mm, F_y(12 mm) = " << fy(0.012)
            << " N, F_y(13 mm) = " << fy(0.013) << " N\n";
  EXPECT_GT(clearance, 0.006);
  EXPECT_LT(clearance, 0.0085);
  EXPECT_GT(-fy(clearance + 5e-4), 10.0 * -fy(0.004));   // steep: flange vs tread
  // Continuous at the edge: the jump over ±1 µm is the edge spring's 1e8 N/m · 1 µm plus
  // the table's own slope there.
  const double below = fy(0.012 - 1e-6), above = fy(0.012 + 1e-6);
  EXPECT_NEAR(above, below, 1e8 * 1e-6 + 5e2);
  EXPECT_NEAR(fy(0.013) - fy(0.012), -1e8 * 1e-3, 1.0);   // the edge spring beyond
  EXPECT_TRUE(CompareRelative(fy(-0.013), -fy(0.013), 1e-9));
  // Beyond the edge the spring's force belongs to the flanging wheel (the left one for a
  // shift to the left, the right one to the right), and the wheels' forces sum to Q_y.
  const auto* e = static_cast<const ProfileWheelsetContact*>(r->element);
  const Eigen::VectorXd z2 = Eigen::VectorXd::Zero(2);
  for (double y : {0.013, -0.013}) {
    const Eigen::VectorXd q = Vec2(y, 0);
    const ProfileContactEvaluation ev = e->Evaluate(r->v, {q, z2, z2, z2, kSpeed});
    const int flanging = y > 0 ? 0 : 1;
    EXPECT_NEAR(std::abs(ev.edge_force_n), 1e8 * 1e-3, 1.0);
    EXPECT_EQ(ev.LateralForceOnWheel(flanging), ev.wheel[flanging].lateral_force_n + ev.edge_force_n);
    EXPECT_EQ(ev.LateralForceOnWheel(1 - flanging), ev.wheel[1 - flanging].lateral_force_n);
    EXPECT_NEAR(ev.LateralForceOnWheel(0) + ev.LateralForceOnWheel(1), fy(y), 1e-9 * std::abs(fy(y)));
    // The rail pushes the flanging wheel back towards the centre.
    EXPECT_LT(ev.LateralForceOnWheel(flanging) * y, 0.0);
  }
}

// The analytic Jacobians (forward-mode derivatives of the same computation) against
// central differences of AddForces, kFiniteDifferenceTol of the largest entry of each
// matrix. Step h = 1e-8 (not the linearizer's 1e-6): inside a cubic interval of the table
// (Δ = 0.1 mm) the truncation error is O((h/Δ)²) relative, 1e-4 at h = 1e-6 where the
// interpolant's curvature is large, 1e-8 here; round-off ε|f|/h ≈ 1e-4 N/m. The points are
// off the nodes (there the C¹ interpolant's second derivative jumps and the central
// difference is only O(h)). On the tread and on the flange
// inside the table, beyond its edge, with saturation partly (u < 3) and fully (u ≥ 3)
// active, with track inputs, and with contact springs (and their damping), spin inertia
// and all six DOFs.
TEST(ProfileWheelsetContactTest, AnalyticJacobiansMatchCentralDifferences) {
  struct Case {
    const char* what;
    double y, psi, yd, psid;
    bool six;
    double contact_damping = 0.0;
  };
  const Case cases[] = {
      {"tread, small creepage", 2.05e-3, 1e-4, 0.002, 0.001, false},
      {"tread, partly saturated", -3.3e-3, 2e-3, 0.05, -0.02, false},
      {"flange", 7.23e-3, 1e-3, 0.01, 0.02, false},
      {"beyond the table edge", 1.27e-2, -1e-3, 0.01, 0.02, false},
      {"fully saturated", 4.1e-3, 5e-2, -0.3, 0.1, false},
      {"six DOFs, contact springs", 3.07e-3, 1.5e-3, 0.04, -0.03, true},
      {"six DOFs, flange", -6.92e-3, -1e-3, 0.02, 0.01, true},
      {"six DOFs, contact damping", 3.07e-3, 1.5e-3, 0.04, -0.03, true, 1e5},
      {"six DOFs, flange, contact damping", -6.92e-3, -1e-3, 0.02, 0.01, true, 1e5},
      {"two-point (tread and flange root loaded)", 5.437e-3, 1e-3, 0.01, 0.02, false},
  };
  // Shen–Hedrick–Elkins, and FASTSIM through its exact Jacobian (fastsim.h) chained through the
  // creepages, the loads and the ellipse (states away from elements switching between
  // adhesion and sliding within the step).
  for (const contact::CreepLaw law : {contact::CreepLaw::kShenHedrickElkins, contact::CreepLaw::kFastsim}) {
    ProfileWheelsetContactParameters p = Params(law);
    p.spin_inertia_kg_m2 = 112.0;
    p.normal_contact_stiffness_n_per_m = 1e9;
    for (const Case& c : cases) {
      SCOPED_TRACE(c.what);
      SCOPED_TRACE(law == contact::CreepLaw::kFastsim ? "FASTSIM" : "Shen-Hedrick-Elkins");
      p.normal_contact_damping_n_s_per_m = c.contact_damping;
      const auto r = c.six ? MakeRig(p, {Axis::kX, Axis::kY, Axis::kZ, Axis::kRoll, Axis::kPitch,
                                         Axis::kYaw})
                           : MakeRig(p);
      const auto* e = static_cast<const ProfileWheelsetContact*>(r->element);
      const int n = r->v.num_dofs();
      Eigen::VectorXd q = Eigen::VectorXd::Zero(n), qd = q;
      const WheelsetDofs ix = ResolveWheelsetDofs(r->v, r->ws, "test");
      q[ix.y] = c.y;
      q[ix.yaw] = c.psi;
      qd[ix.y] = c.yd;
      qd[ix.yaw] = c.psid;
      Eigen::VectorXd u(r->v.num_inputs()), ud(r->v.num_inputs());
      u << 2e-5, 1e-5;    // alignment (m), cross-level (rad): the rails ±7.5 µm
      ud << 3e-3, -2e-3;
      if (c.six) {   // near the rigid pose at y_r, both springs compressed by a few µm
        const double y_r = c.y + e->rolling_radius_m() * u[1] - u[0];
        const contact::ContactTableSample g = SharedTable()->Evaluate(y_r);
        q[ix.z] = g.z_m - SharedTable()->Evaluate(0.0).z_m - 2e-6;
        q[ix.roll] = g.roll_rad - 3e-6;
        qd[ix.x] = 0.01;
        qd[ix.pitch] = -0.02;
        qd[ix.roll] = 0.01;
        qd[ix.z] = -0.005;
      }
      const ElementState s{q, qd, u, ud, kSpeed};
      const ProfileContactEvaluation ev = e->Evaluate(r->v, s);
      std::cout << c.what << ": y_r " << ev.y_r_m * 1e3 << " mm, saturation "
                << ev.wheel[0].saturation << " / " << ev.wheel[1].saturation << ", loads "
                << ev.wheel[0].wheel_load_n << " / " << ev.wheel[1].wheel_load_n << " N, inside "
                << ev.inside_table << "\n";
      if (c.six) {   // the springs' branch, not a lifted wheel
        EXPECT_GT(ev.wheel[0].wheel_load_n, 0.0);
        EXPECT_GT(ev.wheel[1].wheel_load_n, 0.0);
        EXPECT_NE(ev.wheel[0].wheel_load_n, kWheelLoad);
      }
      ExpectJacobiansMatchCentralDifferences(*r, s);
    }
  }
}

// The contact damper acts on the penetration rate: a centred wheelset moving down with ż
// (both wheels compressed at ṗ = −ż) gets Q_z = −2 c_n ż, rolling with φ̇ gets
// Q_φ = −2 ℓ² c_n φ̇ (ℓ the half contact distance); no damping force at rest.
TEST(ProfileWheelsetContactTest, ContactDampingActsOnThePenetrationRate) {
  ProfileWheelsetContactParameters p = Params();
  p.normal_contact_stiffness_n_per_m = 1e9;
  p.normal_contact_damping_n_s_per_m = 2e5;
  p.contact_angle_spin = false;   // no static spin creep forces for the load transfer to unbalance
  const auto r = MakeRig(p, {Axis::kX, Axis::kY, Axis::kZ, Axis::kRoll, Axis::kPitch, Axis::kYaw});
  const auto* e = static_cast<const ProfileWheelsetContact*>(r->element);
  const WheelsetDofs ix = ResolveWheelsetDofs(r->v, r->ws, "test");
  const Eigen::VectorXd z6 = Eigen::VectorXd::Zero(6);
  EXPECT_LT(Forces(*r, z6, z6).cwiseAbs().maxCoeff(), 1e-3);
  Eigen::VectorXd qd = z6;
  qd[ix.z] = -0.01;   // m/s: each wheel +2 kN
  EXPECT_TRUE(CompareRelative(Forces(*r, z6, qd)[ix.z], 2 * 2e5 * 0.01, 1e-12));
  qd.setZero();
  // Rolling about the contact points (ẏ = −r0 φ̇: no lateral creep) at φ̇ = 0.02 rad/s; the
  // penetration rate has ℓ (φ̇ − φ0' ẏ_r), φ0' the table's roll slope at the centre.
  const double l = e->contact_half_distance_m(), r0 = e->rolling_radius_m();
  qd[ix.roll] = 0.02;
  qd[ix.y] = -r0 * 0.02;
  const double roll_rate = 0.02 * (1.0 + r0 * SharedTable()->Evaluate(0.0).d_roll_dy);
  // The load increments act along the normals: their moment about the axle has the lever
  // ℓ − r0 tan δ0 (profile_wheelset_contact.h), the penetration rate the lever ℓ.
  const double tan0 = std::tan(SharedTable()->Evaluate(0.0).wheel[0].contact_angle_rad);
  EXPECT_TRUE(CompareRelative(Forces(*r, z6, qd)[ix.roll] - Forces(*r, z6, z6)[ix.roll],
                              -2 * l * (l - r0 * tan0) * 2e5 * roll_rate, 1e-9));
}

// The linearizer takes the analytic Jacobian; its own differences (off a node, h = 1e-8 as
// above) agree.
TEST(ProfileWheelsetContactTest, TheLinearizerUsesTheAnalyticJacobian) {
  const auto r = MakeRig(Params(contact::CreepLaw::kLinear));
  const Eigen::VectorXd u = Eigen::VectorXd::Zero(2);
  linearize::LinearizeOptions lo = linearize::LinearizeOptions::AtSpeed(kSpeed);
  lo.q0 = Vec2(2.03e-3, 1e-3);
  const linearize::LinearSystem ls = linearize::Linearize(r->v, lo);
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(2);
  ForceJacobians an = ForceJacobians::Zero(2, 2);
  ASSERT_TRUE(r->element->AddJacobians(r->v, {lo.q0, z, u, u, kSpeed}, &an));
  EXPECT_TRUE(CompareMatrices(ls.K, (-an.dq).eval(), kRoundoffTol));
  lo.finite_difference_only = true;
  lo.relative_step = 1e-8;
  const linearize::LinearSystem fd = linearize::Linearize(r->v, lo);
  EXPECT_TRUE(CompareMatrices(ls.K, fd.K, kFiniteDifferenceTol));
  EXPECT_TRUE(CompareMatrices(ls.C, fd.C, kFiniteDifferenceTol));
}

// With `supports_static_load` z and roll get the total wheel loads: a wheelset with Q = m g/2
// stands at the centred pose under its weight (−m g added by hand), Q_z = 2Q there, and Q_z
// falls to 0 when the wheels lift off (z above the rigid pose by more than Q/k_n), where the
// increments of the default give −2Q. The Jacobians are those of the default and match
// central differences.
TEST(ProfileWheelsetContactTest, StaticLoadIsCarriedAndVanishesOnLiftOff) {
  const std::vector<Axis> all{Axis::kX, Axis::kY, Axis::kZ, Axis::kRoll, Axis::kPitch, Axis::kYaw};
  constexpr double kMass = 2 * kWheelLoad / 9.81, kKn = 1e9;
  ProfileWheelsetContactParameters p = Params();
  p.normal_contact_stiffness_n_per_m = kKn;
  p.normal_contact_damping_n_s_per_m = 1e5;
  p.supports_static_load = true;
  p.contact_angle_spin = false;   // no spin creep forces, which a load transfer unbalances
  const auto held = MakeRig(p, all);
  p.supports_static_load = false;
  const auto bare = MakeRig(p, all);
  const WheelsetDofs ix = ResolveWheelsetDofs(held->v, held->ws, "test");
  const Eigen::VectorXd z6 = Eigen::VectorXd::Zero(6);
  Eigen::VectorXd f = Forces(*held, z6, z6);
  EXPECT_TRUE(CompareRelative(f[ix.z], 2 * kWheelLoad, 1e-12));
  f[ix.z] -= kMass * 9.81;
  EXPECT_LT(f.cwiseAbs().maxCoeff(), 1e-3);   // N, N·m (the centred test's round-off)
  // Rolled by a: the left wheel is relieved by k_n ℓ a, the right loaded; Q_z stays 2Q and
  // Q_φ = −2 k_n ℓ (ℓ − r0 tan δ0) a (the normals' lever), as the increments; lifted by 2Q/k_n, both wheels carry nothing.
  const double l = static_cast<const ProfileWheelsetContact*>(held->element)->contact_half_distance_m();
  Eigen::VectorXd q = z6;
  q[ix.roll] = 0.5 * kWheelLoad / (kKn * l);
  const Eigen::VectorXd fh = Forces(*held, q, z6), fb = Forces(*bare, q, z6);
  EXPECT_TRUE(CompareRelative(fh[ix.z], 2 * kWheelLoad, 1e-9));
  const double r0 = static_cast<const ProfileWheelsetContact*>(held->element)->rolling_radius_m();
  const double tan0 = std::tan(SharedTable()->Evaluate(0.0).wheel[0].contact_angle_rad);
  EXPECT_TRUE(CompareRelative(fh[ix.roll], -2 * kKn * l * (l - r0 * tan0) * q[ix.roll], 1e-6));
  EXPECT_TRUE(CompareMatrices(fh, fb + 2 * kWheelLoad * Eigen::VectorXd::Unit(6, ix.z), 1e-12));
  q.setZero();
  q[ix.z] = 2 * kWheelLoad / kKn;
  EXPECT_EQ(Forces(*held, q, z6)[ix.z], 0.0);
  EXPECT_TRUE(CompareRelative(Forces(*bare, q, z6)[ix.z], -2 * kWheelLoad, 1e-12));
  // One wheel off (roll 2Q/(k_n ℓ)): Q_z is the other wheel's load, Q_L + Q_R = Q + 2Q.
  q.setZero();
  q[ix.roll] = 2 * kWheelLoad / (kKn * l);
  const ProfileContactEvaluation ev =
      static_cast<const ProfileWheelsetContact*>(held->element)
          ->Evaluate(held->v, {q, z6, Eigen::VectorXd::Zero(2), Eigen::VectorXd::Zero(2), kSpeed});
  EXPECT_EQ(ev.wheel[0].wheel_load_n, 0.0);
  EXPECT_TRUE(CompareRelative(Forces(*held, q, z6)[ix.z], 3 * kWheelLoad, 1e-6));
  // Jacobians at a loaded state near the rigid pose: equal to the default's, and to
  // central differences.
  q.setZero();
  q[ix.y] = 2.05e-3;
  const contact::ContactTableSample g = SharedTable()->Evaluate(q[ix.y]);
  q[ix.z] = g.z_m - SharedTable()->Evaluate(0.0).z_m - 2e-6;
  q[ix.roll] = g.roll_rad - 3e-6;
  Eigen::VectorXd qd = z6;
  qd[ix.y] = 0.01;
  qd[ix.roll] = 0.01;
  const Eigen::VectorXd u = Eigen::VectorXd::Zero(2);
  const ElementState s{q, qd, u, u, kSpeed};
  ForceJacobians a = ForceJacobians::Zero(6, 2), b = ForceJacobians::Zero(6, 2);
  ASSERT_TRUE(held->element->AddJacobians(held->v, s, &a));
  ASSERT_TRUE(bare->element->AddJacobians(bare->v, s, &b));
  EXPECT_TRUE(CompareMatrices(a.dq, b.dq, 0.0));
  EXPECT_TRUE(CompareMatrices(a.dqd, b.dqd, 0.0));
  const ForceJacobians fd = linearize::FiniteDifferenceJacobians(held->v, held->element, s, 1e-8);
  EXPECT_TRUE(CompareMatrices(a.dq, fd.dq, kFiniteDifferenceTol));
  EXPECT_TRUE(CompareMatrices(a.dqd, fd.dqd, kFiniteDifferenceTol));
  // Without contact springs the wheelset's z still gets the constant 2Q.
  p.normal_contact_stiffness_n_per_m = 0.0;
  p.normal_contact_damping_n_s_per_m = 0.0;
  p.supports_static_load = true;
  EXPECT_TRUE(CompareRelative(Forces(*MakeRig(p, all), z6, z6)[ix.z], 2 * kWheelLoad, 1e-12));
}

// The own roll (roll a DOF): the wheel material at the contact points, r0 below the axle
// of the centred wheelset, slides laterally with ẏ + r0 φ̇. Rolling about the contact points
// (ẏ = −r0 φ̇) leaves the forces of the wheelset at rest; a roll rate a gives the creep forces
// of a lateral slide ẏ = r0 a, and their roll moment is (r0 + ℓ tan δ0) times their lateral
// resultant.
TEST(ProfileWheelsetContactTest, OwnRollMovesTheContactPointsLaterally) {
  ProfileWheelsetContactParameters p = Params();
  p.normal_contact_stiffness_n_per_m = 1e9;
  const auto r = MakeRig(p, {Axis::kX, Axis::kY, Axis::kZ, Axis::kRoll, Axis::kPitch, Axis::kYaw});
  const double r0 = static_cast<const ProfileWheelsetContact*>(r->element)->rolling_radius_m();
  const WheelsetDofs ix = ResolveWheelsetDofs(r->v, r->ws, "test");
  const Eigen::VectorXd z6 = Eigen::VectorXd::Zero(6);
  const double a = 0.02;   // rad/s
  Eigen::VectorXd rolling = z6, roll_rate = z6, slide = z6;
  rolling[ix.y] = -r0 * a;
  rolling[ix.roll] = a;
  roll_rate[ix.roll] = a;
  slide[ix.y] = r0 * a;
  const Eigen::VectorXd rest = Forces(*r, z6, z6);
  EXPECT_TRUE(CompareMatrices(Forces(*r, z6, rolling), rest, 1e-12));
  const Eigen::VectorXd df_roll = Forces(*r, z6, roll_rate) - rest, df_slide = Forces(*r, z6, slide) - rest;
  EXPECT_GT(std::abs(df_slide[ix.y]), 100.0);   // N: f22 r0 a/V ≈ 3 kN per wheel
  EXPECT_TRUE(CompareRelative(df_roll[ix.y], df_slide[ix.y], 1e-9));
  EXPECT_TRUE(CompareRelative(df_roll[ix.yaw], df_slide[ix.yaw], 1e-9));
  // The roll moment of the creep forces F_t about the axle: their lateral parts at r0 below
  // it, their vertical parts s F_t sin δ0 at ±ℓ: (r0 + ℓ tan δ0) times the lateral resultant.
  const double l = static_cast<const ProfileWheelsetContact*>(r->element)->contact_half_distance_m();
  const double lever = r0 + l * std::tan(SharedTable()->Evaluate(0.0).wheel[0].contact_angle_rad);
  EXPECT_TRUE(CompareRelative(df_roll[ix.roll], lever * df_slide[ix.y], 1e-9));
  EXPECT_TRUE(CompareRelative(df_slide[ix.roll], lever * df_slide[ix.y], 1e-9));
}

TEST(ProfileWheelsetContactTest, FactoryAndValidation) {
  Vehicle v;
  const int ws = v.AddRigidBody("ws", 1813.0, {1120.0, 112.0, 1120.0}, {0, 0, 0.46},
                                {Axis::kY, Axis::kYaw});
  contact::ContactTableOptions to;
  to.half_range_m = 0.002;   // quick
  const auto e = ProfileWheelsetContact::FromGeometry("ws.contact", ws, -1, -1, S1002OnUic60(),
                                                      Params(), to);
  EXPECT_NEAR(e->rolling_radius_m(), SharedTable()->CentredRollingRadius(), 1e-12);
  EXPECT_NEAR(e->contact_half_distance_m(), 0.75, 0.01);
  ProfileWheelsetContactParameters bad = Params();
  bad.wheel_load_n = 0.0;
  EXPECT_THROW(ProfileWheelsetContact("x", ws, -1, -1, SharedTable(), bad), std::invalid_argument);
  EXPECT_THROW(ProfileWheelsetContact("x", ws, -1, -1, nullptr, Params()), std::invalid_argument);
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(2);
  Eigen::VectorXd f = z;
  EXPECT_THROW(e->AddForces(v, {z, z, Eigen::VectorXd(), Eigen::VectorXd(), 0.0}, &f),
               std::invalid_argument);
}

}  // namespace
}  // namespace railfreq::model

namespace railfreq::model {
namespace {

// CreepLaw::kFastsim (issue 17 item 3): FASTSIM on the table's ellipse. At small creepage its
// forces are the linear law's (Fx, Fy exact in FASTSIM's limit, to its grid error 1/(2 n²)); at
// large creepage every wheel slides with |F| = μ N; its Jacobian is by central differences.
TEST(ProfileWheelsetContactTest, FastsimIsTheLinearLawAtSmallCreepageAndSlidesAtMuN) {
  ProfileWheelsetContactParameters fp = Params(contact::CreepLaw::kFastsim), lp = Params(contact::CreepLaw::kLinear);
  fp.contact_angle_spin = lp.contact_angle_spin = false;   // no static spin: a small creepage
  fp.fastsim_grid = 200;                                    // grid error 1/(2·200²) = 1.25e-5
  const std::vector<Axis> dofs = {Axis::kX, Axis::kY, Axis::kYaw};
  const auto fr = MakeRig(fp, dofs), lr = MakeRig(lp, dofs);
  const WheelsetDofs ix = ResolveWheelsetDofs(fr->v, fr->ws, "test");
  Eigen::VectorXd q = Eigen::VectorXd::Zero(3), qd = q;
  q[ix.yaw] = 2e-6;    // rad: η = −ψ, 1e-4 of the sliding creepage
  qd[ix.x] = 3e-5;     // m/s: ξ = 1e-6
  const Eigen::VectorXd f = Forces(*fr, q, qd), l = Forces(*lr, q, qd);
  EXPECT_GT(std::abs(l[ix.y]), 10.0);
  EXPECT_GT(std::abs(l[ix.x]), 10.0);
  EXPECT_TRUE(CompareRelative(f[ix.x], l[ix.x], 1e-4)) << f[ix.x] << " vs " << l[ix.x];
  EXPECT_TRUE(CompareRelative(f[ix.y], l[ix.y], 1e-4)) << f[ix.y] << " vs " << l[ix.y];
  // Large yaw (20 mrad): full sliding, |F| = μ N on each wheel (FASTSIM's grid sum is N).
  q[ix.yaw] = 0.02;
  qd.setZero();
  const auto* e = static_cast<const ProfileWheelsetContact*>(fr->element);
  const Eigen::VectorXd zu = Eigen::VectorXd::Zero(2);
  const ProfileContactEvaluation ev = e->Evaluate(fr->v, {q, qd, zu, zu, kSpeed});
  for (const ProfileWheelContactState& w : ev.wheel) {
    EXPECT_TRUE(CompareRelative(std::hypot(w.fx_n, w.ft_n), kMu * w.normal_force_n, 1e-9));
  }
  // The analytic Jacobian (FASTSIM's exact one) is finite in full sliding too.
  ForceJacobians jac = ForceJacobians::Zero(3, 2);
  EXPECT_TRUE(e->AddJacobians(fr->v, {q, qd, zu, zu, kSpeed}, &jac));
  EXPECT_TRUE(jac.dq.allFinite() && jac.dqd.allFinite());
  linearize::LinearizeOptions o = linearize::LinearizeOptions::AtSpeed(kSpeed);
  const linearize::LinearSystem s = linearize::Linearize(fr->v, o);
  EXPECT_TRUE(s.K.allFinite() && s.C.allFinite());
  // The lateral creep damping of the centred wheelset: FASTSIM's tangent is the linear 2 f22/V
  // (to the grid and the central difference).
  const linearize::LinearSystem sl = linearize::Linearize(lr->v, o);
  EXPECT_TRUE(CompareRelative(s.C(ix.y, ix.y), sl.C(ix.y, ix.y), 1e-3)) << s.C(ix.y, ix.y) << " vs " << sl.C(ix.y, ix.y);
  // The conical element refuses FASTSIM (it has no ellipse).
  WheelsetContactParameters wp;
  wp.rolling_radius_m = 0.46;
  wp.contact_half_distance_m = 0.75;
  wp.law = contact::CreepLaw::kFastsim;
  std::string why;
  EXPECT_FALSE(wp.IsValid(&why));
  EXPECT_NE(why.find("FASTSIM"), std::string::npos) << why;
}

// CreepLaw::kPolach: Polach's method (contact/polach.h) on the table's ellipse. A pure lateral
// creepage (yaw 2 µrad, 1e-4 of the sliding creepage, so Polach's O(ε²) curvature is ~1e-8)
// gives the linear law's lateral force and a pure ξ its longitudinal one; a combined creepage
// keeps the linear resultant's magnitude on each wheel (Polach directs it along the creepage);
// at large yaw (0.2 rad, ~10 × the sliding creepage) |F| → μ N; the Jacobian is differenced.
TEST(ProfileWheelsetContactTest, PolachIsTheLinearLawAtSmallCreepageAndSaturates) {
  ProfileWheelsetContactParameters pp = Params(contact::CreepLaw::kPolach), lp = Params(contact::CreepLaw::kLinear);
  pp.contact_angle_spin = lp.contact_angle_spin = false;   // no static spin: a small creepage
  const std::vector<Axis> dofs = {Axis::kX, Axis::kY, Axis::kYaw};
  const auto pr = MakeRig(pp, dofs), lr = MakeRig(lp, dofs);
  const WheelsetDofs ix = ResolveWheelsetDofs(pr->v, pr->ws, "test");
  Eigen::VectorXd q = Eigen::VectorXd::Zero(3), qd = q;
  q[ix.yaw] = 2e-6;    // rad: η = −ψ
  Eigen::VectorXd f = Forces(*pr, q, qd), l = Forces(*lr, q, qd);
  EXPECT_GT(std::abs(l[ix.y]), 10.0);
  EXPECT_TRUE(CompareRelative(f[ix.y], l[ix.y], 1e-6)) << f[ix.y] << " vs " << l[ix.y];
  q.setZero();
  qd[ix.x] = 3e-5;     // m/s: ξ = 1e-6
  f = Forces(*pr, q, qd);
  l = Forces(*lr, q, qd);
  EXPECT_GT(std::abs(l[ix.x]), 10.0);
  EXPECT_TRUE(CompareRelative(f[ix.x], l[ix.x], 1e-6)) << f[ix.x] << " vs " << l[ix.x];
  const auto* pe = static_cast<const ProfileWheelsetContact*>(pr->element);
  const auto* le = static_cast<const ProfileWheelsetContact*>(lr->element);
  const Eigen::VectorXd zu = Eigen::VectorXd::Zero(2);
  q[ix.yaw] = 2e-6;
  const ProfileContactEvaluation pc = pe->Evaluate(pr->v, {q, qd, zu, zu, kSpeed});
  const ProfileContactEvaluation lc = le->Evaluate(lr->v, {q, qd, zu, zu, kSpeed});
  for (int w = 0; w < 2; ++w) {
    EXPECT_TRUE(CompareRelative(std::hypot(pc.wheel[w].fx_n, pc.wheel[w].ft_n),
                                std::hypot(lc.wheel[w].fx_n, lc.wheel[w].ft_n), 1e-6));
  }
  q[ix.yaw] = 0.2;
  qd.setZero();
  const ProfileContactEvaluation big = pe->Evaluate(pr->v, {q, qd, zu, zu, kSpeed});
  for (const ProfileWheelContactState& w : big.wheel) {
    const double ratio = std::hypot(w.fx_n, w.ft_n) / (kMu * w.normal_force_n);
    EXPECT_GT(ratio, 0.999);
    EXPECT_LE(ratio, 1.0);
  }
  ForceJacobians jac = ForceJacobians::Zero(3, 2);
  EXPECT_FALSE(pe->AddJacobians(pr->v, {q, qd, zu, zu, kSpeed}, &jac));
  // The lateral creep damping of the centred wheelset: Polach's tangent is the linear 2 f22/V.
  linearize::LinearizeOptions o = linearize::LinearizeOptions::AtSpeed(kSpeed);
  const linearize::LinearSystem s = linearize::Linearize(pr->v, o), sl = linearize::Linearize(lr->v, o);
  EXPECT_TRUE(CompareRelative(s.C(ix.y, ix.y), sl.C(ix.y, ix.y), 1e-4)) << s.C(ix.y, ix.y) << " vs " << sl.C(ix.y, ix.y);
  // The conical element refuses Polach (it has no ellipse).
  WheelsetContactParameters wp;
  wp.rolling_radius_m = 0.46;
  wp.contact_half_distance_m = 0.75;
  wp.law = contact::CreepLaw::kPolach;
  std::string why;
  EXPECT_FALSE(wp.IsValid(&why));
  EXPECT_NE(why.find("Polach"), std::string::npos) << why;
}

}  // namespace
}  // namespace railfreq::model

namespace railfreq::model {
namespace {

// A gauge widening w in the wheelset's frame (track layouts): each wheel meets its own rail,
// so the left wheel at (y, w) is the left wheel at (y − w/2, 0) and the right wheel at
// (y, w) the right wheel at (y + w/2, 0); a centred wheelset stays in balance.
TEST(ProfileWheelsetContactTest, GaugeWideningPutsEachWheelAgainstItsOwnRail) {
  const auto r = MakeRig(Params());
  const auto* e = static_cast<const ProfileWheelsetContact*>(r->element);
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(2), u = Eigen::VectorXd::Zero(r->v.num_inputs());
  const double w = 0.0254, y = 0.003;
  std::vector<CurveBodyFrame> frames(1);
  frames[0].gauge_widening_m = w;
  const ProfileContactEvaluation widened = e->Evaluate(r->v, {Vec2(y, 0.0), z, u, u, kSpeed, &frames});
  const ProfileContactEvaluation left = e->Evaluate(r->v, {Vec2(y - w / 2, 0.0), z, u, u, kSpeed});
  const ProfileContactEvaluation right = e->Evaluate(r->v, {Vec2(y + w / 2, 0.0), z, u, u, kSpeed});
  EXPECT_EQ(widened.wheel[0].rolling_radius_m, left.wheel[0].rolling_radius_m);
  EXPECT_EQ(widened.wheel[0].contact_angle_rad, left.wheel[0].contact_angle_rad);
  EXPECT_EQ(widened.wheel[1].rolling_radius_m, right.wheel[1].rolling_radius_m);
  EXPECT_EQ(widened.wheel[1].contact_angle_rad, right.wheel[1].contact_angle_rad);
  // The table itself: the left wheel's radius at y − w/2.
  EXPECT_EQ(widened.wheel[0].rolling_radius_m, SharedTable()->Evaluate(y - w / 2).wheel[0].rolling_radius_m);
  // Widened rails: both wheels on smaller radii than centred (the contact moves to the field side).
  const ProfileContactEvaluation centred = e->Evaluate(r->v, {z, z, u, u, kSpeed});
  frames[0].gauge_widening_m = w;
  const ProfileContactEvaluation wide_centred = e->Evaluate(r->v, {z, z, u, u, kSpeed, &frames});
  EXPECT_LT(wide_centred.wheel[0].rolling_radius_m, centred.wheel[0].rolling_radius_m);
  Eigen::VectorXd f = Eigen::VectorXd::Zero(2);
  r->element->AddForces(r->v, {z, z, u, u, kSpeed, &frames}, &f);
  EXPECT_NEAR(f[0], 0.0, 1e-3);   // N: the mirrored table, as without widening
  EXPECT_NEAR(f[1], 0.0, 1e-3);
  // A zero widening in a given frame is the plain contact, bit for bit.
  frames[0].gauge_widening_m = 0.0;
  Eigen::VectorXd f0 = Eigen::VectorXd::Zero(2), f1 = Eigen::VectorXd::Zero(2);
  r->element->AddForces(r->v, {Vec2(y, 1e-3), Vec2(0.01, 0.0), u, u, kSpeed, &frames}, &f0);
  r->element->AddForces(r->v, {Vec2(y, 1e-3), Vec2(0.01, 0.0), u, u, kSpeed}, &f1);
  EXPECT_EQ(f0, f1);
  // The edge spring acts on the wheel beyond the table: the left wheel at y − w/2 > y_max.
  const double y_max = SharedTable()->half_range_m();
  frames[0].gauge_widening_m = w;
  Eigen::VectorXd fa = Eigen::VectorXd::Zero(2), fb = Eigen::VectorXd::Zero(2);
  r->element->AddForces(r->v, {Vec2(y_max + w / 2 + 1e-4, 0.0), z, u, u, kSpeed, &frames}, &fa);
  r->element->AddForces(r->v, {Vec2(y_max + 1e-4, 0.0), z, u, u, kSpeed}, &fb);
  // Both wheels' table samples are clamped at the same edges, the edge spring is stretched alike.
  EXPECT_GT(std::abs(fb[0]), 1e3);
  EXPECT_NEAR(fa[0], fb[0], 1e-9 * std::abs(fb[0]));
}

// Under a widening the rigid pose keeps each wheel's own axle height, H_σ = z0 + s_σ ℓ φ0 of its
// own sample (by hand from the table): the centred wheelset at z = H_L(−w/2) − z0(0), no roll,
// carries the static load on each wheel (zero penetration), also where the sample of the
// other wheel's argument has its flange up (w = 25.4 mm: ±12.7 mm, beyond the flange).
TEST(ProfileWheelsetContactTest, GaugeWideningKeepsEachWheelsAxleHeight) {
  ProfileWheelsetContactParameters p = Params();
  p.normal_contact_stiffness_n_per_m = 1e9;
  const auto r = MakeRig(p, {Axis::kY, Axis::kZ, Axis::kRoll, Axis::kYaw});
  const auto* e = static_cast<const ProfileWheelsetContact*>(r->element);
  const WheelsetDofs ix = ResolveWheelsetDofs(r->v, r->ws, "test");
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(4), u = Eigen::VectorXd::Zero(r->v.num_inputs());
  const double l = SharedTable()->CentredContactHalfDistance(), z_centre = SharedTable()->Evaluate(0.0).z_m;
  for (double w : {0.004, 0.0254}) {
    const contact::ContactTableSample left = SharedTable()->Evaluate(-w / 2), right = SharedTable()->Evaluate(w / 2);
    const double h_left = left.z_m + l * left.roll_rad, h_right = right.z_m - l * right.roll_rad;
    EXPECT_NEAR(h_left, h_right, 1e-12) << w;   // the mirrored table
    Eigen::VectorXd q = z;
    q[ix.z] = h_left - z_centre;
    std::vector<CurveBodyFrame> frames(1);
    frames[0].gauge_widening_m = w;
    const ProfileContactEvaluation ev = e->Evaluate(r->v, {q, z, u, u, kSpeed, &frames});
    EXPECT_NEAR(ev.wheel[0].wheel_load_n, kWheelLoad, 1e-6 * kWheelLoad) << w;
    EXPECT_NEAR(ev.wheel[1].wheel_load_n, kWheelLoad, 1e-6 * kWheelLoad) << w;
    // The mean of the two samples' poses would lift the wheelset by the flange's rise instead.
    if (w > 0.02) EXPECT_GT(0.5 * (left.z_m + right.z_m) - h_left, 1e-3) << w;
  }
}

}  // namespace
}  // namespace railfreq::model

namespace railfreq::model {
namespace {

// The nodes y_i (left wheel flanging, y > 0) where the left wheel's flange patch carries part
// of the load in rigid-pose contact (no springs): Q shared with the tread.
std::vector<double> SharedLoadNodes(const Rig& r) {
  const auto* e = static_cast<const ProfileWheelsetContact*>(r.element);
  const Eigen::VectorXd z2 = Eigen::VectorXd::Zero(2);
  std::vector<double> out;
  for (double y : SharedTable()->y()) {
    if (y <= 0.0) continue;
    const ProfileContactEvaluation ev = e->Evaluate(r.v, {Vec2(y, 0), z2, z2, z2, kSpeed});
    const ProfileWheelContactState& w = ev.wheel[0];
    if (w.num_patches == 2 && w.patch[0].wheel_load_n > 0.0 && w.patch[1].wheel_load_n > 0.0) out.push_back(y);
  }
  return out;
}

// Two-point contact shares the wheel load between tread and flange by a common vertical
// approach p. Checked at table nodes (where the tabulated Hertz constants are those of the
// nodes' curvatures) against SolveHertz at each patch's own normal force over its valley
// weight, independently of the N^{2/3} scaling: the normal approaches δ_k give the same p = δ_k / cos δ_k + g_k for both
// patches (to 1e-9 relative), and Σ Q_k = Q. Off the shared range only one patch carries, and
// on the tread the forces are those of the single-contact table.
TEST(ProfileWheelsetContactTest, TwoPointContactSharesTheLoadByTheHertzApproach) {
  const auto r = MakeRig(Params());
  const auto* e = static_cast<const ProfileWheelsetContact*>(r->element);
  const Eigen::VectorXd z2 = Eigen::VectorXd::Zero(2);
  const std::vector<double> shared = SharedLoadNodes(*r);
  ASSERT_GE(shared.size(), 1u);
  std::cout << "two-point contact (both patches loaded) at " << shared.size() << " nodes, y = "
            << shared.front() * 1e3 << " … " << shared.back() * 1e3 << " mm\n";
  const contact::KalkerCreepOptions& k = SharedTable()->options().kalker;
  int full = 0;
  for (double y : shared) {
    const ProfileContactEvaluation ev = e->Evaluate(r->v, {Vec2(y, 0), z2, z2, z2, kSpeed});
    const ProfileWheelContactState& w = ev.wheel[0];
    std::cout << "  y " << y * 1e3 << " mm: tread Q " << w.patch[0].wheel_load_n << " N, delta "
              << w.patch[0].contact_angle_rad << ", gap " << w.patch[0].gap_m * 1e6 << " um, w "
              << w.patch[0].weight << "; flange Q " << w.patch[1].wheel_load_n << " N, delta "
              << w.patch[1].contact_angle_rad << ", gap " << w.patch[1].gap_m * 1e6 << " um, w "
              << w.patch[1].weight << "\n";
  }
  for (double y : shared) {
    SCOPED_TRACE(y);
    const ProfileContactEvaluation ev = e->Evaluate(r->v, {Vec2(y, 0), z2, z2, z2, kSpeed});
    const ProfileWheelContactState& w = ev.wheel[0];
    EXPECT_NEAR(w.patch[0].wheel_load_n + w.patch[1].wheel_load_n, kWheelLoad, 1e-9 * kWheelLoad);
    EXPECT_EQ(w.patch[0].kind, 0);
    EXPECT_EQ(w.patch[1].kind, 1);
    // The flange root (S1002: 0.2 … 0.3 rad where the contact first jumps to it) is steeper than
    // the tread.
    EXPECT_GT(w.patch[1].contact_angle_rad, w.patch[0].contact_angle_rad);
    EXPECT_LT(w.patch[0].contact_angle_rad, 0.2);
    const contact::ContactTableSample t = SharedTable()->Evaluate(y);
    // The valleys' weights w_k (their depth, 1 from 0.1 mm; S1002/UIC60's ridge between tread
    // and flange root is shallower: 0.05 … 0.99 here) scale K_k: N_k / w_k = K_k δ_k^{3/2}.
    if (w.patch[0].weight < 0.01 || w.patch[1].weight < 0.01) continue;
    ++full;
    double p[2];
    for (int i = 0; i < 2; ++i) {
      const contact::WheelTableSample& s = t.patch[0][i];
      contact::RelativeCurvatures c;
      c.a_per_m = 0.5 * std::cos(s.contact_angle_rad) / s.rolling_radius_m;
      c.b_per_m = std::max(0.5 * (s.wheel_curvature_per_m - s.rail_curvature_per_m),
                           SharedTable()->options().min_lateral_curvature_per_m);
      const contact::HertzContact h =
          contact::SolveHertz(c, w.patch[i].normal_force_n / w.patch[i].weight, k.wheel, k.rail);
      EXPECT_NEAR(w.patch[i].normal_force_n * std::cos(s.contact_angle_rad), w.patch[i].wheel_load_n,
                  1e-9 * kWheelLoad);
      p[i] = h.approach_m / std::cos(s.contact_angle_rad) + s.gap_m;
    }
    EXPECT_NEAR(p[0], p[1], 1e-9 * p[0]);
    // The wheel's forces are the patches' sums.
    EXPECT_NEAR(w.lateral_force_n, w.patch[0].lateral_force_n + w.patch[1].lateral_force_n, 1e-9 * kWheelLoad);
    EXPECT_NEAR(w.fx_n, w.patch[0].fx_n + w.patch[1].fx_n, 1e-9 * kWheelLoad);
  }
  EXPECT_GE(full, 1);
  // On the tread (y = 2 mm) the flange's gap is open: the same forces as the table's one contact.
  ProfileWheelsetContactParameters single = Params();
  single.two_point_contact = false;
  const auto r1 = MakeRig(single);
  for (double y : {0.0, 0.00213, -0.0035}) {
    const Eigen::VectorXd f2 = Forces(*r, Vec2(y, 1e-3), Vec2(0.01, 0.002));
    const Eigen::VectorXd f1 = Forces(*r1, Vec2(y, 1e-3), Vec2(0.01, 0.002));
    EXPECT_TRUE(CompareMatrices(f2, f1, kRoundoffTol)) << y;
    const ProfileContactEvaluation ev = e->Evaluate(r->v, {Vec2(y, 0), z2, z2, z2, kSpeed});
    EXPECT_EQ(ev.wheel[0].patch[1].wheel_load_n, 0.0) << y;
  }
}

// From one point to two: as the wheelset moves towards the flange the flange patch takes the
// load from 0 to all of Q continuously (no step between samples 1 µm apart larger than the
// steepest slope allows) and monotonically, and the lateral force grows monotonically; the
// analytic Jacobian matches central differences inside the shared range (off the nodes).
TEST(ProfileWheelsetContactTest, TwoPointTransitionIsContinuousAndDifferentiable) {
  const auto r = MakeRig(Params());
  const auto* e = static_cast<const ProfileWheelsetContact*>(r->element);
  const Eigen::VectorXd z2 = Eigen::VectorXd::Zero(2);
  const std::vector<double> shared = SharedLoadNodes(*r);
  ASSERT_GE(shared.size(), 1u);
  const double h = SharedTable()->step_m();
  const double y0 = shared.front() - 3 * h, y1 = shared.back() + 3 * h;
  double last_flange = -1.0, last_fy = 0.0, max_step = 0.0;
  bool first = true;
  for (double y = y0; y <= y1; y += 1e-6) {
    const ProfileContactEvaluation ev = e->Evaluate(r->v, {Vec2(y, 0), z2, z2, z2, kSpeed});
    const double flange = ev.wheel[0].patch[1].wheel_load_n;
    const double fy = ev.wheel[0].lateral_force_n + ev.wheel[1].lateral_force_n;
    if (!first) {
      EXPECT_GE(flange, last_flange - 1e-6 * kWheelLoad) << y;
      EXPECT_LE(fy, last_fy + 1e-6 * kWheelLoad) << y;   // restoring: more negative to the left
      max_step = std::max(max_step, std::abs(flange - last_flange));
    }
    first = false;
    last_flange = flange;
    last_fy = fy;
  }
  std::cout << "flange patch load: largest change over 1 µm " << max_step << " N (Q = " << kWheelLoad << " N)\n";
  EXPECT_LT(max_step, 0.05 * kWheelLoad);   // the shared range spans tens of µm at least
  EXPECT_EQ(e->Evaluate(r->v, {Vec2(y0, 0), z2, z2, z2, kSpeed}).wheel[0].patch[1].wheel_load_n, 0.0);
  EXPECT_NEAR(e->Evaluate(r->v, {Vec2(y1, 0), z2, z2, z2, kSpeed}).wheel[0].patch[1].wheel_load_n, kWheelLoad,
              1e-9 * kWheelLoad);
  // Jacobians off the nodes in the shared range (the FD test's step and tolerance).
  const double y = shared[shared.size() / 2] + 0.37 * h;
  const Eigen::VectorXd q = Vec2(y, 1e-3), qd = Vec2(0.01, 0.02);
  Eigen::VectorXd u(r->v.num_inputs()), ud(r->v.num_inputs());
  u << 2e-6, 1e-6;
  ud << 3e-3, -2e-3;
  const ElementState s{q, qd, u, ud, kSpeed};
  const ProfileContactEvaluation ev = e->Evaluate(r->v, s);
  ASSERT_GT(ev.wheel[0].patch[1].wheel_load_n, 0.0);
  ASSERT_GT(ev.wheel[0].patch[0].wheel_load_n, 0.0);
  ExpectJacobiansMatchCentralDifferences(*r, s);
}

}  // namespace
}  // namespace railfreq::model

namespace railfreq::model {
namespace {

// Widened-gauge tables at 4, 6, 12, 14, 24 and 26 mm (the nominal one is 0): enough to blend
// at w = 5, 13 and 25.4 mm.
const std::vector<contact::GaugeWideningTable>& SomeGaugeTables() {
  static const std::vector<contact::GaugeWideningTable> tables = [] {
    std::vector<contact::GaugeWideningTable> t;
    for (double w : {0.005, 0.013, 0.025}) {
      for (auto& g : contact::ComputeGaugeWideningTables(S1002OnUic60(), w - 1e-3, w + 1e-3)) t.push_back(g);
    }
    return t;
  }();
  return tables;
}

// The contact of a wheelset on the gauge widened by w (an independent table of G + w, computed
// directly, not one of the tabulated widenings).
std::shared_ptr<const contact::ContactLookupTable> DirectWidenedTable(double w) {
  contact::WheelsetTrackSetup s = S1002OnUic60();
  s.track_gauge_m += w;
  contact::ContactTableOptions o;
  o.half_range_m = 0.025;
  return std::make_shared<const contact::ContactLookupTable>(
      contact::ContactLookupTable::Compute(contact::ContactGeometry(s), o));
}

// With widened-gauge tables, a frame's widening w between two of them gives each wheel the
// geometry of the track of gauge G + w: against a table computed directly at G + w, over the
// tread and the flange root (|y| < 6 mm + w/2, before the root → flank jump) the contact angles
// agree to 1e-4 rad and the rolling radii to 2 µm (measured: 6e-5 rad, 0.9 µm; each wheel is
// at most 0.5 mm from a node of widening). The nominal table alone, each wheel at y ∓ w/2 with
// the other wheel's flange rolling the sample's pose, misses by 4 mrad (w = 5 mm) to 38 mrad
// (25.4 mm). At a node the tabulated table's values are taken as they are.
TEST(ProfileWheelsetContactTest, WidenedGaugeTablesGiveTheGeometryOfTheWidenedTrack) {
  const auto blended = MakeRig(Params(), {Axis::kY, Axis::kYaw}, SomeGaugeTables());
  const auto plain = MakeRig(Params());
  const auto* eb = static_cast<const ProfileWheelsetContact*>(blended->element);
  const auto* ep = static_cast<const ProfileWheelsetContact*>(plain->element);
  ASSERT_EQ(eb->gauge_widening_tables().size(), 6u);
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(2), u = Eigen::VectorXd::Zero(2);
  std::vector<CurveBodyFrame> frames(1);
  for (double w : {0.005, 0.013, 0.0254}) {
    const auto direct = MakeRig(Params(), {Axis::kY, Axis::kYaw}, {}, DirectWidenedTable(w));
    const auto* ed = static_cast<const ProfileWheelsetContact*>(direct->element);
    frames[0].gauge_widening_m = w;
    double angle = 0.0, radius = 0.0, angle_plain = 0.0;
    for (double y = -0.006 - w / 2; y <= 0.006 + w / 2; y += 2.5e-4) {
      const Eigen::VectorXd q = Vec2(y, 0.0);
      const ProfileContactEvaluation b = eb->Evaluate(blended->v, {q, z, u, u, kSpeed, &frames});
      const ProfileContactEvaluation p = ep->Evaluate(plain->v, {q, z, u, u, kSpeed, &frames});
      const ProfileContactEvaluation d = ed->Evaluate(direct->v, {q, z, u, u, kSpeed});
      for (int k = 0; k < 2; ++k) {
        angle = std::max(angle, std::abs(b.wheel[k].contact_angle_rad - d.wheel[k].contact_angle_rad));
        radius = std::max(radius, std::abs(b.wheel[k].rolling_radius_m - d.wheel[k].rolling_radius_m));
        angle_plain = std::max(angle_plain, std::abs(p.wheel[k].contact_angle_rad - d.wheel[k].contact_angle_rad));
      }
    }
    EXPECT_LT(angle, 1e-4) << w;
    EXPECT_LT(radius, 2e-6) << w;
    EXPECT_GT(angle_plain, 4e-3) << w;
  }
  // At the node w = 12 mm: that table's values at y.
  frames[0].gauge_widening_m = SomeGaugeTables()[2].widening_m;
  const contact::ContactLookupTable& t12 = *SomeGaugeTables()[2].table;
  for (double y : {-0.004, 0.0013, 0.009}) {
    const ProfileContactEvaluation b = eb->Evaluate(blended->v, {Vec2(y, 0.0), z, u, u, kSpeed, &frames});
    const contact::ContactTableSample g = t12.Evaluate(y);
    // (the tread patch of two-point contact: its own channel of the same nodes)
    EXPECT_NEAR(b.wheel[0].rolling_radius_m, g.wheel[0].rolling_radius_m, 1e-12) << y;
    EXPECT_NEAR(b.wheel[1].contact_angle_rad, g.wheel[1].contact_angle_rad, 1e-12) << y;
  }
}

// The blend is continuous in w (at a node and in between), its Jacobians are the central
// differences of its forces, and Evaluate's blended wheel forces add up to AddForces' Q_y.
TEST(ProfileWheelsetContactTest, GaugeTableBlendIsContinuousAndDifferentiable) {
  const auto r = MakeRig(Params(contact::CreepLaw::kFastsim), {Axis::kY, Axis::kYaw}, SomeGaugeTables());
  const auto* e = static_cast<const ProfileWheelsetContact*>(r->element);
  const Eigen::VectorXd u = Eigen::VectorXd::Zero(2);
  // y off the nodes of every table's residual shifts (a central difference across a node of the
  // C¹ interpolant differs from its one derivative by h·Δf''/2, 1e-5 here).
  const Eigen::VectorXd q = Vec2(0.00413, 1e-3), qd = Vec2(0.02, 0.005);
  std::vector<CurveBodyFrame> frames(1);
  auto forces = [&](double w) {
    frames[0].gauge_widening_m = w;
    Eigen::VectorXd f = Eigen::VectorXd::Zero(2);
    r->element->AddForces(r->v, {q, qd, u, u, kSpeed, &frames}, &f);
    return f;
  };
  for (double node : {0.004, 0.006, 0.012}) {
    const Eigen::VectorXd below = forces(node - 1e-9), at = forces(node), above = forces(node + 1e-9);
    EXPECT_LT((below - at).norm(), 1e-5 * at.norm()) << node;
    EXPECT_LT((above - at).norm(), 1e-5 * at.norm()) << node;
  }
  for (double w : {0.005, 0.0093, 0.013}) {
    frames[0].gauge_widening_m = w;
    ExpectJacobiansMatchCentralDifferences(*r, {q, qd, u, u, kSpeed, &frames});
    const ProfileContactEvaluation ev = e->Evaluate(r->v, {q, qd, u, u, kSpeed, &frames});
    const Eigen::VectorXd f = forces(w);
    EXPECT_NEAR(ev.LateralForceOnWheel(0) + ev.LateralForceOnWheel(1), f[0], 1e-9 * f.norm()) << w;
  }
}

// WithParameters keeps the tables and inputs; without `analytic_jacobian` AddJacobians declines
// (the linearizer differences the same forces).
TEST(ProfileWheelsetContactTest, WithParametersCopiesTheElement) {
  const auto r = MakeRig(Params(contact::CreepLaw::kFastsim), {Axis::kY, Axis::kYaw}, {SomeGaugeTables()[0]});
  const auto* e = static_cast<const ProfileWheelsetContact*>(r->element);
  ProfileWheelsetContactParameters p = e->parameters();
  p.analytic_jacobian = false;
  const std::shared_ptr<ProfileWheelsetContact> copy = e->WithParameters(p);
  EXPECT_EQ(copy->name(), e->name());
  EXPECT_EQ(&copy->table(), &e->table());
  EXPECT_EQ(copy->gauge_widening_tables().size(), 1u);
  const Eigen::VectorXd u = Eigen::VectorXd::Zero(2);
  std::vector<CurveBodyFrame> frames(1);
  frames[0].gauge_widening_m = 0.003;
  const Eigen::VectorXd q = Vec2(0.003, 1e-3), qd = Vec2(0.01, 0.0);
  const ElementState s{q, qd, u, u, kSpeed, &frames};
  Eigen::VectorXd f0 = Eigen::VectorXd::Zero(2), f1 = Eigen::VectorXd::Zero(2);
  e->AddForces(r->v, s, &f0);
  copy->AddForces(r->v, s, &f1);
  EXPECT_EQ(f0, f1);
  ForceJacobians jac = ForceJacobians::Zero(2, 2);
  EXPECT_TRUE(e->AddJacobians(r->v, s, &jac));
  EXPECT_FALSE(copy->AddJacobians(r->v, s, &jac));
  p.friction_coefficient = -1.0;
  EXPECT_THROW(e->WithParameters(p), std::invalid_argument);
}

TEST(ProfileWheelsetContactTest, GaugeTablesAreChecked) {
  const auto r = MakeRig(Params());
  auto e = std::make_shared<ProfileWheelsetContact>("c", r->ws, r->align, r->cross, SharedTable(), Params());
  const contact::GaugeWideningTable g = SomeGaugeTables()[0];
  EXPECT_THROW(e->SetGaugeWideningTables({{0.0, g.table}}), std::invalid_argument);
  EXPECT_THROW(e->SetGaugeWideningTables({g, g}), std::invalid_argument);
  EXPECT_THROW(e->SetGaugeWideningTables({{0.004, nullptr}}), std::invalid_argument);
  EXPECT_THROW(e->SetGaugeWideningTables({{std::numeric_limits<double>::quiet_NaN(), g.table}}),
               std::invalid_argument);
  contact::ContactTableOptions other;
  other.reference_normal_load_n = 5e4;
  contact::WheelsetTrackSetup s = S1002OnUic60();
  s.track_gauge_m += 0.004;
  auto t = std::make_shared<const contact::ContactLookupTable>(
      contact::ContactLookupTable::Compute(contact::ContactGeometry(s), other));
  EXPECT_THROW(e->SetGaugeWideningTables({{0.004, t}}), std::invalid_argument);
  e->SetGaugeWideningTables({SomeGaugeTables()[1], g});   // sorted by the element
  EXPECT_LT(e->gauge_widening_tables()[0].widening_m, e->gauge_widening_tables()[1].widening_m);
}

}  // namespace
}  // namespace railfreq::model
