// railfreq-timesim's preset: decay measurement, the linear-contact decay against the
// eigenvalue, and a wheelset set following a lateral track shift.
#include "railfreq/studies/timesim_study.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <iostream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "railfreq/general_vehicle/curving_equilibrium.h"
#include "railfreq/general_vehicle/vehicle_deck.h"
#include "support/compare_matrices.h"
#include "support/deck_error.h"
#include "support/suspended_wheelset.h"

namespace railfreq::studies {
namespace {

using testing::CompareRelative;

std::string Input(const std::string& rel) { return std::string(RAILFREQ_SOURCE_DIR) + "/inputs/" + rel; }

TEST(TimesimPresetTest, MeasureDecayRecoversFrequencyAndDampingOfASampledDecay) {
  // y = e^{−ζωt} cos(ω_d t), sampled 40 times a period: the parabolic maxima give f and ζ.
  const double f = 2.5, zeta = 0.04, w = 2 * M_PI * f / std::sqrt(1 - zeta * zeta);
  std::vector<double> t, y;
  for (int k = 0; k <= 400; ++k) {
    t.push_back(k / (40.0 * f));
    y.push_back(std::exp(-zeta * w * t.back()) * std::cos(2 * M_PI * f * t.back()));
  }
  double fm = 0, zm = 0;
  int n = 0;
  ASSERT_TRUE(MeasureDecay(t, y, &fm, &zm, &n));
  EXPECT_EQ(n, 9);   // interior maxima at 1…9 periods (the record's end points are not maxima)
  EXPECT_TRUE(CompareRelative(fm, f, 1e-4)) << fm;
  EXPECT_TRUE(CompareRelative(zm, zeta, 1e-3)) << zm;
  EXPECT_FALSE(MeasureDecay({0, 1, 2}, {0, 1, 0}, &fm, &zm, &n));
}

TEST(TimesimPresetTest, LinearContactDecayMatchesTheEigenvalue) {
  // The suspended wheelset on linear creep at 50 m/s (its Routh–Hurwitz critical speed is
  // 64.84 m/s): the free decay of its least-damped mode in the time domain has the
  // eigenvalue's frequency and damping (linear model: only integration and sampling error).
  TimesimOptions o;
  o.compare_decay = true;
  const TimesimRun run = RunTimesim(general_vehicle::ReadVehicleDeck(Input("stability/suspended_wheelset.deck")), o);
  ASSERT_TRUE(run.decay.has_value());
  const DecayComparison& d = *run.decay;
  EXPECT_GE(d.cycles, 6);
  EXPECT_TRUE(CompareRelative(d.measured_frequency_hz, d.linear_frequency_hz, 1e-3))
      << d.measured_frequency_hz << " vs " << d.linear_frequency_hz;
  EXPECT_TRUE(CompareRelative(d.measured_damping_ratio, d.linear_damping_ratio, 1e-2))
      << d.measured_damping_ratio << " vs " << d.linear_damping_ratio;
}

TEST(TimesimPresetTest, ARunWithoutTrackInputStaysAtTheStaticEquilibrium) {
  // Manchester vehicle 1 with the nonlinear profile contact under gravity, no track input:
  // the run starts at the static equilibrium the linear analyses use, and stays there.
  std::ifstream file(Input("stability/manchester_vehicle1.deck"));
  std::stringstream text;
  text << file.rdbuf() << "\nDURATION 0.5\n";
  const TimesimRun run = RunTimesim(
      general_vehicle::ParseVehicleDeck(text.str(), "rest.deck", Input("stability")));
  ASSERT_TRUE(run.equilibrium.value("enabled", false));
  // m or rad, from the equilibrium; but for the static spin creep forces' vertical components
  // (2 F_t sin δ0 ≈ 36 N per wheelset, not in the static equilibrium at V = 0), which lift
  // each wheelset by about 36 N / (2 k_n) = 1.3e-8 m.
  EXPECT_LT(run.q.cwiseAbs().maxCoeff(), 5e-8);
}

TEST(TimesimPresetTest, VehicleFollowsALateralTrackShift) {
  // The LATERAL sample vehicle (general deck, wheelsets on creep, no ground springs) after a
  // 5 mm alignment shift: every body ends on the shifted centre line (y − δ → 0).
  std::ifstream file(Input("stability/lateral_15dof.deck"));
  std::stringstream text;
  text << file.rdbuf()
       << "\nDURATION 30\nOUTPUTSTEP 0.01\n"
          "SHIFT AMPLITUDE=0.19685 START=1000 LENGTH=3.937\n";   // US units, inches: 5 mm, 25.4 m, 0.1 m
  const TimesimRun run = RunTimesim(general_vehicle::ParseVehicleDeck(text.str(), "shift.deck", Input("stability")));
  ASSERT_GT(run.lateral_names.size(), 3u);
  for (Eigen::Index b = 0; b < run.lateral_relative.rows(); ++b) {
    const Eigen::RowVectorXd r = run.lateral_relative.row(b);
    EXPECT_GT(r.cwiseAbs().maxCoeff(), 1e-3) << run.lateral_names[b];   // it moved
    EXPECT_LT(std::abs(r[r.size() - 1]), 2e-4) << run.lateral_names[b];  // and settled
  }
}

TEST(TimesimPresetTest, LinearContactFrfMatchesTheTransferFunction) {
  // The LATERAL sample vehicle (conical contact, linear creep: a linear model) under a 1 mm
  // alignment sinusoid from rest: the fitted steady state of the car body's lateral motion
  // equals the transfer function; what remains is the decayed transient (1e-4 of it left by
  // the spin-up rule) and the integration error.
  std::ifstream file(Input("stability/lateral_15dof.deck"));
  std::stringstream text;
  text << file.rdbuf();
  TimesimOptions o;
  o.compare_frf_hz = {0.5, 1.0, 2.0, 4.0};
  const TimesimRun run = RunTimesim(general_vehicle::ParseVehicleDeck(text.str(), "frf.deck", Input("stability")), o);
  ASSERT_EQ(run.frf.size(), 4u);
  for (const FrfComparison& c : run.frf) {
    EXPECT_LT(std::abs(c.time_domain - c.linear), 1e-3 * std::abs(c.linear)) << c.frequency_hz << " Hz";
  }
  EXPECT_NE(run.frf_output.find("CAR.y per unit alignment"), std::string::npos) << run.frf_output;
  o.frf_component = "gauge";
  EXPECT_THROW(RunTimesim(general_vehicle::ParseVehicleDeck(text.str(), "frf.deck", Input("stability")), o),
               std::invalid_argument);
}

TEST(TimesimPresetTest, RandomTrackRmsMatchesTheFrequencyDomainWithinItsStatisticalError) {
  // The LATERAL sample vehicle (linear) on a realisation of ERRI high alignment, 2–100 m,
  // 100 s at 50 mph: the car body's lateral rms against the frequency-domain rms of the same
  // linearised model over the realised band, within 3 standard errors of a Gaussian record
  // of the same length (the random-phase record is closer than that; the bound is the
  // conservative one), and the Welch PSD near the peak within the window-smoothing bias.
  std::ifstream file(Input("stability/lateral_15dof.deck"));
  std::stringstream text;
  text << file.rdbuf() << "\nDURATION 100\nOUTPUTSTEP 0.01\nPSD ERRI:high:alignment,lambda=2:100\nSEED 7\n";
  TimesimOptions o;
  o.compare_psd = true;
  const TimesimRun run = RunTimesim(general_vehicle::ParseVehicleDeck(text.str(), "rnd.deck", Input("stability")), o);
  ASSERT_EQ(run.psd.size(), 1u);   // the car body has y (no z DOF)
  const PsdComparison& c = run.psd[0];
  EXPECT_EQ(c.output, "CAR.y");
  EXPECT_LT(std::abs(c.rms_time / c.rms_linear - 1.0), 3 * c.gaussian_rms_se)
      << c.rms_time << " vs " << c.rms_linear << ", SE " << c.gaussian_rms_se;
  EXPECT_GT(c.welch_bins, 3);
  EXPECT_NEAR(c.welch_mean_ratio, 1.0, 0.3);
}

TEST(TimesimPresetTest, BadOptionsAreClearErrors) {
  const general_vehicle::VehicleInputs in = general_vehicle::ReadVehicleDeck(Input("stability/suspended_wheelset.deck"));
  TimesimOptions o;
  o.duration_s = 0.1;
  o.initial["NOSUCH.y"] = 0.001;
  EXPECT_THROW(RunTimesim(in, o), std::invalid_argument);
  TimesimOptions none;
  EXPECT_THROW(RunTimesim(in, none), deck::DeckError);   // no duration: at the deck (timesim_limits_test)
  const std::string bad = "UNITS SI\nSPEED 10\nDURATION 1\nINITIAL WS.q 0.01\n"
                          "CONTACT cone TYPE=CONICAL LAMBDA=0.2 R0=0.46 L=0.75 F11=7e6 F22=6e6\n"
                          "WHEELSET ws MASS=1813 IXX=800 IYY=100 IZZ=1120 CONTACT=cone DOF=y+yaw\n"
                          "SPRING ky A=GROUND B=ws KY=2e6 KYAW=4e6\n";
  EXPECT_NE(testing::DeckErrorOf([&] { RunTimesim(general_vehicle::ParseVehicleDeck(bad, "bad.deck")); })
                .find("bad.deck:4:9: error: INITIAL value 1: no DOF named 'WS.q'"),
            std::string::npos)
      << testing::DeckErrorOf([&] { RunTimesim(general_vehicle::ParseVehicleDeck(bad, "bad.deck")); });
}

}  // namespace
}  // namespace railfreq::studies

