#include "railfreq/psd/octave_bands.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "railfreq/psd/spectral_integrals.h"

namespace railfreq::psd {
namespace {

struct Fraction {
  double b;
  const char* label;
};
constexpr Fraction kFractions[] = {{1.0, "1/1"},       {4.0 / 3.0, "3/4"}, {1.5, "2/3"},
                                   {2.0, "1/2"},       {3.0, "1/3"},       {4.0, "1/4"}};
constexpr double kFractionTol = 1e-9;
constexpr double kEdgeTol = 1e-9;
constexpr int kMaxBands = 4000;

const Fraction& FindFraction(double b) {
  for (const Fraction& f : kFractions) {
    if (std::abs(b - f.b) <= kFractionTol * f.b) return f;
  }
  throw std::invalid_argument(fmt::format(
      "octave bands: b = {} is not supported (bands of 1/b octave for b = 1, 4/3, 3/2, 2, 3, 4)",
      b));
}

}  // namespace

double BandRatio(BandBase base) { return base == BandBase::kBase2 ? 2.0 : std::pow(10.0, 0.3); }

std::string BandFractionLabel(double b) { return FindFraction(b).label; }

OctaveBand MakeBand(double b, int k, BandBase base) {
  const double bb = FindFraction(b).b;
  const double r = BandRatio(base);
  OctaveBand band;
  band.index = k;
  band.centre_hz = kBandReferenceHz * std::pow(r, k / bb);
  band.lower_hz = kBandReferenceHz * std::pow(r, (2.0 * k - 1.0) / (2.0 * bb));
  band.upper_hz = kBandReferenceHz * std::pow(r, (2.0 * k + 1.0) / (2.0 * bb));
  return band;
}

std::vector<OctaveBand> Bands(double b, double f_lo, double f_hi, BandBase base) {
  const double bb = FindFraction(b).b;
  if (!(std::isfinite(f_lo) && std::isfinite(f_hi) && f_lo > 0.0 && f_hi > f_lo)) {
    throw std::invalid_argument(
        fmt::format("octave bands: need 0 < f_lo < f_hi, finite (got {} … {} Hz)", f_lo, f_hi));
  }
  const double log_r = std::log(BandRatio(base));
  // x = b·log_r(f/f_r): band k spans x ∈ [k − ½, k + ½].
  const double x_lo = bb * std::log(f_lo / kBandReferenceHz) / log_r;
  const double x_hi = bb * std::log(f_hi / kBandReferenceHz) / log_r;
  const double k_lo = std::floor(x_lo + 0.5 + kEdgeTol);
  const double k_hi = std::ceil(x_hi - 0.5 - kEdgeTol);
  if (k_hi - k_lo + 1.0 > kMaxBands) {
    throw std::invalid_argument(
        fmt::format("octave bands: {} … {} Hz needs more than {} bands", f_lo, f_hi, kMaxBands));
  }
  std::vector<OctaveBand> bands;
  for (double k = k_lo; k <= k_hi; k += 1.0) bands.push_back(MakeBand(bb, static_cast<int>(k), base));
  return bands;
}

std::vector<double> BandMeanSquares(const std::vector<double>& f, const std::vector<double>& psd,
                                    const std::vector<OctaveBand>& bands) {
  ValidateSpectrum(f, psd, "BandMeanSquares");
  std::vector<double> out;
  out.reserve(bands.size());
  for (const OctaveBand& band : bands) out.push_back(MeanSquare(f, psd, band.lower_hz, band.upper_hz));
  return out;
}

std::string BandMeanSquaresCsv(const std::vector<OctaveBand>& bands,
                               const std::vector<double>& mean_squares, const std::string& unit,
                               const std::string& rms_unit) {
  if (bands.size() != mean_squares.size()) {
    throw std::invalid_argument(fmt::format("BandMeanSquaresCsv: {} bands but {} values",
                                            bands.size(), mean_squares.size()));
  }
  std::string out = fmt::format(
      "band_index,f_lower_Hz,f_centre_Hz,f_upper_Hz,mean_square_{},rms_{}\n", unit, rms_unit);
  for (std::size_t i = 0; i < bands.size(); ++i) {
    const double ms = mean_squares[i];
    out += fmt::format("{},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g}\n", bands[i].index,
                       bands[i].lower_hz, bands[i].centre_hz, bands[i].upper_hz, ms,
                       ms >= 0.0 ? std::sqrt(ms) : std::nan(""));
  }
  return out;
}

}  // namespace railfreq::psd
