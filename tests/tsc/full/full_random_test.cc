// FULL on random track (PSD card): the car body acceleration PSD against an independent
// route — analysis::SolveRandomResponse on FULL's linear system with the spectrum applied
// to the four delayed wheel inputs — and the 1/3-octave mean squares against the total.
#include <cmath>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "railfreq/analysis/random_response.h"
#include "railfreq/deck/deck_error.h"
#include "railfreq/tsc/full/full_deck.h"
#include "railfreq/tsc/full/full_program.h"
#include "railfreq/psd/spectral_integrals.h"
#include "railfreq/psd/track_spectrum_spec.h"

namespace railfreq::tsc {
namespace {

TEST(FullRandomTest, AccelerationPsdEqualsTheRandomResponseEngine) {
  const FullInputs in = ReadFullDeck(std::string(RAILFREQ_SOURCE_DIR) +
                                     "/inputs/full/intercity_1970s_random_erri.deck");
  ASSERT_EQ(in.psd_spec, "ERRI:high");
  const FullRun run = RunFull(in);
  const psd::TrackSpectrum spectrum =
      psd::Spectrum(psd::ParseTrackSpec("ERRI:high"), psd::Irregularity::kVertical);
  const FullCase& c = run.cases.at(0);
  const FullModel fm = BuildFullModel(in, c.beta);
  analysis::RandomOutput centre{{"centre", Eigen::RowVectorXd::Zero(c.system.num_dofs()), {}}, 2};
  centre.map.Cq[fm.car_z] = 1.0;
  const analysis::RandomResponse r = analysis::SolveRandomResponse(
      c.system, {centre}, in.frequencies_hz,
      {{"vertical", Eigen::VectorXd::Ones(c.system.num_inputs()),
        [&](double f) { return spectrum.Temporal(f, in.speed_mps); }}},
      in.speed_mps);
  ASSERT_TRUE(r.ok()) << r.message;
  const report::ResponseCurve* curve = nullptr;
  for (const auto& rc : run.results.responses) {
    if (rc.family == "psd" && rc.beta == c.beta && rc.variable.find("centre") != std::string::npos) {
      curve = &rc;
    }
  }
  ASSERT_NE(curve, nullptr);
  for (size_t k = 0; k < in.frequencies_hz.size(); ++k) {
    EXPECT_NEAR(curve->magnitude[k], r.psd(0, k), 1e-9 * r.psd(0, k) + 1e-30) << in.frequencies_hz[k];
  }
  // The ride table's rms is the integral of that PSD.
  const auto& ride = run.results.extra["random_response"][0]["ride"][0];
  const std::vector<double> g(r.psd.row(0).data(), r.psd.row(0).data() + r.psd.cols());
  EXPECT_NEAR(ride["rms_m_s2"].get<double>(), psd::Rms(in.frequencies_hz, g, 0.0, INFINITY), 1e-12);
}

// The 1/3-octave bands cover the run's band: their mean squares add up to the total.
TEST(FullRandomTest, OctaveBandMeanSquaresSumToTheTotal) {
  const FullInputs in = ReadFullDeck(std::string(RAILFREQ_SOURCE_DIR) +
                                     "/inputs/full/intercity_1970s_random_erri.deck");
  const FullRun run = RunFull(in);
  const auto& ride = run.results.extra["random_response"][0]["ride"][0];
  const double total = std::pow(ride["rms_m_s2"].get<double>(), 2);
  const core::OutputFile* csv = nullptr;
  for (const auto& f : run.results.extra_files) {
    if (f.name == "beta0.05_octaves.csv") csv = &f;
  }
  ASSERT_NE(csv, nullptr);
  std::istringstream lines(csv->content);
  std::string line;
  std::getline(lines, line);   // header
  double sum = 0.0;
  while (std::getline(lines, line)) {
    std::istringstream fields(line);
    std::string cell;
    for (int i = 0; i < 5 && std::getline(fields, cell, ','); ++i) {
      if (i == 4) sum += std::stod(cell);
    }
  }
  EXPECT_NEAR(sum, total, 1e-8 * total);
}

TEST(FullRandomTest, PsdNeedsAConstantSpeedAndAValidSpec) {
  const std::string base = std::string("UNITS US\nINCLUDE ") + RAILFREQ_SOURCE_DIR +
                           "/inputs/full/amfleet_car.inc\nFREQ 0.1 30 50\n";
  EXPECT_THROW(ParseFullDeck(base + "LAMBDA 468\nPSD ERRI:high\n", "p.deck"), deck::DeckError);
  const FullInputs in = ParseFullDeck(base + "V 80\nPSD ERRI:medium\n", "p.deck");
  EXPECT_THROW(RunFull(in), deck::DeckError);
}

}  // namespace
}  // namespace railfreq::tsc
