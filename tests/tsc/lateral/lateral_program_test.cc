// Oracle for program LATERAL: the linearised M, C, K in the report's coordinates equal,
// term by term, the matrices written here by hand from the energies 6-1…6-3 and the
// wheel–rail force terms 6-4 (printed OCR damage corrected: ½ I_t in 6-1; "+ wb/2 q8"
// in the k3 term of 6-2, as 6-3 has it; 6-2's k1 bracket with θ11 read as θ14).
#include "railfreq/tsc/lateral/lateral_program.h"

#include <gtest/gtest.h>

#include "railfreq/deck/deck_error.h"
#include "railfreq/linearize/quasi_linear_contact.h"
#include "support/compare_matrices.h"

namespace railfreq::tsc {
namespace {

using testing::CompareMatrices;
using testing::kTightTol;

// Figure 6-2 parameters (TSC sample run), converted to SI by hand:
// lb/in → 175.1268 N/m, in·lb → 0.1129848 N·m, ft → 0.3048 m, in·lb·s² → 0.1129848 kg·m²,
// weight lb at g = 386.4 in/s² → mass × 0.4532204 kg.
LateralInputs Figure6_2(int iopt) {
  LateralInputs in;
  in.iopt = iopt;
  in.speed_mps = 50 * 0.44704;
  in.gravity_mps2 = 386.4 * 0.0254;
  in.wheelset_mass_kg = 5220 * 0.4532204;
  in.axle_lateral_damping = 116.0 * 175.1268;
  in.axle_yaw_damping = 2.206e5 * 0.1129848;
  in.axle_lateral_stiffness = 2.786e4 * 175.1268;
  in.axle_yaw_stiffness = 440.0 * 0.1129848;
  in.axle_spacing_m = 8.5 * 0.3048;
  in.wheelset_yaw_inertia = 8129 * 0.1129848;
  in.truck_mass_kg = 12610 * 0.4532204;
  in.truck_lateral_damping = 173.0 * 175.1268;
  in.truck_yaw_damping = 2.8e4 * 0.1129848;
  in.truck_lateral_stiffness = 3385 * 175.1268;
  in.truck_yaw_stiffness = 2.8e8 * 0.1129848;
  in.truck_yaw_inertia = 5.5e4 * 0.1129848;
  in.body_mass_kg = 127600 * 0.4532204;
  in.secondary_vertical_stiffness = 3900 * 175.1268;
  in.body_yaw_inertia = 2.878e7 * 0.1129848;
  in.body_roll_inertia = 6.552e5 * 0.1129848;
  in.body_length_m = 85 * 0.3048;
  in.gauge_m = 4.83 * 0.3048;
  in.truck_inset_m = 12.75 * 0.3048;
  in.truck_centres_m = 59.5 * 0.3048;
  in.body_cg_above_secondary_m = 2.1 * 0.3048;
  in.secondary_above_truck_cg_m = 1.9 * 0.3048;
  in.secondary_spacing_m = 3.65 * 0.3048;
  in.secondary_vertical_damping = 57.54 * 175.1268;
  in.gravitational_yaw_stiffness = 5.8e4 * 0.1129848;
  in.gravitational_stiffness = 3.82e4 * 175.1268;
  in.lateral_creep_coefficient_n = 1.2e6 * 4.448222;
  in.longitudinal_creep_coefficient_n = 1.0e6 * 4.448222;
  in.conicity = 0.052;
  in.rolling_radius_m = 1.5 * 0.3048;
  in.spin_inertia = 0.0;
  for (double f = 0.1; f <= 10.0; f *= 1.2) in.frequencies_hz.push_back(f);
  in.dtag.fill(2);
  in.atag.fill(1);
  return in;
}

struct ByHand {
  Eigen::MatrixXd m, c, k;
};

// q indices 0-based: q1 → 0, …, q15 → 14.
ByHand FromEnergies(const LateralInputs& in) {
  ByHand h;
  h.m = Eigen::MatrixXd::Zero(15, 15);
  h.c = h.m;
  h.k = h.m;
  const double hl = in.axle_spacing_m / 2, wb2 = in.truck_centres_m / 2;
  const double e = in.body_cg_above_secondary_m, b = in.secondary_spacing_m / 2;
  const double l = in.gauge_m / 2, v = in.speed_mps;
  // T (6-1).
  for (int i : {0, 4, 9, 13}) h.m(i, i) = in.wheelset_mass_kg;
  for (int i : {1, 5, 10, 14}) h.m(i, i) = in.wheelset_yaw_inertia;
  for (int i : {2, 11}) h.m(i, i) = in.truck_mass_kg;
  for (int i : {3, 12}) h.m(i, i) = in.truck_yaw_inertia;
  h.m(6, 6) = in.body_mass_kg;
  h.m(7, 7) = in.body_yaw_inertia;
  h.m(8, 8) = in.body_roll_inertia;
  // A spring k on a linear combination g·q contributes k g gᵀ.
  auto add = [](Eigen::MatrixXd* mat, double k, std::initializer_list<std::pair<int, double>> g) {
    Eigen::VectorXd v = Eigen::VectorXd::Zero(15);
    for (const auto& [i, a] : g) v[i] += a;
    *mat += k * v * v.transpose();
  };
  for (auto* mat : {&h.k, &h.c}) {
    const bool stiff = mat == &h.k;
    const double k1 = stiff ? in.axle_lateral_stiffness : in.axle_lateral_damping;
    const double k2 = stiff ? in.axle_yaw_stiffness : in.axle_yaw_damping;
    const double k3 = stiff ? in.truck_lateral_stiffness : in.truck_lateral_damping;
    const double k4 = stiff ? in.truck_yaw_stiffness : in.truck_yaw_damping;
    const double k6 = stiff ? in.secondary_vertical_stiffness : in.secondary_vertical_damping;
    add(mat, k1, {{0, 1}, {2, -1}, {3, -hl}});
    add(mat, k1, {{4, 1}, {2, -1}, {3, hl}});
    add(mat, k1, {{9, 1}, {11, -1}, {12, -hl}});
    add(mat, k1, {{13, 1}, {11, -1}, {12, hl}});
    add(mat, k2, {{1, 1}, {3, -1}});
    add(mat, k2, {{5, 1}, {3, -1}});
    add(mat, k2, {{10, 1}, {12, -1}});
    add(mat, k2, {{14, 1}, {12, -1}});
    add(mat, k3, {{6, 1}, {2, -1}, {7, wb2}, {8, -e}});
    add(mat, k3, {{6, 1}, {11, -1}, {7, -wb2}, {8, -e}});
    add(mat, k4, {{3, 1}, {7, -1}});
    add(mat, k4, {{12, 1}, {7, -1}});
    // k6 B² [(q9 − θ3)² + (q9 − θ12)²]: second derivative 4 k6 B² on q9.
    (*mat)(8, 8) += 4 * k6 * b * b;
  }
  // Wheel–rail terms 6-4 (on the left-hand side of 6-5).
  const double fl = in.lateral_creep_coefficient_n, ft = in.longitudinal_creep_coefficient_n;
  for (int i : {0, 4, 9, 13}) {
    h.c(i, i) += 2 * fl / v;
    h.k(i, i + 1) += -2 * fl;
    h.k(i, i) += in.gravitational_stiffness;
    h.c(i + 1, i + 1) += 2 * ft * l * l / v;
    h.k(i + 1, i) += 2 * ft * in.conicity * l / in.rolling_radius_m;
    h.k(i + 1, i + 1) += -in.gravitational_yaw_stiffness;
  }
  return h;
}

TEST(LateralPresetTest, MatricesEqualTheReportEnergiesTermByTerm) {
  for (int iopt : {1, 2}) {
    const LateralInputs in = Figure6_2(iopt);
    const LateralRun run = RunLateral(in);
    const ByHand h = FromEnergies(in);
    const Eigen::MatrixXd& t = run.model.report_transform;
    EXPECT_TRUE(CompareMatrices(t * run.system.M * t.transpose(), h.m, kTightTol)) << iopt;
    EXPECT_TRUE(CompareMatrices(t * run.system.C * t.transpose(), h.c, kTightTol)) << iopt;
    EXPECT_TRUE(CompareMatrices(t * run.system.K * t.transpose(), h.k, kTightTol)) << iopt;
  }
}

TEST(LateralPresetTest, AlignmentForcingIsEquations6_36To6_43AtTheLeadingWheelset) {
  // Q(1) = δ0 K_g, Q(2) = δ0 2 f_T α ℓ/r0 (at zero phase): the stiffness part of the input
  // matrix of the leading wheelset.
  const LateralInputs in = Figure6_2(1);
  const LateralRun run = RunLateral(in);
  const auto& lm = run.model;
  const int u = lm.wheelset_input[0];
  EXPECT_NEAR(run.system.Ku(lm.dof[0], u), in.gravitational_stiffness, 1e-6);
  EXPECT_NEAR(run.system.Ku(lm.dof[1], u),
              2 * in.longitudinal_creep_coefficient_n * in.conicity * (in.gauge_m / 2) /
                  in.rolling_radius_m,
              1e-3);
}

TEST(LateralPresetTest, ZeroFrequencyAlignmentMovesTheVehicleWithTheTrack) {
  // A uniform lateral shift of the whole track (ω → 0): every lateral coordinate follows
  // it (response 1 per δ0), yaw and roll vanish.
  LateralInputs in = Figure6_2(1);
  in.frequencies_hz = {1e-5};
  const LateralRun run = RunLateral(in);
  for (int j = 0; j < 15; ++j) {
    const double expected = kLateralCoordinates[j].angular ? 0.0 : 1.0;
    EXPECT_NEAR(std::abs(run.q_report(j, 0)), expected, 1e-3) << kLateralCoordinates[j].symbol;
  }
}

TEST(LateralPresetTest, ProfileContactReplacesTheGivenCoefficients) {
  // A cone of slope 0.05 on a 0.3 m crown (the closed forms are in
  // tests/linearize/quasi_linear_contact_test.cc): the model must use the derived
  // coefficients at the static wheel load, and its yaw–lateral creep stiffness is
  // 2 f11 ℓ λ / r0 with them (eq. 6-4b).
  LateralInputs in = Figure6_2(2);
  std::vector<double> wy, wz, ry, rz;
  for (double y = -0.07; y <= 0.0600001; y += 0.001) wy.push_back(y), wz.push_back(0.05 * y);
  const double z30 = std::sqrt(0.09 - 0.0009) - 0.3;
  for (double y = -0.04; y <= 0.0300001; y += 0.0005) {
    ry.push_back(y);
    rz.push_back(y < -0.03 ? z30 - 2.0 * (-0.03 - y) : std::sqrt(0.09 - y * y) - 0.3);
  }
  linearize::ProfileContactSettings pc;
  pc.setup.wheel_left = pc.setup.wheel_right = contact::Profile(wy, wz);
  pc.setup.rail_left = pc.setup.rail_right = contact::Profile(ry, rz);
  pc.setup.track_gauge_m = 2 * (0.75 - 0.03 - (0.014 + z30) / 2.0);
  pc.amplitude_m = 3e-3;
  in.profile_contact = pc;
  const LateralRun run = RunLateral(in);
  const auto& lm = run.model;
  ASSERT_TRUE(lm.quasi_linear.has_value());
  const double q = in.gravity_mps2 * (in.body_mass_kg / 8 + in.truck_mass_kg / 4 +
                                      in.wheelset_mass_kg / 2);
  EXPECT_DOUBLE_EQ(lm.static_wheel_load_n, q);
  linearize::QuasiLinearContactOptions o;
  o.amplitude_m = 3e-3;
  o.vertical_wheel_load_n = q;
  const auto expected = linearize::QuasiLineariseContact(contact::ContactGeometry(pc.setup), o);
  const auto& c = expected.parameters;
  EXPECT_DOUBLE_EQ(lm.contact.conicity, c.conicity);
  EXPECT_DOUBLE_EQ(lm.contact.f11_n, c.f11_n);
  const Eigen::MatrixXd& t = lm.report_transform;
  const Eigen::MatrixXd k = t * run.system.K * t.transpose();
  EXPECT_TRUE(testing::CompareRelative(
      k(1, 0), 2 * c.f11_n * c.contact_half_distance_m * c.conicity / c.rolling_radius_m, 1e-9));
  EXPECT_EQ(run.results.extra["wheel_rail_contact"]["source"], "profiles");
}

TEST(LateralPresetTest, InconsistentTruckCentresAreADeckError) {
  LateralInputs in = Figure6_2(2);
  in.truck_centres_m += 1.0;
  EXPECT_THROW(RunLateral(in), deck::DeckError);
}

}  // namespace
}  // namespace railfreq::tsc
