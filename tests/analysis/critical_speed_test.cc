// Oracles for FindCriticalSpeed:
//  - the suspended wheelset with linear creep, whose critical speed has a Routh–Hurwitz
//    closed form (as in tests/model/wheelset_contact_test.cc, re-derived here), and whose
//    damping-threshold crossings are bracketed by the roots of its characteristic quartic
//    (companion matrix: a route independent of Linearize and ComputeModes);
//  - a 1-DOF oscillator with a speed-dependent damper c(V) = c0 (V − 20)(V − 40), whose
//    damping ratio ζ = c / (2√(k m)) crosses 0 at exactly 20 and 40 m/s (re-stabilisation);
//  - a system stable over the whole range, a numerical failure, and rejected options.
#include "railfreq/analysis/critical_speed.h"

#include <cmath>
#include <complex>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "railfreq/analysis/complex_modes.h"
#include "railfreq/analysis/mode_tracking.h"
#include "railfreq/linearize/linearize.h"
#include "railfreq/model/linear_spring_damper.h"
#include "railfreq/model/rotational_spring_damper.h"
#include "railfreq/model/vehicle.h"
#include "railfreq/model/wheelset_contact.h"
#include "support/compare_matrices.h"
#include "support/suspended_wheelset.h"
#include "support/standard_vehicles.h"

