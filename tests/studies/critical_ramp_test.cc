// The ramp method of the nonlinear critical speed against independent routes: the
// closed-form critical speed of the suspended wheelset on linear creep, the eigenvalues of
// the nonlinear profile contact linearised at the centre, and held constant-speed runs on
// either side of the speed where the ramp loses the limit cycle.
#include "railfreq/studies/critical_ramp.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <fmt/format.h>

#include <gtest/gtest.h>

#include "railfreq/general_vehicle/general_vehicle.h"
#include "railfreq/studies/stability_study.h"
#include "railfreq/studies/stability_report_builder.h"
#include "railfreq/studies/timesim_study.h"
#include "railfreq/general_vehicle/vehicle_deck.h"
#include "railfreq/core/atomic_output.h"
#include "railfreq/report/stability_report.h"
#include "railfreq/timesim/integrator.h"
#include "railfreq/timesim/vehicle_ode.h"
#include "support/compare_matrices.h"
#include "support/deck_error.h"

namespace railfreq::studies {
namespace {

using testing::CompareRelative;

std::string Input(const std::string& rel) { return std::string(RAILFREQ_SOURCE_DIR) + "/inputs/" + rel; }

general_vehicle::GeneralVehicle Nonlinear(const general_vehicle::VehicleInputs& in) {
  general_vehicle::GeneralVehicleOptions o;
  o.nonlinear_profile_contact = true;
  o.friction_coefficient = 0.4;
  return general_vehicle::BuildGeneralVehicle(in, o);
}

TEST(CriticalRampTest, RampUpEnvelopeMinimumIsTheClosedFormCriticalSpeed) {
  // Suspended wheelset on linear creep: its Routh–Hurwitz critical speed is 64.8434 m/s
  // (tests/support/suspended_wheelset.h). Ramped up at 1 m/s² from where the hunting mode
  // decays by 1000 before reaching it, the envelope minimum sits at σ = 0 up to the ramp's
  // adiabatic bias, O(rate): measured +0.03 % at 1 m/s² and +0.01 % at 0.25 m/s²; the bound
  // is 0.1 % (a 5 % error in a creep coefficient moves the critical speed by ~2.5 %).
  const general_vehicle::VehicleInputs in = general_vehicle::ReadVehicleDeck(Input("stability/suspended_wheelset.deck"));
  const general_vehicle::GeneralVehicle gv = general_vehicle::BuildGeneralVehicle(in, {});
  CriticalRampOptions o;
  o.run_down = false;
  const CriticalRampComparison c = RunCriticalRamp(in, gv, nullptr, o, {});
  ASSERT_TRUE(c.linear_critical_mps.has_value());
  EXPECT_NEAR(*c.linear_critical_mps, 64.8434, 0.01);
  ASSERT_TRUE(c.hopf_mps.has_value()) << (c.warnings.empty() ? "" : c.warnings[0]);
  EXPECT_TRUE(CompareRelative(*c.hopf_mps, 64.8434, 1e-3)) << *c.hopf_mps;
  EXPECT_TRUE(CompareRelative(c.hopf_frequency_hz, c.linear_frequency_hz, 2e-3)) << c.hopf_frequency_hz;
  EXPECT_FALSE(c.down.has_value());
  EXPECT_TRUE(c.warnings.empty()) << c.warnings[0];
}

TEST(CriticalRampTest, LateralSampleHopfPointIsItsLinearCriticalSpeed) {
  // The LATERAL sample vehicle (15 DOF, conical contact, linear creep) written as a general
  // deck: its critical speed 132.85 m/s lies above the deck's CRITICAL range, so the search
  // range is given. Measured +0.18 % at 1 m/s² (+0.10 %, +0.14 % at 0.5 and 0.25 m/s²: the
  // cycle sampling's scatter); bound 0.5 %.
  const general_vehicle::VehicleInputs in = general_vehicle::ReadVehicleDeck(Input("stability/lateral_15dof.deck"));
  CriticalRampOptions o;
  o.run_down = false;
  o.linear_min_mps = 5.0;
  o.linear_max_mps = 300.0;
  o.linear_step_mps = 2.0;
  const CriticalRampComparison c = RunCriticalRamp(in, general_vehicle::BuildGeneralVehicle(in, {}), nullptr, o, {});
  ASSERT_TRUE(c.linear_critical_mps && c.hopf_mps);
  EXPECT_NEAR(*c.linear_critical_mps, 132.85, 0.01);
  EXPECT_TRUE(CompareRelative(*c.hopf_mps, *c.linear_critical_mps, 5e-3)) << *c.hopf_mps;
  EXPECT_TRUE(CompareRelative(c.hopf_frequency_hz, c.linear_frequency_hz, 2e-3)) << c.hopf_frequency_hz;
  o.linear_max_mps = 1.0;   // below the minimum
  EXPECT_THROW(RunCriticalRamp(in, general_vehicle::BuildGeneralVehicle(in, {}), nullptr, o, {}), std::invalid_argument);
}

TEST(CriticalRampTest, ProfileContactHopfPointIsTheLinearisedCriticalSpeed) {
  // The same wheelset on S1002/UIC60 with the nonlinear profile contact: at the envelope
  // minimum the amplitude is ~0.5 µm, where the tables are linear, so the time-domain Hopf
  // point must be the critical speed of the centre linearisation (eigenvalues of central
  // differences of the same element). Measured +0.01 %, frequency −0.02 %; bound 0.1 % as above.
  const general_vehicle::VehicleInputs in = general_vehicle::ReadVehicleDeck(Input("timesim/suspended_wheelset_profile.deck"));
  const general_vehicle::GeneralVehicle gv = Nonlinear(in);
  CriticalRampOptions o;
  o.run_down = false;
  const CriticalRampComparison c = RunCriticalRamp(in, gv, nullptr, o, {});
  ASSERT_TRUE(c.linear_critical_mps && c.hopf_mps);
  EXPECT_TRUE(CompareRelative(*c.hopf_mps, *c.linear_critical_mps, 1e-3)) << *c.hopf_mps;
  EXPECT_TRUE(CompareRelative(c.hopf_frequency_hz, c.linear_frequency_hz, 2e-3)) << c.hopf_frequency_hz;
  EXPECT_LT(c.hopf_amplitude_m, 1e-5);
}

// Held at v_hold after a ramp down from a limit cycle at v_top: the signal's peak-to-peak over
// the last 2 s of `hold` s.
double HeldPeakToPeak(const general_vehicle::GeneralVehicle& gv, double v_top, double v_hold, double hold) {
  const double ramp = v_top - v_hold, t_top = 4.0, t_end = t_top + ramp + hold;
  auto speed = [=](double t) { return t <= t_top ? v_top : std::max(v_hold, v_top - (t - t_top)); };
  const timesim::VehicleOde ode(gv.vehicle, gv.blocked_dofs, {}, speed);
  const int y = gv.vehicle.DofIndex("WS.y");
  Eigen::VectorXd q = Eigen::VectorXd::Zero(gv.vehicle.num_dofs()), qd = q;
  q[y] = 5e-3;
  std::vector<double> t;
  for (double s = t_end - 2.0; s <= t_end + 1e-9; s += 0.002) t.push_back(s);
  t.insert(t.begin(), 0.0);
  timesim::IntegratorOptions io;
  io.absolute_tolerance_m = 1e-7;
  const timesim::TimeHistory h = timesim::Integrate(ode, ode.State(q, qd), t, io);
  EXPECT_TRUE(h.ok()) << h.message;
  double lo = INFINITY, hi = -INFINITY;
  for (size_t k = 1; k < h.times_s.size(); ++k) {
    Eigen::VectorXd qq, qqd;
    ode.Expand(h.times_s[k], h.states.col(k), &qq, &qqd);
    lo = std::min(lo, qq[y]);
    hi = std::max(hi, qq[y]);
  }
  return hi - lo;
}

TEST(CriticalRampTest, RampDownLossSpeedIsBracketedByHeldRuns) {
  // Ramp down from the flange-bounded limit cycle (~13 mm at 132 m/s): the speed where it is
  // lost, V_nl, is checked without the ramp's lag: ramped to V_nl + 3 m/s and held 8 s the
  // wheelset still hunts (peak-to-peak above the limit cycle's half); ramped to V_nl − 3 m/s
  // and held, it has come to rest (below 1 % of it).
  const general_vehicle::VehicleInputs in = general_vehicle::ReadVehicleDeck(Input("timesim/suspended_wheelset_profile.deck"));
  const general_vehicle::GeneralVehicle gv = Nonlinear(in);
  CriticalRampOptions o;
  o.run_up = false;
  o.v_min_mps = 20.0;
  o.hold_s = 4.0;
  const CriticalRampComparison c = RunCriticalRamp(in, gv, nullptr, o, {});
  ASSERT_TRUE(c.nonlinear_critical_mps.has_value()) << (c.warnings.empty() ? "" : c.warnings[0]);
  ASSERT_GT(c.limit_cycle_amplitude_m, 5e-3);
  const double v_nl = *c.nonlinear_critical_mps;
  EXPECT_LT(v_nl, *c.linear_critical_mps);   // far below: the flange-bounded cycle
  EXPECT_GT(HeldPeakToPeak(gv, c.v_max_mps, v_nl + 3.0, 8.0), c.limit_cycle_amplitude_m);
  EXPECT_LT(HeldPeakToPeak(gv, c.v_max_mps, v_nl - 3.0, 8.0), 0.02 * c.limit_cycle_amplitude_m);
}

TEST(CriticalRampTest, RampCardFieldsAndErrors) {
  const std::string base = "UNITS SI\nCONTACT c TYPE=CONICAL LAMBDA=0.2 R0=0.46 L=0.75 F11=7e6 F22=6e6\n"
                           "WHEELSET ws MASS=1813 IXX=800 IYY=100 IZZ=1120 CONTACT=c DOF=y+yaw\n";
  const general_vehicle::VehicleInputs in =
      general_vehicle::ParseVehicleDeck(base + "RAMP VMAX=120 VMIN=40 VUP=90 RATE=0.5 HOLD=3 DOWN=0.004 UP=0.0002 SIGNAL=ws.y\n",
                       "ramp.deck", Input("stability"));
  const general_vehicle::VehicleTimesimInput::Ramp& r = in.timesim.ramp;
  EXPECT_TRUE(r.given);
  EXPECT_DOUBLE_EQ(*r.v_max_mps, 120.0);
  EXPECT_DOUBLE_EQ(*r.v_min_mps, 40.0);
  EXPECT_DOUBLE_EQ(*r.v_up_start_mps, 90.0);
  EXPECT_DOUBLE_EQ(*r.rate_mps2, 0.5);
  EXPECT_DOUBLE_EQ(*r.hold_s, 3.0);
  EXPECT_DOUBLE_EQ(*r.down_amplitude_m, 0.004);
  EXPECT_DOUBLE_EQ(*r.up_amplitude_m, 0.0002);
  EXPECT_EQ(r.signal, "ws.y");
  const std::string bad_rate = testing::DeckErrorOf(
      [&] { general_vehicle::ParseVehicleDeck(base + "RAMP RATE=-1\n", "ramp.deck", Input("stability")); });
  EXPECT_NE(bad_rate.find("ramp.deck:4"), std::string::npos) << bad_rate;
  EXPECT_NE(bad_rate.find("RAMP"), std::string::npos) << bad_rate;
  EXPECT_NE(bad_rate.find("RATE"), std::string::npos) << bad_rate;
  const std::string positional = testing::DeckErrorOf(
      [&] { general_vehicle::ParseVehicleDeck(base + "RAMP 100\n", "ramp.deck", Input("stability")); });
  EXPECT_NE(positional.find("RAMP takes"), std::string::npos) << positional;
  // The ramp options check their speeds.
  CriticalRampOptions o;
  o.v_max_mps = 50.0;
  o.v_min_mps = 60.0;
  EXPECT_THROW(RunCriticalRamp(in, general_vehicle::BuildGeneralVehicle(in, {}), nullptr, o, {}), std::invalid_argument);
}

}  // namespace
}  // namespace railfreq::studies

