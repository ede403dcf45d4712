#pragma once
/// Hertz normal contact of two elastic bodies: the contact ellipse, the approach and the
/// peak pressure for a given normal load (Johnson, "Contact Mechanics", 1985, §4.2;
/// Kalker 1990, App. E).
///
/// Geometry. Near the contact point the undeformed gap between the surfaces is
///   h(x, y) = A x² + B y²,   x along the rolling direction, y lateral (in the contact plane),
///   A = ½ (1/R1x + 1/R2x),   B = ½ (1/R1y + 1/R2y),
///   A + B = ½ (1/R1x + 1/R2x + 1/R1y + 1/R2y),
/// body 1 the wheel (R1x rolling radius, R1y transverse profile radius), body 2 the rail
/// (R2x longitudinal radius, ∞ on straight track; R2y crown/profile radius). A radius is
/// positive for a convex surface, negative for a concave one, ∞ for a flat or straight one.
/// A, B are CONTACT's "A1, B1" (half the relative curvatures).
///
/// Exact solution (Johnson eqs. 3.39–3.41 with the load P = (2/3)π a b p0). Let
/// g = minor/major semi-axis ≤ 1, e = √(1 − g²) the eccentricity, K = K(e), E = E(e) the
/// complete elliptic integrals of the first and second kind (modulus e). The major axis
/// lies along the direction of the smaller curvature, and e solves
///   max(A,B)/min(A,B) = [E/(1 − e²) − K] / [K − E]
/// (found by bisection in ln g; K, E from std::comp_ellint_1/2). Then
///   major³ = 3 P E / (2π g² (A + B) E*),   minor = g · major,
///   p0 = 3P / (2π a b),   δ = minor² (A + B) K / E,
///   1/E* = (1 − ν1²)/E1 + (1 − ν2²)/E2.
/// Circular check (A = B = 1/(2R)): a = b = (3 P R / (4 E*))^{1/3}, δ = a²/R.
///
/// Approximation (Hamrock & Brewe, "Simplified solution for stresses and deformations",
/// J. Lubrication Technology 105, 1983, eqs. for k̄, Ē, F̄), with α = max(A,B)/min(A,B):
///   k̄ = major/minor ≈ 1.0339 α^0.6360,  Ē ≈ 1.0003 + 0.5968/α,  F̄ ≈ 1.5277 + 0.6023 ln α,
///   major = (3 k̄² Ē P / (2π E* (A + B)))^{1/3},  minor = major / k̄,
///   δ = F̄ [(9 (A + B)/Ē) (P / (2π k̄ E*))²]^{1/3}.
/// Errors against the exact solution (tests/contact/hertz_test.cc): for 1 ≤ α ≤ 100 the
/// semi-axes within 4.3 %, δ within 5.5 %, p0 within 2.2 % (worst at a circle, where
/// k̄ = 1.0339, and at α = 100); for wheel–rail treads, 1.5 ≤ α ≤ 20: semi-axes 1.6 %,
/// δ 2.6 %, p0 1.1 %. Use SolveHertz where accuracy matters; the approximation is for
/// quick estimates and as a plausibility check.
#include <limits>

namespace railfreq::contact {

/// Isotropic linear-elastic material of one body.
struct ElasticMaterial {
  double youngs_modulus_pa = 210e9;  ///< E, Pa, > 0.
  double poisson_ratio = 0.3;        ///< ν, in (−1, 0.5].
  /// G = E / (2 (1 + ν)), Pa.
  double ShearModulus() const { return youngs_modulus_pa / (2.0 * (1.0 + poisson_ratio)); }
};

/// Wheel and rail steel as in Jiang (LUT MSc thesis) and data/contact.md: E = 210 GPa, ν = 0.3
/// (G = 80.77 GPa). Kalker's tables are given for ν = 0, 0.25, 0.5; 0.3 is interpolated.
inline constexpr ElasticMaterial kSteel{210e9, 0.3};

/// E* of the pair: 1/E* = (1 − ν1²)/E1 + (1 − ν2²)/E2, Pa (steel on steel: 115.4 GPa).
/// @throws std::invalid_argument if a modulus is not positive and finite or a Poisson ratio is
///         outside (−1, 0.5].
double EffectiveModulus(const ElasticMaterial& body1, const ElasticMaterial& body2);

/// Principal radii of curvature at the contact point, m (sign: + convex, − concave, ∞ flat).
struct ContactRadii {
  double wheel_rolling_radius_m = 0.46;                                       ///< R1x
  double wheel_profile_radius_m = std::numeric_limits<double>::infinity();    ///< R1y (∞: cone)
  double rail_longitudinal_radius_m = std::numeric_limits<double>::infinity();  ///< R2x
  double rail_profile_radius_m = 0.3;                                         ///< R2y (crown)
};

/// The gap coefficients A (rolling direction) and B (lateral), 1/m: h = A x² + B y².
struct RelativeCurvatures {
  double a_per_m = 0.0;
  double b_per_m = 0.0;
};

/// A = ½(1/R1x + 1/R2x), B = ½(1/R1y + 1/R2y).
/// @throws std::invalid_argument if a radius is zero or NaN (∞ is allowed).
RelativeCurvatures RelativeCurvaturesFromRadii(const ContactRadii& radii);

/// The Hertz solution. a_m lies along x (rolling), b_m along y (lateral).
struct HertzContact {
  double a_m = 0.0;              ///< semi-axis in the rolling direction, m
  double b_m = 0.0;              ///< semi-axis in the lateral direction, m
  double approach_m = 0.0;       ///< δ, mutual approach of distant points, m
  double max_pressure_pa = 0.0;  ///< p0 = 3P/(2π a b), Pa
  double eccentricity = 0.0;     ///< e = √(1 − (minor/major)²)
  /// a/b, the ratio Kalker's coefficients are tabulated against.
  double AspectRatio() const { return a_m / b_m; }
  /// Pressure p0 √(1 − x²/a² − y²/b²) at (x, y), 0 outside the ellipse, Pa.
  double PressureAt(double x_m, double y_m) const;
};

/// Exact Hertz solution (elliptic integrals, see the file comment).
/// @param curvatures     A, B in 1/m, each > 0 (a non-positive one is not a Hertzian
///                       point contact: conformal or saddle geometry).
/// @param normal_load_n  P > 0, N.
/// @throws std::invalid_argument on a non-positive or non-finite load, curvature (or
///         curvature sum) or modulus, or a Poisson ratio outside (−1, 0.5].
HertzContact SolveHertz(const RelativeCurvatures& curvatures, double normal_load_n,
                        const ElasticMaterial& body1 = kSteel,
                        const ElasticMaterial& body2 = kSteel);

/// Hamrock–Brewe closed-form approximation (see the file comment); same contract.
HertzContact SolveHertzApproximate(const RelativeCurvatures& curvatures, double normal_load_n,
                                   const ElasticMaterial& body1 = kSteel,
                                   const ElasticMaterial& body2 = kSteel);

}  // namespace railfreq::contact