namespace railfreq::analysis {
namespace {

using model::Attachment;
using model::Axis;

constexpr double kSpeedTol = 0.01;  // m/s, the bisection tolerance asked for
using namespace testing::suspended_wheelset;

// Wheelset (lateral y, yaw ψ) on linear Kalker creep, no spin or gravitational terms,
// held to ground by a lateral spring k_y and a yaw spring k_ψ.
model::Vehicle SuspendedWheelset() {
  model::WheelsetContactParameters p;
  p.rolling_radius_m = kR0;
  p.conicity = kLambda;
  p.contact_half_distance_m = kL;
  p.f11_n = kF11;
  p.f22_n = kF22;
  model::Vehicle v;
  const int ws = v.AddRigidBody("ws", kMass, {800.0, 100.0, kYawInertia}, {0, 0, 0},
                                {Axis::kY, Axis::kYaw});
  const int align = v.AddTrackInput("align", 0.0, Axis::kY);
  const int cross = v.AddTrackInput("cross", 0.0, Axis::kRoll);
  v.PrescribeAxis(ws, Axis::kRoll, cross);
  v.AddElement(std::make_shared<model::WheelsetContact>("contact", ws, align, cross, p));
  v.AddElement(std::make_shared<model::LinearSpringDamper>(
      "ky", Attachment::Ground(), Attachment::BodyPoint(ws, {0, 0, 0}),
      Eigen::Vector3d(0, kKy, 0), Eigen::Vector3d::Zero()));
  v.AddElement(std::make_shared<model::RotationalSpringDamper>(
      model::RotationalSpringDamper::Yaw("kpsi", -1, ws, kKpsi, 0.0)));
  return v;
}

Eigen::Matrix<double, 5, 1> WheelsetQuartic(double v) { return Quartic(v); }

// Smallest damping ratio −Re s/|s| over the complex roots (Im s ≠ 0) of the quartic.
double QuarticMinDampingRatio(double v) {
  const Eigen::Matrix<double, 5, 1> q = WheelsetQuartic(v);
  Eigen::Matrix4d companion = Eigen::Matrix4d::Zero();
  for (int i = 0; i < 4; ++i) companion(0, i) = -q(3 - i) / q(4);
  companion.block<3, 3>(1, 0).setIdentity();
  const Eigen::Vector4cd roots = companion.eigenvalues();
  double worst = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 4; ++i) {
    if (roots(i).imag() == 0.0) continue;
    worst = std::min(worst, -roots(i).real() / std::abs(roots(i)));
  }
  return worst;
}

LinearSystemBuilder WheelsetBuilder() {
  auto vehicle = std::make_shared<model::Vehicle>(SuspendedWheelset());
  return [vehicle](double speed_mps) {
    linearize::LinearizeOptions o;
    o.speed_mps = speed_mps;
    return linearize::Linearize(*vehicle, o);
  };
}

CriticalSpeedOptions Scan(double v_min, double v_max, double step, double threshold = 0.0) {
  CriticalSpeedOptions o;
  o.v_min_mps = v_min;
  o.v_max_mps = v_max;
  o.v_step_mps = step;
  o.damping_threshold = threshold;
  o.tolerance_mps = kSpeedTol;
  return o;
}

TEST(CriticalSpeedTest, SuspendedWheelsetMatchesHurwitzClosedForm) {
  const double v_crit = HurwitzCriticalSpeed();
  // The independent quartic agrees that the closed form is the stability boundary.
  ASSERT_GT(QuarticMinDampingRatio(0.99 * v_crit), 0.0);
  ASSERT_LT(QuarticMinDampingRatio(1.01 * v_crit), 0.0);
  const CriticalSpeedResult r = FindCriticalSpeed(WheelsetBuilder(), Scan(1.0, 150.0, 1.0));
  ASSERT_EQ(r.status, CriticalSpeedStatus::kFound) << ToString(r.status) << ": " << r.message;
  EXPECT_NEAR(r.critical_speed_mps, v_crit, kSpeedTol);
  // The mode at onset: damping ratio ≈ 0, a yaw–lateral (hunting) oscillation.
  EXPECT_NEAR(r.critical_mode.damping_ratio, 0.0, 1e-3);
  EXPECT_GT(r.critical_mode.damped_frequency_hz, 0.0);
  EXPECT_EQ(r.critical_mode.shape.size(), 2);
  // Hurwitz at the onset: the eigenvalue is ±iω with ω² = a1/a3 of the quartic.
  const Eigen::Matrix<double, 5, 1> q = WheelsetQuartic(v_crit);
  EXPECT_TRUE(testing::CompareRelative(r.critical_mode.eigenvalue.imag(), std::sqrt(q(1) / q(3)),
                                       1e-3));
  // Above v_crit the linear wheelset never re-stabilises in the range: one crossing.
  ASSERT_EQ(r.crossings.size(), 1u);
  EXPECT_EQ(r.crossings[0].direction, CrossingDirection::kDestabilising);
  EXPECT_EQ(r.scan.size(), 150u);
  EXPECT_EQ(r.scan.front().modes.size(), r.scan.front().track_ids.size());
  RecordProperty("critical_speed_mps", std::to_string(r.critical_speed_mps));
  RecordProperty("hurwitz_mps", std::to_string(v_crit));
}

TEST(CriticalSpeedTest, PositiveThresholdGivesLowerSpeedBracketedByQuartic) {
  const CriticalSpeedResult r0 = FindCriticalSpeed(WheelsetBuilder(), Scan(1.0, 150.0, 1.0));
  const CriticalSpeedResult r5 =
      FindCriticalSpeed(WheelsetBuilder(), Scan(1.0, 150.0, 1.0, 0.05));
  ASSERT_TRUE(r0.found()) << r0.message;
  ASSERT_TRUE(r5.found()) << r5.message;
  EXPECT_LT(r5.critical_speed_mps, r0.critical_speed_mps);
  // Independent route: the quartic's least-damped complex root crosses ζ = 0.05 inside
  // [V − tol, V + tol].
  EXPECT_GT(QuarticMinDampingRatio(r5.critical_speed_mps - kSpeedTol), 0.05);
  EXPECT_LT(QuarticMinDampingRatio(r5.critical_speed_mps + kSpeedTol), 0.05);
  EXPECT_NEAR(r5.critical_mode.damping_ratio, 0.05, 1e-3);
  RecordProperty("critical_speed_zeta005_mps", std::to_string(r5.critical_speed_mps));
}

// 1-DOF oscillator (plus an uncoupled, always-stable second DOF) with c(V) = c0 (V−20)(V−40).
LinearSystemBuilder DipBuilder(double c0) {
  return [c0](double v) {
    linearize::LinearSystem s;
    s.M = Eigen::Vector2d(2.0, 1.0).asDiagonal();
    s.K = Eigen::Vector2d(2.0 * 100.0, 400.0).asDiagonal();  // ω = 10 and 20 rad/s
    s.C = Eigen::Vector2d(c0 * (v - 20.0) * (v - 40.0), 4.0).asDiagonal();
    s.Ku = Eigen::MatrixXd::Zero(2, 0);
    s.Cu = Eigen::MatrixXd::Zero(2, 0);
    s.dof_names = {"x", "y"};
    s.speed_mps = v;
    return s;
  };
}

TEST(CriticalSpeedTest, ReportsDestabilisingAndRestabilisingCrossings) {
  const CriticalSpeedResult r = FindCriticalSpeed(DipBuilder(0.01), Scan(0.5, 60.0, 1.5));
  ASSERT_TRUE(r.found()) << r.message;
  EXPECT_NEAR(r.critical_speed_mps, 20.0, kSpeedTol);
  ASSERT_EQ(r.crossings.size(), 2u);
  EXPECT_EQ(r.crossings[0].direction, CrossingDirection::kDestabilising);
  EXPECT_EQ(r.crossings[1].direction, CrossingDirection::kRestabilising);
  EXPECT_NEAR(r.crossings[1].speed_mps, 40.0, kSpeedTol);
  EXPECT_EQ(r.crossings[0].track_id, r.crossings[1].track_id);
  EXPECT_NEAR(r.critical_mode.damped_frequency_hz, 10.0 / (2 * M_PI), 1e-6);
  // Threshold ζ* = 0.01: c = 2 ζ* √(k m) = 0.4 = c0 (V−20)(V−40) → V² − 60 V + 760 = 0,
  // V = 30 ∓ √140 (ζ ≤ ζ* between the two).
  const CriticalSpeedResult r1 = FindCriticalSpeed(DipBuilder(0.01), Scan(0.5, 60.0, 1.5, 0.01));
  ASSERT_TRUE(r1.found()) << r1.message;
  EXPECT_NEAR(r1.critical_speed_mps, 30.0 - std::sqrt(140.0), kSpeedTol);
  ASSERT_EQ(r1.crossings.size(), 2u);
  EXPECT_NEAR(r1.crossings[1].speed_mps, 30.0 + std::sqrt(140.0), kSpeedTol);
}

TEST(CriticalSpeedTest, StableOverTheRangeIsNotFound) {
  const CriticalSpeedResult r = FindCriticalSpeed(DipBuilder(0.01), Scan(41.0, 90.0, 2.0));
  EXPECT_EQ(r.status, CriticalSpeedStatus::kNotFoundInRange);
  EXPECT_TRUE(r.crossings.empty());
  EXPECT_EQ(r.scan.size(), 26u);  // 41, 43, …, 89, then 90
  EXPECT_DOUBLE_EQ(r.scan.back().speed_mps, 90.0);
  // The wheelset below its critical speed.
  const CriticalSpeedResult w =
      FindCriticalSpeed(WheelsetBuilder(), Scan(1.0, 0.9 * HurwitzCriticalSpeed(), 2.0));
  EXPECT_EQ(w.status, CriticalSpeedStatus::kNotFoundInRange) << w.message;
}

TEST(CriticalSpeedTest, UnstableAtMinimumIsReported) {
  const CriticalSpeedResult r = FindCriticalSpeed(DipBuilder(0.01), Scan(25.0, 60.0, 1.0));
  EXPECT_EQ(r.status, CriticalSpeedStatus::kBelowThresholdAtMinimum);
  EXPECT_DOUBLE_EQ(r.critical_speed_mps, 25.0);
  ASSERT_EQ(r.crossings.size(), 1u);
  EXPECT_EQ(r.crossings[0].direction, CrossingDirection::kRestabilising);
  EXPECT_NEAR(r.crossings[0].speed_mps, 40.0, kSpeedTol);
}

TEST(CriticalSpeedTest, NumericalFailureIsAStatusNotAnException) {
  LinearSystemBuilder dip = DipBuilder(0.01);
  LinearSystemBuilder bad = [dip](double v) {
    linearize::LinearSystem s = dip(v);
    if (v > 10.0) s.K(0, 0) = std::numeric_limits<double>::quiet_NaN();
    return s;
  };
  CriticalSpeedResult r;
  EXPECT_NO_THROW(r = FindCriticalSpeed(bad, Scan(1.0, 60.0, 1.0)));
  EXPECT_EQ(r.status, CriticalSpeedStatus::kNumericalFailure);
  EXPECT_NE(r.message.find("V = 11"), std::string::npos) << r.message;
  EXPECT_EQ(r.scan.size(), 10u);  // 1 … 10 m/s kept
}

TEST(CriticalSpeedTest, BuilderExceptionsPropagate) {
  const LinearSystemBuilder throws = [](double) -> linearize::LinearSystem {
    throw std::invalid_argument("bad vehicle");
  };
  EXPECT_THROW(FindCriticalSpeed(throws, Scan(1.0, 10.0, 1.0)), std::invalid_argument);
}

TEST(CriticalSpeedTest, RejectsBadOptions) {
  std::string why;
  EXPECT_TRUE(Scan(1.0, 10.0, 1.0).IsValid(&why));
  EXPECT_FALSE(Scan(-1.0, 10.0, 1.0).IsValid(&why));
  EXPECT_FALSE(Scan(10.0, 10.0, 1.0).IsValid(&why));
  EXPECT_FALSE(Scan(10.0, 5.0, 1.0).IsValid(&why));
  EXPECT_FALSE(Scan(1.0, 10.0, 0.0).IsValid(&why));
  EXPECT_FALSE(Scan(1.0, 10.0, -1.0).IsValid(&why));
  EXPECT_FALSE(Scan(1.0, 10.0, 1.0, 1.0).IsValid(&why));
  EXPECT_FALSE(Scan(1.0, 10.0, 1.0, -1.5).IsValid(&why));
  EXPECT_FALSE(Scan(1.0, std::numeric_limits<double>::infinity(), 1.0).IsValid(&why));
  CriticalSpeedOptions o = Scan(1.0, 10.0, 1.0);
  o.tolerance_mps = 0.0;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("tolerance_mps"), std::string::npos);
  EXPECT_FALSE(o.IsValid(nullptr));
  const CriticalSpeedResult r = FindCriticalSpeed(DipBuilder(0.01), o);
  EXPECT_EQ(r.status, CriticalSpeedStatus::kInvalidOptions);
  EXPECT_NE(r.message.find("tolerance_mps"), std::string::npos);
}

