#pragma once
/// One-sided spatial PSD of one track irregularity component (railfreq random-track extension;
/// shared/data/track_psd.md; TSC RAILPL / TRKVPSD, TSC report §3 and §8.4).
///
/// Conventions (every description() says which applies):
///   Ω = 2π/λ in rad/m, n = 1/λ in cycles/m. The library works in S(Ω), one-sided per rad/m:
///   mean square = ∫₀^∞ S(Ω) dΩ = ∫₀^∞ S(n) dn with S(n) = 2π S(Ω = 2πn).
///   Temporal one-sided PSD at speed V: f = nV, S_t(f) = S(n = f/V)/V, ∫ S_t df = ∫ S(n) dn.
///   Components, with the two rails' vertical z_L, z_R and lateral y_L, y_R positions and
///   b = 0.75 m the half distance between the rails' contact points:
///     kVertical   z_v = (z_L + z_R)/2 (m), the half-sum (track centre-line level);
///     kAlignment  y_a = (y_L + y_R)/2 (m), the half-sum;
///     kCrossLevel φ = (z_L − z_R)/(2b) (rad, as an angle) = half-difference / b;
///     kGauge      Δg = y_L − y_R (m), the gauge variation (twice the half-difference).
///   Sources that give a half-difference d are converted: S_φ = S_d / b², S_Δg = 4 S_d.
///
/// Forms (coefficients in track_spectrum.cc, each with its source):
///   FRA Hamid–Yang   S(Ω) = k A Ωc²/(Ω²(Ω²+Ωc²)), k = 0.25, Ωc = 0.8245 rad/m, A in
///                    cm²·rad/m (×1e-4 → m²·rad/m); per rad/m; vertical (Av, track_psd.md)
///                    and alignment (Aa, Alkan 2013 Table 2.2.1). No source gives cross-level
///                    or gauge in this k-form: use FraSixClassSeed003.
///   FRA-SEED003      UM six-class set, Alkan 2013 eqs. 2.2–2.5 as re-derived (no k):
///                    half-sums Φ = A Ωc²/(Ω²(Ω²+Ωc²)) (A = Aa horizontal, Av vertical),
///                    half-differences Φ_d = 4 Av Ωc²/((Ω²+Ωc²)(Ω²+Ωs²)); per rad/m.
///   FRA Fryba        S(n) = A Ω2²(n²+Ω1²)/(n⁴(n²+Ω2²)), Ω1 = 0.0233, Ω2 = 0.131 cycle/m,
///                    per cycle/m, vertical, valid 1.524–304.8 m; A in m (= m²·cycle/m).
///   ERRI / ORE B176  per rad/m, Ωc = 0.8246, Ωr = 0.0206, Ωs = 0.4380 rad/m, A in m·rad:
///                    Sv = Av Ωc²/((Ω²+Ωr²)(Ω²+Ωc²)), Sa likewise with Aa,
///                    Sc = (Av/b²) Ωc²Ω²/((Ω²+Ωr²)(Ω²+Ωc²)(Ω²+Ωs²)), Sg likewise with Ag.
///   SNCF             S(n) = A/(1 + n/n0)³, n0 = 0.0489 cycle/m, A in m³ (m²/(cycle/m)),
///                    per cycle/m, vertical.
///   Power law        TRKVPSD S = C·λⁿ (TSC report §8.4 gives the form only, no units): here
///                    λ in m and S per cycle/m (or per rad/m if asked), C in (unit)²·m^(1−n)
///                    for S(n) [(unit)²·m^(1−n)/rad for S(Ω)].
///   Tabulated        log-log interpolation between points, 0 outside the table.
#include <filesystem>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace railfreq::psd {

/// vertical profile (m), alignment (m), cross-level (rad, as an angle), gauge (m).
enum class Irregularity { kVertical, kAlignment, kCrossLevel, kGauge };
/// S(Ω) per rad/m or S(n) per cycle/m; S(n) = 2π S(Ω).
enum class SpatialUnit { kPerRadPerMetre, kPerCyclePerMetre };

const char* ToString(Irregularity c);  ///< "vertical", "alignment", "cross-level", "gauge"
const char* UnitOf(Irregularity c);    ///< "m", or "rad" for kCrossLevel

/// b: half the distance between the two rails' contact points (m), for cross-level angles.
constexpr double kHalfContactDistanceM = 0.75;

/// A one-sided spatial PSD of one irregularity component.
class TrackSpectrum {
 public:
  /// What a form supplies. `s_per_rad_per_m(Ω)` is the unscaled, unlimited S(Ω) for Ω > 0.
  struct Definition {
    Irregularity component = Irregularity::kVertical;
    std::string name;        ///< e.g. "ERRI high disturbance"
    std::string formula;     ///< the form in the source's variable, with its coefficients
    SpatialUnit native_unit = SpatialUnit::kPerRadPerMetre;  ///< as the source gives it
    std::string convention;  ///< rail convention, e.g. "half-sum of the two rails"
    std::function<double(double)> s_per_rad_per_m;
    double min_wavelength_m = 0.0;  ///< validity range of the form (0, ∞ when unbounded)
    double max_wavelength_m = std::numeric_limits<double>::infinity();
    std::vector<double> breakpoints_rad_per_m;  ///< kinks (table points) for integration
    bool zero_outside_validity = false;         ///< tables: 0 outside their range
  };

  /// @throws std::invalid_argument without a density function or with a bad range.
  explicit TrackSpectrum(Definition definition);