namespace railfreq::studies {
namespace {

TEST(TimesimPresetTest, WheelRailForcesAtRestAndAfterTheShift) {
  // Track case 2 with the nonlinear profile contact. At t = 0 (centred, at rest) every wheel
  // carries its static load Q0 and the normal force's lateral component Q0 tan δ0 (the left
  // wheel pushes its rail to the left, the right one to the right), less the static spin
  // creep force of the contact-angle spin (on by default, issue 20), f23 sin δ0 cos δ0/r0:
  // with tan δ0 = 0.0207, f23 = 1.99e4 N·m, r0 = 0.46 m (the Manchester contact), Y ≈
  // 1129 − 896 = 233 N = 0.0043 Q0, bounded here by 0.003…0.006 Q0; ΣY = 0. At the
  // end the vehicle runs on the shifted centre line: ΣY per axle back near 0 and, averaged over
  // the last 2 s (the rear bogie's wheelsets still ring vertically by ±5–14 kN at 1–2 Hz),
  // Q_L + Q_R = 2 Q0 (vertical equilibrium of the wheelset under its static load).
  TimesimRun run = RunTimesim(general_vehicle::ReadVehicleDeck(Input("timesim/manchester_track_case2.deck")));
  ASSERT_EQ(run.wheel_names.size(), 8u);
  ASSERT_EQ(run.axle_names.size(), 4u);
  const double q0 = (32000.0 + 2 * 2615.0 + 4 * 1813.0) * 9.81 / 8.0;   // N, the deck's masses
  const Eigen::Index last = run.wheel_q.cols() - 1;
  // Q is the rail's whole vertical force: Q0 plus the static spin creep force's vertical
  // component, ε f23 sin δ0 cos δ0/r0 · sin δ0 = 0.986 · 1.99e4 · 0.0207² / 0.46 ≈ 18.3 N
  // (ε the Shen–Hedrick–Elkins factor of an 0.9 kN force against μ Q0 = 21.8 kN; the inputs
  // to three digits: ±0.5 N).
  const double q_spin = 0.986 * 1.99e4 * 0.0207 * 0.0207 / 0.46;
  for (Eigen::Index w = 0; w < 8; w += 2) {
    EXPECT_NEAR(run.wheel_q(w, 0), q0 + q_spin, 0.5);
    EXPECT_NEAR(run.wheel_q(w + 1, 0), q0 + q_spin, 0.5);
    EXPECT_NEAR(run.wheel_q(w, 0), run.wheel_q(w + 1, 0), 1e-9 * q0);
    EXPECT_GT(run.wheel_y(w, 0), 0.003 * q0);   // tan δ0 − f23 sin δ0 cos δ0/(r0 Q0) ≈ 0.0043
    EXPECT_LT(run.wheel_y(w, 0), 0.006 * q0);
    EXPECT_NEAR(run.wheel_y(w + 1, 0), -run.wheel_y(w, 0), 1e-9 * q0);
    // The last 2 s (OUTPUTSTEP 0.005 s): at least two periods of the 1–2 Hz ringing (with the
    // contact-angle spin the rear wheelsets' 1 s mean was off by 1.1–1.4 % of Q0, their 2 s
    // mean is within 0.6 %).
    const Eigen::Index window = static_cast<Eigen::Index>(2.0 / 0.005);
    const double mean = (run.wheel_q.row(w) + run.wheel_q.row(w + 1)).tail(window).mean();
    EXPECT_NEAR(mean, 2 * q0, 0.01 * q0) << run.wheel_names[w];
  }
  for (Eigen::Index a = 0; a < 4; ++a) {
    EXPECT_LT(std::abs(run.axle_sum_y(a, last)), 0.02 * q0) << run.axle_names[a];
    EXPECT_GT(run.axle_sum_y.row(a).cwiseAbs().maxCoeff(), 0.1 * q0) << run.axle_names[a];   // the shift loads it
    EXPECT_NEAR(run.prudhomme_limit_n[a], 1e4 + 2 * q0 / 3, 1e-6);
  }
  // EN 14363 on straight track: the Prud'homme limit of the same Q0, and the 2 m means of the
  // 20 Hz filtered ΣY below the raw maximum (a mean of a low-passed signal; no overshoot
  // beyond 5 % for a 4th-order Butterworth's step response); Y/Q far below 0.8.
  ASSERT_TRUE(run.en14363.has_value());
  ASSERT_EQ(run.en14363->wheelsets.size(), 4u);
  for (Eigen::Index a = 0; a < 4; ++a) {
    const analysis::En14363WheelsetResult& r = run.en14363->wheelsets[static_cast<size_t>(a)];
    EXPECT_EQ(r.name, run.axle_names[static_cast<size_t>(a)]);
    EXPECT_NEAR(r.sum_y_2m.limit, 1e4 + 2 * q0 / 3, 1e-6);
    EXPECT_LE(r.sum_y_2m.value, 1.05 * run.axle_sum_y.row(a).cwiseAbs().maxCoeff());
    EXPECT_GT(r.sum_y_2m.value, 0.0);
    EXPECT_LT(r.left.y_over_q_2m.value, 0.8);
  }
  EXPECT_TRUE(run.en14363->pass);
  bool csv = false;
  for (const core::OutputFile& f : TimesimOutputFiles(run)) {
    if (f.name == "wheel_rail.csv") {
      csv = true;
      EXPECT_NE(f.content.find("BOGIE1.WS1.left.Y/Q [-]"), std::string::npos);
      EXPECT_NE(f.content.find("BOGIE2.WS2.sumY [N]"), std::string::npos);
    }
  }
  EXPECT_TRUE(csv);
}

}  // namespace
}  // namespace railfreq::studies