// Robustness #5: TOLERANCE 1e-14 at 120 m/s is below one ulp (1.4e-14): the bisection
// never narrowed its bracket that far and looped for ever. Refused; 1e-9 x V_max is the
// finest accepted and converges (on the closed-form wheelset) within its step bound.
TEST(CriticalSpeedTest, UnresolvableToleranceIsRefusedAndTheFinestAcceptedConverges) {
  CriticalSpeedOptions o = Scan(10.0, 120.0, 1.0);
  o.tolerance_mps = 1e-14;
  std::string why;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("below what double precision resolves"), std::string::npos) << why;
  const CriticalSpeedResult refused = FindCriticalSpeed(WheelsetBuilder(), o);
  EXPECT_EQ(refused.status, CriticalSpeedStatus::kInvalidOptions);
  o.tolerance_mps = kMinRelativeCriticalTolerance * 120.0;
  ASSERT_TRUE(o.IsValid(&why)) << why;
  const CriticalSpeedResult r = FindCriticalSpeed(WheelsetBuilder(), o);
  ASSERT_EQ(r.status, CriticalSpeedStatus::kFound) << r.message;
  EXPECT_NEAR(r.critical_speed_mps, HurwitzCriticalSpeed(), 1e-4 * HurwitzCriticalSpeed());
}

