#pragma once
/// Sperling's ride index Wz from a one-sided acceleration PSD (../shared/data/comfort.md;
/// Ravichandran (PoliMi MSc thesis) §2.10.2).
///   Bz(f) = 0.588 √((1.911 f² + (0.25 f²)²) / ((1 − 0.277 f²)² + (1.563 f − 0.0368 f³)²))
///   By(f) = 1.25 Bz(f)                                   (f in Hz; B dimensionless)
///   Wz = (kSperlingAmplitudeFactor · ∫_{f_lo}^{f_hi} (100 B(f))² G(f) df)^0.15
/// with G in (m/s²)²/Hz (100 B turns m/s² into cm/s²), f_lo = 0.5, f_hi = 30 Hz by default.
/// Constant: the classic amplitude form for one harmonic of amplitude b (cm/s²) at f,
///   Wz = 0.896 (b³/f · F(f))^0.1,
/// equals (b B(f))^0.3 when F(f) = f B(f)³ / 0.896^10 (B is the smooth fit of that
/// correction: with the piecewise F = 0.325 f² of Ravichandran (PoliMi MSc thesis) (0.5–5.4 Hz), (0.896^10 F/f)^(1/3)
/// is 0.477 at 1 Hz and 0.815 at 5 Hz against Bz = 0.489 and 0.813). A sinusoid of
/// amplitude b has mean square b²/2, so the spectral form gives the same Wz only with the
/// factor 2 = kSperlingAmplitudeFactor (without it Wz is lower by 2^0.15 = 1.110).
/// Lateral: By = 1.25 Bz (comfort.md); the classic k ratio (0.8/0.325)^(1/3) = 1.35 would
/// give a lateral Wz higher by (1.35/1.25)^0.3 ≈ 2.3 %.
/// For several harmonics the classic rule sums Wz_i^10 while the spectral form sums
/// squared amplitudes (the exponent 0.15 = 0.3/2); the two agree only for one harmonic.
#include <vector>

namespace railfreq::psd {

/// Mean square → squared amplitude of a sinusoid (b² = 2 · mean square).
inline constexpr double kSperlingAmplitudeFactor = 2.0;
inline constexpr double kSperlingLateralFactor = 1.25;
inline constexpr double kSperlingExponent = 0.15;
inline constexpr double kSperlingLoHz = 0.5;
inline constexpr double kSperlingHiHz = 30.0;

enum class SperlingDirection { kVertical, kLateral };

/// B(f). @throws std::invalid_argument unless f ≥ 0 and finite.
double SperlingWeighting(SperlingDirection direction, double f_hz);

/// Wz of a one-sided acceleration PSD over [f_lo, f_hi] ∩ the samples, by
/// WeightedMeanSquare (16 subdivisions per sample interval).
/// @throws std::invalid_argument as WeightedMeanSquare.
double SperlingIndex(const std::vector<double>& f_hz, const std::vector<double>& psd,
                     SperlingDirection direction, double f_lo_hz = kSperlingLoHz,
                     double f_hi_hz = kSperlingHiHz);

/// Wz of one harmonic: (100 b B(f))^0.3, b = amplitude in m/s².
/// @throws std::invalid_argument unless b ≥ 0 and f ≥ 0, both finite.
double SperlingIndexOfHarmonic(double amplitude_m_s2, double f_hz, SperlingDirection direction);

}  // namespace railfreq::psd