namespace railfreq::studies {
namespace {

// lateral.csv as rows of numbers (the header dropped).
std::vector<std::vector<double>> LateralRows(const std::string& csv) {
  std::vector<std::vector<double>> rows;
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::istringstream fields(line);
    std::string field;
    while (std::getline(fields, field, ',')) row.push_back(std::stod(field));
    rows.push_back(row);
  }
  return rows;
}

std::string LateralCsv(const TimesimRun& run) {
  for (const core::OutputFile& f : TimesimOutputFiles(run)) {
    if (f.name == "lateral.csv") return f.content;
  }
  ADD_FAILURE() << "no lateral.csv";
  return {};
}

// Largest |a − b| (m) over the body columns of two lateral.csv tables.
double LargestDeviation(const std::vector<std::vector<double>>& a,
                        const std::vector<std::vector<double>>& b) {
  EXPECT_EQ(a.size(), b.size());
  double worst = 0.0;
  for (size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    EXPECT_EQ(a[i].size(), b[i].size());
    for (size_t j = 1; j < std::min(a[i].size(), b[i].size()); ++j) {
      worst = std::max(worst, std::abs(a[i][j] - b[i][j]));
    }
  }
  return worst;
}

TEST(TimesimAccuracyTest, TrackCase2StaysWithinTheBenchmarkAccuracy) {
  // Issue 16 goal 4 (bench/timesim_track_case2.sh, BENCH_ACCURACY=1): at the default
  // tolerances the lateral positions of track case 2 with the nonlinear profile contact lie
  // within 0.01 mm of a run at rtol 1e-8, atol 1e-10 m (whose own error is ~1e-4 mm), and
  // within the same of the committed outputs/timesim reference, computed before the force
  // path without dense point Jacobians and the one-pass Newton matrix (the step sequence
  // changes with the round-off, the trajectory may not move by more than the accuracy).
  constexpr double kAccuracyM = 1e-5;
  const auto inputs = general_vehicle::ReadVehicleDeck(Input("timesim/manchester_track_case2.deck"));
  const auto run = LateralRows(LateralCsv(RunTimesim(inputs)));
  TimesimOptions tight;
  tight.relative_tolerance = 1e-8;
  tight.absolute_tolerance_m = 1e-10;
  const auto reference = LateralRows(LateralCsv(RunTimesim(inputs, tight)));
  std::ifstream committed_file(std::string(RAILFREQ_SOURCE_DIR) +
                               "/outputs/timesim/manchester_track_case2/lateral.csv");
  std::stringstream committed;
  committed << committed_file.rdbuf();
  const auto before = LateralRows(committed.str());
  const double to_reference = LargestDeviation(run, reference);
  const double to_before = LargestDeviation(run, before);
  std::cout << "track case 2: largest lateral deviation " << 1e3 * to_reference
            << " mm from rtol 1e-8, " << 1e3 * to_before << " mm from the committed outputs\n";
  EXPECT_LT(to_reference, kAccuracyM);
  EXPECT_LT(to_before, kAccuracyM);
  EXPECT_GT(to_reference, 0.0);   // a different integration, not the same numbers
}

}  // namespace
}  // namespace railfreq::studies