// Robustness #9: the number of speeds is counted before the scan (1e6 speeds of 10:1e6:1
// passed the old 1e6-point check and grew to GB); the memory of a big system's scan too.
TEST(CriticalSpeedTest, TooManySpeedsOrTooMuchScanMemoryIsRefusedBeforeTheScan) {
  EXPECT_EQ(CriticalScanPointCount(Scan(10.0, 20.0, 1.0)), 11.0);
  EXPECT_EQ(CriticalScanPointCount(Scan(10.0, 20.5, 1.0)), 12.0);   // last point v_max
  CriticalSpeedOptions o = Scan(10.0, 1e6, 1.0);
  std::string why;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("above the limit of 100000 speeds"), std::string::npos) << why;
  int calls = 0;
  const LinearSystemBuilder counting = [&calls, b = WheelsetBuilder()](double v) {
    ++calls;
    return b(v);
  };
  EXPECT_EQ(FindCriticalSpeed(counting, o).status, CriticalSpeedStatus::kInvalidOptions);
  EXPECT_EQ(calls, 0);
  // 58 DOFs (the Manchester car): 2·58·(16·58 + 128) bytes = 122 kB a speed.
  EXPECT_DOUBLE_EQ(CriticalScanBytes(Scan(0.5, 100.0, 1.0), 58), 101.0 * 116.0 * 1056.0);
}

}  // namespace
}  // namespace railfreq::analysis

