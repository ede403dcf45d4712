#include "app/timesim_command.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ostream.h>

#include "app/cli_parsers.h"
#include "app/program_main.h"
#include "app/run_timings.h"
#include "railfreq/general_vehicle/vehicle_deck.h"
#include "railfreq/core/atomic_output.h"
#include "railfreq/core/phase_timings.h"
#include "railfreq/studies/timesim_study.h"

namespace railfreq::app {
namespace {

// The command line as given (parsed into studies::TimesimOptions by ToOptions).
struct TimesimArgs {
  std::string deck, out_dir, speed, ramp, track, mode, frf_component = "alignment";
  std::vector<double> frf;
  double frf_amplitude = 1e-3, decay_amplitude = 1e-3;
  std::optional<double> duration, tolerance, atol;
  std::vector<std::string> initial;
  bool compare_decay = false, linear_contact = false, compare_psd = false;
  double mu = 0.4;
  std::string creep_law = "fastsim";
  int fastsim_grid = 20;
  bool critical_ramp = false, no_gravity = false;
  std::string ramp_speeds, ramp_signal, ramp_only, critical_range, method = "bdf";
  std::optional<double> ramp_rate, ramp_hold;
};

void AddOptions(CLI::App& app, TimesimArgs* a) {
  app.add_option("deck", a->deck, "general vehicle deck (README: the general vehicle deck)")->required();
  app.add_option("--speed", a->speed, "constant speed: 55 (m/s), 198km/h, 125mph");
  app.add_flag("--no-gravity", a->no_gravity,
               "no gravity and no preload (as EQUILIBRIUM OFF): start from the deck's geometry");
  app.add_option("--speed-ramp", a->ramp, "linear speed ramp V0:V1 over the duration, or V0:V1:T over T s (sets the duration unless --duration)");
  app.add_option("--duration", a->duration, "simulated time (s)")->check(PositiveFinite());
  app.add_option("--track", a->track, "random track spectrum spec (as railfreq-psd), realised with SEED");
  app.add_option("--initial", a->initial, "initial displacement NAME=VALUE (m or rad), repeatable");
  app.add_option("--tolerance", a->tolerance, "CVODE relative tolerance (default 1e-6)")
      ->check(FiniteRange(1e-12, 0.1));
  app.add_option("--atol", a->atol, "CVODE absolute tolerance of positions, m or rad (default 1e-7; rates: atol/0.01 s)")
      ->check(FiniteRange(1e-15, 1e-2));
  app.add_option("--method", a->method, "bdf (default; stiff contact) or adams (non-stiff models)")
      ->check(CLI::IsMember({"bdf", "adams"}));
  app.add_flag("--compare-decay", a->compare_decay,
               "free decay of the least-damped mode: frequency and damping against the eigenvalue");
  app.add_option("--decay-amplitude", a->decay_amplitude,
                 "--compare-decay: largest component of the initial mode shape (m or rad, default 1e-3)")
      ->check(PositiveFinite());
  app.add_option("--mode", a->mode, "--compare-decay: the least-damped mode whose label contains this text (e.g. hunting)");
  app.add_option("--compare-frf", a->frf, "sinusoidal track input at these frequencies (Hz, comma-separated): "
                 "steady-state harmonic of the car body against the transfer function")->delimiter(',');
  app.add_flag("--compare-psd", a->compare_psd, "random track: car body rms and Welch PSD against the frequency-domain PSD");
  app.add_option("--frf-component", a->frf_component, "alignment (default), vertical or cross-level");
  app.add_option("--frf-amplitude", a->frf_amplitude, "amplitude of the sinusoid (m or rad, default 1e-3)")
      ->check(PositiveFinite());
  app.add_flag("--linear-contact", a->linear_contact,
               "use the quasi-linear contact of the linear analyses instead of the nonlinear profile contact");
  app.add_option("--mu", a->mu, "wheel-rail friction coefficient of the nonlinear contact (default 0.4)")
      ->check(FiniteRange(0.01, 1.5));
  app.add_option("--creep-law", a->creep_law,
                 "creep law of the nonlinear contact: fastsim (Kalker's FASTSIM with spin, default), she "
                 "(Shen-Hedrick-Elkins) or polach (Polach 1999)")
      ->check(CLI::IsMember({"she", "fastsim", "polach"}));
  app.add_option("--fastsim-grid", a->fastsim_grid,
                 "FASTSIM's elements per strip and strips n (n x n; force error ~1/(2 n^2); default 20)")
      ->check(CLI::Range(1, 200));
  app.add_flag("--critical-ramp", a->critical_ramp,
               "nonlinear critical speed by ramping speed down from a hunting limit cycle and up from a "
               "perturbed state, against the linear critical speed (also run by a RAMP card)");
  app.add_option("--ramp-speeds", a->ramp_speeds, "VMIN:VUP:VMAX (m/s or with a unit): ramp down VMAX->VMIN, up VUP->VMAX "
                 "(default 0.5, 0.85, 1.15 x the linear critical speed)");
  app.add_option("--ramp-rate", a->ramp_rate, "speed change per second of the ramps (m/s per s, default 1)")
      ->check(PositiveFinite());
  app.add_option("--ramp-hold", a->ramp_hold, "time at VMAX before the ramp down (s, default 5)")
      ->check(NonNegativeFinite());
  app.add_option("--ramp-signal", a->ramp_signal, "DOF whose cycles are measured (default: leading wheelset y)");
  app.add_option("--critical", a->critical_range,
                 "range of the linear critical-speed search V1:V2[:dV] (m/s; default the deck's CRITICAL)");
  app.add_option("--ramp-only", a->ramp_only, "down or up: run one of the two ramps")
      ->check(CLI::IsMember({"down", "up"}));
  app.add_option("--out,-o", a->out_dir, "output directory (default ./<deck-stem>.out)");
}

// @throws std::invalid_argument for a bad speed, ramp, initial value or range.
studies::TimesimOptions ToOptions(const TimesimArgs& a) {
  studies::TimesimOptions o;
  if (!a.speed.empty()) o.speed_mps = ParseSpeedWithUnit(a.speed, "--speed");
  o.duration_s = a.duration;
  std::optional<double> ramp_time;
  if (!a.ramp.empty()) o.speed_ramp = ParseSpeedRamp(a.ramp, &ramp_time);
  if (ramp_time && !o.duration_s) o.duration_s = ramp_time;
  if (!a.track.empty()) o.track_spec = a.track;
  for (const std::string& i : a.initial) o.initial.insert(ParseInitial(i));
  o.relative_tolerance = a.tolerance;
  o.absolute_tolerance_m = a.atol;
  o.compare_decay = a.compare_decay;
  o.method = a.method == "adams" ? timesim::Method::kAdams : timesim::Method::kBdf;
  o.linear_contact = a.linear_contact;
  o.decay_mode_filter = a.mode;
  o.decay_amplitude = a.decay_amplitude;
  o.compare_frf_hz = a.frf;
  o.compare_psd = a.compare_psd;
  o.frf_component = a.frf_component;
  o.frf_amplitude = a.frf_amplitude;
  o.friction_coefficient = a.mu;
  o.creep_law = a.creep_law == "fastsim"  ? contact::CreepLaw::kFastsim
                : a.creep_law == "polach" ? contact::CreepLaw::kPolach
                                          : contact::CreepLaw::kShenHedrickElkins;
  o.fastsim_grid = a.fastsim_grid;
  o.critical_ramp = a.critical_ramp;
  if (!a.ramp_speeds.empty()) {
    ParseRampSpeeds(a.ramp_speeds, &o.ramp);
  }
  if (!a.critical_range.empty()) {
    const studies::SpeedRange r = ParseSpeedRange(a.critical_range, false, "--critical");
    o.ramp.linear_min_mps = r.min_mps;
    o.ramp.linear_max_mps = r.max_mps;
    o.ramp.linear_step_mps = r.step_mps;
  }
  o.ramp.rate_mps2 = a.ramp_rate;
  o.ramp.hold_s = a.ramp_hold;
  o.ramp.signal = a.ramp_signal;
  o.ramp.run_down = a.ramp_only != "up";
  o.ramp.run_up = a.ramp_only != "down";
  return o;
}

int Run(const TimesimArgs& a) {
  const auto start = std::chrono::steady_clock::now();
  const studies::TimesimOptions o = ToOptions(a);
  core::PhaseTimings read_timing;
  general_vehicle::VehicleInputs inputs =
      read_timing.Time("setup", [&] { return general_vehicle::ReadVehicleDeck(a.deck); });
  if (a.no_gravity) inputs.static_equilibrium = false;
  // Progress bar on stderr when it is a terminal.
  const bool tty = isatty(fileno(stderr)) != 0;
  int last_percent = -1;
  studies::TimesimRun run = studies::RunTimesim(inputs, o, [&](int, double t, const Eigen::VectorXd&) {
    const double total = o.duration_s.value_or(inputs.timesim.duration_s);
    if (!tty || !(total > 0.0)) return true;
    const int percent = static_cast<int>(100.0 * t / total);
    if (percent != last_percent) {
      last_percent = percent;
      fmt::print(std::cerr, "\r[{:<40}] {:3d}%  t = {:.3f} s", std::string(percent * 40 / 100, '#'),
                 percent, t);
      if (percent >= 100) fmt::print(std::cerr, "\n");
    }
    return true;
  });
  run.timings.Add("setup", read_timing.Seconds("setup"));
  core::ScopedPhase output_phase(&run.timings, "output");
  studies::PrintTimesimReport(std::cout, run);
  const std::filesystem::path dir =
      a.out_dir.empty() ? std::filesystem::path(std::filesystem::path(a.deck).stem().string() + ".out")
                        : std::filesystem::path(a.out_dir);
  std::vector<core::OutputFile> files = studies::TimesimOutputFiles(run);
  // results.json's timings_s (app/run_timings.h), then the writing.
  output_phase.Stop();
  run.timings.Add("total", SecondsSince(start));
  ReplaceFile(&files, "results.json", studies::TimesimResultsJson(run));
  core::WriteOutputFiles(files, dir);
  if (run.critical_ramp) {
    fmt::print(std::cout, "\nSUMMARY: critical ramp, {} steps, wall time {:.1f} s; outputs in {}/\n",
               run.stats.steps, run.wall_time_s, dir.string());
    return 0;
  }
  if (!run.frf.empty()) {
    fmt::print(std::cout, "\nSUMMARY: {} frequencies compared; outputs in {}/\n", run.frf.size(), dir.string());
    return 0;
  }
  fmt::print(std::cout, "\nSUMMARY: {} output times, {} steps, wall time {:.3f} s; outputs in {}/\n",
             run.times_s.size(), run.stats.steps, run.wall_time_s, dir.string());
  return 0;
}

}  // namespace

int TimesimCommand(int argc, char** argv) {
  CLI::App app{
      "Time integration (SUNDIALS CVODE) of the nonlinear model of a general vehicle deck on "
      "straight track with a lateral shift (SHIFT card) and/or a random realisation of a track "
      "spectrum (PSD card / --track); --compare-decay checks the linear eigenvalues against "
      "the decay of the least-damped mode.",
      "railfreq-timesim"};
  TimesimArgs args;
  AddOptions(app, &args);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return ParseErrorExit(app, e);
  }
  return RunReportingErrors("timesim", [&]() -> int { return Run(args); });
}

}  // namespace railfreq::app
