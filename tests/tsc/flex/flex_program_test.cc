// Oracles for program FLEX.
// M, C, K are re-derived here by hand from the energies of TSC eqs. 5-2…5-4 and
// Lagrange's equation 5-13, in the report's coordinates q' = (e, z2, φ, y1, y2, z1):
//   T = ½ M2 ż2² + ½ I2 φ̇² + ½ M11 ė² + ½ M1 (ẏ1² + ẏ2²) + ½ MT ż1²
//   V = ½ k11 e² + ½ k1 (y1 − (v10+v20)/2)² + ½ k1 (y2 − (v30+v40)/2)²
//       + ½ k2 s1² + ½ k2 s2² + ½ kT sT²,           F = same with c2, cT and rates,
//   s1 = z2 − (x̄ − d) φ + W(d) e − y1,   s2 = z2 + (L − d − x̄) φ + W(L − d) e − y2,
//   sT = z2 + (b − x̄) φ + W(b) e − z1.
// (Printed 5-10/5-11 read "ė1² M11" for ½ M11 ė², 5-12a "k11 e1" for ½ k11 e²;
// 5-19 puts the factor 2 of 2ż2 outside the whole bracket and writes W2(L−d) for
// W1(L−d); 5-17/5-18 drop the "+" between the φ and e terms; 5-20's second C2
// group repeats the first; 5-22 has k1 for kT and "+ (v3+v4)/2" for "−". None of
// these survives Lagrange's equation applied to the energies above.)
#include "railfreq/tsc/flex/flex_program.h"

#include <complex>

#include <gtest/gtest.h>

#include "railfreq/analysis/frequency_response.h"
#include "railfreq/deck/deck_error.h"
#include "railfreq/model/beam_mode.h"
#include "railfreq/tsc/full/full_program.h"
#include "support/compare_matrices.h"