namespace railfreq::studies {
namespace {

TEST(CriticalRampTest, StabilityReportGainsTheTimeDomainSection) {
  // The suspended wheelset on linear creep: the ramp-up run's results.json (written by
  // TimesimOutputFiles) read back into the stability report of the same deck.
  const general_vehicle::VehicleInputs in = general_vehicle::ReadVehicleDeck(Input("stability/suspended_wheelset.deck"));
  TimesimOptions o;
  o.critical_ramp = true;
  o.ramp.run_down = false;
  const TimesimRun t = RunTimesim(in, o);
  ASSERT_TRUE(t.critical_ramp.has_value());
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "railfreq_critical_ramp_report";
  std::filesystem::remove_all(dir);
  core::WriteOutputFiles(TimesimOutputFiles(t), dir);
  ASSERT_TRUE(std::filesystem::exists(dir / "ramp_cycles.csv"));
  const StabilityRun run = RunStability(in, {});
  report::StabilityReport r = MakeStabilityReport(run);
  AddTimeDomainCriticalSpeed(dir / "results.json", run, &r);
  ASSERT_GE(r.nonlinear_comparison.rows.size(), 4u);
  EXPECT_EQ(r.nonlinear_comparison.rows[0][1], fmt::format("{:.2f}", *t.critical_ramp->linear_critical_mps));
  EXPECT_EQ(r.nonlinear_comparison.rows[0][2], fmt::format("{:.2f}", *t.critical_ramp->hopf_mps));
  EXPECT_EQ(r.nonlinear_comparison.rows[3][1], fmt::format("{:.2f}", run.critical->critical_speed_mps));
  EXPECT_EQ(r.nonlinear_comparison.rows[3][2], "-");   // no ramp down
  ASSERT_TRUE(r.nonlinear_plot.has_value());
  const std::string html = report::RenderStabilityReportHtml(r);
  EXPECT_NE(html.find("id=\"nonlinear-critical-speed\""), std::string::npos);
  EXPECT_NE(html.find("figure-railfreq-nonlinear-critical"), std::string::npos);
  EXPECT_LT(html.find("id=\"nonlinear-critical-speed\""), html.find("id=\"notes\""));
  // A results.json without the ramp is refused.
  std::ofstream(dir / "plain.json") << "{\"program\": \"TIMESIM\"}";
  EXPECT_THROW(AddTimeDomainCriticalSpeed(dir / "plain.json", run, &r), std::invalid_argument);
  EXPECT_THROW(AddTimeDomainCriticalSpeed(dir / "missing.json", run, &r), std::invalid_argument);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace railfreq::studies