namespace railfreq::studies {
namespace {

// A CURVE card: railfreq-timesim runs the vehicle in that steady curve from t = 0 (the car
// body's x held), and the run ends on the quasi-static curving state (1e-4).
TEST(TimesimPresetTest, CurveCardRunsIntoTheQuasiStaticCurvingState) {
  std::ifstream file(Input("timesim/suspended_wheelset_profile.deck"));
  std::stringstream text;
  text << file.rdbuf() << "\nCURVE RADIUS=800 CANT=0.02\n";
  const general_vehicle::VehicleInputs in =
      general_vehicle::ParseVehicleDeck(text.str(), "curve.deck", Input("timesim"));
  TimesimOptions o;
  o.speed_mps = 20.0;
  o.duration_s = 4.0;
  o.relative_tolerance = 1e-9;
  o.absolute_tolerance_m = 1e-12;
  const TimesimRun run = RunTimesim(in, o);
  general_vehicle::GeneralVehicleOptions go;
  go.nonlinear_profile_contact = true;
  go.creep_law = TimesimOptions{}.creep_law;   // the same law as the run (FASTSIM by default)
  const general_vehicle::GeneralVehicle gv = general_vehicle::BuildGeneralVehicle(in, go);
  const general_vehicle::CurvingEquilibrium eq = general_vehicle::SolveCurvingEquilibrium(gv, {800.0, 0.02, 20.0});
  ASSERT_EQ(eq.wheelsets.size(), 1u);
  EXPECT_LT(eq.wheelsets[0].lateral_shift_m, -1e-4);   // outwards, under cant deficiency
  for (size_t i = 0; i < run.dof_names.size(); ++i) {
    const int d = gv.vehicle.DofIndex(run.dof_names[i]);
    EXPECT_TRUE(CompareRelative(run.q(static_cast<Eigen::Index>(i), run.q.cols() - 1), eq.q[d], 1e-4, 1e-9))
        << run.dof_names[i];
  }
  EXPECT_NE(run.track_description.find("steady curve"), std::string::npos) << run.track_description;
}

}  // namespace
}  // namespace railfreq::studies

