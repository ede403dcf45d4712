#pragma once
/// n-th octave bands (RAILPL, TSC report §3: mean square per band for n = 1, 3/4, 2/3,
/// 1/2, 1/3, 1/4) and their CSV table (the bar graph is report/band_bar_graph.h).
///
/// A band of 1/b octave, b ∈ {1, 4/3, 3/2, 2, 3, 4} (n = 1/b), index k ∈ ℤ:
///   f_c = f_r · r^(k/b),  f_lower = f_r · r^((2k−1)/(2b)),  f_upper = f_r · r^((2k+1)/(2b)),
///   f_r = 1000 Hz.
/// Base (BandBase): kBase2, r = 2 (the default: exact octaves, defined for every b of
/// RAILPL, including 4/3 and 3/2 that IEC 61260 does not list), or kBase10,
/// r = G = 10^(3/10) (IEC 61260-1's base-ten ratio, k/b applied as for odd b). Base 2 puts
/// the 1/3-octave centre near 1 Hz at 1000·2^(−10) = 0.9765625 Hz (nominal "1 Hz"), base 10
/// at exactly 1 Hz; the two differ by 0.24 % per octave away from 1000 Hz. Adjacent bands
/// share their edge exactly (the same expression), so they tile the frequency axis.
#include <string>
#include <vector>

namespace railfreq::psd {

inline constexpr double kBandReferenceHz = 1000.0;

enum class BandBase { kBase2, kBase10 };

struct OctaveBand {
  int index = 0;            ///< k
  double lower_hz = 0.0;
  double centre_hz = 0.0;
  double upper_hz = 0.0;
};

/// r: 2 or 10^0.3.
double BandRatio(BandBase base);

/// "1/1", "3/4", "2/3", "1/2", "1/3", "1/4" for b = 1, 4/3, 3/2, 2, 3, 4.
/// @throws std::invalid_argument unless b is one of those (within 1e-9).
std::string BandFractionLabel(double b);

/// Band k of 1/b octave. @throws std::invalid_argument for an unsupported b.
OctaveBand MakeBand(double b, int k, BandBase base = BandBase::kBase2);

/// The bands of 1/b octave that cover [f_lo, f_hi], ascending: from the band containing
/// f_lo to the band containing f_hi (a band touching the range only within 1e-9 of a band
/// step, in log terms, is left out). Their union contains [f_lo, f_hi].
/// @throws std::invalid_argument for an unsupported b, unless 0 < f_lo < f_hi (finite), or
///         if more than 4000 bands would result.
std::vector<OctaveBand> Bands(double b, double f_lo_hz, double f_hi_hz,
                              BandBase base = BandBase::kBase2);

/// MeanSquare (spectral_integrals.h) of a one-sided PSD over each band [lower, upper].
/// @throws std::invalid_argument as MeanSquare.
std::vector<double> BandMeanSquares(const std::vector<double>& f_hz, const std::vector<double>& psd,
                                    const std::vector<OctaveBand>& bands);

/// CSV table, one row per band:
///   band_index,f_lower_Hz,f_centre_Hz,f_upper_Hz,mean_square_<unit>,rms_<unit_rms>
/// numbers with 10 significant digits ("{:.10g}"); `unit` is the unit of the mean square,
/// e.g. "(m/s2)2", `rms_unit` that of its root, e.g. "m/s2" (written as given).
/// @throws std::invalid_argument if the sizes differ.
std::string BandMeanSquaresCsv(const std::vector<OctaveBand>& bands,
                               const std::vector<double>& mean_squares, const std::string& unit,
                               const std::string& rms_unit);

}  // namespace railfreq::psd
