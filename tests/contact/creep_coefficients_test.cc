#include "railfreq/contact/creep_coefficients.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "railfreq/contact/hertz.h"
#include "railfreq/contact/kalker.h"
#include "support/compare_matrices.h"

namespace railfreq::contact {
namespace {

using testing::CompareRelative;
using testing::kRoundoffTol;

// E chosen for G = 80 GPa at the tabulated ν = 0.25: E = 2 G (1 + ν) = 200 GPa.
constexpr ElasticMaterial kNodeMaterial{200e9, 0.25};

TEST(CreepCoefficientsTest, HandComputedAtATableNode) {
  // a = 6 mm, b = 12 mm: a/b = 0.5, ν = 0.25, table E.3 row a/b = 0.5:
  // C11 = 3.62, C22 = 3.01, C23 = 0.929, C33 = 1.93.
  KalkerCreepOptions o;
  o.wheel = o.rail = kNodeMaterial;
  const CreepCoefficients f = KalkerCreepCoefficients(6e-3, 12e-3, o);
  const double g = 80e9, ab = 72e-6;
  EXPECT_TRUE(CompareRelative(f.f11_n, g * ab * 3.62, kRoundoffTol));  // 20.85 MN
  EXPECT_TRUE(CompareRelative(f.f22_n, g * ab * 3.01, kRoundoffTol));
  EXPECT_TRUE(CompareRelative(f.f23_nm, g * std::pow(ab, 1.5) * 0.929, kRoundoffTol));
  EXPECT_TRUE(CompareRelative(f.f33_nm2, g * ab * ab * 1.93, kRoundoffTol));
  EXPECT_TRUE(CompareRelative(f.f11_n, 20.8512e6, 1e-5));
  EXPECT_FALSE(f.clamped);
}

TEST(CreepCoefficientsTest, KalkerFactorScalesAllFour) {
  KalkerCreepOptions full, half;
  half.kalker_factor = 0.5;
  const CreepCoefficients f1 = KalkerCreepCoefficients(7e-3, 5e-3, full);
  const CreepCoefficients f2 = KalkerCreepCoefficients(7e-3, 5e-3, half);
  EXPECT_TRUE(CompareRelative(f2.f11_n, 0.5 * f1.f11_n, kRoundoffTol));
  EXPECT_TRUE(CompareRelative(f2.f22_n, 0.5 * f1.f22_n, kRoundoffTol));
  EXPECT_TRUE(CompareRelative(f2.f23_nm, 0.5 * f1.f23_nm, kRoundoffTol));
  EXPECT_TRUE(CompareRelative(f2.f33_nm2, 0.5 * f1.f33_nm2, kRoundoffTol));
}

// Why not the ADAMS/Rail values quoted in a Marmara University thesis (κ = 0.5: f33 =
// 10.23e6 N longitudinal, f11 = 9.430e6 N lateral, f12 = 23730 N·m, f22 = 66.11 N·m²)? It
// gives no contact geometry, and its four numbers fit no single ellipse of Kalker's table with
// steel (G = 80.8 GPa, ν = 0.3) and κ = 0.5: C11/C22 = 10.23/9.430 needs a/b = 1.57; then
// √(ab) = 7.2 mm from the lateral value but 5.2 mm from f12/f11, and the spin value would be
// 50.8, not 66.11 N·m².
// A published exact-theory result with its full input is used instead.
TEST(CreepCoefficientsTest, HertzToKalkerChainMatchesContactPublishedForce) {
  // eve70a/CONTACT examples/tractcurv.inp / .ref_out, case 1: curvatures A1 = 0.8e-3 /mm,
  // B1 = 0.2814e-3 /mm, FN = 106700 N, G = 82000 N/mm², ν = 0.28, pure longitudinal
  // creepage ξ = 1e-5 (linear regime: 2 of 1384 elements slip): FX = −247.0 N by Kalker's
  // exact theory. Hertz (a = 6.304, b = 12.61 mm) → table → f11 must give FX = −f11 ξ within
  // the 1.5 % discretisation error of that run (allow 2 %).
  const ElasticMaterial m{2.0 * 82000e6 * 1.28, 0.28};
  const HertzContact h = SolveHertz({0.8000, 0.2814}, 106700.0, m, m);
  KalkerCreepOptions o;
  o.wheel = o.rail = m;
  const CreepCoefficients f = KalkerCreepCoefficients(h, o);
  const CreepForces forces = LinearCreepForces(f, 1e-5, 0.0, 0.0);
  EXPECT_TRUE(CompareRelative(forces.fx_n, -247.0, 0.02));
  EXPECT_EQ(forces.fy_n, 0.0);
  EXPECT_EQ(forces.mz_nm, 0.0);
}

TEST(CreepCoefficientsTest, CouplingIsAntisymmetricAndDissipative) {
  const CreepCoefficients f = CreepCoefficients::Given(9e6, 8e6, 2.5e4, 60.0);
  const double xi = 3e-4, eta = -2e-4, phi = 0.02;
  const CreepForces c = LinearCreepForces(f, xi, eta, phi);
  EXPECT_DOUBLE_EQ(c.fx_n, -9e6 * xi);
  EXPECT_DOUBLE_EQ(c.fy_n, -8e6 * eta - 2.5e4 * phi);
  EXPECT_DOUBLE_EQ(c.mz_nm, 2.5e4 * eta - 60.0 * phi);
  // Power of the creep forces: the f23 terms cancel.
  const double power = xi * c.fx_n + eta * c.fy_n + phi * c.mz_nm;
  EXPECT_TRUE(CompareRelative(power, -(9e6 * xi * xi + 8e6 * eta * eta + 60.0 * phi * phi),
                              kRoundoffTol));
  EXPECT_LT(power, 0.0);
}

TEST(CreepCoefficientsTest, TwoMaterialsCombineAsInContact) {
  // G = 2/(1/G1 + 1/G2), ν = G (ν1/G1 + ν2/G2)/2 (CONTACT m_hierarch_data.f90). With
  // G1 = 60, G2 = 120 GPa (G = 80 GPa) and ν1 = 0.1875, ν2 = 0.375:
  // ν = 80 (0.1875/60 + 0.375/120)/2 = 0.25, so the hand values of the node test apply.
  KalkerCreepOptions mixed;
  mixed.wheel = {2.0 * 60e9 * 1.1875, 0.1875};
  mixed.rail = {2.0 * 120e9 * 1.375, 0.375};
  const CreepCoefficients f = KalkerCreepCoefficients(6e-3, 12e-3, mixed);
  EXPECT_TRUE(CompareRelative(f.f11_n, 80e9 * 72e-6 * 3.62, 1e-12));
  EXPECT_TRUE(CompareRelative(f.f33_nm2, 80e9 * 72e-6 * 72e-6 * 1.93, 1e-12));
}

TEST(CreepCoefficientsTest, GivenDirectlyAndInPounds) {
  // TSC LATERAL gives f_T (longitudinal) and f_L (lateral) in lb: 1 lbf = 4.4482216152605 N.
  const CreepCoefficients f = CreepCoefficients::FromPoundsForce(1.0e6, 1.2e6);
  EXPECT_TRUE(CompareRelative(f.f11_n, 4.4482216152605e6, kRoundoffTol));
  EXPECT_TRUE(CompareRelative(f.f22_n, 5.3378659383126e6, kRoundoffTol));
  EXPECT_EQ(f.f23_nm, 0.0);
  EXPECT_EQ(f.f33_nm2, 0.0);
  std::string why;
  EXPECT_TRUE(f.IsValid(&why)) << why;
  CreepCoefficients bad = f;
  bad.f22_n = -1.0;
  EXPECT_FALSE(bad.IsValid(&why));
  EXPECT_NE(why.find("f22"), std::string::npos);
  EXPECT_THROW(CreepCoefficients::Given(1.0, -2.0), std::invalid_argument);
  EXPECT_THROW(CreepCoefficients::Given(1.0, 2.0, std::nan("")), std::invalid_argument);
}

TEST(CreepCoefficientsTest, ClampedFlagPropagates) {
  EXPECT_TRUE(KalkerCreepCoefficients(20e-3, 1e-3).clamped);
  EXPECT_FALSE(KalkerCreepCoefficients(7e-3, 5e-3).clamped);
}

TEST(CreepCoefficientsTest, RejectsInvalidInput) {
  EXPECT_THROW(KalkerCreepCoefficients(0.0, 5e-3), std::invalid_argument);
  EXPECT_THROW(KalkerCreepCoefficients(7e-3, -5e-3), std::invalid_argument);
  KalkerCreepOptions o;
  o.kalker_factor = 0.0;
  std::string why;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_THROW(KalkerCreepCoefficients(7e-3, 5e-3, o), std::invalid_argument);
  o.kalker_factor = 1.0;
  o.rail.poisson_ratio = 0.55;  // outside Kalker's table
  EXPECT_THROW(KalkerCreepCoefficients(7e-3, 5e-3, o), std::invalid_argument);
}

}  // namespace
}  // namespace railfreq::contact