namespace railfreq::studies {
namespace {

// A track layout: the wheelset runs from straight track through a 20 m transition into a
// 800 m curve with 20 mm cant and, left to settle there, ends on the quasi-static curving
// state of that curve (the moving frames are the steady curve's once the transition is
// behind it: timesim/track_frames.h).
TEST(TimesimPresetTest, LayoutRunsThroughATransitionIntoTheQuasiStaticState) {
  std::ifstream file(Input("timesim/suspended_wheelset_profile.deck"));
  std::stringstream text;
  text << file.rdbuf()
       << "\nLAYOUT ROUNDING=2\nSECTION STRAIGHT LENGTH=5\nSECTION TRANSITION LENGTH=20\n"
          "SECTION CURVE LENGTH=500 RADIUS=800 CANT=0.02\n";
  const general_vehicle::VehicleInputs in =
      general_vehicle::ParseVehicleDeck(text.str(), "layout.deck", Input("timesim"));
  TimesimOptions o;
  o.speed_mps = 20.0;
  o.duration_s = 6.0;
  o.relative_tolerance = 1e-9;
  o.absolute_tolerance_m = 1e-12;
  const TimesimRun run = RunTimesim(in, o);
  EXPECT_TRUE(run.layout_run);
  ASSERT_EQ(run.path_m.size(), run.times_s.size());
  EXPECT_NEAR(run.path_m.back(), 120.0, 1e-9);
  general_vehicle::GeneralVehicleOptions go;
  go.nonlinear_profile_contact = true;
  go.creep_law = TimesimOptions{}.creep_law;   // the same law as the run (FASTSIM by default)
  const general_vehicle::GeneralVehicle gv = general_vehicle::BuildGeneralVehicle(in, go);
  const general_vehicle::CurvingEquilibrium eq = general_vehicle::SolveCurvingEquilibrium(gv, {800.0, 0.02, 20.0});
  for (size_t i = 0; i < run.dof_names.size(); ++i) {
    const int d = gv.vehicle.DofIndex(run.dof_names[i]);
    EXPECT_TRUE(CompareRelative(run.q(static_cast<Eigen::Index>(i), run.q.cols() - 1), eq.q[d], 1e-4, 1e-9))
        << run.dof_names[i];
  }
  EXPECT_NE(run.track_description.find("transition R = inf to 800 m"), std::string::npos) << run.track_description;
}

}  // namespace
}  // namespace railfreq::studies

