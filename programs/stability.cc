// railfreq-stability: linear stability of a general vehicle deck (README "railfreq-stability").
#include <iostream>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ostream.h>

#include "railfreq/app/program_main.h"
#include "railfreq/app/stability_default_deck.h"
#include "railfreq/studies/stability_study.h"
#include "railfreq/studies/stability_report_builder.h"
#include "railfreq/general_vehicle/vehicle_deck.h"
#include "railfreq/report/output_files.h"
#include "railfreq/report/stability_report.h"

namespace general_vehicle = railfreq::general_vehicle;
namespace studies = railfreq::studies;

int main(int argc, char** argv) {
  CLI::App app{
      "Linear stability of a general 3-D vehicle: eigenvalues with mode labels at a design "
      "speed, speed sweeps with MAC mode tracking, the linear critical speed, and an HTML "
      "linear stability report. Without DECK the embedded Manchester benchmark vehicle 1 "
      "deck is run and its report written.",
      "railfreq-stability"};
  std::string deck, out_dir, speeds, critical, report, time_domain;
  std::optional<double> speed, threshold;
  bool undamped = false, block = false;
  app.add_option("deck", deck, "general vehicle deck (README: the general vehicle deck)");
  app.add_option("--speed", speed, "design speed V (m/s) of the eigenvalue table")
      ->check(CLI::PositiveNumber);
  app.add_option("--speeds", speeds, "speed sweep V1:V2:dV (m/s), with MAC mode tracking");
  app.add_option("--critical", critical, "critical-speed range V1:V2[:dV] (m/s)");
  app.add_option("--threshold", threshold, "damping-ratio threshold of the critical speed (default 0)")
      ->check(CLI::Range(-0.99, 0.99));
  app.add_flag("--undamped", undamped, "remove every damper: natural frequencies");
  app.add_flag("--block-wheelsets", block, "fix the wheelset DOFs: car body and bogie modes only");
  app.add_option("--report", report, "write the HTML linear stability report to this file");
  app.add_option("--time-domain", time_domain,
                 "results.json of a railfreq-timesim --critical-ramp run: the report gains the nonlinear "
                 "critical speed against the linear one");
  app.add_option("--out,-o", out_dir, "output directory (default ./<deck-stem>.out)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  return railfreq::app::RunReportingErrors("stability", [&]() -> int {
    studies::StabilityOptions options;
    options.speed_mps = speed;
    options.threshold = threshold;
    options.undamped = undamped;
    options.block_wheelsets = block;
    if (!speeds.empty()) options.sweep = studies::ParseSpeedRange(speeds, true, "--speeds");
    if (!critical.empty()) options.critical = studies::ParseSpeedRange(critical, false, "--critical");
    const bool embedded = deck.empty();
    const std::string stem = embedded ? std::string(railfreq::app::kStabilityDefaultDeckName)
                                      : std::filesystem::path(deck).stem().string();
    const general_vehicle::VehicleInputs inputs =
        embedded ? railfreq::app::ReadStabilityDefaultDeck() : general_vehicle::ReadVehicleDeck(deck);
    if (options.critical && !critical.empty() &&
        std::count(critical.begin(), critical.end(), ':') == 1) {
      options.critical->step_mps = inputs.has_critical_range ? inputs.critical_step_mps : 1.0;
    }
    const studies::StabilityRun run = studies::RunStability(inputs, options);
    studies::PrintStabilityReport(std::cout, run);
    for (const std::string& w : run.warnings) {
      fmt::print(std::cerr, "railfreq-stability: warning: {}\n", w);
    }
    const std::filesystem::path dir = out_dir.empty() ? std::filesystem::path(stem + ".out")
                                                      : std::filesystem::path(out_dir);
    railfreq::report::StabilityReport html = studies::MakeStabilityReport(run);
    if (!time_domain.empty()) {
      studies::AddTimeDomainCriticalSpeed(time_domain, run, &html);
      fmt::print(std::cout, "\nNONLINEAR CRITICAL SPEED (time domain, {}):\n", time_domain);
      for (const auto& row : html.nonlinear_comparison.rows) {
        fmt::print(std::cout, "  {:<92} {:>8} {:>12} {:>10}\n", row[0], row[1], row[2], row[3]);
      }
    }
    std::vector<railfreq::report::OutputFile> files = studies::StabilityOutputFiles(run);
    std::string report_path = report;
    if (report_path.empty() && (embedded || !time_domain.empty())) report_path = (dir / "stability_report.html").string();
    railfreq::report::WriteOutputFiles(files, dir);
    if (!report_path.empty()) railfreq::report::WriteStabilityReport(html, report_path);
    fmt::print(std::cout, "\nSUMMARY: {} modes, {} real roots at {:.4g} m/s; {} speeds swept; "
                          "outputs in {}/{}\n",
               run.design.modes.size(), run.design.real_roots.size(), run.design_speed_mps,
               run.sweep.size(), dir.string(),
               report_path.empty() ? "" : "; report " + report_path);
    return 0;
  });
}
