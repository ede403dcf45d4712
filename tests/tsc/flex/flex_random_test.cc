// FLEX on random track (PSD card): the car body acceleration PSD against an independent
// route (FLEX's own harmonic response per unit v0, (2πf)⁴|H|²S_t by hand); the flexible car
// with a very stiff bending mode against FULL's rigid car; octave band sums against the
// total; and the card's errors.
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "railfreq/deck/deck_error.h"
#include "railfreq/model/attachment.h"
#include "railfreq/tsc/flex/flex_deck.h"
#include "railfreq/tsc/flex/flex_program.h"
#include "railfreq/tsc/full/full_deck.h"
#include "railfreq/tsc/full/full_program.h"
#include "railfreq/psd/spectral_integrals.h"
#include "railfreq/psd/track_spectrum_spec.h"
#include "support/deck_error.h"
#include "support/octave_csv.h"

namespace railfreq::tsc {
namespace {

const std::string kDeck =
    std::string(RAILFREQ_SOURCE_DIR) + "/inputs/flex/metroliner_random_erri.deck";

const report::ResponseCurve* PsdCurve(const report::Results& r, const std::string& variable) {
  for (const auto& c : r.responses) {
    if (c.family == "psd" && c.variable == variable) return &c;
  }
  return nullptr;
}

TEST(FlexRandomTest, CgAccelerationPsdEqualsTheHarmonicResponseByHand) {
  const FlexInputs in = ReadFlexDeck(kDeck);
  ASSERT_EQ(in.random_track.spec, "ERRI:high");
  const FlexRun run = RunFlex(in);
  ASSERT_EQ(run.frequencies_hz, in.frequencies_hz);   // no eccentricity frequency added
  const psd::TrackSpectrum s =
      psd::Spectrum(psd::ParseTrackSpec("ERRI:high"), psd::Irregularity::kVertical);
  const Eigen::RowVectorXd cg =
      run.model.vehicle.Kinematics(model::Attachment::BodyPoint(run.model.car, {0, 0, 0})).Jq.row(2);
  const report::ResponseCurve* curve =
      PsdCurve(run.results, "PSD of vertical acceleration, car body at the CG");
  ASSERT_NE(curve, nullptr);
  for (size_t k = 0; k < in.frequencies_hz.size(); ++k) {
    const double f = in.frequencies_hz[k];
    const double hand =
        std::pow(2 * M_PI * f, 4) * std::norm((cg * run.q.col(k))(0)) * s.Temporal(f, in.speed_mps);
    EXPECT_NEAR(curve->magnitude[k], hand, 1e-9 * hand + 1e-30) << f;
  }
  // The ride table's rms is that PSD's integral, the band rms its 0.4–10 Hz part.
  const auto& e = run.results.extra["random_response"][0];
  EXPECT_NEAR(e["ride"][0]["rms_m_s2"].get<double>(),
              psd::Rms(in.frequencies_hz, curve->magnitude, 0, INFINITY), 1e-12);
  EXPECT_NEAR(e["ride"][0]["rms_0_4_10_hz_m_s2"].get<double>(),
              psd::Rms(in.frequencies_hz, curve->magnitude, 0.4, 10.0), 1e-12);
  EXPECT_EQ(e["responses"].size(), 4u);   // CG, two trucks, transformer
}

// A bending mode at 3 kHz leaves the rigid car: FULL with the same car (RHO = LL/√12 as
// INCODE 1's I2 = M2 LL²/12, A2 = 2A) gives the same PSDs at the centre and over the trucks.
TEST(FlexRandomTest, VeryStiffBendingModeGivesFullsRigidCar) {
  const double ll = 25.9, d = 3.886, a = 0.5 * (ll - 2 * d);
  const std::string car = fmt::format(
      "UNITS SI\nL 2.59\nW1 5443\nW2 49895\nK1 6.655e6\nK2 1.0945e6\nFREQ 0.1 30 300\nPSD "
      "ERRI:high\n");
  const FlexInputs flex = ParseFlexDeck(
      car + fmt::format("LL {}\nXBAR {}\nD {}\nA {:.17g}\nB 1\nWT 0\nKT 0\nBETAT 0\nBETA2 0.2\n"
                        "VLTEST 1\nVORLAM 40\nG 9.80665\nINCODE 1\nFB 3000\n",
                        ll, 0.5 * ll, d, a),
      "flex.deck");
  const FullInputs full = ParseFullDeck(
      car + fmt::format("V 40\nA2 {:.17g}\nRHO {:.17g}\nBETA 0.2\n", 2 * a, ll / std::sqrt(12.0)),
      "full.deck");
  const report::Results rf = RunFlex(flex).results, rr = RunFull(full).results;
  const std::pair<const char*, const char*> pairs[] = {
      {"PSD of vertical acceleration, car body at the CG",
       "PSD of vertical acceleration, car body centre"},
      {"PSD of vertical acceleration, car body over truck 1",
       "PSD of vertical acceleration, car body over truck 1"},
      {"PSD of vertical acceleration, car body over truck 2",
       "PSD of vertical acceleration, car body over truck 2"}};
  for (const auto& [fv, rv] : pairs) {
    const report::ResponseCurve* cf = PsdCurve(rf, fv);
    const report::ResponseCurve* cr = PsdCurve(rr, rv);
    ASSERT_NE(cf, nullptr) << fv;
    ASSERT_NE(cr, nullptr) << rv;
    double peak = 0.0;
    for (double g : cr->magnitude) peak = std::max(peak, g);
    for (size_t k = 0; k < cr->magnitude.size(); ++k) {
      EXPECT_NEAR(cf->magnitude[k], cr->magnitude[k], 1e-3 * cr->magnitude[k] + 1e-6 * peak)
          << fv << " at " << flex.frequencies_hz[k] << " Hz";
    }
    const double rms_f = psd::Rms(flex.frequencies_hz, cf->magnitude, 0, INFINITY);
    const double rms_r = psd::Rms(full.frequencies_hz, cr->magnitude, 0, INFINITY);
    EXPECT_NEAR(rms_f, rms_r, 1e-4 * rms_r) << fv;
  }
}

TEST(FlexRandomTest, OctaveBandMeanSquaresSumToTheTotalForEveryFraction) {
  const FlexInputs in = ReadFlexDeck(kDeck);
  const FlexRun run = RunFlex(in);
  const auto& responses = run.results.extra["random_response"][0]["responses"];
  int checked = 0;
  for (const auto& r : responses) {
    const double total = std::pow(r["rms"].get<double>(), 2);
    for (const auto& file : run.results.extra_files) {
      if (file.name != r["octave_file"].get<std::string>()) continue;
      const auto sums = testing::OctaveMeanSquareSums(file.content);
      ASSERT_EQ(sums.size(), 6u);
      for (const auto& [fraction, sum] : sums) {
        EXPECT_NEAR(sum, total, 1e-9 * total) << file.name << " " << fraction;
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 24);
}

// With ECCEN the eccentricity frequency FW joins the grid; the random response (track input
// only) is evaluated on that grid too, and the results stay consistent.
TEST(FlexRandomTest, EccentricityRunsKeepOneFrequencyGrid) {
  std::ifstream file(std::string(RAILFREQ_SOURCE_DIR) + "/inputs/flex/incode1_uniform.deck");
  std::stringstream text;
  text << file.rdbuf() << "\nPSD ERRI:low\n";
  const FlexInputs in = ParseFlexDeck(text.str(), "ecc.deck",
                                      std::string(RAILFREQ_SOURCE_DIR) + "/inputs/flex");
  const FlexRun run = RunFlex(in);
  ASSERT_GE(run.eccentricity_index, 0);
  EXPECT_NO_THROW(report::ValidateResults(run.results));
  const report::ResponseCurve* curve =
      PsdCurve(run.results, "PSD of vertical acceleration, car body at the CG");
  ASSERT_NE(curve, nullptr);
  EXPECT_EQ(curve->magnitude.size(), run.frequencies_hz.size());
}

TEST(FlexRandomTest, CardErrorsNameTheCard) {
  const std::string base = std::string("UNITS US\nINCLUDE ") + RAILFREQ_SOURCE_DIR +
                           "/inputs/flex/metroliner_car.inc\nB 42.5\nWT 0\nKT 0\nBETAT 0\n"
                           "INCODE 1\nFB 9\nFREQ 0.1 30 50\n";
  auto error = [&](const std::string& extra) {
    return testing::DeckErrorOf([&] { ParseFlexDeck(base + extra, "p.deck"); });
  };
  EXPECT_EQ(error("VLTEST 2\nVORLAM 500\nPSD ERRI:high\n"),
            "p.deck:12:1: error: PSD: a random response needs a constant speed (VLTEST = 1, not "
            "2: VORLAM a speed, not a wavelength)");
  EXPECT_EQ(error("VLTEST 1\nVORLAM 60\nPSD ERRI:medium\n"),
            "p.deck:12:5: error: PSD value: track spec 'ERRI:medium': expected ERRI:low or "
            "ERRI:high, got 'ERRI:medium'");
  EXPECT_EQ(error("VLTEST 1\nVORLAM 60\nPSD FRA:4:alignment\n"),
            "p.deck:12:5: error: PSD value: track spec 'FRA:4:alignment' names the alignment "
            "component; this program takes vertical");
  EXPECT_EQ(error("VLTEST 1\nVORLAM 60\nPSDBAND 0.4 10\n"),
            "p.deck:12:1: error: PSDBAND: card not used without PSD");
  EXPECT_NE(error("VLTEST 1\nVORLAM 60\nPSD ERRI:high\nPSDBAND 10 0.4\n").find("PSDBAND value 2"),
            std::string::npos);
  EXPECT_EQ(error("VLTEST 1\nVORLAM 60\nPSD SNCF:poor\n"), "<no error>");
}

}  // namespace
}  // namespace railfreq::tsc