namespace railfreq::studies {
namespace {

// Manchester track case 1 (inputs/timesim/manchester_track_case1.deck): the vehicle runs from
// straight track through the transition into the 150 m curve; while all four wheelsets are
// in the circular part (leading wheelset at s = 110 … 138 m) their mean lateral shift and yaw
// equal the quasi-static curving state of the deck's CURVE card (railfreq-curving's solve,
// an independent route: Newton on the steady equations) to 1e-3, the wheel loads to 1 % (the
// flanging wheel chatters by a few kN about its mean).
TEST(TimesimPresetTest, TrackCase1MidCurveIsTheQuasiStaticCurvingState) {
  const general_vehicle::VehicleInputs in =
      general_vehicle::ReadVehicleDeck(Input("timesim/manchester_track_case1.deck"));
  const TimesimRun run = RunTimesim(in);
  ASSERT_TRUE(run.layout_run);
  general_vehicle::GeneralVehicleOptions go;
  go.nonlinear_profile_contact = true;
  go.creep_law = TimesimOptions{}.creep_law;   // the same law as the run (FASTSIM by default)
  const general_vehicle::GeneralVehicle gv = general_vehicle::BuildGeneralVehicle(in, go);
  const general_vehicle::CurvingEquilibrium eq = general_vehicle::SolveCurvingEquilibrium(gv, {150.0, 0.1, 4.4});
  std::vector<Eigen::Index> window;
  for (size_t k = 0; k < run.path_m.size(); ++k) {
    if (run.path_m[k] >= 110.0 && run.path_m[k] <= 138.0) window.push_back(static_cast<Eigen::Index>(k));
  }
  ASSERT_GT(window.size(), 100u);
  auto mean = [&](const Eigen::MatrixXd& m, Eigen::Index row) {
    double s = 0.0;
    for (Eigen::Index k : window) s += m(row, k);
    return s / static_cast<double>(window.size());
  };
  ASSERT_EQ(eq.wheelsets.size(), 4u);
  for (size_t i = 0; i < run.dof_names.size(); ++i) {
    const std::string& n = run.dof_names[i];
    const bool wheelset = n.find(".WS") != std::string::npos;
    if (!wheelset || (n.substr(n.size() - 2) != ".y" && n.substr(n.size() - 4) != ".yaw")) continue;
    const int d = gv.vehicle.DofIndex(n);
    EXPECT_TRUE(CompareRelative(mean(run.q, static_cast<Eigen::Index>(i)), eq.q[d], 1e-3)) << n;
  }
  for (size_t w = 0; w < run.wheel_names.size(); ++w) {
    const general_vehicle::CurvingWheelset& ws = eq.wheelsets[w / 2];
    const double q_qs = ws.wheels[w % 2].q_n;
    EXPECT_TRUE(CompareRelative(mean(run.wheel_q, static_cast<Eigen::Index>(w)), q_qs, 1e-2)) << run.wheel_names[w];
  }
  // The EN 14363 assessment sees the 150 m curve (Y/Q limit 1.2 below 250 m).
  ASSERT_TRUE(run.en14363.has_value());
  EXPECT_EQ(run.en14363->curve_radius_m, 150.0);
  EXPECT_EQ(run.en14363->wheelsets[0].left.y_over_q_2m.limit, 1.2);
}

}  // namespace
}  // namespace railfreq::studies