  /// S(Ω) in (unit)²/(rad/m), one-sided, Ω in rad/m (the library's internal convention);
  /// 0 outside [2π/λ_max, 2π/λ_min] when limited. @throws std::invalid_argument if Ω ≤ 0
  /// or not finite.
  double PerRadPerMetre(double omega_rad_per_m) const;
  /// S(n) = 2π S(Ω = 2πn) in (unit)²/(cycle/m). @throws as PerRadPerMetre for n ≤ 0.
  double PerCyclePerMetre(double n_cycles_per_m) const;
  /// Temporal one-sided PSD at speed V: S_t(f) = S(n = f/V)/V in (unit)²/Hz.
  /// @throws std::invalid_argument if f ≤ 0 or V ≤ 0.
  double Temporal(double frequency_hz, double speed_mps) const;
  /// Mean square ∫ S(Ω) dΩ over wavelengths [λ_lo, λ_hi] (m), i.e. Ω ∈ [2π/λ_hi, 2π/λ_lo],
  /// with scale and limits applied; 8-point Gauss–Legendre on panels of 1/64 decade in
  /// ln Ω, split at the table points (relative error ~1e-13 on the smooth forms).
  /// @throws std::invalid_argument unless 0 < λ_lo < λ_hi < ∞.
  double MeanSquare(double min_wavelength_m, double max_wavelength_m) const;

  /// e.g. "ERRI high disturbance, vertical: S(Ω) = Av Ωc²/((Ω²+Ωr²)(Ω²+Ωc²)), Av = …;
  /// one-sided, m²/(rad/m), half-sum of the two rails …" — what every output prints.
  std::string description() const;
  std::string unit() const;  ///< "m" or "rad"
  Irregularity component() const { return definition_.component; }
  const std::string& name() const { return definition_.name; }

  /// Validity range of the form in wavelength (m): 0 and ∞ where the source gives none.
  double min_wavelength_m() const { return definition_.min_wavelength_m; }
  double max_wavelength_m() const { return definition_.max_wavelength_m; }
  /// The user limit (Limited): S = 0 outside it; 0 and ∞ when not limited.
  bool limited() const { return limited_; }
  double limit_min_wavelength_m() const { return limit_min_m_; }
  double limit_max_wavelength_m() const { return limit_max_m_; }
  double scale() const { return scale_; }

  /// S × factor. @throws std::invalid_argument unless factor ≥ 0 and finite.
  TrackSpectrum Scaled(double factor) const;
  /// S = 0 outside wavelengths [min, max] (m), intersected with any earlier limit.
  /// @throws std::invalid_argument unless 0 ≤ min < max (max may be ∞).
  TrackSpectrum Limited(double min_wavelength_m, double max_wavelength_m) const;

 private:
  Definition definition_;
  double scale_ = 1.0;
  bool limited_ = false;
  double limit_min_m_ = 0.0;
  double limit_max_m_ = std::numeric_limits<double>::infinity();
};

/// FRA classes 1 (worst) … 6 (best), Hamid–Yang form with k = 0.25 (track_psd.md): kVertical
/// (Av) and kAlignment (Aa of Alkan 2013 Table 2.2.1). Convention: half-sum of the two rails
/// (the sources do not say; see the .cc). @throws std::invalid_argument for a class outside
/// 1..6 or kCrossLevel / kGauge (no source gives them in this form: FraSixClassSeed003).
TrackSpectrum FraHamidYang(int track_class, Irregularity c);
/// Alkan 2013 Table 2.2.1 (UM set), eqs. 2.2–2.5 re-derived: vertical/alignment half-sums
/// Φ = A Ωc²/(Ω²(Ω²+Ωc²)); cross-level = eq. 2.5 half-difference / b² (rad²/(rad/m));
/// gauge = 4 × eq. 2.4 half-difference. A in cm²·rad/m → S in m². All four components.
/// @throws std::invalid_argument for a class outside 1..6.
TrackSpectrum FraSixClassSeed003(int track_class, Irregularity c);
/// Fryba's FRA vertical form, classes 1..6 (track_psd.md), per cycle/m, 1.524–304.8 m.
TrackSpectrum FraFryba(int track_class);
/// ORE B176 / ERRI low or high disturbance, all four components (track_psd.md).
TrackSpectrum Erri(bool high_disturbance, Irregularity c);
/// SNCF good or poor track, vertical only. @throws std::invalid_argument for another c.
TrackSpectrum Sncf(bool poor, Irregularity c = Irregularity::kVertical);
/// TRKVPSD power law S = C·λⁿ (λ in m), S per cycle/m unless `unit` says per rad/m.
/// @throws std::invalid_argument unless C ≥ 0 and both finite.
TrackSpectrum PowerLaw(double c, double n_exponent, Irregularity comp,
                       SpatialUnit unit = SpatialUnit::kPerCyclePerMetre);
/// A table of (n in cycle/m, S(n)) or (Ω in rad/m, S(Ω)) by `unit`; log-log interpolation,
/// 0 outside the table; validity range = the table's. @throws std::invalid_argument for
/// fewer than 2 points, sizes that differ, abscissae not > 0 and strictly increasing, or
/// S not > 0 and finite.
TrackSpectrum Tabulated(std::vector<double> n_or_omega, std::vector<double> s,
                        SpatialUnit unit, Irregularity c, std::string name);
/// Reads a table file: '#' starts a comment, blank lines skipped; the first other line is
/// the header, naming the convention:
///     n_cycles_per_m  s_per_cycle_per_m     (S(n) in (unit)²/(cycle/m)), or
///     omega_rad_per_m s_per_rad_per_m       (S(Ω) in (unit)²/(rad/m));
/// then two numbers a line (blanks, tabs or ',' between). The unit is m² (rad² for
/// cross-level). @throws std::runtime_error "file:line: error: message" (":line" omitted
/// for an unreadable file) for a missing or unknown header, a line that is not two numbers,
/// and the table errors of Tabulated.
TrackSpectrum ReadTabulated(const std::filesystem::path& file, Irregularity c);

}  // namespace railfreq::psd
