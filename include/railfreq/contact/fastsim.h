#pragma once
/// Kalker's FASTSIM: creep forces of an elliptical contact by the simplified theory of rolling
/// contact (Kalker, "A fast algorithm for the simplified theory of rolling contact", Vehicle
/// System Dynamics 11, 1982; Kalker, "Three-dimensional elastic bodies in rolling contact",
/// Kluwer 1990; the chapter on the simplified theory, not checked here). Steady rolling, Hertzian ellipse |x| ≤ a, |y| ≤ b, x the rolling
/// direction (material enters at the leading edge x = +a(y), a(y) = a √(1 − y²/b²)).
///
/// Simplified theory. The surface displacement is u = L p (p the tangential traction on the
/// wheel, body 1), with one flexibility per creepage term, chosen so that at vanishing
/// creepage the forces are those of Kalker's exact linear theory (creep_coefficients.h):
///   L1 = 8a / (3 G C11),   L2 = 8a / (3 G C22),   L3 = π a √(a/b) / (4 G C23),
/// C_ij from KalkerLinearCoefficients(a/b, ν) (kalker.h). Same formulas in eve70a/CONTACT,
/// src/m_hertz.f90, subroutine simpflex (flx(1..3)); re-derived here: in adhesion
///   p_x = (ξ/L1 − φ y/L3)(x − a(y)),   p_y = (η/L2)(x − a(y)) + φ (x² − a(y)²)/(2 L3),
/// and ∫∫(x − a(y)) = −8a²b/3, ½∫∫(x² − a(y)²) = −π a³ b/4 give Fx = −G a b C11 ξ,
/// Fy = −G a b C22 η − G (ab)^{3/2} C23 φ. CONTACT additionally blends L1, L2, L3 towards one
/// combined flexibility at large creepage (Vollebregt's modification); this function keeps
/// Kalker's three fixed flexibilities.
///
/// Linear limit of Mz. With three flexibilities the moment is not Kalker's exact one:
///   Mz → (π a³ b / (4 L2)) η − (8 a² b³ / (15 L3)) φ,
/// i.e. (3π/32) √(a/b) C22/C23 times f23 for the η term (0.73 at a = b, ν = 0.25) and
/// (32/(15π)) (b/a)^{3/2} C23/C33 times f33 for the φ term. Fx and Fy are exact in the limit.
///
/// Traction bound |p| ≤ μ p_z with FASTSIM's parabolic pressure
///   p_z = p_s (1 − x²/a² − y²/b²),
/// continuous normalisation p_s = 2N/(π a b); here p_s is instead chosen so that the grid sum
/// Σ p_z ΔA is exactly N (it differs from 2N/(πab) by O(1/n²)), so that full sliding gives
/// |F| = μN exactly on every grid (a choice of railfreq; Kalker 1982 is not at hand to say
/// which his code uses).
///
/// Discretisation: ny strips of equal width 2b/ny, strip j at its mid-line y_j; each strip
/// −a(y_j) ≤ x ≤ a(y_j) split into nx elements of equal length, tractions held at the element
/// midpoints x_k. Marching from the leading edge (p = 0 there) to x_k, the adhesion increment
/// is the exact integral of the rigid-slip gradient over the step (the spin term φx is
/// evaluated at the mid-step), so in adhesion p(x_k) is exact; then, if |p| > μ p_z(x_k, y_j),
/// p is scaled onto the bound (Kalker's rule: the direction of the tentative traction is
/// kept). F = Σ p ΔA, Mz = Σ (x p_y − y p_x) ΔA. Forces converge as O(1/n²); e.g. for pure
/// ξ in full adhesion Fx/(−f11 ξ) = 1 + 1/(2 ny²) exactly.
///
/// Signs and units as creep_force_law.h / creep_coefficients.h (Kalker's convention): (Fx,
/// Fy, Mz) on the wheel from the rail in the contact frame, N and N·m; small creepage gives
/// Fx = −f11 ξ, Fy = −f22 η − f23 φ; F(−ξ, −η, −φ) = −F(ξ, η, φ).
#include "railfreq/contact/kalker.h"

