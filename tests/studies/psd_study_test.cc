// railfreq-psd on general vehicle decks: checked against a hand-assembled model, the
// component sum, the band sum, and the per rad/m ↔ per cycle/m conventions end to end.
#include "railfreq/studies/psd_study.h"

#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <string>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "railfreq/psd/octave_bands.h"
#include "railfreq/psd/spectral_integrals.h"
#include "railfreq/psd/track_spectrum.h"
#include "railfreq/general_vehicle/vehicle_deck.h"
#include "support/compare_matrices.h"
#include "support/deck_error.h"
#include "support/program_run.h"
#include "support/suspended_wheelset.h"

namespace railfreq::studies {
namespace {

using testing::CompareRelative;
using testing::DeckErrorOf;

// Two wheelsets under a car body (stable at every speed to 200 m/s): the vertical path is a
// 4-DOF chain (wheelset z on 2 k_n; primary k/c per wheelset, two mirrored bushings at
// y = ±1 m, to the car body point above; car bounce and pitch), decoupled from the lateral
// DOFs (diagonal bushings, no wheelset roll DOF) when the track only rises. The bushings'
// longitudinal stiffness k_x sits 1.05 m below the car body CoM: it adds 4 k_x 1.05² to the
// pitch stiffness (the wheelsets have no x DOF).
constexpr double kSpeed = 30.0, kKn = 1.0e9, kMw = 1500.0, kMc = 30000.0, kIyy = 1.5e6;
constexpr double kK = 2.0e6, kC = 3.0e4, kA = 8.0, kKx = 5.0e6, kDz = 1.5 - 0.45;

std::string TwoAxleDeck(const std::string& psd_card) {
  return "UNITS SI\nSPEED 30\n" + psd_card +
         "\nPSDFREQ 0.2 50 400\n"
         "CONTACT c TYPE=CONICAL LAMBDA=0.2 R0=0.45 L=0.75 F11=1e7 F22=1e7 F23=0 F33=0 KN=1e9\n"
         "BODY car ROLE=CARBODY MASS=30000 IXX=5e4 IYY=1.5e6 IZZ=1.5e6 X=0 Z=1.5 DOF=y+z+roll+pitch+yaw\n"
         "WHEELSET w1 MASS=1500 IXX=800 IYY=100 IZZ=800 X=8 CONTACT=c DOF=y+z+yaw\n"
         "WHEELSET w2 MASS=1500 IXX=800 IYY=100 IZZ=800 X=-8 CONTACT=c DOF=y+z+yaw\n"
         "SPRING p1 A=w1 B=car X=8 Y=1 Z=0.45 KX=5e6 KY=2.5e6 KZ=1e6 CY=1e4 CZ=1.5e4 MIRROR=Y\n"
         "SPRING p2 A=w2 B=car X=-8 Y=1 Z=0.45 KX=5e6 KY=2.5e6 KZ=1e6 CY=1e4 CZ=1.5e4 MIRROR=Y\n"
         "RIDEPOINT front X=8 Z=1.5\nRIDEPOINT centre X=0 Z=1.5\n";
}

PsdRun RunDeck(const std::string& deck_text, const PsdOptions& o = {}) {
  return RunPsd(general_vehicle::ParseVehicleDeck(deck_text, "test.deck"), o);
}

// Normalised comparison of two spectra (relative to the larger's peak).
::testing::AssertionResult SameSpectrum(const std::vector<double>& a, const std::vector<double>& b,
                                        double tol) {
  const Eigen::Map<const Eigen::VectorXd> va(a.data(), a.size()), vb(b.data(), b.size());
  const double peak = std::max(va.cwiseAbs().maxCoeff(), vb.cwiseAbs().maxCoeff());
  if (!(peak > 0.0)) return ::testing::AssertionFailure() << "both spectra are zero";
  return testing::CompareMatrices(va / peak, vb / peak, tol, testing::MatrixCompareType::kAbsolute);
}

TEST(PsdPresetTest, VerticalResponseEqualsTheHandAssembledTwoAxleChain) {
  const PsdRun run = RunDeck(TwoAxleDeck("PSD ERRI:high:vertical"));
  ASSERT_EQ(run.applied.size(), 1u);
  const psd::TrackSpectrum s = psd::Erri(true, psd::Irregularity::kVertical);
  // q = [z_w1, z_w2, z_c, θ_c]; a car-body point at x moves z_c − x θ_c (θ about +y).
  Eigen::Matrix4d m = Eigen::Vector4d(kMw, kMw, kMc, kIyy).asDiagonal();
  Eigen::Matrix4d k = Eigen::Matrix4d::Zero(), c = Eigen::Matrix4d::Zero();
  const double x[2] = {kA, -kA};
  for (int j = 0; j < 2; ++j) {
    Eigen::Vector4d b = Eigen::Vector4d::Zero();   // spring deflection = b · q
    b[j] = -1.0;
    b[2] = 1.0;
    b[3] = -x[j];
    k += kK * b * b.transpose();
    c += kC * b * b.transpose();
    k(j, j) += 2 * kKn;
  }
  k(3, 3) += 4 * kKx * kDz * kDz;
  // Gravity (EQUILIBRIUM ON, the default; g = 9.81): the car's weight rests on the four
  // springs kDz below its centre of mass, whose preload takes m g kDz from the pitch stiffness
  // (the springs' wheelset ends are at the axles: no term there).
  k(3, 3) -= kMc * 9.81 * kDz;
  const double tau2 = 2 * kA / kSpeed;   // the rear wheelset meets the track 2a/V later
  for (size_t i = 0; i < run.frequencies_hz.size(); ++i) {
    const double f = run.frequencies_hz[i], w = 2 * M_PI * f;
    const Eigen::Matrix4cd d = k.cast<std::complex<double>>() - w * w * m.cast<std::complex<double>>() +
                               std::complex<double>(0, w) * c.cast<std::complex<double>>();
    Eigen::Vector4cd rhs = Eigen::Vector4cd::Zero();
    rhs[0] = 2 * kKn;
    rhs[1] = 2 * kKn * std::exp(std::complex<double>(0, -w * tau2));
    const Eigen::Vector4cd q = d.partialPivLu().solve(rhs);
    const double g_front = std::pow(w, 4) * std::norm(q[2] - kA * q[3]) * s.Temporal(f, kSpeed);
    const double g_centre = std::pow(w, 4) * std::norm(q[2]) * s.Temporal(f, kSpeed);
    EXPECT_TRUE(CompareRelative(run.points[0].vertical[i], g_front, 1e-8)) << f << " Hz";
    EXPECT_TRUE(CompareRelative(run.points[1].vertical[i], g_centre, 1e-8)) << f << " Hz";
    EXPECT_LT(run.points[0].lateral[i], 1e-20 * (1.0 + g_front));
  }
  // Point names and positions as given; the wheelset vertical rms equals the track's own
  // (the wheelsets follow the rails at these frequencies, k_n being 1e9 N/m).
  EXPECT_EQ(run.points[0].name, "front");
  const double track_rms = run.components[0].track_rms;
  for (const PsdDofRms& d : run.dof_rms) {
    if (d.dof == "W1.z") {
      EXPECT_TRUE(CompareRelative(d.rms, track_rms, 1e-3)) << d.rms;
    }
  }
}

TEST(PsdPresetTest, LateralResponseEqualsTheHandDerivedSuspendedWheelset) {
  // One wheelset (y, ψ) on ground springs, conical contact with linear creep (f23 = f33 = 0,
  // k_g = k_a = 0) and spin inertia I0, driven by alignment δ and cross-level θ. By hand:
  //   Q_y = −2f22((ẏ + r0θ̇)/V − ψ) − k_y y,
  //   Q_ψ = −2f11ℓ(ℓψ̇/V + λ(y + r0θ − δ)/r0) − k_ψ ψ − I0 (V/r0) θ̇.
  const double m = 1813, iz = 1120, i0 = 100, r0 = 0.46, l = 0.75, lam = 0.2, f11 = 7e6,
               f22 = 6e6, ky = 2e6, kpsi = 4e6, v = 40;
  const std::string deck =
      "UNITS SI\nSPEED 40\nPSD ERRI:high\nPSDFREQ 0.5 40 300\n"
      + testing::suspended_wheelset::DeckCards("", "", "100", " F23=0 F33=0") +
      "RIDEPOINT axle BODY=ws X=0 Z=0.46\n";
  const PsdRun run = RunDeck(deck);
  ASSERT_EQ(run.applied.size(), 2u);   // alignment, cross-level (no vertical DOF)
  EXPECT_FALSE(run.components[0].applied);
  EXPECT_NE(run.components[0].note.find("vertical contact springs"), std::string::npos);
  const psd::TrackSpectrum sa = psd::Erri(true, psd::Irregularity::kAlignment);
  const psd::TrackSpectrum sc = psd::Erri(true, psd::Irregularity::kCrossLevel);
  using cd = std::complex<double>;
  for (size_t i = 0; i < run.frequencies_hz.size(); ++i) {
    const double f = run.frequencies_hz[i], w = 2 * M_PI * f;
    const cd iw(0.0, w);
    Eigen::Matrix2cd d;
    d << -w * w * m + iw * 2.0 * f22 / v + ky, -2 * f22,
        2 * f11 * l * lam / r0, -w * w * iz + iw * 2.0 * f11 * l * l / v + kpsi;
    const Eigen::Vector2cd f_align(0.0, 2 * f11 * l * lam / r0);
    const Eigen::Vector2cd f_cross(-2 * f22 * r0 * iw / v, -2 * f11 * l * lam - i0 * (v / r0) * iw);
    const Eigen::Vector2cd ha = d.partialPivLu().solve(f_align), hc = d.partialPivLu().solve(f_cross);
    const double g = std::pow(w, 4) * (std::norm(ha[0]) * sa.Temporal(f, v) + std::norm(hc[0]) * sc.Temporal(f, v));
    EXPECT_TRUE(CompareRelative(run.points[0].lateral[i], g, 1e-8)) << f << " Hz";
    EXPECT_EQ(run.points[0].vertical[i], 0.0);
  }
}

TEST(PsdPresetTest, TotalIsTheSumOfTheComponentsAndBandsSumToTheTotal) {
  const PsdRun run = RunDeck(TwoAxleDeck("PSD ERRI:low"));
  ASSERT_EQ(run.applied.size(), 3u);   // vertical, alignment, cross-level; gauge reported
  EXPECT_FALSE(run.components[3].applied);
  EXPECT_NE(run.components[3].note.find("gauge variation"), std::string::npos);
  const std::vector<double>& f = run.frequencies_hz;
  for (const PsdPoint& p : run.points) {
    for (int dir = 0; dir < 2; ++dir) {
      const std::vector<double>& total = dir == 0 ? p.vertical : p.lateral;
      std::vector<double> sum(f.size(), 0.0);
      for (const auto& by : dir == 0 ? p.vertical_by_component : p.lateral_by_component) {
        for (size_t i = 0; i < f.size(); ++i) sum[i] += by[i];
      }
      EXPECT_TRUE(SameSpectrum(total, sum, 1e-12)) << p.name << " dir " << dir;
      // The n-th octave bands tile the grid: their mean squares add up to the total.
      for (double b : {1.0, 4.0 / 3, 1.5, 2.0, 3.0, 4.0}) {
        const auto bands = psd::Bands(b, f.front(), f.back());
        double acc = 0.0;
        for (double ms : psd::BandMeanSquares(f, total, bands)) acc += ms;
        EXPECT_TRUE(CompareRelative(acc, psd::MeanSquare(f, total, 0.0, INFINITY), 1e-12)) << b;
      }
    }
  }
  // Alignment and cross-level move the car body laterally.
  EXPECT_GT(run.points[1].lateral_rms, 0.0);
}

TEST(PsdPresetTest, SpectrumPerRadianOrPerCycleGivesTheSameResponse) {
  // The ERRI high vertical spectrum written as two tables, S(n) per cycle/m and S(Ω) per
  // rad/m at the same wavelengths: the ride results agree to round-off (log-log
  // interpolation is invariant under the scaling Ω = 2πn).
  const std::filesystem::path dir = testing::ScratchDirectory("psd_units");
  const psd::TrackSpectrum s = psd::Erri(true, psd::Irregularity::kVertical);
  std::ofstream per_n(dir / "per_n.psd"), per_omega(dir / "per_omega.psd");
  per_n << "# ERRI high vertical\nn_cycles_per_m s_per_cycle_per_m\n";
  per_omega << "omega_rad_per_m s_per_rad_per_m\n";
  per_n.precision(17);
  per_omega.precision(17);
  for (int i = 0; i <= 200; ++i) {
    const double n = 1e-3 * std::pow(10.0, 4.0 * i / 200.0);   // 1e-3 … 10 cycles/m
    per_n << n << " " << s.PerCyclePerMetre(n) << "\n";
    per_omega << 2 * M_PI * n << " " << s.PerRadPerMetre(2 * M_PI * n) << "\n";
  }
  per_n.close();
  per_omega.close();
  PsdOptions a, b;
  a.track_spec = "TABLE:" + (dir / "per_n.psd").string();
  b.track_spec = "TABLE:" + (dir / "per_omega.psd").string();
  const PsdRun ra = RunDeck(TwoAxleDeck("PSD ERRI:high"), a), rb = RunDeck(TwoAxleDeck("PSD ERRI:high"), b);
  ASSERT_EQ(ra.points.size(), rb.points.size());
  for (size_t p = 0; p < ra.points.size(); ++p) {
    EXPECT_TRUE(CompareRelative(ra.points[p].vertical_rms, rb.points[p].vertical_rms, 1e-9));
    EXPECT_TRUE(CompareRelative(ra.ride.points[p].wb_vertical_rms_m_s2,
                                rb.ride.points[p].wb_vertical_rms_m_s2, 1e-9));
  }
  // And the table reproduces the closed form it was sampled from (within the log-log
  // interpolation error of 50 points per decade).
  const PsdRun rc = RunDeck(TwoAxleDeck("PSD ERRI:high:vertical"));
  EXPECT_TRUE(CompareRelative(ra.points[0].vertical_rms, rc.points[0].vertical_rms, 1e-3));
  std::filesystem::remove_all(dir);
}

TEST(PsdPresetTest, AnUnstableSystemIsFlagged) {
  // The two-axle car at 30 m/s is stable (no warning); with the primary bushings on the
  // centre line and no longitudinal stiffness it is not (railfreq-stability: car body lower
  // sway unstable from 10.0 m/s).
  EXPECT_TRUE(RunDeck(TwoAxleDeck("PSD ERRI:high")).warnings.empty());
  std::string deck = TwoAxleDeck("PSD ERRI:high");
  const std::string stable = "Y=1 Z=0.45 KX=5e6 KY=2.5e6 KZ=1e6 CY=1e4 CZ=1.5e4 MIRROR=Y";
  for (int i = 0; i < 2; ++i) {
    deck.replace(deck.find(stable), stable.size(), "Z=0.45 KY=5e6 KZ=2e6 CY=1e4 CZ=3e4 KROLL=1e6 KYAW=1e6");
  }
  const PsdRun run = RunDeck(deck);
  ASSERT_FALSE(run.warnings.empty());
  EXPECT_NE(run.warnings[0].find("UNSTABLE"), std::string::npos) << run.warnings[0];
}

TEST(PsdPresetTest, CommandLineOverridesTheDeck) {
  PsdOptions o;
  o.track_spec = "ERRI:low:vertical";
  o.speed_mps = 20.0;
  const PsdRun run = RunDeck(TwoAxleDeck("PSD ERRI:high"), o);
  EXPECT_EQ(run.spec_text, "ERRI:low:vertical");
  EXPECT_EQ(run.speed_mps, 20.0);
  EXPECT_EQ(run.applied.size(), 1u);
}

TEST(PsdPresetTest, BadCardsAreLocated) {
  std::string deck = TwoAxleDeck("PSD ERRI:medium");
  EXPECT_EQ(DeckErrorOf([&] { RunDeck(deck); }).rfind("test.deck:3:5: error: PSD value: ", 0), 0u)
      << DeckErrorOf([&] { RunDeck(deck); });
  deck = TwoAxleDeck("PSD ERRI:low") + "OCTAVE 1/5\n";
  EXPECT_NE(DeckErrorOf([&] { general_vehicle::ParseVehicleDeck(deck, "test.deck"); }).find("test.deck:13:8: error: OCTAVE value"),
            std::string::npos)
      << DeckErrorOf([&] { general_vehicle::ParseVehicleDeck(deck, "test.deck"); });
  deck = TwoAxleDeck("PSD ERRI:low") + "RIDEPOINT rear BODY=nobody X=-8\n";
  EXPECT_NE(DeckErrorOf([&] { general_vehicle::ParseVehicleDeck(deck, "test.deck"); }).find("RIDEPOINT BODY: no body named 'NOBODY'"),
            std::string::npos)
      << DeckErrorOf([&] { general_vehicle::ParseVehicleDeck(deck, "test.deck"); });
  deck = TwoAxleDeck("PSD ERRI:low");
  deck.replace(deck.find("PSDFREQ 0.2 50 400"), 18, "PSDFREQ 10 1");
  EXPECT_NE(DeckErrorOf([&] { general_vehicle::ParseVehicleDeck(deck, "test.deck"); }).find("PSDFREQ value 2: f2 must be > f1"),
            std::string::npos)
      << DeckErrorOf([&] { general_vehicle::ParseVehicleDeck(deck, "test.deck"); });
  // No spectrum, no speed: clear errors.
  const general_vehicle::VehicleInputs no_psd = general_vehicle::ParseVehicleDeck(TwoAxleDeck(""), "test.deck");
  EXPECT_THROW(RunPsd(no_psd), std::invalid_argument);
  std::string no_speed = TwoAxleDeck("PSD ERRI:low");
  no_speed.replace(no_speed.find("SPEED 30\n"), 9, "");
  EXPECT_THROW(RunPsd(general_vehicle::ParseVehicleDeck(no_speed, "test.deck")), std::invalid_argument);
  // A spectrum with only a gauge component drives nothing.
  PsdOptions gauge;
  gauge.track_spec = "ERRI:low:gauge";
  EXPECT_THROW(RunPsd(general_vehicle::ParseVehicleDeck(TwoAxleDeck(""), "test.deck"), gauge), std::invalid_argument);
}

TEST(PsdPresetTest, ResultsCarryTheRideTableAndOctaveFiles) {
  const PsdRun run = RunDeck(TwoAxleDeck("PSD ERRI:high,scale=2 LAMBDA=1:200"));
  EXPECT_EQ(run.spec_text, "ERRI:high,scale=2,lambda=1:200");
  const report::Results res = PsdResults(run);
  EXPECT_EQ(res.extra["ride"]["points"].size(), 2u);
  EXPECT_TRUE(res.extra["random_response"]["conventions"].get<std::string>().find("one-sided") !=
              std::string::npos);
  int csv = 0, svg = 0;
  for (const auto& f : res.extra_files) {
    csv += f.name.size() > 4 && f.name.substr(f.name.size() - 4) == ".csv";
    svg += f.name.size() > 4 && f.name.substr(f.name.size() - 4) == ".svg";
  }
  EXPECT_EQ(csv, 4);   // 2 points × (vertical, lateral)
  EXPECT_EQ(svg, 4);
  // The chosen band (PSDBAND default 0.4–10 Hz) is a part of the whole band.
  EXPECT_LT(run.points[0].vertical_band_rms, run.points[0].vertical_rms);
  EXPECT_TRUE(CompareRelative(run.points[0].vertical_band_rms,
                              psd::Rms(run.frequencies_hz, run.points[0].vertical, 0.4, 10.0), 1e-15));
  // scale=2 doubles every PSD of a linear system.
  const PsdRun one = RunDeck(TwoAxleDeck("PSD ERRI:high LAMBDA=1:200"));
  EXPECT_TRUE(CompareRelative(run.points[0].vertical_rms, std::sqrt(2.0) * one.points[0].vertical_rms, 1e-12));
}

}  // namespace
}  // namespace railfreq::studies
