// HALF on random track (PSD card): the PSDs against an independent assembly from per-wheel
// responses (unit irregularity under one wheelset, then Σ_j H_j e^{−iωτ_j} by hand); the
// very stiff track against the rigid-track half car in closed form; octave band sums; errors.
#include <cmath>
#include <complex>
#include <string>

#include <Eigen/LU>
#include <gtest/gtest.h>

#include "railfreq/analysis/track_coupled_response.h"
#include "railfreq/tsc/half/half_deck.h"
#include "railfreq/tsc/half/half_program.h"
#include "railfreq/psd/spectral_integrals.h"
#include "railfreq/psd/track_spectrum_spec.h"
#include "support/deck_error.h"
#include "support/octave_csv.h"

namespace railfreq::tsc {
namespace {

using Complex = std::complex<double>;

const std::string kDir = std::string(RAILFREQ_SOURCE_DIR) + "/inputs/half/";

const report::ResponseCurve* PsdCurve(const report::Results& r, const std::string& variable) {
  for (const auto& c : r.responses) {
    if (c.family == "psd" && c.variable == variable) return &c;
  }
  return nullptr;
}

TEST(HalfRandomTest, PsdsEqualTheSumOverWheelsOfDelayedUnitResponses) {
  const HalfInputs in = ReadHalfDeck(kDir + "passenger_amfleet_random_fra.deck");
  ASSERT_EQ(in.random_track.spec, "FRA:4");
  const HalfRun run = RunHalf(in);
  const std::vector<double>& f = in.frequencies_hz;
  // The same vehicle and rail compliance, one wheelset excited at a time (no delays).
  analysis::TrackCoupling coupling;
  coupling.wheel_displacement = Eigen::MatrixXd::Zero(2, run.system.num_dofs());
  for (int j = 0; j < 2; ++j) coupling.wheel_displacement(j, run.model.wheels[j]) = 1.0;
  coupling.compliance = [&](double w) {
    size_t k = 0;
    for (size_t i = 1; i < f.size(); ++i) {
      if (std::abs(2 * M_PI * f[i] - w) < std::abs(2 * M_PI * f[k] - w)) k = i;
    }
    Eigen::Matrix2cd g;
    g << run.compliance[k].g11, run.compliance[k].g12, run.compliance[k].g12, run.compliance[k].g11;
    return Eigen::MatrixXcd(0.5 * g);
  };
  std::vector<analysis::CoupledFrequencyResponse> unit;
  for (int j = 0; j < 2; ++j) {
    unit.push_back(analysis::SolveCoupledFrequencyResponse(run.system, coupling, f, [j](double) {
      Eigen::VectorXcd v = Eigen::VectorXcd::Zero(2);
      v[j] = 1.0;
      return v;
    }));
    ASSERT_TRUE(unit.back().ok());
  }
  const psd::TrackSpectrum s =
      psd::Spectrum(psd::ParseTrackSpec("FRA:4"), psd::Irregularity::kVertical);
  const report::ResponseCurve* acc = PsdCurve(run.results, "PSD of vertical acceleration, half car body y1");
  const report::ResponseCurve* force = PsdCurve(run.results, "PSD of wheel-rail force F2 (wheelset)");
  const report::ResponseCurve* defl = PsdCurve(run.results, "PSD of rail deflection delta1");
  ASSERT_NE(acc, nullptr);
  ASSERT_NE(force, nullptr);
  ASSERT_NE(defl, nullptr);
  for (size_t k = 0; k < f.size(); ++k) {
    const double w = 2 * M_PI * f[k];
    const Complex delay = std::exp(Complex(0, -w * in.wheelbase_m / in.speed_mps));
    const double st = s.Temporal(f[k], in.speed_mps);
    const int y1 = run.model.body;
    const double g_acc =
        std::pow(w, 4) * std::norm(unit[0].vehicle.q(y1, k) + delay * unit[1].vehicle.q(y1, k)) * st;
    const double g_force = std::norm(unit[0].force(1, k) + delay * unit[1].force(1, k)) * st;
    const double g_defl = std::norm(unit[0].deflection(0, k) + delay * unit[1].deflection(0, k)) * st;
    EXPECT_NEAR(acc->magnitude[k], g_acc, 1e-8 * g_acc + 1e-300) << f[k];
    EXPECT_NEAR(force->magnitude[k], g_force, 1e-8 * g_force + 1e-300) << f[k];
    EXPECT_NEAR(defl->magnitude[k], g_defl, 1e-8 * g_defl + 1e-300) << f[k];
  }
  const auto& e = run.results.extra["random_response"][0];
  EXPECT_EQ(e["ride"].size(), 1u);
  EXPECT_NEAR(e["ride"][0]["rms_m_s2"].get<double>(), psd::Rms(f, acc->magnitude, 0, INFINITY), 1e-12);
}

// Track modulus × 1e6: the wheelsets follow the irregularity, and the half car body y1 is
// the two-mass system M1 (on K1, C1) – M2 (on K2 to the mean (v1 + v2)/2 of the wheelsets):
//   [K1 + iωC1 − ω²M1, −(K1 + iωC1); −(K1 + iωC1), K1 + iωC1 + K2 − ω²M2] [y1; y2] = [0; K2 u].
TEST(HalfRandomTest, VeryStiffTrackGivesTheRigidTrackHalfCar) {
  std::string text = "UNITS US\nPARAM u 2500.0e6\nPARAM zeta 0.1\nPARAM lt 21.0\nINCLUDE " + kDir +
                     "us_track_132re_wood.inc\nW1 41000\nW2 7000\nW 3500\nK1 4200\nK2 36000\n"
                     "BETA 0.1\nL 102\nV 80\nFREQ 0.3 40 200\nPSD FRA:4\n";
  const HalfInputs in = ParseHalfDeck(text, "stiff.deck");
  const HalfRun run = RunHalf(in);
  const psd::TrackSpectrum s =
      psd::Spectrum(psd::ParseTrackSpec("FRA:4"), psd::Irregularity::kVertical);
  const report::ResponseCurve* acc = PsdCurve(run.results, "PSD of vertical acceleration, half car body y1");
  ASSERT_NE(acc, nullptr);
  const double m1 = in.half_body_mass_kg, m2 = in.truck_mass_kg;
  const double k1 = in.secondary_stiffness_n_per_m, k2 = in.primary_stiffness_n_per_m;
  const double c1 = 2 * in.vehicle_damping_ratio * std::sqrt(k1 * m1);
  std::vector<double> hand(in.frequencies_hz.size());
  for (size_t k = 0; k < hand.size(); ++k) {
    const double f = in.frequencies_hz[k], w = 2 * M_PI * f;
    const Complex u = 0.5 * (1.0 + std::exp(Complex(0, -w * in.wheelbase_m / in.speed_mps)));
    const Complex z1(k1, w * c1);
    Eigen::Matrix2cd d;
    d << z1 - w * w * m1, -z1, -z1, z1 + k2 - w * w * m2;
    const Eigen::Vector2cd y = d.partialPivLu().solve(Eigen::Vector2cd(0, k2 * u));
    hand[k] = std::pow(w, 4) * std::norm(y[0]) * s.Temporal(f, in.speed_mps);
  }
  double peak = 0.0;
  for (double g : hand) peak = std::max(peak, g);
  for (size_t k = 0; k < hand.size(); ++k) {
    EXPECT_NEAR(acc->magnitude[k], hand[k], 1e-3 * hand[k] + 1e-6 * peak) << in.frequencies_hz[k];
  }
  const double rms_hand = psd::Rms(in.frequencies_hz, hand, 0, INFINITY);
  EXPECT_NEAR(run.results.extra["random_response"][0]["ride"][0]["rms_m_s2"].get<double>(),
              rms_hand, 1e-4 * rms_hand);
}

TEST(HalfRandomTest, OctaveBandMeanSquaresSumToTheTotalForEveryFraction) {
  const HalfRun run = RunHalf(ReadHalfDeck(kDir + "passenger_amfleet_random_fra.deck"));
  int checked = 0;
  for (const auto& r : run.results.extra["random_response"][0]["responses"]) {
    const double total = std::pow(r["rms"].get<double>(), 2);
    for (const auto& file : run.results.extra_files) {
      if (file.name != r["octave_file"].get<std::string>()) continue;
      for (const auto& [fraction, sum] : testing::OctaveMeanSquareSums(file.content)) {
        EXPECT_NEAR(sum, total, 1e-9 * total) << file.name << " " << fraction;
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 12 * 6);   // y1…y4 accelerations and displacements, F1, F2, δ1, δ2
}

TEST(HalfRandomTest, PsdNeedsTheSpeedAndAVerticalSpectrum) {
  const std::string base = "UNITS US\nPARAM u 2500.0\nPARAM zeta 0.1\nPARAM lt 21.0\nINCLUDE " +
                           kDir + "us_track_132re_wood.inc\nW1 41000\nW2 7000\nW 3500\nK1 4200\n"
                           "K2 36000\nBETA 0.1\nL 102\nFREQ 0.3 40 20\n";
  auto error = [&](const std::string& extra) {
    return testing::DeckErrorOf([&] { ParseHalfDeck(base + extra, "h.deck"); });
  };
  EXPECT_EQ(error("LAMBDA 40\nPSD FRA:4\n"),
            "h.deck:15:1: error: PSD: a random response needs a constant speed (give V (IFV 2), "
            "not LAMBDA)");
  EXPECT_EQ(error("V 80\nPSD FRA:4:alignment\n"),
            "h.deck:15:5: error: PSD value: track spec 'FRA:4:alignment' names the alignment "
            "component; this program takes vertical");
  EXPECT_EQ(error("V 80\nPSD ERRI:high\n"), "<no error>");
}

}  // namespace
}  // namespace railfreq::tsc
