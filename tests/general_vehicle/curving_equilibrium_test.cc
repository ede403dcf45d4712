// Oracles for quasi-static curving (general_vehicle/curving_equilibrium.h): the force balance of
// the whole vehicle in the curve, a curve of infinite radius against straight track (state and
// linearisation), the mirror image of a left and a right curve, and the time domain run into the
// same curve and left to settle.
#include "railfreq/general_vehicle/curving_equilibrium.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "railfreq/analysis/complex_modes.h"
#include "railfreq/general_vehicle/vehicle_deck.h"
#include "railfreq/linearize/linearize.h"
#include "railfreq/timesim/integrator.h"
#include "railfreq/timesim/vehicle_ode.h"
#include "support/compare_matrices.h"

namespace railfreq::general_vehicle {
namespace {

using testing::CompareMatrices;
using testing::CompareRelative;
using testing::kTightTol;

std::string Input(const std::string& rel) { return std::string(RAILFREQ_SOURCE_DIR) + "/inputs/" + rel; }

GeneralVehicle Manchester() {
  GeneralVehicleOptions o;
  o.nonlinear_profile_contact = true;
  return BuildGeneralVehicle(ReadVehicleDeck(Input("stability/manchester_vehicle1.deck")), o);
}

const GeneralVehicle& SharedManchester() {
  static const GeneralVehicle v = Manchester();
  return v;
}

// Σ over the wheelsets of the rails' forces (each in its own track frame, turned into the vehicle
// frame), plus the body forces m a in each body's frame, plus the traction on the held DOF: zero
// for a steady state (the internal forces cancel as vectors), to 1e-6 of the weight. Vertical:
// Σ Q against Σ m (−a_z).
void ExpectForcesBalance(const GeneralVehicle& gv, const CurveCase& c, const CurvingEquilibrium& eq) {
  double mass = 0.0;
  for (const model::Body& b : gv.vehicle.bodies()) mass += b.mass_kg;
  const double weight = mass * gv.vehicle.gravity_mps2();
  const model::Vehicle v = VehicleInCurve(gv, c);
  const Eigen::Vector2d a = c.Curve().Acceleration(c.speed_mps, v.gravity_mps2());
  Eigen::Vector2d sum(eq.traction_n, 0.0);   // the car body's frame is the vehicle frame (x = 0)
  double vertical = 0.0;
  for (const model::Body& b : v.bodies()) {
    sum += b.curve_frame.rotation.topLeftCorner<2, 2>() * Eigen::Vector2d(0.0, b.mass_kg * a[0]);
  }
  for (const CurvingWheelset& w : eq.wheelsets) {
    const double yaw = c.Curve().curvature_1_per_m * w.x_m;
    const Eigen::Rotation2Dd frame(yaw);
    // ΣY is the force on the track along the outside; the rails' force on the wheelset, + left:
    const double lateral = c.radius_m < 0.0 ? -w.sum_y_n : w.sum_y_n;
    sum += frame * Eigen::Vector2d(w.wheels[0].longitudinal_n + w.wheels[1].longitudinal_n, lateral);
    vertical += w.wheels[0].q_n + w.wheels[1].q_n;
  }
  EXPECT_LT(sum.cwiseAbs().maxCoeff(), 1e-6 * weight) << c.radius_m << ": " << sum.transpose();
  EXPECT_TRUE(CompareRelative(vertical, -mass * a[1], 1e-6)) << c.radius_m;
  // The scalar form, Σ ΣY = m (V²/R − g h/2b): each ΣY is in its own wheelset's
  // frame, so it differs from the outward body force m |a_y| (exact, track plane) by at most
  // the longitudinal wheel forces' and the bodies' turn, Σ |F_x| |sin κ x| + Σ m |a_y| (1 − cos κ x).
  const double kappa = c.Curve().curvature_1_per_m;
  double sum_y = 0.0, turn = 0.0;
  for (const CurvingWheelset& w : eq.wheelsets) {
    sum_y += w.sum_y_n;
    turn += std::abs(w.wheels[0].longitudinal_n + w.wheels[1].longitudinal_n) * std::abs(std::sin(kappa * w.x_m));
  }
  for (const model::Body& b : v.bodies()) {
    turn += b.mass_kg * std::abs(a[0]) * (1.0 - std::cos(b.curve_frame.yaw_rad));
  }
  const double outward = (kappa < 0.0 ? 1.0 : -1.0) * mass * a[0];
  const double small_angle =
      mass * (c.speed_mps * c.speed_mps / std::abs(c.radius_m) - v.gravity_mps2() * c.cant_m / 1.5);
  std::cout << "R = " << c.radius_m << " m: sum of sum Y " << sum_y << " N; m |a_y| " << outward
            << " N; m (V^2/R - g h/2b) " << small_angle << " N; bound of the turn " << turn
            << " N; continuation steps " << eq.continuation_steps << ", iterations " << eq.iterations << "\n";
  EXPECT_LE(std::abs(sum_y - outward), turn + 1e-6 * weight) << c.radius_m;
}

// The steady states balance the body forces (ExpectForcesBalance), with two-point wheels too.
TEST(CurvingEquilibriumTest, WheelRailForcesBalanceTheBodyForcesOfTheWholeVehicle) {
  const GeneralVehicle& gv = SharedManchester();
  // R = 1500 m without cant at 30 m/s: the leading outer wheel in two-point contact (tread and
  // flange root both loaded).
  for (const CurveCase& c : {CurveCase{1000.0, 0.05, 30.0}, CurveCase{-600.0, 0.08, 20.0},
                             CurveCase{150.0, 0.1, 4.4}, CurveCase{1500.0, 0.0, 30.0}}) {
    const CurvingEquilibrium eq = SolveCurvingEquilibrium(gv, c);
    int two_point = 0;
    for (const CurvingWheelset& w : eq.wheelsets) {
      for (int side = 0; side < 2; ++side) {
        const CurvingWheel& h = w.wheels[side];
        if (h.contacts.size() < 2) continue;
        ++two_point;
        // The wheel's vertical force is its patches' N cos δ + s F_t sin δ.
        double q = 0.0;
        for (const CurvingContact& k : h.contacts) {
          q += k.normal_n * std::cos(k.contact_angle_rad) +
               (side == 0 ? 1.0 : -1.0) * k.creep_lat_n * std::sin(k.contact_angle_rad);
        }
        EXPECT_TRUE(CompareRelative(q, h.q_n, 1e-9)) << w.name << " " << h.side;
        EXPECT_EQ(h.contacts[0].kind, "tread");
        EXPECT_EQ(h.contacts[1].kind, "flange");
      }
    }
    if (c.radius_m == 1500.0) EXPECT_GE(two_point, 1);
    ExpectForcesBalance(gv, c, eq);
  }
}

// FASTSIM at R = 250 m, h = 100 mm, 4.4 m/s (the Manchester vehicle): Newton with FASTSIM's
// exact tangent cycles (2026-12, max |f| 457 after 50 iterations); the retry with the contacts'
// tangents by central differences finds the steady state, which balances the body forces and
// is near the Shen–Hedrick–Elkins state (the laws differ, the leading wheelset's shift by less
// than 0.5 mm, both flanging).
TEST(CurvingEquilibriumTest, FastsimStateWhereItsExactTangentCycles) {
  GeneralVehicleOptions o;
  o.nonlinear_profile_contact = true;
  o.creep_law = contact::CreepLaw::kFastsim;
  const GeneralVehicle gv = BuildGeneralVehicle(ReadVehicleDeck(Input("stability/manchester_vehicle1.deck")), o);
  const CurveCase c{250.0, 0.1, 4.4};
  const CurvingEquilibrium eq = SolveCurvingEquilibrium(gv, c);
  ExpectForcesBalance(gv, c, eq);
  const CurvingEquilibrium she = SolveCurvingEquilibrium(SharedManchester(), c);
  ASSERT_EQ(eq.wheelsets.size(), she.wheelsets.size());
  EXPECT_NEAR(eq.wheelsets[0].lateral_shift_m, she.wheelsets[0].lateral_shift_m, 5e-4);
  EXPECT_GT(std::abs(eq.wheelsets[0].lateral_shift_m), 6e-3);   // at the flange
  bool differenced = false;
  for (const std::string& n : eq.notes) differenced |= n.find("central differences") != std::string::npos;
  std::cout << "R = 250 m, FASTSIM: leading shift " << 1e3 * eq.wheelsets[0].lateral_shift_m << " mm (SHE "
            << 1e3 * she.wheelsets[0].lateral_shift_m << "), tangent by differences: " << differenced
            << ", iterations " << eq.iterations << "\n";
}

// R → ∞: the steady state and the linearisation about it are straight track's (the centred
// vehicle at rest), to 1e-9.
TEST(CurvingEquilibriumTest, InfiniteRadiusIsStraightTrack) {
  const GeneralVehicle& gv = SharedManchester();
  const double speed = 40.0;
  const CurvingEquilibrium straight = SolveCurvingEquilibrium(gv, {0.0, 0.0, speed});
  const CurvingEquilibrium far = SolveCurvingEquilibrium(gv, {1e12, 0.0, speed});
  // The straight steady state of the symmetric vehicle: at rest laterally, no traction; the
  // static spin creep forces' vertical components (2 F_t sin δ0 ≈ 36 N per wheelset, which
  // the static equilibrium at V = 0 has not) lift each wheelset by about 36 N / (2 k_n) =
  // 1.3e-8 m, and the bodies above it.
  EXPECT_LT(straight.q.cwiseAbs().maxCoeff(), 5e-8);
  for (const CurvingWheelset& w : straight.wheelsets) {
    EXPECT_LT(std::abs(w.lateral_shift_m), 1e-12) << w.name;
    EXPECT_LT(std::abs(w.yaw_rad), 1e-12) << w.name;
  }
  EXPECT_LT(std::abs(straight.traction_n), 1e-6);
  EXPECT_LT((far.q - straight.q).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((far.qd - straight.qd).cwiseAbs().maxCoeff(), 1e-9);
  auto linear = [&](const CurvingEquilibrium& eq, const CurveCase& c) {
    linearize::LinearizeOptions o = linearize::LinearizeOptions::AtSpeed(speed);
    o.q0 = eq.q;
    o.qd0 = eq.qd;
    return linearize::Linearize(VehicleInCurve(gv, c), o);
  };
  const linearize::LinearSystem a = linear(straight, {0.0, 0.0, speed});
  const linearize::LinearSystem b = linear(far, {1e12, 0.0, speed});
  EXPECT_TRUE(CompareMatrices(b.K, a.K, kTightTol));
  EXPECT_TRUE(CompareMatrices(b.C, a.C, kTightTol));
  // The eigenvalues: the curve's system is not mirror-symmetric (solved whole), straight
  // track's is (solved as two halves); the least-damped non-zero root agrees.
  auto least_damped = [](const linearize::LinearSystem& s) {
    const analysis::ModesResult m = analysis::ComputeModes(s);
    EXPECT_TRUE(m.ok()) << m.message;
    std::complex<double> best(-1e300, 0.0);
    for (const analysis::Mode& mode : m.modes) {
      if (std::abs(mode.eigenvalue) > 1e-3 && mode.eigenvalue.real() > best.real()) best = mode.eigenvalue;
    }
    return best;
  };
  const std::complex<double> la = least_damped(a), lb = least_damped(b);
  EXPECT_LT(std::abs(la - lb), kTightTol * std::abs(la)) << la << " vs " << lb;
}

// A right curve is the mirror image of the left one: y, yaw and the lateral forces change
// sign, the loads swap sides.
TEST(CurvingEquilibriumTest, RightCurveIsTheMirrorImageOfTheLeftCurve) {
  const GeneralVehicle& gv = SharedManchester();
  const CurvingEquilibrium left = SolveCurvingEquilibrium(gv, {500.0, 0.06, 25.0});
  const CurvingEquilibrium right = SolveCurvingEquilibrium(gv, {-500.0, 0.06, 25.0});
  ASSERT_EQ(left.wheelsets.size(), right.wheelsets.size());
  for (size_t i = 0; i < left.wheelsets.size(); ++i) {
    const CurvingWheelset &l = left.wheelsets[i], &r = right.wheelsets[i];
    EXPECT_NEAR(l.lateral_shift_m, -r.lateral_shift_m, 1e-9) << l.name;
    EXPECT_NEAR(l.yaw_rad, -r.yaw_rad, 1e-9) << l.name;
    EXPECT_NEAR(l.sum_y_n, r.sum_y_n, 1e-6 * 1e5) << l.name;
    EXPECT_NEAR(l.wheels[0].q_n, r.wheels[1].q_n, 1e-6 * 1e5) << l.name;
    EXPECT_NEAR(l.wheels[1].y_n, r.wheels[0].y_n, 1e-6 * 1e5) << l.name;
    EXPECT_TRUE(l.wheels[1].outer && r.wheels[0].outer && !l.wheels[0].outer);
  }
  // Under cant deficiency every wheelset shifts outwards (right in the left curve).
  for (const CurvingWheelset& w : left.wheelsets) EXPECT_LT(w.lateral_shift_m, 0.0) << w.name;
}

// The time domain (timesim::Integrate of the same vehicle in the same curve, from the straight
// static state) settles on the quasi-static state: relative difference 1e-4.
TEST(CurvingEquilibriumTest, TimeDomainSettlesOnTheQuasiStaticState) {
  GeneralVehicleOptions o;
  o.nonlinear_profile_contact = true;
  const GeneralVehicle gv = BuildGeneralVehicle(ReadVehicleDeck(Input("timesim/suspended_wheelset_profile.deck")), o);
  const CurveCase c{800.0, 0.0, 20.0};
  const CurvingEquilibrium eq = SolveCurvingEquilibrium(gv, c);
  const model::Vehicle v = VehicleInCurve(gv, c);
  const timesim::VehicleOde ode(v, gv.blocked_dofs, {}, [&](double) { return c.speed_mps; });
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(v.num_dofs());
  timesim::IntegratorOptions io;
  io.relative_tolerance = 1e-9;
  io.absolute_tolerance_m = 1e-12;
  const timesim::TimeHistory h = timesim::Integrate(ode, ode.State(zero, zero), {0.0, 4.0}, io);
  ASSERT_TRUE(h.ok()) << h.message;
  Eigen::VectorXd q, qd;
  ode.Expand(4.0, h.states.col(h.states.cols() - 1), &q, &qd);
  EXPECT_LT(qd.cwiseAbs().maxCoeff(), 1e-9);   // settled
  for (int i = 0; i < v.num_dofs(); ++i) {
    EXPECT_TRUE(CompareRelative(q[i], eq.q[i], 1e-4, 1e-9)) << v.dofs()[i].name;
  }
  std::cout << "time domain after 4 s: y " << q[0] << " m (quasi-static " << eq.q[0] << "), yaw " << q[1]
            << " rad (" << eq.q[1] << ")\n";
}

}  // namespace
}  // namespace railfreq::general_vehicle

namespace railfreq::general_vehicle {
namespace {

// The whole Manchester vehicle (7 bodies, contact springs, series dampers) into a 1000 m curve
// at 30 m/s from its straight static state, left to settle for 40 s (the car body's sway on the
// secondary suspension takes ~30 s to die out): the quasi-static state to 1e-4, the wheelsets'
// spin perturbations β̇ included.
TEST(CurvingEquilibriumTest, ManchesterVehicleSettlesOnTheQuasiStaticState) {
  const GeneralVehicle& gv = SharedManchester();
  const CurveCase c{1000.0, 0.05, 30.0};
  const CurvingEquilibrium eq = SolveCurvingEquilibrium(gv, c);
  const model::Vehicle v = VehicleInCurve(gv, c);
  // The speed held as in the quasi-static solve: the car body's x at rest (else the curving
  // resistance slows it and its ẋ/V enters every longitudinal creepage).
  std::vector<int> held = gv.blocked_dofs;
  held.push_back(v.DofIndex(eq.held_dof));
  const timesim::VehicleOde ode(v, held, {}, [&](double) { return c.speed_mps; });
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(v.num_dofs());
  timesim::IntegratorOptions io;
  io.relative_tolerance = 1e-8;
  io.absolute_tolerance_m = 1e-11;
  const timesim::TimeHistory h = timesim::Integrate(ode, ode.State(zero, zero), {0.0, 30.0, 40.0}, io);
  ASSERT_TRUE(h.ok()) << h.message;
  Eigen::VectorXd q, qd;
  ode.Expand(40.0, h.states.col(h.states.cols() - 1), &q, &qd);
  for (int i = 0; i < v.num_dofs(); ++i) {   // at rest but for the spin
    if (v.dofs()[i].axis != model::Axis::kPitch) {
      EXPECT_LT(std::abs(qd[i]), 1e-6) << v.dofs()[i].name;
    }
  }
  for (const CurvingWheelset& w : eq.wheelsets) {
    int body = 0;
    while (v.body(body).name != w.name) ++body;
    const int y = v.BodyDof(body, model::Axis::kY), yaw = v.BodyDof(body, model::Axis::kYaw);
    std::cout << w.name << ": y " << q[y] << " vs " << w.lateral_shift_m << ", yaw " << q[yaw] << " vs "
              << w.yaw_rad << "\n";
    EXPECT_TRUE(CompareRelative(q[y], w.lateral_shift_m, 1e-4)) << w.name;
    EXPECT_TRUE(CompareRelative(q[yaw], w.yaw_rad, 1e-4)) << w.name;
    EXPECT_TRUE(CompareRelative(qd[v.BodyDof(body, model::Axis::kPitch)], w.pitch_rate_rad_s, 1e-4)) << w.name;
  }
  std::cout << "wall time " << h.wall_time_s << " s, " << h.stats.steps << " steps\n";
}

}  // namespace
}  // namespace railfreq::general_vehicle
