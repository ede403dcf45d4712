#include "app/psd_command.h"

#include <chrono>
#include <filesystem>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ostream.h>

#include "app/cli_parsers.h"
#include "app/program_main.h"
#include "app/run_timings.h"
#include "railfreq/core/phase_timings.h"
#include "railfreq/general_vehicle/vehicle_deck.h"
#include "railfreq/report/results.h"
#include "railfreq/studies/psd_study.h"

namespace railfreq::app {

int PsdCommand(int argc, char** argv) {
  CLI::App app{
      "Response of a general 3-D vehicle deck to random track irregularities (RAILPL): "
      "car-body acceleration PSDs at the ride points, rms, n-th octave band mean squares, "
      "and the ride table (EN 12299 Wb/Wd, N_MV estimate, Sperling Wz, EN 14363 0.4-10 Hz "
      "rms against the limits). The deck's PSD and SPEED cards give the track spectrum and "
      "the speed; --track and --speed override them.",
      "railfreq-psd"};
  std::string deck, out_dir, track, speed;
  bool no_gravity = false;
  app.add_option("deck", deck, "general vehicle deck (README: the general vehicle deck)")->required();
  app.add_option("--track", track,
                 "track spectrum spec, e.g. ERRI:high, FRA:4, FRA-SEED003:6, SNCF:poor, "
                 "TABLE:file, POWER:C:n, with ,scale= ,lambda=min:max");
  app.add_option("--speed", speed, "running speed: 55 (m/s), 55m/s, 198km/h or 125mph");
  app.add_flag("--no-gravity", no_gravity, "no gravity and no preload (as EQUILIBRIUM OFF)");
  app.add_option("--out,-o", out_dir, "output directory (default ./<deck-stem>.out)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return ParseErrorExit(app, e);
  }
  return RunReportingErrors("psd", [&]() -> int {
    const auto start = std::chrono::steady_clock::now();
    studies::PsdOptions options;
    if (!track.empty()) options.track_spec = track;
    if (!speed.empty()) options.speed_mps = ParseSpeedWithUnit(speed, "--speed");
    core::PhaseTimings read_timing;
    general_vehicle::VehicleInputs inputs =
        read_timing.Time("setup", [&] { return general_vehicle::ReadVehicleDeck(deck); });
    if (no_gravity) inputs.static_equilibrium = false;
    studies::PsdRun run = studies::RunPsd(inputs, options);
    run.timings.Add("setup", read_timing.Seconds("setup"));
    core::ScopedPhase output_phase(&run.timings, "output");
    const report::Results results = studies::PsdResults(run);
    studies::PrintPsdReport(std::cout, run);
    for (const std::string& w : run.warnings) fmt::print(std::cerr, "railfreq-psd: warning: {}\n", w);
    const std::filesystem::path dir =
        out_dir.empty() ? std::filesystem::path(std::filesystem::path(deck).stem().string() + ".out")
                        : std::filesystem::path(out_dir);
    output_phase.Stop();
    WriteTimedResults(results, run.timings, start, dir);   // adds the rendering to "output"
    fmt::print(std::cout, "\nSUMMARY: {} ride points, {} components applied, {} frequencies; "
                          "outputs in {}/\n",
               run.points.size(), run.applied.size(), run.frequencies_hz.size(), dir.string());
    return 0;
  });
}

}  // namespace railfreq::app
