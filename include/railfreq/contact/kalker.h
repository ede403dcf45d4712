#pragma once
/// Kalker's linear creepage coefficients C11, C22, C23, C33 of an elliptical Hertzian
/// contact (Kalker, "On the rolling contact of two elastic bodies in the presence of dry
/// friction", thesis, Delft 1967; table E.3 of Kalker, "Three-dimensional elastic bodies in
/// rolling contact", Kluwer 1990). With G the shear modulus and a, b the semi-axes
/// (a along the rolling direction) they give the creep forces at vanishing creepage
/// (see creep_coefficients.h): f11 = G a b C11, f22 = G a b C22, f23 = G (ab)^{3/2} C23,
/// f33 = G (ab)² C33.
///
/// Table. The coefficients are tabulated for g = min(a/b, b/a) = 0.1, 0.2, …, 1.0 on two
/// branches (a/b ≤ 1 and a/b ≥ 1, equal at g = 1) and for ν = 0, 0.25, 0.5. The numbers in
/// src/contact/kalker.cc are Kalker's table E.3 as transcribed in
///   - eve70a/CONTACT, src/m_hertz.f90, subroutine linrol (C11, C22, C23; Apache-2.0), and
///   - aitorplaza/lib_3d_mec_ginac, examples/wheel_rail/train_functions/Table_Kalker.c
///     (C11, C22, C23 and C33; also SOURCE_matlab_OLD/kalker_coeff.m).
/// The two transcriptions agree in all 171 C11/C22/C23 entries; C33 has the second one
/// only. data/contact.md's partial table agrees with both.
///
/// Interpolation (KalkerLinearCoefficients):
///   1. in ν, at each of the two tabulated g bracketing the input, on 1/C: the quadratic
///      through the three ν nodes (CONTACT linrol's scheme; 1/C is linear in ν for the g → 0
///      limits C11 = π²/(4(1 − ν)), C22 = π²/4), limited to the range of the two bracketing
///      ν nodes (the limit is active only for C33 at b/a = 0.1, 0 < ν < 0.075, where the
///      quadratic would exceed the ν = 0 value by up to 1.7 %);
///   2. linear in g between the two tabulated g, on the branch of a/b.
/// Every node is reproduced exactly and every value lies between its neighbours.
/// Outside the table (g < 0.1, i.e. a/b < 0.1 or a/b > 10) the value at g = 0.1 of the same
/// branch is returned and `clamped` is set: Kalker's slender-ellipse asymptotes
/// (KalkerSlenderAsymptotes) differ from the table at g = 0.1 by up to 5 %, so extrapolating
/// with them would put a jump at the table edge, and no asymptote of C33 is at hand.
#include <array>

namespace railfreq::contact {

/// The tabulated Poisson ratios.
inline constexpr std::array<double, 3> kKalkerPoissonNodes{0.0, 0.25, 0.5};

/// C11 (longitudinal), C22 (lateral), C23 (lateral/spin), C33 (spin), dimensionless.
struct KalkerCoefficients {
  double c11 = 0.0;
  double c22 = 0.0;
  double c23 = 0.0;
  double c33 = 0.0;
  /// True if a/b was outside [0.1, 10] and the table edge was used instead.
  bool clamped = false;
};

/// One row of table E.3: g and each coefficient at ν = 0, 0.25, 0.5.
struct KalkerTableRow {
  double g;
  std::array<double, 3> c11, c22, c23, c33;
};

/// Branch a/b ≤ 1: rows g = a/b = 0.1, 0.2, …, 1.0.
const std::array<KalkerTableRow, 10>& KalkerTableAOverBAtMostOne();
/// Branch a/b ≥ 1: rows g = b/a = 0.1, 0.2, …, 1.0.
const std::array<KalkerTableRow, 10>& KalkerTableBOverAAtMostOne();

/// Interpolated coefficients (see the file comment).
/// @param a_over_b       a/b > 0, a along the rolling direction.
/// @param poisson_ratio  ν in [0, 0.5] (the tabulated range).
/// @throws std::invalid_argument if a/b is not positive and finite or ν is outside [0, 0.5].
KalkerCoefficients KalkerLinearCoefficients(double a_over_b, double poisson_ratio);

/// As above, and if `d_da_over_b` is not null the exact derivative of that interpolant,
/// ∂C_ij/∂(a/b) (c11 … c33; `clamped` copied): linear in g between the tabulated g, so
///   ∂C/∂(a/b) = (C(g_{i+1}) − C(g_i)) / (g_{i+1} − g_i) · dg/d(a/b),
///   dg/d(a/b) = 1 (a/b ≤ 1, g = a/b) or −g² (a/b > 1, g = b/a),
/// and 0 when clamped. At the nodes g = 0.1, …, 1.0 the interpolant has a kink: there
/// the derivative returned is that of the interval [g_i, g_{i+1}] the value is computed on,
/// i.e. the side of larger g, and at a/b = 1 that of [0.9, 1] on the a/b ≤ 1 branch (the
/// derivative for a/b → 1 from below).
KalkerCoefficients KalkerLinearCoefficients(double a_over_b, double poisson_ratio,
                                            KalkerCoefficients* d_da_over_b);

/// Kalker's asymptotes for a slender ellipse, g = min(a/b, b/a) → 0 (Kalker 1990, App. E,
/// as in CONTACT linrol), Λ = ln(16/g²):
///   a/b → 0:  C11 = π²/(4(1 − ν)),  C22 = π²/4,
///             C23 = π √g / (3(1 − ν)) · [1 + ν (ln(16/g) − 5)];
///   b/a → 0:  C11 = 2π / ((Λ − 2ν) g) · [1 + (3 − ln 4)/(Λ − 2ν)],
///             C22 = 2π / (g ((1 − ν)Λ + 2ν)) · [1 + (1 − ν)(3 − ln 4)/((1 − ν)Λ + 2ν)],
///             C23 = 2π / (3 g^{3/2} ((1 − ν)Λ − 2 + 4ν)).
/// C33 is not given (c33 = NaN). For comparison with the table; not used by
/// KalkerLinearCoefficients.
/// @throws std::invalid_argument as KalkerLinearCoefficients.
KalkerCoefficients KalkerSlenderAsymptotes(double a_over_b, double poisson_ratio);

}  // namespace railfreq::contact