namespace railfreq::studies {
namespace {

// SPEEDPOINT cards: the wheelset brakes from 20 m/s to 10 m/s over the first 30 m (V linear in
// s), then runs on at 10 m/s through a 20 m transition into the 800 m curve and, left to settle
// there, ends on the quasi-static curving state at 10 m/s. Its path is the closed form of
// ds/dt = V(s): t = 3 ln 2 s to s = 30 m, then 10 m/s.
TEST(TimesimPresetTest, SpeedProfileBrakesIntoTheCurveAndEndsOnItsQuasiStaticState) {
  std::ifstream file(Input("timesim/suspended_wheelset_profile.deck"));
  std::stringstream text;
  text << file.rdbuf()
       << "\nLAYOUT ROUNDING=2\nSECTION STRAIGHT LENGTH=40\nSECTION TRANSITION LENGTH=20\n"
          "SECTION CURVE LENGTH=500 RADIUS=800 CANT=0.02\nSPEEDPOINT S=0 V=20\nSPEEDPOINT S=30 V=10\n";
  const general_vehicle::VehicleInputs in =
      general_vehicle::ParseVehicleDeck(text.str(), "profile.deck", Input("timesim"));
  TimesimOptions o;
  o.duration_s = 10.0;
  o.creep_law = contact::CreepLaw::kShenHedrickElkins;
  o.relative_tolerance = 1e-9;
  o.absolute_tolerance_m = 1e-12;
  const TimesimRun run = RunTimesim(in, o);
  EXPECT_EQ(run.speed_start_mps, 20.0);
  EXPECT_NEAR(run.speed_end_mps, 10.0, 1e-12);
  ASSERT_EQ(run.path_m.size(), run.times_s.size());
  const double t_brake = 3.0 * std::log(2.0);   // ∫ ds / (20 − s/3) over 0 … 30 m
  EXPECT_NEAR(run.path_m.back(), 30.0 + 10.0 * (10.0 - t_brake), 1e-9);
  for (size_t k = 0; k < run.times_s.size(); ++k) {
    const double t = run.times_s[k];
    if (t < t_brake) EXPECT_NEAR(run.path_m[k], 60.0 * (1.0 - std::exp(-t / 3.0)), 1e-9) << t;
  }
  general_vehicle::GeneralVehicleOptions go;
  go.nonlinear_profile_contact = true;
  go.creep_law = o.creep_law;
  const general_vehicle::GeneralVehicle gv = general_vehicle::BuildGeneralVehicle(in, go);
  const general_vehicle::CurvingEquilibrium eq = general_vehicle::SolveCurvingEquilibrium(gv, {800.0, 0.02, 10.0});
  for (size_t i = 0; i < run.dof_names.size(); ++i) {
    const int d = gv.vehicle.DofIndex(run.dof_names[i]);
    EXPECT_TRUE(CompareRelative(run.q(static_cast<Eigen::Index>(i), run.q.cols() - 1), eq.q[d], 1e-4, 1e-9))
        << run.dof_names[i];
  }
  EXPECT_NE(run.track_description.find("speed profile"), std::string::npos) << run.track_description;
  // --speed overrides the profile; the comparisons need a constant speed.
  TimesimOptions c = o;
  c.duration_s = 0.2;
  c.speed_mps = 15.0;
  EXPECT_EQ(RunTimesim(in, c).speed_end_mps, 15.0);
  c.speed_mps.reset();
  c.compare_decay = true;
  EXPECT_THROW(RunTimesim(in, c), std::invalid_argument);
}

}  // namespace
}  // namespace railfreq::studies

