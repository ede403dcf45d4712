// LATERAL on random track (PSD card): the car body lateral acceleration PSD against an
// independent route — the preset's own deterministic runs, IOPT 1 (per δ0) and IOPT 2 (per
// 2ℓθ0), on their separate one-input-kind models, combined by hand as
// ω⁴ (|H_a|² S_a + |H_c|² S_c); one-component runs against the two-component sum; octave
// band sums; the card's errors.
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "railfreq/tsc/lateral/lateral_deck.h"
#include "railfreq/tsc/lateral/lateral_program.h"
#include "railfreq/psd/spectral_integrals.h"
#include "railfreq/psd/track_spectrum_spec.h"
#include "support/deck_error.h"
#include "support/octave_csv.h"

namespace railfreq::tsc {
namespace {

const std::string kDir = std::string(RAILFREQ_SOURCE_DIR) + "/inputs/lateral";

std::string DeckText() {
  std::ifstream file(kDir + "/tsc_sample_random_erri.deck");
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

// The example deck with `from` replaced by `to` (once; the text must contain it).
LateralInputs Variant(const std::string& from, const std::string& to) {
  std::string text = DeckText();
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return ParseLateralDeck(text, "variant.deck", kDir);
}

std::vector<double> Psd(const report::Results& r, const std::string& variable) {
  for (const auto& c : r.responses) {
    if (c.family == "psd" && c.variable == variable) return c.magnitude;
  }
  ADD_FAILURE() << "no PSD curve " << variable;
  return {};
}

const char* const kPoints[] = {"PSD of lateral acceleration, car body centre",
                               "PSD of lateral acceleration, car body over truck 1",
                               "PSD of lateral acceleration, car body over truck 2"};

TEST(LateralRandomTest, PsdEqualsTheIoptRunsCombinedByHand) {
  const LateralInputs in = ReadLateralDeck(kDir + "/tsc_sample_random_erri.deck");
  ASSERT_EQ(in.iopt, 1);
  const LateralRun alignment = RunLateral(in);
  const LateralRun cross = RunLateral(Variant("IOPT   1", "IOPT   2"));
  const psd::TrackSpec spec = psd::ParseTrackSpec("ERRI:high");
  const psd::TrackSpectrum sa = psd::Spectrum(spec, psd::Irregularity::kAlignment);
  const psd::TrackSpectrum sc = psd::Spectrum(spec, psd::Irregularity::kCrossLevel);
  const double two_l = 2.0 * alignment.model.contact.contact_half_distance_m;
  const double x_truck[] = {0.0, 0.5 * in.truck_centres_m, -0.5 * in.truck_centres_m};
  for (int p = 0; p < 3; ++p) {
    const std::vector<double> g = Psd(alignment.results, kPoints[p]);
    ASSERT_EQ(g.size(), in.frequencies_hz.size());
    for (size_t k = 0; k < g.size(); ++k) {
      const double f = in.frequencies_hz[k], w2 = std::pow(2 * M_PI * f, 2);
      // X4 (row 6) car body lateral, PSI4 (row 7) yaw: y + x ψ at the point.
      const std::complex<double> ha =
          alignment.q_report(6, k) + x_truck[p] * alignment.q_report(7, k);
      const std::complex<double> hc =
          two_l * cross.q_report(6, k) + x_truck[p] * cross.q_report(7, k);
      const double hand = w2 * w2 *
                          (std::norm(ha) * sa.Temporal(f, in.speed_mps) +
                           std::norm(hc) * sc.Temporal(f, in.speed_mps));
      EXPECT_NEAR(g[k], hand, 1e-8 * hand + 1e-300) << kPoints[p] << " at " << f << " Hz";
    }
  }
  const auto& ride = alignment.results.extra["random_response"][0]["ride"];
  ASSERT_EQ(ride.size(), 3u);
  EXPECT_EQ(ride[0]["direction"], "lateral");
  EXPECT_EQ(ride[0]["en14363_limit_m_s2"].get<double>(), 0.5);
  const std::vector<double> g0 = Psd(alignment.results, kPoints[0]);
  EXPECT_NEAR(ride[0]["rms_0_4_10_hz_m_s2"].get<double>(),
              psd::Rms(in.frequencies_hz, g0, 0.4, 10.0), 1e-12);
}

TEST(LateralRandomTest, OneComponentRunsAddUpToTheTwoComponentRun) {
  const report::Results both = RunLateral(ReadLateralDeck(kDir + "/tsc_sample_random_erri.deck")).results;
  const report::Results a = RunLateral(Variant("ERRI:high", "ERRI:high:alignment")).results;
  const report::Results c = RunLateral(Variant("ERRI:high", "ERRI:high:cross-level")).results;
  for (const char* point : kPoints) {
    const std::vector<double> gb = Psd(both, point), ga = Psd(a, point), gc = Psd(c, point);
    ASSERT_EQ(gb.size(), ga.size());
    double share_c = 0.0, total = 0.0;
    for (size_t k = 0; k < gb.size(); ++k) {
      EXPECT_NEAR(gb[k], ga[k] + gc[k], 1e-10 * gb[k] + 1e-300) << point;
      share_c += gc[k];
      total += gb[k];
    }
    EXPECT_GT(share_c, 0.01 * total) << point;   // both components matter
    EXPECT_LT(share_c, 0.99 * total) << point;
  }
  EXPECT_NE(a.extra["random_response"][0]["notes"].dump().find("cross-level is not applied"),
            std::string::npos);
}

TEST(LateralRandomTest, OctaveBandMeanSquaresSumToTheTotalForEveryFraction) {
  const report::Results r = RunLateral(ReadLateralDeck(kDir + "/tsc_sample_random_erri.deck")).results;
  int checked = 0;
  for (const auto& q : r.extra["random_response"][0]["responses"]) {
    const double total = std::pow(q["rms"].get<double>(), 2);
    for (const auto& file : r.extra_files) {
      if (file.name != q["octave_file"].get<std::string>()) continue;
      for (const auto& [fraction, sum] : testing::OctaveMeanSquareSums(file.content)) {
        EXPECT_NEAR(sum, total, 1e-9 * total) << file.name << " " << fraction;
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 3 * 6);
}

TEST(LateralRandomTest, SpecMustProvideAlignmentAndCrossLevelOrNameOne) {
  auto error = [](const std::string& spec) {
    return testing::DeckErrorOf([&] { Variant("ERRI:high", spec); });
  };
  const std::string fra = error("FRA:4");
  EXPECT_NE(fra.find("variant.deck:"), std::string::npos) << fra;
  EXPECT_NE(fra.find("error: PSD value: track spec 'FRA:4' has no cross-level spectrum"),
            std::string::npos)
      << fra;
  EXPECT_NE(fra.find("'FRA:4:alignment'"), std::string::npos) << fra;
  EXPECT_NE(error("ERRI:high:vertical").find("names the vertical component; this program takes "
                                             "alignment and cross-level"),
            std::string::npos);
  EXPECT_EQ(error("FRA:4:alignment"), "<no error>");
  EXPECT_EQ(error("FRA-SEED003:5"), "<no error>");
  EXPECT_NE(error("ERRI:high\nPSDBAND 3 1").find("PSDBAND value 2"), std::string::npos);
}

}  // namespace
}  // namespace railfreq::tsc
