// Oracles for program FULL: the transfer functions of TSC eqs. 4-4 and 4-5
// re-derived by hand from eqs. 4-2 and 4-3, the equivalent wheel inputs of
// eqs. 4-12…4-18, and closed-form natural frequencies, against the model
// assembled from general elements and linearised.
//
// Re-derivation (s = iω; ω1² = k1/m1, ω2² = k2/m2, μ = m2/m1, G = a²/ρ², β = c2/(2 m2 ω2)):
//  eq. 4-2: z2 (m2 s² + 2c2 s + 2k2) = (2c2 s + 2k2) z1,
//           z1 (m1 s² + c2 s + k1 + k2) − (c2 s + k2) z2 = k1 v̄
//  ⇒ z2/v̄ = (1 + 2βs/ω2) / (1 + 2βs/ω2 + [ω1² + (2+μ)ω2²]/(2ω1²ω2²) s²
//                             + (2+μ)β/(ω2 ω1²) s³ + s⁴/(2ω1²ω2²)).
//  The printed eq. 4-4 has ω1 instead of ω1² in the s³ coefficient (OCR / typesetting).
//  eq. 4-3 with ψ = aφ and I2/a² = m2/G gives the same form with m2 → m2/G:
//   aφ/vΔ = −(1 + 2βs/ω2) / (1 + 2βs/ω2 + [ω1² + (2G+μ)ω2²]/(2Gω1²ω2²) s²
//                             + (2G+μ)β/(G ω2 ω1²) s³ + s⁴/(2Gω1²ω2²)).
//  The printed eq. 4-5 has 2Gβs/ω2 in numerator and denominator, (2G²+μ) and ω1 in
//  the s³ coefficient: none of these survives the derivation (the s¹ term is
//  c2/k2 · s whatever the inertia, since it comes from 2c2k1 s / 2k1k2).
#include "railfreq/tsc/full/full_program.h"

#include <complex>

#include <gtest/gtest.h>

#include "railfreq/analysis/frequency_response.h"
#include "support/compare_matrices.h"