namespace railfreq::analysis {
namespace {

CriticalSpeedOptions Track(CriticalSpeedOptions o) {
  o.method = CriticalSpeedMethod::kTrack;
  return o;
}

TEST(CriticalSpeedTrackTest, SuspendedWheelsetMatchesHurwitzToTheSecantPrecision) {
  const double v_crit = HurwitzCriticalSpeed();
  const CriticalSpeedResult r = FindCriticalSpeed(WheelsetBuilder(), Track(Scan(1.0, 150.0, 1.0)));
  ASSERT_EQ(r.status, CriticalSpeedStatus::kFound) << ToString(r.status) << ": " << r.message;
  // The secant refinement converges to |ζ| ≤ 1e-12, far inside the 0.01 m/s tolerance.
  EXPECT_NEAR(r.critical_speed_mps, v_crit, 1e-4);
  // The reported mode is ComputeModes' at that speed (the check of the Newton pair), whose
  // Re λ carries the real Schur form's error, ~1e-8 of |λ| here.
  EXPECT_NEAR(r.critical_mode.damping_ratio, 0.0, 1e-7);
  const Eigen::Matrix<double, 5, 1> q = WheelsetQuartic(v_crit);
  EXPECT_TRUE(testing::CompareRelative(r.critical_mode.eigenvalue.imag(), std::sqrt(q(1) / q(3)),
                                       1e-6));
  ASSERT_EQ(r.crossings.size(), 1u);
  EXPECT_LT(r.scan.size(), 60u);   // adaptive: fewer than the 150 uniform speeds
}

TEST(CriticalSpeedTrackTest, FindsBothCrossingsOfTheDipToTheirClosedForms) {
  const CriticalSpeedResult r = FindCriticalSpeed(DipBuilder(0.01), Track(Scan(0.5, 60.0, 1.5)));
  ASSERT_TRUE(r.found()) << r.message;
  ASSERT_EQ(r.crossings.size(), 2u);
  EXPECT_NEAR(r.crossings[0].speed_mps, 20.0, 1e-6);
  EXPECT_NEAR(r.crossings[1].speed_mps, 40.0, 1e-6);
  EXPECT_EQ(r.crossings[1].direction, CrossingDirection::kRestabilising);
  const CriticalSpeedResult r1 =
      FindCriticalSpeed(DipBuilder(0.01), Track(Scan(0.5, 60.0, 1.5, 0.01)));
  ASSERT_TRUE(r1.found()) << r1.message;
  ASSERT_EQ(r1.crossings.size(), 2u);
  EXPECT_NEAR(r1.crossings[0].speed_mps, 30.0 - std::sqrt(140.0), 1e-6);
  EXPECT_NEAR(r1.crossings[1].speed_mps, 30.0 + std::sqrt(140.0), 1e-6);
  // Stable over the range, and unstable at the minimum: the same statuses as kScan.
  EXPECT_EQ(FindCriticalSpeed(DipBuilder(0.01), Track(Scan(41.0, 90.0, 2.0))).status,
            CriticalSpeedStatus::kNotFoundInRange);
  EXPECT_EQ(FindCriticalSpeed(DipBuilder(0.01), Track(Scan(25.0, 35.0, 1.0))).status,
            CriticalSpeedStatus::kBelowThresholdAtMinimum);
}

TEST(CriticalSpeedTrackTest, ManchesterVehicleAgreesWithTheUniformScanInFewerDecompositions) {
  const testing::GeneralVehicleModel v = testing::ManchesterVehicle1();
  int calls = 0;
  const LinearSystemBuilder builder = [&](double speed) {
    ++calls;
    return linearize::Linearize(v.vehicle, linearize::LinearizeOptions::AtSpeed(speed));
  };
  CriticalSpeedOptions o = Scan(5.0, 120.0, 1.0);
  o.max_frequency_hz = 30.0;   // the deck's FMAX
  const CriticalSpeedResult scan = FindCriticalSpeed(builder, o);
  const int scan_calls = calls;
  calls = 0;
  const CriticalSpeedResult track = FindCriticalSpeed(builder, Track(o));
  ASSERT_TRUE(scan.found()) << scan.message;
  ASSERT_TRUE(track.found()) << track.message;
  // The bisection's answer is the mid-point of a bracket ≤ 0.01 m/s around the root.
  EXPECT_NEAR(track.critical_speed_mps, scan.critical_speed_mps, 0.5 * kSpeedTol);
  EXPECT_NEAR(track.critical_mode.damped_frequency_hz, scan.critical_mode.damped_frequency_hz, 1e-3);
  EXPECT_GT(ModalAssuranceCriterion(track.critical_mode.shape, scan.critical_mode.shape), 0.999);
  ASSERT_EQ(track.crossings.size(), scan.crossings.size());
  for (size_t i = 0; i < scan.crossings.size(); ++i) {
    EXPECT_NEAR(track.crossings[i].speed_mps, scan.crossings[i].speed_mps, 0.5 * kSpeedTol) << i;
    EXPECT_EQ(track.crossings[i].direction, scan.crossings[i].direction) << i;
  }
  EXPECT_LT(2 * calls, scan_calls) << calls << " vs " << scan_calls;
  RecordProperty("scan_builder_calls", scan_calls);
  RecordProperty("track_builder_calls", calls);
}

}  // namespace
}  // namespace railfreq::analysis