namespace railfreq::contact {

/// Largest nx and ny accepted (10⁶ elements at most; no storage is allocated per element).
inline constexpr int kFastsimMaxGrid = 1000;

struct FastsimInput {
  double a_m = 0.0;                     ///< semi-axis along the rolling direction, m, > 0
  double b_m = 0.0;                     ///< lateral semi-axis, m, > 0
  double normal_force_n = 0.0;          ///< N ≥ 0
  double friction_coefficient = 0.3;    ///< μ ≥ 0
  double shear_modulus_pa = 80.77e9;    ///< combined G, Pa, > 0 (creep_coefficients.h)
  double poisson_ratio = 0.3;           ///< combined ν in Kalker's [0, 0.5]
  double xi = 0.0;                      ///< longitudinal creepage ξ
  double eta = 0.0;                     ///< lateral creepage η
  double phi_per_m = 0.0;               ///< spin creepage φ, 1/m
  int nx = 40;                          ///< elements per strip, 1 … kFastsimMaxGrid
  int ny = 40;                          ///< strips, 1 … kFastsimMaxGrid
};

struct FastsimResult {
  double fx_n = 0.0;
  double fy_n = 0.0;
  double mz_nm = 0.0;
  /// Area fraction of the elements in adhesion (|p| below the bound), in [0, 1].
  double adhesion_fraction = 1.0;
  double l1_m_per_pa = 0.0;  ///< flexibilities L1, L2, L3, m/Pa
  double l2_m_per_pa = 0.0;
  double l3_m_per_pa = 0.0;
  KalkerCoefficients coefficients;  ///< C11 … C33 used (clamped flag as in kalker.h)
};

/// FASTSIM (see the file comment); the same as Fastsim(input, nullptr).
/// @throws std::invalid_argument naming the field if a value is not finite or out of range,
///         a grid size is outside 1 … kFastsimMaxGrid, a/b is not finite, or φ·max(a, b)
///         overflows.
FastsimResult Fastsim(const FastsimInput& input);

/// The inputs FastsimJacobian differentiates with respect to: ξ, η, φ (1/m), N (N), a, b (m).
enum FastsimVariable : int {
  kFastsimXi,
  kFastsimEta,
  kFastsimPhi,
  kFastsimNormal,
  kFastsimA,
  kFastsimB,
  kNumFastsimVariables
};

/// ∂(Fx, Fy, Mz)/∂(ξ, η, φ, N, a, b): rows fx, fy, mz; columns in the order of
/// FastsimVariable; units N (or N·m for mz) per unit of the variable.
struct FastsimJacobian {
  double d[3][kNumFastsimVariables] = {};
};

/// FASTSIM and, if `jacobian` is not null, the exact derivatives of its result on the same
/// grid, by forward-mode differentiation (a dual number with six derivatives) through the
/// one marching loop; the forces are the same bit for bit with and without the Jacobian.
/// The derivatives pass through
///   - C_ij(a/b): ∂C/∂(a/b) of the interpolant of KalkerLinearCoefficients (exact: linear
///     in g between table rows; kalker.h), ∂(a/b)/∂a = 1/b, ∂(a/b)/∂b = −a/b²;
///   - L1 = 8a/(3 G C11), L2 = 8a/(3 G C22), L3 = π a √(a/b)/(4 G C23) on a, b;
///   - the strips: y_j = t_j b, a(y_j) = a √(1 − t_j²), x_k = s_k a(y_j), ΔA = Δx Δy with
///     Δx = 2a(y_j)/nx, Δy = 2b/ny (t_j, s_k fixed grid fractions);
///   - p_s = N / Σ(1 − x²/a² − y²/b²)ΔA, the sum being a b times a grid constant, so
///     ∂p_s/∂N = p_s/N, ∂p_s/∂a = −p_s/a, ∂p_s/∂b = −p_s/b; bound g = μ p_s (1 − s_k²)(1 − t_j²);
///   - adhesion: p(x_k) = p(x_{k−1}) − (x_{k−1} − x_k) (rigid-slip gradient), linear in the
///     creepages, 1/L and the geometry;
///   - sliding, |p| > g: p ← g p/|p|, ∂(g p/|p|) = (g/|p|)(I − p̂ p̂ᵀ) ∂p + p̂ ∂g
///     (p̂ = p/|p|, the traction of the previous elements entering through ∂p);
///   - F = Σ p ΔA, Mz = Σ (x p_y − y p_x) ΔA.
/// The internal creepage scale S (ScaledProblem in fastsim.cc) leaves the forces unchanged
/// and carries no derivative. FASTSIM's result is piecewise smooth: where a change of a
/// variable moves an element between adhesion and sliding (|p| = g at that element), the
/// result is continuous with a kink, and the derivative returned is that of the side the
/// element is on (sliding only if |p| > g strictly), i.e. one-sided. Likewise at the nodes
/// of Kalker's table in a/b (a/b = 1 included; kalker.h says which side) and where a/b is
/// clamped (derivative 0 in a/b beyond the table). At zero creepage the creepage columns are
/// the linear ones (all elements in adhesion) and the N, a, b columns are 0; with μN = 0 the
/// whole Jacobian is 0 at zero creepage.
/// @throws std::invalid_argument as Fastsim(input).
FastsimResult Fastsim(const FastsimInput& input, FastsimJacobian* jacobian);

}  // namespace railfreq::contact
