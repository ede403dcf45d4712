#pragma once
/// One realisation of a TrackSpectrum along the track: a sum of harmonics with random
/// phases (Shinozuka's spectral representation),
///   ξ(x) = Σ_{k=0}^{N−1} a_k cos(Ω_k x + φ_k),   a_k = √(2 S(Ω_k) ΔΩ),
/// S the one-sided spatial PSD per rad/m (scale and limits of the spectrum applied), x in m,
/// φ_k independent and uniform on [0, 2π) from std::mt19937_64 seeded with `seed`
/// (φ_k = 2π·std::generate_canonical<double, 53>(generator), k = 0, 1, …; reproducible on
/// every conforming standard library, the engine being fully specified).
///
/// Frequencies: equally spaced, every Ω_k = (k0 + k) ΔΩ an integer multiple of ΔΩ and the
/// midpoint of its cell [Ω_k − ΔΩ/2, Ω_k + ΔΩ/2], with ΔΩ = (Ω_hi − Ω_lo)/N exactly for the
/// requested band Ω_lo = 2π/λ_max, Ω_hi = 2π/λ_min, and k0 = max(1, round(Ω_lo/ΔΩ + ½)).
/// The N cells tile the realised band [(k0 − ½)ΔΩ, (k0 − ½ + N)ΔΩ]: both edges move by the
/// same amount, at most ½ΔΩ (the resolution of the realisation), from the requested ones;
/// realised_min/max_wavelength_m() give them exactly. Consequences:
///   - ξ is periodic with period L = 2π/ΔΩ (m): period_m();
///   - over one period (continuous, or any grid of M > 2(k0 + N − 1) equal steps) the mean of
///     ξ is 0 and its mean square is exactly σ² = Σ a_k²/2 = Σ S(Ω_k) ΔΩ: variance();
///   - σ² is the midpoint rule for ∫ S dΩ over the realised band (TrackSpectrum::MeanSquare),
///     relative error ≈ (ΔΩ²/24)·S''/S.
/// Derivatives (for inputs u = ξ(Vt − d): u̇ = V ξ', ü = V² ξ''):
///   ξ' = −Σ a_k Ω_k sin(Ω_k x + φ_k),  ξ'' = −Σ a_k Ω_k² cos(Ω_k x + φ_k)  (unit/m, unit/m²).
#include <cstdint>
#include <string>

#include <Eigen/Core>

#include "railfreq/psd/track_spectrum.h"

namespace railfreq::psd {

struct TrackRealisationOptions {
  double min_wavelength_m = 1.0;    ///< λ_min > 0 (m): the upper band edge Ω_hi = 2π/λ_min
  double max_wavelength_m = 100.0;  ///< λ_max > λ_min, finite (m): Ω_lo = 2π/λ_max
  int num_harmonics = 1000;         ///< N ≥ 1
  std::uint64_t seed = 1;           ///< std::mt19937_64 seed of the phases
  bool IsValid(std::string* why) const;
};

class TrackRealisation {
 public:
  /// @throws std::invalid_argument if the options are not valid (message from IsValid).
  TrackRealisation(const TrackSpectrum& spectrum, const TrackRealisationOptions& options);

  /// ξ^(d)(x) for derivative d ∈ {0, 1, 2} (unit, unit/m, unit/m²), by the direct sum.
  /// @throws std::invalid_argument for another d or a non-finite x.
  double Evaluate(double x_m, int derivative = 0) const;

  /// ξ^(d) on the grid x_i = x0 + i·dx, i = 0 … n−1: row d of the result (rows 0 … max_d,
  /// n columns). Harmonics are advanced by complex rotation e^{iΩ dx}, re-started from
  /// exact cos/sin every 1024 points (relative round-off ~1e-13).
  /// @throws std::invalid_argument unless n ≥ 0, 0 ≤ max_d ≤ 2, x0 and dx finite.
  Eigen::MatrixXd Sample(double x0_m, double dx_m, int n, int max_derivative = 0) const;

  /// σ² = Σ a_k²/2 = Σ S(Ω_k) ΔΩ, (unit)²: the mean square over one period.
  double variance() const { return variance_; }
  double period_m() const;                       ///< L = 2π/ΔΩ
  double delta_omega_rad_per_m() const { return delta_omega_; }
  /// The realised band: 2π/((k0 − ½ + N)ΔΩ) and 2π/((k0 − ½)ΔΩ) (m).
  double realised_min_wavelength_m() const;
  double realised_max_wavelength_m() const;
  const Eigen::VectorXd& wavenumbers_rad_per_m() const { return omega_; }  ///< Ω_k
  const Eigen::VectorXd& amplitudes() const { return amplitude_; }          ///< a_k (unit)
  const Eigen::VectorXd& phases_rad() const { return phase_; }              ///< φ_k
  int first_harmonic_index() const { return k0_; }   ///< k0: Ω_k = (k0 + k)ΔΩ
  std::uint64_t seed() const { return seed_; }
  /// "std::mt19937_64, seed S, N harmonics Ω = (k0+k)·ΔΩ, …": what outputs print.
  std::string description() const;

 private:
  std::string spectrum_description_;
  std::uint64_t seed_ = 0;
  int k0_ = 1;
  double delta_omega_ = 0.0;
  double variance_ = 0.0;
  Eigen::VectorXd omega_, amplitude_, phase_;
};

}  // namespace railfreq::psd