namespace railfreq::analysis {
namespace {

TEST(CriticalSpeedThreadsTest, AnyThreadCountGivesTheSameScanBitForBit) {
  CriticalSpeedOptions o = Scan(1.0, 150.0, 1.0);
  const CriticalSpeedResult one = FindCriticalSpeed(WheelsetBuilder(), o);
  o.threads = 3;
  const CriticalSpeedResult three = FindCriticalSpeed(WheelsetBuilder(), o);
  const CriticalSpeedResult scan3 = ScanModes(WheelsetBuilder(), o);
  ASSERT_TRUE(one.found() && three.found()) << one.message << three.message;
  EXPECT_EQ(one.critical_speed_mps, three.critical_speed_mps);
  ASSERT_EQ(one.scan.size(), three.scan.size());
  ASSERT_EQ(one.scan.size(), scan3.scan.size());
  for (size_t i = 0; i < one.scan.size(); ++i) {
    ASSERT_EQ(one.scan[i].modes.size(), three.scan[i].modes.size());
    EXPECT_EQ(one.scan[i].track_ids, three.scan[i].track_ids);
    EXPECT_EQ(one.scan[i].track_ids, scan3.scan[i].track_ids);
    for (size_t k = 0; k < one.scan[i].modes.size(); ++k) {
      EXPECT_EQ(one.scan[i].modes[k].eigenvalue, three.scan[i].modes[k].eigenvalue);
      EXPECT_EQ(one.scan[i].modes[k].eigenvalue, scan3.scan[i].modes[k].eigenvalue);
    }
  }
  EXPECT_EQ(scan3.status, CriticalSpeedStatus::kNotFoundInRange);
  EXPECT_TRUE(scan3.crossings.empty());
}

TEST(CriticalSpeedThreadsTest, AWorkerThreadsBuilderExceptionReachesTheCaller) {
  CriticalSpeedOptions o = Scan(1.0, 50.0, 1.0);
  o.threads = 4;
  const LinearSystemBuilder inner = WheelsetBuilder();
  const LinearSystemBuilder builder = [&](double v) {
    if (v > 30.5) throw std::invalid_argument("no system above 30 m/s");
    return inner(v);
  };
  EXPECT_THROW(ScanModes(builder, o), std::invalid_argument);
  o.threads = 0;
  EXPECT_EQ(ScanModes(builder, o).status, CriticalSpeedStatus::kInvalidOptions);
}

}  // namespace
}  // namespace railfreq::analysis
