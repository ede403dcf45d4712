#pragma once
// Random-track post-processing shared by the TSC programs (the PSD card, after TSC RAILPL): the
// acceleration PSD of chosen vertical outputs from their transfer functions per unit
// irregularity, G_a(f) = (2πf)⁴ |H(f)|² S_t(f), S_t the temporal one-sided PSD of the track
// spectrum at the speed V (S_t(f) = S(n = f/V)/V); rms over the run's band and over EN 14363's
// 0.4–10 Hz, EN 12299 Wb-weighted rms, a mean-comfort estimate from the vertical only,
// Sperling's Wz, 1/3-octave mean squares (CSV and bar graph) — FULL's AddVerticalRandomResponse.
// FLEX, LATERAL and HALF compute their response PSDs themselves (analysis::SolveRandomResponse,
// or |H|² S_t of HALF's coupled solve) and hand them to AddRandomResponse: rms over the band
// and a chosen band, n-th octave mean squares for n = 1 … 1/4, the ride table (vertical or
// lateral), with every convention written beside the numbers.
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "railfreq/psd/track_spectrum.h"
#include "railfreq/report/results.h"
#include "railfreq/tsc/random_track_card.h"

namespace railfreq::tsc::internal {

struct RandomPoint {
  std::string name;          ///< e.g. "car body centre"
  std::string tag;           ///< file-name part, e.g. "centre"
  Eigen::VectorXcd h;        ///< displacement per unit irregularity at each frequency
};

/// EN 14363 limit of the 0.4–10 Hz vertical rms for passenger coaches (m/s²), EN 14363 Table 6
/// "Limit values for ride characteristics" (as quoted by Ravichandran, PoliMi MSc thesis).
inline constexpr double kEn14363VerticalRmsLimit = 0.75;

/// Adds the PSD curves (family "psd", figure `figure`), the ride table to
/// results->extra["random_response"] (an array, one entry per call) and, for the first
/// point, its 1/3-octave mean squares as <tag>_octaves.csv and .svg.
/// @throws std::invalid_argument on an invalid spectrum or speed.
void AddVerticalRandomResponse(const psd::TrackSpectrum& spectrum, double speed_mps,
                               const std::vector<double>& f_hz, const std::vector<RandomPoint>& points,
                               std::optional<double> beta, const std::string& figure,
                               const std::string& file_tag, report::Results* results);

/// Which ride indices a response gets: none, or those of a vertical (Wb, Sperling Wz vertical,
/// EN 14363 z̈ ≤ 0.75 m/s²) or lateral (Wd, Sperling lateral, EN 14363 ÿ ≤ 0.5 m/s²) car body
/// acceleration (psd/ride_indices.h, passenger coach limits).
enum class RideDirection { kNone, kVertical, kLateral };

/// One response of a program on random track (FLEX, LATERAL, HALF).
struct RandomQuantity {
  std::string name;          ///< e.g. "vertical acceleration, car body over truck 1"
  std::string tag;           ///< file stem, e.g. "truck1_acceleration"
  std::string unit;          ///< of the response: "m/s^2", "m", "N", "rad"
  std::string figure;        ///< figure of its PSD curve (family "psd")
  std::vector<double> psd;   ///< one-sided PSD, (unit)²/Hz, at the run's frequencies
  RideDirection ride = RideDirection::kNone;
};

struct RandomRun {
  std::vector<std::string> spectra;   ///< TrackSpectrum::description() of each component
  double speed_mps = 0.0;             ///< V > 0
  std::vector<double> f_hz;           ///< the run's frequencies (> 0, increasing, ≥ 2)
  double band_lo_hz = 0.4;            ///< the chosen band of "rms_band" (PSDBAND)
  double band_hi_hz = 10.0;
  std::vector<std::string> notes;     ///< program conventions (output points, inputs, omissions)
};

/// A RandomRun at speed_mps over the frequencies f_hz with the card's PSDBAND; the program
/// adds its spectra and notes.
RandomRun MakeRandomRun(const RandomTrackCard& card, double speed_mps, const std::vector<double>& f_hz);

/// The n-th octave fractions b of RAILPL (n = 1/b = 1, 3/4, 2/3, 1/2, 1/3, 1/4).
inline constexpr double kOctaveFractions[] = {1.0, 4.0 / 3.0, 1.5, 2.0, 3.0, 4.0};

/// Adds, for each quantity: its PSD curve (family "psd"); rms over the whole band
/// √∫G df and over [band_lo, band_hi]; the mean square per n-th octave band for every
/// kOctaveFractions as <tag>_octaves.csv (column `fraction` before BandMeanSquaresCsv's)
/// and a 1/3-octave bar graph <tag>_octaves.svg; for ride quantities the ride row (rms,
/// EN 14363 0.4–10 Hz rms vs limit, Wb or Wd rms, a mean-comfort estimate from this one
/// direction, Sperling). All in one entry of results->extra["random_response"].
/// @throws std::invalid_argument on a PSD of the wrong size, a non-positive speed.
void AddRandomResponse(const RandomRun& run, const std::vector<RandomQuantity>& quantities,
                       report::Results* results);

/// Prints every results.extra["random_response"] entry written by AddRandomResponse:
/// spectra, conventions, the rms table and the ride table with pass/fail.
void PrintRandomResponse(std::ostream& out, const report::Results& results);

}  // namespace railfreq::tsc::internal
