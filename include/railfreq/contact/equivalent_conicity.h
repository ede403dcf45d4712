#pragma once
/// Equivalent conicity tan γe(ŷ) of a wheelset from its Δr function (EN 15302:2008+A1:2010).
///
/// (a) The Standard's method (EN 15302 §6 / Annex B: integration of the kinematic equation,
///     then Klingel's formula). Klingel's kinematic wheelset (pure rolling, no inertia) with
///     lateral displacement y(x) along the track:
///       y'' + Δr(y) / (2·e0·r0) = 0,
///     e0 half the lateral distance between the contact points, r0 the nominal rolling
///     radius. It conserves ½y'² + S(y)/(2 e0 r0), S(y) = ∫ Δr dy, so between the turning
///     points y1 < y2 with S(y1) = S(y2) = C the motion is y' = √((C − S(y))/(e0 r0)) and
///     its wavelength is
///       λ = 2 ∫_{y1}^{y2} dy / y' = 2 √(e0 r0) ∫_{y1}^{y2} dy / √(C − S(y)).
///     The amplitude is half the peak-to-peak motion, ŷ = (y2 − y1)/2 (the oscillation is
///     off-centre for asymmetric Δr); y1 is found by bisection on S(y1 + 2ŷ) − S(y1) = 0 in
///     [y_eq − 2ŷ, y_eq], y_eq the equilibrium (DeltaRFunction::Equilibrium). The equivalent
///     conicity is the cone angle giving the same wavelength by Klingel's formula
///     λ = 2π √(e0 r0 / tan γe):
///       tan γe = e0 r0 (2π/λ)².
///     λ scales with √(e0 r0) and tan γe does not depend on e0 and r0 at all; they only set
///     the reported wavelength. For a cone, Δr = 2 tanγ·y, tan γe = tan γ for every ŷ.
///     Quadrature: y = y1 + ŷ(1 − cos θ), θ ∈ [0, π], which removes the inverse-square-root
///     end singularities (the integrand ŷ sin θ / √(C − S) stays finite where Δr(y1,2) ≠ 0);
///     composite 4-point Gauss–Legendre on `quadrature_panels` equal θ-panels.
///     If Δr vanishes at a turning point (a flat Δr = 0 zone, EN 15302 case E4 for
///     ŷ ≤ 1.7 mm) the wheelset does not return in finite distance: λ = ∞, tan γe = 0
///     (status kInfiniteWavelength).
///     Table ends are inclusive: at ŷ equal to the table's half-range the turning points are
///     its ends if S(y_max) = S(y_min) up to 1 nm of turning-point shift (an odd Δr on a
///     symmetric table); otherwise the oscillation needs Δr beyond the table: kOutOfRange.
/// (b) EN 15302 Annex C: linear regression of Δr over y ∈ [−ŷ, ŷ],
///       Δr ≈ a + 2 tan γe · y,
///     least squares over the interval for the linearly interpolated Δr (exact integrals,
///     independent of the grid; on a symmetric grid it differs from the regression on the
///     grid points by O(step²)): tan γe = ½ ∫(y − ȳ)(Δr − Δr̄) dy / ∫(y − ȳ)² dy.
#include <limits>
#include <string>
#include <vector>

#include "railfreq/contact/delta_r_function.h"

namespace railfreq::contact {

struct KinematicConicityOptions {
  double e0_m = 0.75;   ///< half the distance between the contact points, > 0, m
  double r0_m = 0.46;   ///< nominal rolling radius, > 0, m
  int quadrature_panels = 2000;  ///< ≥ 16
  bool IsValid(std::string* why) const;
};

enum class ConicityStatus {
  kOk,
  kInfiniteWavelength,  ///< Δr = 0 at a turning point: tan γe = 0, λ = ∞
  kOutOfRange,          ///< the turning points lie outside the Δr table
  kNoEquilibrium,       ///< Δr has no zero in the table
  kNoOscillation,       ///< C − S(y) ≤ 0 between the turning points (Δr not monotone):
                        ///< the wheelset turns back before y2; no tan γe
};
const char* ToString(ConicityStatus status);  ///< "ok", "infinite_wavelength", …

struct ConicityPoint {
  double amplitude_m = 0.0;   ///< ŷ
  ConicityStatus status = ConicityStatus::kOk;
  double tan_gamma_e = 0.0;   ///< meaningful for kOk and kInfiniteWavelength (0)
  double wavelength_m = std::numeric_limits<double>::infinity();  ///< λ (kOk only)
  double y_lower_m = 0.0;     ///< turning points y1, y2 (kOk, kInfiniteWavelength)
  double y_upper_m = 0.0;
};

/// Method (a) at each amplitude.
/// @throws std::invalid_argument if !options.IsValid() or an amplitude is not positive
///         and finite.
std::vector<ConicityPoint> KinematicEquivalentConicity(const DeltaRFunction& delta_r,
                                                       const std::vector<double>& amplitudes_m,
                                                       const KinematicConicityOptions& options = {});

/// Method (b) at each amplitude (status kOutOfRange if [−ŷ, ŷ] is not inside the table;
/// wavelength is then left infinite; y_lower/upper = ∓ŷ).
/// @throws std::invalid_argument if an amplitude is not positive and finite.
std::vector<ConicityPoint> RegressionEquivalentConicity(const DeltaRFunction& delta_r,
                                                        const std::vector<double>& amplitudes_m);

/// first, first + step, … up to last (inclusive within 1e-9·step).
/// @throws std::invalid_argument unless 0 < first ≤ last, step > 0, at most 100000 values.
std::vector<double> AmplitudeGrid(double first_m, double step_m, double last_m);

}  // namespace railfreq::contact