namespace railfreq::tsc {
namespace {

using testing::CompareMatrices;
using testing::CompareRelative;
using testing::kRoundoffTol;
using testing::kTightTol;

FlexInputs Metroliner() {
  FlexInputs in;
  in.body_length_m = 25.9;
  in.body_cg_position_m = 12.95;
  in.truck_inset_m = 3.35;
  in.half_wheelbase_m = (25.9 - 2 * 3.35) / 2;
  in.truck_wheelbase_m = 2.59;
  in.hanging_mass_position_m = 10.0;
  in.truck_mass_kg = 5000.0;
  in.body_mass_kg = 38000.0;
  in.hanging_mass_kg = 4500.0;
  in.primary_stiffness_n_per_m = 5.0e6;
  in.secondary_stiffness_n_per_m = 8.0e5;
  in.secondary_damping_ratio = 0.15;
  in.hanging_stiffness_n_per_m = 4500.0 * std::pow(2 * M_PI * 8.5, 2);
  in.hanging_damping_ratio = 0.1;
  in.vltest = 1;
  in.speed_mps = 40.0;
  in.gravity_mps2 = 9.81456;
  in.incode = 1;
  in.bending_frequency_hz = 9.0;
  for (double f = 0.2; f < 40.0; f *= 1.25) in.frequencies_hz.push_back(f);
  return in;
}

// Hand-assembled M', C', K', Ku' in q' = (e, z2, φ, y1, y2, z1).
struct Primed {
  Eigen::MatrixXd m, c, k, ku;
};

Primed ByHand(const FlexInputs& in, const FlexModel& fm) {
  const double ll = in.body_length_m, d = in.truck_inset_m, b = in.hanging_mass_position_m;
  const double xbar = fm.cg_position_m;
  auto w = [&](double x) { return model::UniformFreeFreeMode(x, ll); };
  Primed p;
  p.m = Eigen::MatrixXd::Zero(6, 6);
  p.m.diagonal() << fm.modal_mass, in.body_mass_kg, fm.pitch_inertia_kg_m2, in.truck_mass_kg,
      in.truck_mass_kg, in.hanging_mass_kg;
  p.k = Eigen::MatrixXd::Zero(6, 6);
  p.c = p.k;
  p.k(0, 0) = fm.modal_stiffness;
  p.k(3, 3) += in.primary_stiffness_n_per_m;
  p.k(4, 4) += in.primary_stiffness_n_per_m;
  Eigen::VectorXd s1(6), s2(6), st(6);
  s1 << w(d), 1.0, -(xbar - d), -1.0, 0.0, 0.0;
  s2 << w(ll - d), 1.0, ll - d - xbar, 0.0, -1.0, 0.0;
  st << w(b), 1.0, b - xbar, 0.0, 0.0, -1.0;
  const double k2 = in.secondary_stiffness_n_per_m, kt = in.hanging_stiffness_n_per_m;
  const double c2 = 2 * in.secondary_damping_ratio * std::sqrt(k2 * in.body_mass_kg);      // 5-42a
  const double ct = 2 * in.hanging_damping_ratio * std::sqrt(kt * in.hanging_mass_kg);     // 5-42b
  p.k += k2 * (s1 * s1.transpose() + s2 * s2.transpose()) + kt * st * st.transpose();
  p.c += c2 * (s1 * s1.transpose() + s2 * s2.transpose()) + ct * st * st.transpose();
  p.ku = Eigen::MatrixXd::Zero(6, 4);   // Q of eq. 5-26: k1 (v1 + v2)/2 on y1, k1 (v3 + v4)/2 on y2
  p.ku(3, 0) = p.ku(3, 1) = p.ku(4, 2) = p.ku(4, 3) = in.primary_stiffness_n_per_m / 2;
  return p;
}

TEST(FlexPresetTest, AssembledMatricesEqualLagrangeEquationsFromTheEnergies) {
  const FlexInputs in = Metroliner();
  const FlexRun run = RunFlex(in);
  const FlexModel& fm = run.model;
  const Primed p = ByHand(in, fm);
  // q' = P q.
  Eigen::MatrixXd perm = Eigen::MatrixXd::Zero(6, 6);
  const int order[6] = {fm.bending, fm.car_z, fm.car_pitch, fm.truck1_z, fm.truck2_z, fm.hanging_z};
  for (int i = 0; i < 6; ++i) perm(i, order[i]) = 1.0;
  const auto& s = run.system;
  EXPECT_TRUE(CompareMatrices(perm * s.M * perm.transpose(), p.m, kTightTol));
  EXPECT_TRUE(CompareMatrices(perm * s.C * perm.transpose(), p.c, kTightTol));
  EXPECT_TRUE(CompareMatrices(perm * s.K * perm.transpose(), p.k, kTightTol));
  EXPECT_TRUE(CompareMatrices(perm * s.Ku, p.ku, kTightTol));
  EXPECT_TRUE(CompareMatrices(s.K, s.K.transpose(), kRoundoffTol));
  EXPECT_TRUE(CompareMatrices(s.C, s.C.transpose(), kRoundoffTol));
  EXPECT_TRUE(CompareMatrices(s.M, s.M.transpose(), kRoundoffTol));
}

TEST(FlexPresetTest, ZeroFrequencyLimitIsUnitTransmissibility) {
  FlexInputs in = Metroliner();
  in.frequencies_hz = {1e-4};
  const FlexRun run = RunFlex(in);
  for (const auto& c : run.results.responses) {
    if (c.family == "displacement") {
      EXPECT_NEAR(c.magnitude[0], 1.0, 1e-6) << c.title;
    }
    if (c.family == "relative") {
      EXPECT_NEAR(c.magnitude[0], 0.0, 1e-6) << c.title;
    }
  }
}

TEST(FlexPresetTest, StiffBodyWithoutHangingMassEqualsFull) {
  FlexInputs flex = Metroliner();
  flex.hanging_mass_kg = 0.0;
  flex.hanging_stiffness_n_per_m = 0.0;
  flex.bending_frequency_hz = 1e5;
  FullInputs full;
  full.constant_speed = true;
  full.speed_mps = flex.speed_mps;
  full.truck_wheelbase_m = flex.truck_wheelbase_m;
  full.vehicle_wheelbase_m = 2 * flex.half_wheelbase_m;
  full.truck_mass_kg = flex.truck_mass_kg;
  full.body_mass_kg = flex.body_mass_kg;
  full.primary_stiffness_n_per_m = flex.primary_stiffness_n_per_m;
  full.secondary_stiffness_n_per_m = flex.secondary_stiffness_n_per_m;
  full.damping_ratios = {flex.secondary_damping_ratio};
  full.body_radius_of_gyration_m = flex.body_length_m / std::sqrt(12.0);   // eq. 5-36
  full.gravity_mps2 = flex.gravity_mps2;
  full.frequencies_hz = flex.frequencies_hz;
  const FlexRun fr = RunFlex(flex);
  const FullRun ur = RunFull(full);
  auto find = [](const report::Results& r, const std::string& var) -> const report::ResponseCurve& {
    for (const auto& c : r.responses)
      if (c.variable == var) return c;
    throw std::runtime_error(var);
  };
  const auto& flex_cg = find(fr.results, "(z2+W(xbar)e)/v0");
  const auto& full_cg = find(ur.results, "z2/v0");
  const auto& flex_truck = find(fr.results, "(z2+W(L-d)e+(L-d-xbar)phi)/v0");
  const auto& full_truck = find(ur.results, "(z2+a*phi)/v0");
  for (size_t i = 0; i < flex.frequencies_hz.size(); ++i) {
    // Residual bending contribution ~ (f/FB)²: below 1e-6 here.
    EXPECT_TRUE(CompareRelative(flex_cg.magnitude[i], full_cg.magnitude[i], 1e-6, 1e-9))
        << flex.frequencies_hz[i];
    EXPECT_TRUE(CompareRelative(flex_truck.magnitude[i], full_truck.magnitude[i], 1e-6, 1e-9))
        << flex.frequencies_hz[i];
  }
}

FlexInputs Tabulated(const FlexInputs& base, int incode, int n) {
  FlexInputs in = base;
  in.incode = incode;
  in.intdim = n;
  in.intdel_m = in.body_length_m / n;
  const double m = in.body_mass_kg / in.body_length_m;
  in.mass_per_length_kg_per_m.assign(n, m);
  in.mode_shape.resize(n);
  for (int i = 0; i < n; ++i) {
    in.mode_shape[i] = model::UniformFreeFreeMode((i + 0.5) * in.intdel_m, in.body_length_m);
  }
  // EI of the uniform beam with the same first bending frequency:
  // ω² = EI β⁴ / m, β = 4.73/L.
  const double beta = 4.73 / in.body_length_m, w = 2 * M_PI * base.bending_frequency_hz;
  const double ei = w * w * m / std::pow(beta, 4);
  in.youngs_modulus_pa = 2.0e11;
  in.area_inertia_m4 = ei / in.youngs_modulus_pa;
  in.area_inertia_table_m4.assign(n, in.area_inertia_m4);
  return in;
}

TEST(FlexPresetTest, TabulatedUniformBeamReproducesIncode1) {
  const FlexInputs base = Metroliner();
  const FlexRun ref = RunFlex(base);
  for (int incode : {2, 3, 4}) {
    const FlexRun run = RunFlex(Tabulated(base, incode, 200));
    EXPECT_TRUE(run.results.warnings.empty()) << incode << ": " << run.results.warnings[0];
    EXPECT_TRUE(CompareRelative(std::sqrt(run.model.modal_stiffness / run.model.modal_mass),
                                2 * M_PI * base.bending_frequency_hz, 2e-3))
        << incode;
    ASSERT_EQ(run.results.responses.size(), ref.results.responses.size());
    for (size_t c = 0; c < ref.results.responses.size(); ++c) {
      const auto& a = run.results.responses[c];
      const auto& b = ref.results.responses[c];
      for (size_t i = 0; i < a.magnitude.size(); ++i) {
        // Midpoint tables (Δ = L/200) and the report's rounded β, α: agreement to 1%.
        EXPECT_TRUE(CompareRelative(a.magnitude[i], b.magnitude[i], 1e-2, 1e-6))
            << "INCODE " << incode << " " << a.title << " f = " << run.frequencies_hz[i];
      }
    }
  }
}

TEST(FlexPresetTest, NonOrthogonalTabulatedModeIsWarned) {
  FlexInputs in = Tabulated(Metroliner(), 2, 40);
  for (double& w : in.mode_shape) w += 0.5;   // adds a rigid translation to the mode
  const FlexRun run = RunFlex(in);
  ASSERT_FALSE(run.results.warnings.empty());
  EXPECT_NE(run.results.warnings[0].find("not orthogonal"), std::string::npos);
}

TEST(FlexPresetTest, EccentricityAddsToTheTrackInputAtFw) {
  FlexInputs in = Metroliner();
  in.eccentricity = true;
  in.wheel_radius_m = 0.4572;
  in.eccentricity_ratio = {0.5, 0.0, 0.25, 0.0};
  in.eccentricity_phase_rad = {0.0, 0.0, M_PI / 2, 0.0};
  const FlexRun run = RunFlex(in);
  const double fw = in.speed_mps / (2 * M_PI * in.wheel_radius_m);
  ASSERT_GE(run.eccentricity_index, 0);
  EXPECT_DOUBLE_EQ(run.frequencies_hz[run.eccentricity_index], fw);
  // Independent superposition: q = H (phasors + ε e^{iθ}) with H from unit inputs per wheel.
  Eigen::VectorXcd q_expected = Eigen::VectorXcd::Zero(run.system.num_dofs());
  const Eigen::VectorXcd track = analysis::TrackInputPhasors(run.system, fw, in.speed_mps);
  for (int k = 0; k < 4; ++k) {
    const auto unit = analysis::SolveFrequencyResponse(run.system, {fw}, [k](double) {
      Eigen::VectorXcd u = Eigen::VectorXcd::Zero(4);
      u[k] = 1.0;
      return u;
    });
    ASSERT_TRUE(unit.ok());
    q_expected += unit.q.col(0) * (track[k] + std::polar(in.eccentricity_ratio[k],
                                                         in.eccentricity_phase_rad[k]));
  }
  const Eigen::VectorXcd q = run.q.col(run.eccentricity_index);
  EXPECT_TRUE(CompareMatrices(q.real(), q_expected.real(), 1e-10));
  EXPECT_TRUE(CompareMatrices(q.imag(), q_expected.imag(), 1e-10));
  EXPECT_TRUE(CompareRelative(run.results.extra["FW_hz"].get<double>(), fw, kRoundoffTol));
}

TEST(FlexPresetTest, InconsistentWheelbaseIsADeckError) {
  FlexInputs in = Metroliner();
  in.half_wheelbase_m += 0.5;
  try {
    RunFlex(in);
    FAIL() << "expected DeckError";
  } catch (const deck::DeckError& e) {
    EXPECT_EQ(e.card(), "A");
    EXPECT_NE(std::string(e.what()).find("LL − 2D"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace railfreq::tsc
