#pragma once
/// A TrackRealisation tabulated once with its exact slopes on a uniform grid and evaluated by
/// cubic Hermite interpolation, for time integration (the harmonic sum, thousands of terms,
/// is not repeated at every right-hand side). With step h = λ_min/40 the interpolation error
/// of a harmonic of wavelength λ ≥ λ_min is at most (2π h/λ)⁴/384 ≤ 1.6e-6 of its amplitude
/// (value) and (2π h/λ)³/(72√3)·2π/λ-scaled for the slope; outside [s_min, s_max] the
/// harmonic sum itself is evaluated.
#include <memory>
#include <vector>

#include "railfreq/psd/track_realisation.h"

namespace railfreq::psd {

/// 1e6 grid points (16 MB, ~4e9 harmonic terms to fill): 25 km of track at λ_min = 1 m, over
/// 100x the path of the longest committed random-track run.
constexpr double kMaxTabulatedPoints = 1e6;

class TabulatedRealisation {
 public:
  /// @param step_m  h > 0; @throws std::invalid_argument if h ≤ 0, s_max ≤ s_min, a bound is
  ///   not finite, the grid (s_max − s_min)/h exceeds kMaxTabulatedPoints (the message gives
  ///   the length, the step, the points and the limit) or the realisation is null.
  TabulatedRealisation(std::shared_ptr<const TrackRealisation> realisation, double s_min_m, double s_max_m,
                       double step_m);
  /// Value (m or rad) and slope (per m) at s (m).
  void Evaluate(double s_m, double* value, double* slope) const;
  double step_m() const { return h_; }

 private:
  std::shared_ptr<const TrackRealisation> r_;
  double s0_ = 0.0, h_ = 1.0;
  std::vector<double> f_, d_;
};

}  // namespace railfreq::psd
