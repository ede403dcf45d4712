#include "railfreq/contact/fastsim.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "railfreq/contact/kalker.h"
#include "support/compare_matrices.h"

namespace railfreq::contact {
namespace {

using testing::CompareRelative;
using testing::kRoundoffTol;

constexpr double kPi = 3.14159265358979323846;
// Linear-regime results are exact polynomials of the grid, summed over up to 160² elements:
// allow 10⁻¹⁰ for round-off.
constexpr double kSumTol = 1e-10;

// Circular contact at Kalker's table node a/b = 1, ν = 0.25: C11 = 4.12, C22 = 3.67,
// C23 = 1.47 (table E.3). G = 80 GPa, N = 100 kN, μ = 0.3.
FastsimInput Circle(int n) {
  FastsimInput in;
  in.a_m = 6e-3;
  in.b_m = 6e-3;
  in.normal_force_n = 100e3;
  in.friction_coefficient = 0.3;
  in.shear_modulus_pa = 80e9;
  in.poisson_ratio = 0.25;
  in.nx = in.ny = n;
  return in;
}

double Ab(const FastsimInput& in) { return in.a_m * in.b_m; }

TEST(FastsimTest, FlexibilitiesAreKalkersFromTheTable) {
  const FastsimResult r = Fastsim(Circle(10));
  EXPECT_DOUBLE_EQ(r.coefficients.c11, 4.12);
  const double g = 80e9, a = 6e-3;
  EXPECT_TRUE(CompareRelative(r.l1_m_per_pa, 8 * a / (3 * g * 4.12), kRoundoffTol));
  EXPECT_TRUE(CompareRelative(r.l2_m_per_pa, 8 * a / (3 * g * 3.67), kRoundoffTol));
  EXPECT_TRUE(CompareRelative(r.l3_m_per_pa, kPi * a / (4 * g * 1.47), kRoundoffTol));
}

// Pure ξ in full adhesion: each strip's traction is linear in x and exact at the element
// midpoints, so the x sum is exact; the y sum is the midpoint rule on 1 − y²/b², which
// overestimates 4b/3 by the factor 1 + 1/(2 ny²) exactly. Hence Fx/(−f11 ξ) = 1 + 1/(2ny²):
// 1.00125 at 20 × 20, 7.8e-5 above 1 at 80 × 80.
TEST(FastsimTest, SmallLongitudinalCreepageGivesKalkersC11WithPredictedGridError) {
  double previous_error = 1.0;
  for (int n : {20, 40, 80, 160}) {
    FastsimInput in = Circle(n);
    in.xi = 1e-6;
    const FastsimResult r = Fastsim(in);
    const double f11 = in.shear_modulus_pa * Ab(in) * r.coefficients.c11;
    const double ratio = r.fx_n / (-f11 * in.xi);
    EXPECT_TRUE(CompareRelative(ratio, 1.0 + 0.5 / (n * n), kSumTol)) << n;
    EXPECT_EQ(r.adhesion_fraction, 1.0);
    EXPECT_EQ(r.fy_n, 0.0);                                // p_y ≡ 0
    EXPECT_LE(std::abs(r.mz_nm), kSumTol * std::abs(r.fx_n) * in.b_m);  // ±y strips cancel
    EXPECT_LT(std::abs(ratio - 1.0), previous_error);
    previous_error = std::abs(ratio - 1.0);
  }
}

// Pure η: Fy exactly as Fx above with C22. Mz tends to FASTSIM's own π a³ b η/(4 L2)
// (header), not Kalker's f23 η.
TEST(FastsimTest, SmallLateralCreepageGivesC22AndConvergingMoment) {
  double previous_error = 1.0;
  for (int n : {20, 40, 80, 160}) {
    FastsimInput in = Circle(n);
    in.eta = 1e-6;
    const FastsimResult r = Fastsim(in);
    const double f22 = in.shear_modulus_pa * Ab(in) * r.coefficients.c22;
    EXPECT_TRUE(CompareRelative(r.fy_n / (-f22 * in.eta), 1.0 + 0.5 / (n * n), kSumTol)) << n;
    EXPECT_EQ(r.fx_n, 0.0);
    const double a = in.a_m, b = in.b_m;
    const double mz_limit = kPi * a * a * a * b * in.eta / (4.0 * r.l2_m_per_pa);
    const double error = std::abs(r.mz_nm / mz_limit - 1.0);
    EXPECT_LT(error, previous_error) << n;
    previous_error = error;
  }
  EXPECT_LT(previous_error, 1e-3);  // O(1/n²): 160² → about 10⁻⁴
}

// Pure spin: Fy/(−f23 φ) → 1 and Mz/φ → −8a²b³/(15 L3) as the grid is refined.
TEST(FastsimTest, SmallSpinGivesC23AndConvergingMoment) {
  double previous_fy_error = 1.0, previous_mz_error = 1.0;
  for (int n : {20, 40, 80, 160}) {
    FastsimInput in = Circle(n);
    in.phi_per_m = 1e-6 / in.a_m;
    const FastsimResult r = Fastsim(in);
    EXPECT_EQ(r.adhesion_fraction, 1.0);
    const double f23 = in.shear_modulus_pa * std::pow(Ab(in), 1.5) * r.coefficients.c23;
    const double fy_error = std::abs(r.fy_n / (-f23 * in.phi_per_m) - 1.0);
    const double a = in.a_m, b = in.b_m;
    const double mz_limit = -8.0 * a * a * b * b * b * in.phi_per_m / (15.0 * r.l3_m_per_pa);
    const double mz_error = std::abs(r.mz_nm / mz_limit - 1.0);
    EXPECT_LT(fy_error, previous_fy_error) << n;
    EXPECT_LT(mz_error, previous_mz_error) << n;
    previous_fy_error = fy_error;
    previous_mz_error = mz_error;
  }
  EXPECT_LT(previous_fy_error, 1e-3);
  EXPECT_LT(previous_mz_error, 1e-3);
}

// ξ = 0.1: ε/(2a) = 3 G C11 ξ/(16 μ p_m) ≈ 1.1e4 ≫ 1, so every element slides (the first one
// of each strip slides when ε > 2a(y) − Δx/2) and |F| = μN up to round-off, the pressure
// being normalised to the grid. With ξ and η the direction is (ξ/L1, η/L2) everywhere.
TEST(FastsimTest, LargeCreepageSaturatesAtMuN) {
  for (int n : {5, 40, 200}) {
    FastsimInput in = Circle(n);
    in.xi = 0.1;
    const FastsimResult r = Fastsim(in);
    EXPECT_TRUE(CompareRelative(r.fx_n, -0.3 * 100e3, kSumTol)) << n;
    EXPECT_EQ(r.adhesion_fraction, 0.0);
    in.eta = 0.05;
    const FastsimResult r2 = Fastsim(in);
    EXPECT_TRUE(CompareRelative(std::hypot(r2.fx_n, r2.fy_n), 0.3 * 100e3, kSumTol)) << n;
    EXPECT_TRUE(CompareRelative(r2.fy_n / r2.fx_n,
                                (0.05 / r2.l2_m_per_pa) / (0.1 / r2.l1_m_per_pa), kSumTol));
  }
  // Huge creepage: scaled internally, no overflow.
  FastsimInput in = Circle(40);
  in.xi = -1e300;
  EXPECT_TRUE(CompareRelative(Fastsim(in).fx_n, 0.3 * 100e3, kSumTol));
}

// With spin the slip direction varies over the ellipse, so |F| < μN, but never above.
TEST(FastsimTest, SpinKeepsForceBelowMuN) {
  FastsimInput in = Circle(60);
  in.xi = 2e-3;
  in.eta = 1e-3;
  in.phi_per_m = 0.5;
  const FastsimResult r = Fastsim(in);
  EXPECT_LE(std::hypot(r.fx_n, r.fy_n), 0.3 * 100e3 * (1.0 + kSumTol));
  EXPECT_GT(r.adhesion_fraction, 0.0);
  EXPECT_LT(r.adhesion_fraction, 1.0);
}

TEST(FastsimTest, OddAndMirrorSymmetry) {
  FastsimInput in = Circle(30);
  in.b_m = 4e-3;
  in.xi = 1.5e-3;
  in.eta = -0.8e-3;
  in.phi_per_m = 0.7;
  const FastsimResult r = Fastsim(in);
  FastsimInput neg = in;
  neg.xi = -in.xi;
  neg.eta = -in.eta;
  neg.phi_per_m = -in.phi_per_m;
  const FastsimResult rn = Fastsim(neg);
  EXPECT_EQ(rn.fx_n, -r.fx_n);
  EXPECT_EQ(rn.fy_n, -r.fy_n);
  EXPECT_EQ(rn.mz_nm, -r.mz_nm);
  // Reflection y → −y: ξ kept, η and φ change sign; Fx kept, Fy and Mz change sign.
  FastsimInput mirror = in;
  mirror.eta = -in.eta;
  mirror.phi_per_m = -in.phi_per_m;
  const FastsimResult rm = Fastsim(mirror);
  const double tol = kSumTol * std::hypot(r.fx_n, r.fy_n);
  EXPECT_NEAR(rm.fx_n, r.fx_n, tol);
  EXPECT_NEAR(rm.fy_n, -r.fy_n, tol);
  EXPECT_NEAR(rm.mz_nm, -r.mz_nm, tol * in.a_m);
  // Pure ξ, odd in ξ alone; Fy = 0 by symmetry.
  FastsimInput pure = in;
  pure.eta = pure.phi_per_m = 0.0;
  const FastsimResult rp = Fastsim(pure);
  pure.xi = -pure.xi;
  EXPECT_EQ(Fastsim(pure).fx_n, -rp.fx_n);
  EXPECT_EQ(rp.fy_n, 0.0);
}

// Continuous simplified theory, pure ξ (derived here, not taken from a source): in a strip of
// half-length l the traction is k (l − x) (k = ξ/L1) from the leading edge until it meets
// the bound q (l² − x²) (q = μ p_m/a², p_m = 2N/(πab)) at l + x = ε = k a²/(μ p_m); behind
// that point it slides at the bound. The strip force is q (4/3) l³ [1 − (1 − ε/(2l))³]
// (ε < 2l), and summing over y = b sin θ with s = ε/(2a):
//   |Fx|/(μN) = 1 − (8/(3π)) ∫_{−θ*}^{θ*} (cos θ − s)³ cos θ dθ,  cos θ* = s.
double StripTheoryForceRatio(double s) {
  const double theta_star = std::acos(s);
  const int m = 20000;  // Simpson, smooth integrand: error ~ 1e-16
  const double h = 2.0 * theta_star / m;
  auto f = [s](double th) { return std::pow(std::cos(th) - s, 3) * std::cos(th); };
  double sum = f(-theta_star) + f(theta_star);
  for (int i = 1; i < m; ++i) sum += (i % 2 ? 4.0 : 2.0) * f(-theta_star + i * h);
  return 1.0 - 8.0 / (3.0 * kPi) * sum * h / 3.0;
}

TEST(FastsimTest, StripTheoryClosedFormHasTheRightLimits) {
  EXPECT_NEAR(StripTheoryForceRatio(1.0), 1.0, 1e-15);      // full slip
  // Linear: 2 q l² ε per strip, ∫ over y gives (8/3) q ε a² b = (32 s/(3π)) μN; the
  // O(s²) term bounds the difference at s = 1e-4 by about 1e-4 relative.
  const double s = 1e-4;
  EXPECT_NEAR(StripTheoryForceRatio(s) / s, 32.0 / (3.0 * kPi), 1e-3);
}

// The grid error is second order: the traction at each midpoint equals the continuous one
// up to the O(1/n²) pressure normalisation, and the midpoint sums of a piecewise-smooth
// traction (kink at the slip onset) are O(1/n²). Asserted: |error| ≤ 1/n² (measured
// n²·|error| = 0.46 … 0.55 at s = 0.2, ≤ 0.1 at s = 0.5, 0.8; at s = 0.8 the error changes
// sign between n = 40 and 80, so it is not monotone). The constant 1 is a round bound above
// the measurement, not derived.
TEST(FastsimTest, PartialSlipConvergesToStripTheory) {
  for (double s : {0.2, 0.5, 0.8}) {
    for (int n : {20, 40, 80, 160, 320}) {
      FastsimInput in = Circle(n);
      const FastsimResult probe = Fastsim(in);
      const double p_m = 2.0 * in.normal_force_n / (kPi * Ab(in));
      in.xi = 2.0 * s * probe.l1_m_per_pa * in.friction_coefficient * p_m / in.a_m;
      const FastsimResult r = Fastsim(in);
      const double ratio = -r.fx_n / (in.friction_coefficient * in.normal_force_n);
      const double error = std::abs(ratio / StripTheoryForceRatio(s) - 1.0);
      EXPECT_LE(error, 1.0 / (n * n)) << "s = " << s << ", n = " << n;
    }
  }
}

// ---- Jacobian (Fastsim(input, &jacobian)) -------------------------------------------------

double& VariableOf(FastsimInput& in, int k) {
  switch (k) {
    case kFastsimXi: return in.xi;
    case kFastsimEta: return in.eta;
    case kFastsimPhi: return in.phi_per_m;
    case kFastsimNormal: return in.normal_force_n;
    case kFastsimA: return in.a_m;
    default: return in.b_m;
  }
}

// Central differences of Fastsim itself, step h_k = 1e-6 of the variable's scale (the
// creepage scale S = max(|ξ|, |η|, |φ| max(a, b)) for ξ, η, φ; N, a, b themselves): the
// truncation error is O(h²) ~ 1e-12 relative and the round-off ~ 1e-16/1e-6.
FastsimJacobian CentralDifferences(const FastsimInput& in) {
  const double lmax = std::max(in.a_m, in.b_m);
  const double s = std::max({std::abs(in.xi), std::abs(in.eta), std::abs(in.phi_per_m) * lmax});
  const double h[kNumFastsimVariables] = {1e-6 * s, 1e-6 * s, 1e-6 * s / lmax,
                                          1e-6 * in.normal_force_n, 1e-6 * in.a_m,
                                          1e-6 * in.b_m};
  FastsimJacobian j;
  for (int k = 0; k < kNumFastsimVariables; ++k) {
    FastsimInput plus = in, minus = in;
    VariableOf(plus, k) += h[k];
    VariableOf(minus, k) -= h[k];
    const FastsimResult rp = Fastsim(plus), rm = Fastsim(minus);
    const double step = VariableOf(plus, k) - VariableOf(minus, k);  // as represented
    j.d[0][k] = (rp.fx_n - rm.fx_n) / step;
    j.d[1][k] = (rp.fy_n - rm.fy_n) / step;
    j.d[2][k] = (rp.mz_nm - rm.mz_nm) / step;
  }
  return j;
}

// Worst |J_ik − FD_ik| / scale_k over the 18 entries, scale_k = max(|FD_xk|, |FD_yk|,
// |FD_zk|/max(a, b)) (the Mz row compared in N·m / max(a, b)).
double WorstRelativeDifference(const FastsimInput& in, const FastsimJacobian& j,
                               const FastsimJacobian& fd, std::string* where) {
  const double lmax = std::max(in.a_m, in.b_m);
  double worst = 0.0;
  for (int k = 0; k < kNumFastsimVariables; ++k) {
    const double scale = std::max({std::abs(fd.d[0][k]), std::abs(fd.d[1][k]),
                                   std::abs(fd.d[2][k]) / lmax});
    for (int i = 0; i < 3; ++i) {
      const double d = std::abs(j.d[i][k] - fd.d[i][k]) / (scale * (i == 2 ? lmax : 1.0));
      if (!(d <= worst)) {
        worst = d;
        *where = "row " + std::to_string(i) + ", column " + std::to_string(k) + ": " +
                 std::to_string(j.d[i][k]) + " vs " + std::to_string(fd.d[i][k]);
      }
    }
  }
  return worst;
}

FastsimInput Ellipse(double a, double b, double xi, double eta, double phi, int nx, int ny) {
  FastsimInput in;
  in.a_m = a;
  in.b_m = b;
  in.normal_force_n = 80e3;
  in.friction_coefficient = 0.3;
  in.shear_modulus_pa = 80e9;
  in.poisson_ratio = 0.28;  // between the ν nodes
  in.xi = xi;
  in.eta = eta;
  in.phi_per_m = phi;
  in.nx = nx;
  in.ny = ny;
  return in;
}

// a/b from 0.31 to 2.9, none at a node of Kalker's table (where ∂C/∂(a/b) is one-sided).
// The adhesion fraction and |F|/(μN) of each state are asserted so that the states stay
// what they are meant to be. An element switching between adhesion and sliding within ±h
// would show as an error of up to half the change of its contribution's slope (of the order
// of 1/(nx ny) of the column scale); none does at these states. Measured worst differences (the
// test prints them): 2.5e-8 (near full sliding, ∂Fx/∂a), ≤ 4e-9 at the other states.
constexpr double kJacobianFdTol = 1e-6;

TEST(FastsimJacobianTest, AgreesWithCentralDifferencesOfFastsim) {
  struct State {
    const char* name;
    FastsimInput in;
    double adhesion_min, adhesion_max, force_ratio_min, force_ratio_max;
  };
  const std::vector<State> states = {
      {"adhesion", Ellipse(5e-3, 6.5e-3, 2e-6, -1e-6, 1e-3, 20, 20), 1.0, 1.0, 0.0, 0.01},
      {"partial slip", Ellipse(4e-3, 9e-3, 8e-4, 6e-4, 0.6, 20, 20), 0.2, 0.8, 0.4, 0.6},
      {"partial slip odd grid", Ellipse(4e-3, 9e-3, 8e-4, 6e-4, 0.6, 17, 23), 0.2, 0.8, 0.4,
       0.6},
      {"near full sliding", Ellipse(7e-3, 4.4e-3, 8e-3, 4e-3, 0.2, 20, 20), 0.0, 0.05, 0.99,
       1.0},
      {"spin dominated", Ellipse(6.1e-3, 2.1e-3, 1e-4, -1e-4, 3.0, 20, 20), 0.05, 0.5, 0.3,
       0.9},
      {"slender a/b = 0.31", Ellipse(2.2e-3, 7.1e-3, -6e-4, 2e-4, -0.4, 20, 20), 0.5, 0.95,
       0.05, 0.5},
      {"nearly round", Ellipse(6e-3, 6.3e-3, 3e-4, -2e-4, 0.1, 20, 20), 0.5, 0.99, 0.05, 0.5},
  };
  for (const State& st : states) {
    FastsimJacobian j;
    const FastsimResult r = Fastsim(st.in, &j);
    const double ratio = std::hypot(r.fx_n, r.fy_n) /
                         (st.in.friction_coefficient * st.in.normal_force_n);
    EXPECT_GE(r.adhesion_fraction, st.adhesion_min) << st.name;
    EXPECT_LE(r.adhesion_fraction, st.adhesion_max) << st.name;
    EXPECT_GE(ratio, st.force_ratio_min) << st.name;
    EXPECT_LE(ratio, st.force_ratio_max) << st.name;
    std::string where;
    const double worst = WorstRelativeDifference(st.in, j, CentralDifferences(st.in), &where);
    EXPECT_LE(worst, kJacobianFdTol) << st.name << ": " << where;
    std::printf("[ %s ] worst relative difference %.2e (%s)\n", st.name, worst, where.c_str());
  }
}

// Fastsim before the Jacobian was added, at Ellipse(5e-3, 4e-3, 1.5e-3, −0.8e-3, 0.7, 20, 23)
// with N = 90 kN, ν = 0.27 (printed with %.17g).
constexpr double kPreviousFx = -7984.0743267659736;
constexpr double kPreviousFy = -4151.3460581662694;
constexpr double kPreviousMz = -18.837623639586749;

// The forces do not depend on whether the Jacobian is requested (bit for bit), at the
// states of the tests above; and a null Jacobian is the plain call.
TEST(FastsimJacobianTest, SameForcesWithAndWithoutJacobian) {
  std::vector<FastsimInput> inputs;
  for (int n : {1, 5, 20, 60}) {
    FastsimInput in = Circle(n);
    in.xi = 1e-6;
    inputs.push_back(in);
    in.xi = 0.1;
    in.eta = 0.05;
    inputs.push_back(in);
    in.xi = 2e-3;
    in.eta = 1e-3;
    in.phi_per_m = 0.5;
    inputs.push_back(in);
    in.b_m = 4e-3;
    in.xi = 1.5e-3;
    in.eta = -0.8e-3;
    in.phi_per_m = 0.7;
    inputs.push_back(in);
  }
  inputs.push_back(Circle(10));  // no creepage
  for (const FastsimInput& in : inputs) {
    FastsimJacobian j;
    const FastsimResult plain = Fastsim(in);
    const FastsimResult null_jacobian = Fastsim(in, nullptr);
    const FastsimResult with = Fastsim(in, &j);
    for (const FastsimResult* r : {&null_jacobian, &with}) {
      EXPECT_EQ(r->fx_n, plain.fx_n);
      EXPECT_EQ(r->fy_n, plain.fy_n);
      EXPECT_EQ(r->mz_nm, plain.mz_nm);
      EXPECT_EQ(r->adhesion_fraction, plain.adhesion_fraction);
      EXPECT_EQ(r->l1_m_per_pa, plain.l1_m_per_pa);
      EXPECT_EQ(r->l2_m_per_pa, plain.l2_m_per_pa);
      EXPECT_EQ(r->l3_m_per_pa, plain.l3_m_per_pa);
    }
  }
  // The values of the implementation before the Jacobian was added (a regression check, to
  // round-off so that it does not depend on the compiler's floating-point contraction).
  FastsimInput in = Ellipse(5e-3, 4e-3, 1.5e-3, -0.8e-3, 0.7, 20, 23);
  in.normal_force_n = 90e3;
  in.poisson_ratio = 0.27;
  FastsimJacobian j;
  const FastsimResult r = Fastsim(in, &j);
  EXPECT_TRUE(CompareRelative(r.fx_n, kPreviousFx, 1e-14));
  EXPECT_TRUE(CompareRelative(r.fy_n, kPreviousFy, 1e-14));
  EXPECT_TRUE(CompareRelative(r.mz_nm, kPreviousMz, 1e-14));
}

// Linear limit (full adhesion): F is linear in the creepages, so the derivatives are the
// creep coefficients of the grid: ∂Fx/∂ξ = −G a b C11 (1 + 1/(2ny²)) and ∂Fy/∂η =
// −G a b C22 (1 + 1/(2ny²)) exactly (file comment of fastsim.h), ∂Fy/∂φ → −G (ab)^{3/2} C23
// as O(1/n²) (asserted: |∂Fy/∂φ / (−f23) − 1| ≤ 1/n²; measured n²·(ratio − 1) = 0.60 at
// n = 20, 0.55 at n = 80).
// Also at zero creepage (the linear columns, F = 0).
TEST(FastsimJacobianTest, LinearLimitGivesKalkersCoefficients) {
  for (int n : {20, 40, 80}) {
    FastsimInput in = Circle(n);
    const double g = in.shear_modulus_pa, ab = Ab(in);
    const double grid = 1.0 + 0.5 / (n * n);
    for (double creepage : {0.0, 1e-7}) {
      in.xi = creepage;
      in.eta = -0.5 * creepage;
      in.phi_per_m = 0.3 * creepage / in.a_m;
      FastsimJacobian j;
      const FastsimResult r = Fastsim(in, &j);
      ASSERT_EQ(r.adhesion_fraction, 1.0);
      const KalkerCoefficients& c = r.coefficients;
      EXPECT_TRUE(CompareRelative(j.d[0][kFastsimXi], -g * ab * c.c11 * grid, kSumTol)) << n;
      EXPECT_TRUE(CompareRelative(j.d[1][kFastsimEta], -g * ab * c.c22 * grid, kSumTol)) << n;
      const double f23 = g * std::pow(ab, 1.5) * c.c23;
      EXPECT_LE(std::abs(j.d[1][kFastsimPhi] / -f23 - 1.0), 1.0 / (n * n)) << n;
      // By symmetry ξ does not couple to Fy, Mz and η, φ not to Fx.
      EXPECT_LE(std::abs(j.d[0][kFastsimEta]), kSumTol * std::abs(j.d[1][kFastsimEta]));
      EXPECT_LE(std::abs(j.d[1][kFastsimXi]), kSumTol * std::abs(j.d[0][kFastsimXi]));
      // Linearity: F = J (ξ, η, φ).
      const double fy = j.d[1][kFastsimEta] * in.eta + j.d[1][kFastsimPhi] * in.phi_per_m;
      EXPECT_NEAR(r.fy_n, fy, kSumTol * std::abs(j.d[1][kFastsimEta]) * creepage);
      // N does not enter in adhesion; a, b do (through f11 ∝ a b C11(a/b)).
      EXPECT_EQ(j.d[0][kFastsimNormal], 0.0);
      if (creepage == 0.0) {
        EXPECT_EQ(r.fx_n, 0.0);
        EXPECT_EQ(j.d[0][kFastsimA], 0.0);
      }
    }
  }
  // Unloaded at zero creepage: F ≡ 0 near there, the Jacobian is 0.
  FastsimInput in = Circle(10);
  in.normal_force_n = 0.0;
  FastsimJacobian j;
  Fastsim(in, &j);
  for (const auto& row : j.d) {
    for (double v : row) EXPECT_EQ(v, 0.0);
  }
}

// Full sliding without spin: every element slides in the direction u = (ξ/L1, η/L2), so
// F = −μN u/|u|: ∂|F|/∂N = μ, and the creepage derivatives are tangent to the circle,
// ∂F/∂ξ = −μN (I − ûûᵀ) e_x/(L1 |u|), ∂F/∂η = −μN (I − ûûᵀ) e_y/(L2 |u|).
TEST(FastsimJacobianTest, FullSlidingDerivativesAreOnTheFrictionCircle) {
  for (int n : {5, 20, 40}) {
    FastsimInput in = Ellipse(5e-3, 7.3e-3, 0.1, -0.04, 0.0, n, n);
    FastsimJacobian j;
    const FastsimResult r = Fastsim(in, &j);
    ASSERT_EQ(r.adhesion_fraction, 0.0);
    const double mu = in.friction_coefficient, mu_n = mu * in.normal_force_n;
    const double f = std::hypot(r.fx_n, r.fy_n);
    EXPECT_TRUE(CompareRelative(f, mu_n, kSumTol));
    const double df_dn = (r.fx_n * j.d[0][kFastsimNormal] + r.fy_n * j.d[1][kFastsimNormal]) / f;
    EXPECT_TRUE(CompareRelative(df_dn, mu, kSumTol)) << n;
    const double ux = in.xi / r.l1_m_per_pa, uy = in.eta / r.l2_m_per_pa;
    const double u = std::hypot(ux, uy), hx = ux / u, hy = uy / u;
    // (I − ûûᵀ) e_x = (hy², −hx hy), (I − ûûᵀ) e_y = (−hx hy, hx²).
    const double kx = -mu_n / (r.l1_m_per_pa * u), ky = -mu_n / (r.l2_m_per_pa * u);
    const double scale = std::abs(kx);
    EXPECT_NEAR(j.d[0][kFastsimXi], kx * hy * hy, kSumTol * scale) << n;
    EXPECT_NEAR(j.d[1][kFastsimXi], -kx * hx * hy, kSumTol * scale) << n;
    EXPECT_NEAR(j.d[0][kFastsimEta], -ky * hx * hy, kSumTol * scale) << n;
    EXPECT_NEAR(j.d[1][kFastsimEta], ky * hx * hx, kSumTol * scale) << n;
    // Radial components vanish: F · ∂F/∂ξ = F · ∂F/∂η = 0.
    for (int k : {kFastsimXi, kFastsimEta, kFastsimPhi}) {
      const double radial = (r.fx_n * j.d[0][k] + r.fy_n * j.d[1][k]) / f;
      const double size = std::hypot(j.d[0][k], j.d[1][k]);
      EXPECT_LE(std::abs(radial), kSumTol * size) << n << " " << k;
    }
  }
}

void ExpectInvalid(const FastsimInput& in, const std::string& field) {
  try {
    Fastsim(in);
    ADD_FAILURE() << "no exception for " << field;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
  }
}

TEST(FastsimTest, InvalidInputsThrowNamingTheField) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  FastsimInput in = Circle(10);
  in.xi = 1e-3;
  // Each edit makes one field invalid; the message must name it.
  const std::vector<std::pair<std::string, std::function<void(FastsimInput&)>>> edits = {
      {"a_m", [](FastsimInput& b) { b.a_m = -1e-3; }},
      {"b_m", [](FastsimInput& b) { b.b_m = 0.0; }},
      {"a_m", [&](FastsimInput& b) { b.a_m = nan; }},
      {"normal_force_n", [&](FastsimInput& b) { b.normal_force_n = nan; }},
      {"normal_force_n", [](FastsimInput& b) { b.normal_force_n = -1.0; }},
      {"friction_coefficient", [&](FastsimInput& b) { b.friction_coefficient = inf; }},
      {"shear_modulus_pa", [](FastsimInput& b) { b.shear_modulus_pa = 0.0; }},
      {"poisson_ratio", [](FastsimInput& b) { b.poisson_ratio = 0.6; }},
      {"xi", [&](FastsimInput& b) { b.xi = nan; }},
      {"eta", [&](FastsimInput& b) { b.eta = -inf; }},
      {"phi_per_m", [&](FastsimInput& b) { b.phi_per_m = nan; }},
      {"nx", [](FastsimInput& b) { b.nx = 0; }},
      {"ny", [](FastsimInput& b) { b.ny = -5; }},
      {"nx", [](FastsimInput& b) { b.nx = std::numeric_limits<int>::max(); }},
      {"ny", [](FastsimInput& b) { b.ny = kFastsimMaxGrid + 1; }},
      {"a_m/b_m", [](FastsimInput& b) { b.a_m = 1e300, b.b_m = 1e-300; }},
      {"phi_per_m", [](FastsimInput& b) { b.a_m = b.b_m = 10.0, b.phi_per_m = 1e308; }},
  };
  for (const auto& [field, edit] : edits) {
    FastsimInput bad = in;
    edit(bad);
    ExpectInvalid(bad, field);
  }
}

TEST(FastsimTest, DegenerateButValidInputs) {
  FastsimInput in = Circle(1);
  in.xi = 1e-3;
  EXPECT_LT(Fastsim(in).fx_n, 0.0);  // 1 × 1 grid works
  in = Circle(10);
  const FastsimResult zero = Fastsim(in);  // no creepage
  EXPECT_EQ(zero.fx_n, 0.0);
  EXPECT_EQ(zero.adhesion_fraction, 1.0);
  in.xi = 1e-3;
  in.normal_force_n = 0.0;  // unloaded: no traction
  EXPECT_EQ(Fastsim(in).fx_n, 0.0);
}

}  // namespace
}  // namespace railfreq::contact
