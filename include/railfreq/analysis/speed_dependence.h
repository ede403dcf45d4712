#pragma once
/// How a vehicle's linear system on tangent track depends on the speed V (issue 16): the
/// creep forces give terms ∝ 1/V in C (creepages ẏ/V, a ψ̇/V) and terms independent of V in
/// K (the yaw angle ψ), the gyroscopic moments of the spinning wheelsets terms ∝ V in C, and
/// centripetal or moving-load terms would be ∝ V²; so every matrix X ∈ {M, C, K, Ku, Cu} is
///   X(V) = X₋₁ / V + X₀ + X₁ V + X₂ V²
/// (a matrix equal at the four builds, such as M, is kept exactly as X₀).
/// SpeedDependence takes the four coefficient matrices from builds at four speeds of a range
/// and then gives the system at any speed by that sum, about 20× cheaper than a build of the
/// Manchester car (0.5 ms). The structure is not assumed but checked: Fit compares the sum
/// with a fifth build, entry by entry, and refuses (nullopt) where they differ by more than
/// kSpeedFitRelTol of the entry's largest magnitude over the five builds plus
/// kSpeedFitAbsTol of the matrix's largest magnitude; the caller then builds at every speed.
#include <array>
#include <optional>
#include <string>

#include "railfreq/analysis/critical_speed.h"
#include "railfreq/linearize/linear_system.h"

namespace railfreq::analysis {

constexpr double kSpeedFitRelTol = 1e-10;
constexpr double kSpeedFitAbsTol = 1e-13;

class SpeedDependence {
 public:
  /// Fits on [v_lo, v_hi] (0 < v_lo < v_hi, m/s): builds at the four Chebyshev points of the
  /// range and checks at its midpoint. nullopt with the reason in *why (if not null) when the
  /// range is unusable, the builds differ in shape or names, or the check fails. Exceptions
  /// of `builder` propagate.
  static std::optional<SpeedDependence> Fit(const LinearSystemBuilder& builder, double v_lo,
                                            double v_hi, std::string* why = nullptr);
  /// The system at speed_mps (> 0): names and input positions of the first build, matrices
  /// by the fitted sum. Safe to call from several threads at once.
  linearize::LinearSystem At(double speed_mps) const;
  /// At as a LinearSystemBuilder (holds a copy of this).
  LinearSystemBuilder Builder() const;

 private:
  linearize::LinearSystem base_;   // names, input positions; its matrices are unused
  double v_ref_ = 1.0;             // the basis is in V / v_ref_ (conditioning)
  // Per matrix (M, C, K, Ku, Cu) the coefficients of (V/v_ref)^-1, 1, V/v_ref, (V/v_ref)^2.
  std::array<std::array<Eigen::MatrixXd, 4>, 5> coef_;
};

}  // namespace railfreq::analysis