namespace railfreq::tsc {
namespace {

using testing::CompareMatrices;
using testing::CompareRelative;
using testing::kRoundoffTol;
using testing::kTightTol;
using Complex = std::complex<double>;

FullInputs Intercity() {
  FullInputs in;
  in.constant_speed = true;
  in.speed_mps = 35.0;
  in.truck_wheelbase_m = 2.59;
  in.vehicle_wheelbase_m = 18.14;
  in.truck_mass_kg = 4500.0;
  in.body_mass_kg = 36000.0;
  in.primary_stiffness_n_per_m = 4.0e6;
  in.secondary_stiffness_n_per_m = 7.1e5;
  in.damping_ratios = {0.0, 0.1, 0.3};
  in.body_radius_of_gyration_m = 7.3;
  in.gravity_mps2 = 9.81456;
  for (double f = 0.2; f < 40.0; f *= 1.37) in.frequencies_hz.push_back(f);
  return in;
}

struct Derived {
  double w1, w2, mu, g, beta;
};

Derived Parameters(const FullInputs& in, double beta) {
  const double a = in.vehicle_wheelbase_m / 2;
  return {std::sqrt(in.primary_stiffness_n_per_m / in.truck_mass_kg),
          std::sqrt(in.secondary_stiffness_n_per_m / in.body_mass_kg),
          in.body_mass_kg / in.truck_mass_kg,
          a * a / (in.body_radius_of_gyration_m * in.body_radius_of_gyration_m), beta};
}

Complex H1(const Derived& p, double f) {
  const Complex s(0.0, 2 * M_PI * f);
  const double w1s = p.w1 * p.w1, w2s = p.w2 * p.w2;
  const Complex num = 1.0 + 2 * p.beta * s / p.w2;
  const Complex den = num + (w1s + (2 + p.mu) * w2s) / (2 * w1s * w2s) * s * s +
                      (2 + p.mu) * p.beta / (p.w2 * w1s) * s * s * s +
                      s * s * s * s / (2 * w1s * w2s);
  return num / den;
}

Complex H2(const Derived& p, double f) {
  const Complex s(0.0, 2 * M_PI * f);
  const double w1s = p.w1 * p.w1, w2s = p.w2 * p.w2, g = p.g;
  const Complex num = 1.0 + 2 * p.beta * s / p.w2;
  const Complex den = num + (w1s + (2 * g + p.mu) * w2s) / (2 * g * w1s * w2s) * s * s +
                      (2 * g + p.mu) * p.beta / (g * p.w2 * w1s) * s * s * s +
                      s * s * s * s / (2 * g * w1s * w2s);
  return -num / den;
}

const report::ResponseCurve& Find(const report::Results& r, const std::string& variable,
                                  std::optional<double> beta) {
  for (const auto& c : r.responses) {
    if (c.variable == variable && c.beta == beta) return c;
  }
  throw std::runtime_error("no response " + variable);
}

TEST(FullPresetTest, TransmissibilitiesMatchHandDerivedEquations4_4And4_5) {
  const FullInputs in = Intercity();
  const FullRun run = RunFull(in);
  for (double beta : in.damping_ratios) {
    const Derived p = Parameters(in, beta);
    const auto& t1 = Find(run.results, "z2/v_bar", beta);
    const auto& t2 = Find(run.results, "a*phi/v_delta", beta);
    for (size_t i = 0; i < in.frequencies_hz.size(); ++i) {
      const double f = in.frequencies_hz[i];
      EXPECT_TRUE(CompareRelative(t1.magnitude[i], std::abs(H1(p, f)), kTightTol)) << f;
      EXPECT_TRUE(CompareRelative(t2.magnitude[i], std::abs(H2(p, f)), kTightTol)) << f;
      // Phases compared modulo 360° (β = 0 sits on the ±180° branch cut).
      EXPECT_NEAR(std::remainder(t1.phase_deg[i] - std::arg(H1(p, f)) * 180 / M_PI, 360.0), 0.0,
                  1e-7)
          << f;
      EXPECT_NEAR(std::remainder(t2.phase_deg[i] - std::arg(H2(p, f)) * 180 / M_PI, 360.0), 0.0,
                  1e-7)
          << f;
    }
  }
}

TEST(FullPresetTest, TrackResponsesAreTransmissibilitiesTimesEquivalentWheelInputs) {
  const FullInputs in = Intercity();
  const FullRun run = RunFull(in);
  const double l = in.truck_wheelbase_m, a2 = in.vehicle_wheelbase_m, v = in.speed_mps;
  const auto& vbar_curve = Find(run.results, "v_bar/v0", std::nullopt);
  const auto& vdelta_curve = Find(run.results, "v_delta/v0", std::nullopt);
  for (double beta : in.damping_ratios) {
    const Derived p = Parameters(in, beta);
    const auto& z2 = Find(run.results, "z2/v0", beta);
    const auto& aphi = Find(run.results, "a*phi/v0", beta);
    const auto& over = Find(run.results, "(z2+a*phi)/v0", beta);
    const auto& acc = Find(run.results, "z2''/v0", beta);
    const auto& spec = Find(run.results, "z2''/a1", beta);
    for (size_t i = 0; i < in.frequencies_hz.size(); ++i) {
      const double f = in.frequencies_hz[i];
      const double fb = 2 * M_PI * f / v;   // f̄ = 2π/λ
      // Eqs. 4-13, 4-15, 4-17, 4-18.
      const double a1 = 1 + std::cos(fb * l) + std::cos(fb * a2) +
                        std::cos(fb * l) * std::cos(fb * a2) - std::sin(fb * l) * std::sin(fb * a2);
      const double b1 = std::sin(fb * l) + std::sin(fb * a2) + std::sin(fb * l) * std::cos(fb * a2) +
                        std::cos(fb * l) * std::sin(fb * a2);
      const double a2c = 1 + std::cos(fb * l) - std::cos(fb * a2) -
                         std::cos(fb * l) * std::cos(fb * a2) + std::sin(fb * l) * std::sin(fb * a2);
      const double b2 = std::sin(fb * l) - std::sin(fb * a2) - std::sin(fb * l) * std::cos(fb * a2) -
                        std::cos(fb * l) * std::sin(fb * a2);
      const double vbar = 0.25 * std::hypot(a1, b1), vdelta = 0.25 * std::hypot(a2c, b2);
      EXPECT_NEAR(vbar_curve.magnitude[i], vbar, 1e-12);
      EXPECT_NEAR(vdelta_curve.magnitude[i], vdelta, 1e-12);
      // Eq. 4-8: |z2/v0| = |z2/v̄| |v̄/v0|, |aφ/v0| = |aφ/vΔ| |vΔ/v0|.
      EXPECT_TRUE(CompareRelative(z2.magnitude[i], std::abs(H1(p, f)) * vbar, kTightTol, 1e-6));
      EXPECT_TRUE(CompareRelative(aphi.magnitude[i], std::abs(H2(p, f)) * vdelta, kTightTol, 1e-6));
      // Over the trailing truck: the complex sum H1 v̄ + H2 vΔ with trailing-wheel
      // phasors exp(−iωτ) (the conjugates of the report's exp(+i f̄ x)).
      const Complex vb = 0.25 * Complex(a1, -b1), vd = 0.25 * Complex(a2c, -b2);
      EXPECT_TRUE(CompareRelative(over.magnitude[i], std::abs(H1(p, f) * vb + H2(p, f) * vd),
                                  kTightTol, 1e-6));
      // Eqs. 4-20, 4-21: × (2πf)²/g and × λ.
      const double w = 2 * M_PI * f;
      EXPECT_TRUE(CompareRelative(acc.magnitude[i], z2.magnitude[i] * w * w / in.gravity_mps2,
                                  kRoundoffTol, 1e-9));
      EXPECT_TRUE(CompareRelative(spec.magnitude[i], acc.magnitude[i] * v / f, kRoundoffTol, 1e-9));
    }
  }
}

TEST(FullPresetTest, UndampedNaturalFrequenciesByHand) {
  FullInputs in = Intercity();
  in.damping_ratios = {0.0};
  const FullRun run = RunFull(in);
  const auto& modes = run.cases[0].modes.modes;
  ASSERT_EQ(modes.size(), 6u);
  const double m1 = in.truck_mass_kg, m2 = in.body_mass_kg, k1 = in.primary_stiffness_n_per_m,
               k2 = in.secondary_stiffness_n_per_m;
  const double a = in.vehicle_wheelbase_m / 2, rho = in.body_radius_of_gyration_m;
  // Roots in ω² of m1 M s⁴ + (2 m1 k2 + (k1 + k2) M) s² + 2 k1 k2 = 0 (denominator of 4-4/4-5
  // at β = 0) with M = m2 (bounce) or m2 ρ²/a² (pitch).
  auto roots = [&](double mm) {
    const double qa = m1 * mm, qb = -(2 * m1 * k2 + (k1 + k2) * mm), qc = 2 * k1 * k2;
    const double d = std::sqrt(qb * qb - 4 * qa * qc);
    return std::pair<double, double>{std::sqrt((-qb - d) / (2 * qa)) / (2 * M_PI),
                                     std::sqrt((-qb + d) / (2 * qa)) / (2 * M_PI)};
  };
  const auto bounce = roots(m2), pitch = roots(m2 * rho * rho / (a * a));
  // Truck pitch: two springs k1/2 at ±L/2, I1 = m1 L²/12 (default): ω² = k1 L²/4 / I1 = 3 k1/m1.
  const double truck_pitch = std::sqrt(3 * k1 / m1) / (2 * M_PI);
  std::vector<double> expected{bounce.first, pitch.first, bounce.second, pitch.second, truck_pitch,
                               truck_pitch};
  std::sort(expected.begin(), expected.end());
  for (size_t i = 0; i < 6; ++i) {
    EXPECT_TRUE(CompareRelative(modes[i].natural_frequency_hz, expected[i], 1e-9)) << i;
    EXPECT_NEAR(modes[i].damping_ratio, 0.0, 1e-9);
  }
}

TEST(FullPresetTest, AssembledMatricesEqualEquations4_1InTrackCoordinates) {
  // Eqs. 4-1 in q' = (z2, φ, v1, v2, v3, v4), with v = z_t ∓ (L/2) θ_t at the truck
  // ends; our q = (z2, φ, z_t1, θ_t1, z_t2, θ_t2) and q' = T q.
  FullInputs in = Intercity();
  const double beta = 0.2;
  const FullModel fm = BuildFullModel(in, beta);
  const auto run = RunFull([&] { FullInputs x = in; x.damping_ratios = {beta}; return x; }());
  const auto& sys = run.cases[0].system;
  const double a = in.vehicle_wheelbase_m / 2, l = in.truck_wheelbase_m;
  const double m1 = in.truck_mass_kg, m2 = in.body_mass_kg, k1 = in.primary_stiffness_n_per_m,
               k2 = in.secondary_stiffness_n_per_m, i2 = m2 * std::pow(in.body_radius_of_gyration_m, 2);
  const double i1 = m1 * l * l / 12, c2 = 2 * beta * std::sqrt(k2 * m2);
  // M', C', K' read off eqs. 4-1a…f (rows: equations for z2, φ, v1…v4).
  Eigen::MatrixXd mp = Eigen::MatrixXd::Zero(6, 6), cp = mp, kp = mp;
  mp(0, 0) = m2;
  mp(1, 1) = i2;
  for (int t = 0; t < 2; ++t) {
    const int i = 2 + 2 * t;
    mp(i, i) = mp(i + 1, i + 1) = m1 / 4 + i1 / (l * l);
    mp(i, i + 1) = mp(i + 1, i) = m1 / 4 - i1 / (l * l);
  }
  // Secondary relative displacement at truck t: y_t − (z2 ∓ aφ), y_t = (v_{2t+1} + v_{2t+2})/2.
  for (int t = 0; t < 2; ++t) {
    Eigen::VectorXd g = Eigen::VectorXd::Zero(6);   // ∂(relative displacement)/∂q'
    g[0] = -1.0;
    g[1] = t == 0 ? a : -a;
    g[2 + 2 * t] = g[3 + 2 * t] = 0.5;
    kp += k2 * g * g.transpose();
    cp += c2 * g * g.transpose();
  }
  for (int w = 0; w < 4; ++w) kp(2 + w, 2 + w) += k1 / 2;
  Eigen::MatrixXd t = Eigen::MatrixXd::Zero(6, 6);   // q' = T q
  t(0, fm.car_z) = 1;
  t(1, fm.car_pitch) = 1;
  for (int k = 0; k < 2; ++k) {
    t(2 + 2 * k, fm.truck_z[k]) = 1;
    t(2 + 2 * k, fm.truck_pitch[k]) = -l / 2;   // leading end of the truck
    t(3 + 2 * k, fm.truck_z[k]) = 1;
    t(3 + 2 * k, fm.truck_pitch[k]) = l / 2;
  }
  EXPECT_TRUE(CompareMatrices(sys.M, t.transpose() * mp * t, kTightTol));
  EXPECT_TRUE(CompareMatrices(sys.C, t.transpose() * cp * t, kTightTol));
  EXPECT_TRUE(CompareMatrices(sys.K, t.transpose() * kp * t, kTightTol));
  // Right-hand side ½ k1 v_i0 of eqs. 4-1c…f.
  Eigen::MatrixXd kup = Eigen::MatrixXd::Zero(6, 4);
  for (int w = 0; w < 4; ++w) kup(2 + w, w) = k1 / 2;
  EXPECT_TRUE(CompareMatrices(sys.Ku, t.transpose() * kup, kTightTol));
}

TEST(FullPresetTest, ConstantWavelengthGivesWavelengthIndependentPhases) {
  FullInputs in = Intercity();
  in.constant_speed = false;
  in.wavelength_m = 2 * in.vehicle_wheelbase_m;   // antisymmetric: v̄ = ¼|1 + e^{−iπL/A2}|·|1 + e^{−iπ}| = 0
  const FullRun run = RunFull(in);
  const auto& vbar = Find(run.results, "v_bar/v0", std::nullopt);
  for (double m : vbar.magnitude) EXPECT_NEAR(m, 0.0, 1e-12);
  const auto& z2 = Find(run.results, "z2/v0", 0.1);
  for (double m : z2.magnitude) EXPECT_NEAR(m, 0.0, 1e-10);
}

}  // namespace
}  // namespace railfreq::tsc
