#include "railfreq/psd/octave_bands.h"

#include <cmath>
#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "railfreq/psd/spectral_integrals.h"
#include "support/compare_matrices.h"
#include "support/resonance_spectrum.h"

namespace railfreq::psd {
namespace {

using railfreq::testing::CompareRelative;
using railfreq::testing::kRoundoffTol;

constexpr double kAllB[] = {1.0, 4.0 / 3.0, 1.5, 2.0, 3.0, 4.0};

// A response-like spectrum: log-spaced, a resonance and a zero tail sample.
void Spectrum(std::vector<double>* f, std::vector<double>* g) { testing::ResonanceSpectrum(f, g); }

TEST(OctaveBands, ThirdOctaveCentresAndEdgesBase2) {
  // Base 2: f_c = 1000·2^(k/3), edges f_c·2^(±1/6); k = −30 is the nominal 1 Hz band.
  const std::vector<OctaveBand> bands = Bands(3.0, 1.0, 1.6);
  ASSERT_EQ(bands.size(), 3u);
  EXPECT_EQ(bands[0].index, -30);
  EXPECT_TRUE(CompareRelative(bands[0].centre_hz, 0.9765625, kRoundoffTol));
  EXPECT_TRUE(CompareRelative(bands[1].centre_hz, 0.9765625 * std::cbrt(2.0), kRoundoffTol));
  EXPECT_TRUE(CompareRelative(bands[2].centre_hz, 0.9765625 * std::cbrt(4.0), kRoundoffTol));
  for (const OctaveBand& band : bands) {
    EXPECT_TRUE(CompareRelative(band.lower_hz, band.centre_hz / std::pow(2.0, 1.0 / 6.0), kRoundoffTol));
    EXPECT_TRUE(CompareRelative(band.upper_hz, band.centre_hz * std::pow(2.0, 1.0 / 6.0), kRoundoffTol));
  }
  EXPECT_LE(bands.front().lower_hz, 1.0);
  EXPECT_GE(bands.back().upper_hz, 1.6);
}

TEST(OctaveBands, ThirdOctaveCentresBase10AreTheNominalSeries) {
  const std::vector<OctaveBand> bands = Bands(3.0, 0.95, 2.1, BandBase::kBase10);
  const double nominal[] = {1.0, 1.25, 1.6, 2.0};
  ASSERT_EQ(bands.size(), 4u);
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(bands[i].index, -30 + i);
    EXPECT_TRUE(CompareRelative(bands[i].centre_hz, std::pow(10.0, i / 10.0), kRoundoffTol));
    EXPECT_NEAR(bands[i].centre_hz, nominal[i], 0.013 * nominal[i]);  // IEC nominal labels
    EXPECT_TRUE(CompareRelative(bands[i].upper_hz, std::pow(10.0, (2 * i + 1) / 20.0), kRoundoffTol));
  }
}

TEST(OctaveBands, EveryFractionTilesAndBandSumEqualsTotal) {
  std::vector<double> f, g;
  Spectrum(&f, &g);
  for (double b : kAllB) {
    const std::vector<OctaveBand> bands = Bands(b, 0.1, 150.0);
    ASSERT_FALSE(bands.empty());
    for (std::size_t i = 1; i < bands.size(); ++i) {
      EXPECT_EQ(bands[i].lower_hz, bands[i - 1].upper_hz) << "b = " << b;
      EXPECT_EQ(bands[i].index, bands[i - 1].index + 1);
      // 1/b octave wide.
      EXPECT_TRUE(CompareRelative(std::log2(bands[i].upper_hz / bands[i].lower_hz), 1.0 / b,
                                  kRoundoffTol));
    }
    const std::vector<double> ms = BandMeanSquares(f, g, bands);
    double sum = 0.0;
    for (double v : ms) sum += v;
    const double total = MeanSquare(f, g, bands.front().lower_hz, bands.back().upper_hz);
    EXPECT_TRUE(CompareRelative(sum, total, kRoundoffTol)) << "b = " << b;
    EXPECT_GT(total, 0.0);
  }
}

TEST(OctaveBands, EdgeOnTheRangeLimitDoesNotAddAnEmptyBand) {
  const OctaveBand band = MakeBand(1.0, 0);  // 707 … 1414 Hz
  const std::vector<OctaveBand> bands = Bands(1.0, band.lower_hz, band.upper_hz);
  ASSERT_EQ(bands.size(), 1u);
  EXPECT_EQ(bands[0].index, 0);
  EXPECT_EQ(BandFractionLabel(4.0 / 3.0), "3/4");
  EXPECT_EQ(BandFractionLabel(1.5), "2/3");
}

TEST(OctaveBands, Csv) {
  std::vector<double> f, g;
  Spectrum(&f, &g);
  const std::vector<OctaveBand> bands = Bands(2.0, 0.5, 20.0);
  const std::vector<double> ms = BandMeanSquares(f, g, bands);
  const std::string csv = BandMeanSquaresCsv(bands, ms, "(m/s2)2", "m/s2");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "band_index,f_lower_Hz,f_centre_Hz,f_upper_Hz,mean_square_(m/s2)2,rms_m/s2");
  EXPECT_EQ(static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n')), bands.size() + 1);
}

TEST(OctaveBands, InvalidInputsThrowWithMessages) {
  auto message = [](auto&& call) -> std::string {
    try {
      call();
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "no exception";
  };
  EXPECT_NE(message([] { Bands(5.0, 1.0, 10.0); }).find("b = 5 is not supported"), std::string::npos);
  EXPECT_NE(message([] { Bands(3.0, 0.0, 10.0); }).find("0 < f_lo < f_hi"), std::string::npos);
  EXPECT_NE(message([] { Bands(3.0, 10.0, 1.0); }).find("0 < f_lo < f_hi"), std::string::npos);
  EXPECT_NE(message([] { Bands(4.0, 1e-300, 1e300); }).find("more than"), std::string::npos);
  EXPECT_NE(message([] { BandMeanSquaresCsv(Bands(1.0, 1, 10), {1.0}, "u", "v"); }).find("values"),
            std::string::npos);
}

}  // namespace
}  // namespace railfreq::psd