namespace railfreq::studies {
namespace {

// A gauge widening beyond the widened-gauge tables' range is a located error at the RAIL card
// that widens most, before anything is built.
TEST(TimesimPresetTest, GaugeWideningBeyondTheTablesIsALocatedError) {
  std::ifstream file(Input("timesim/manchester_track_case3.deck"));
  std::stringstream text;
  text << file.rdbuf();
  std::string deck = text.str();
  const std::string from = "AMPLITUDE=0.0254";
  deck.replace(deck.find(from), from.size(), "AMPLITUDE=0.0700");
  const general_vehicle::VehicleInputs in = general_vehicle::ParseVehicleDeck(deck, "wide.deck", Input("timesim"));
  const std::string e = testing::DeckErrorOf([&] { RunTimesim(in, TimesimOptions{}); });
  const int line = 1 + static_cast<int>(std::count(deck.begin(), deck.begin() + deck.find("AMPLITUDE=0.0700"), '\n'));
  EXPECT_EQ(e.substr(0, e.find(" error:")), "wide.deck:" + std::to_string(line) + ":1:") << e;
  EXPECT_NE(e.find("RAIL: the rails' gauge widening reaches 0 … 70 mm"), std::string::npos) << e;
}

}  // namespace
}  // namespace railfreq::studies
