#include "app/curving_command.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ostream.h>

#include "app/cli_parsers.h"
#include "app/program_main.h"
#include "app/run_timings.h"
#include "app/stability_default_deck.h"
#include "railfreq/core/atomic_output.h"
#include "railfreq/general_vehicle/vehicle_deck.h"
#include "railfreq/studies/curving_study.h"

namespace railfreq::app {
namespace {

struct CurvingArgs {
  std::string deck, out_dir, radius, speed;
  double cant_m = 0.0, mu = 0.4, rail_distance = 1.5;
  std::string creep_law = "fastsim";
  int fastsim_grid = 20;
  bool cant_given = false, rail_distance_given = false;
};

// "150", "150,300,-600", "inf": radii in m.
std::vector<double> ParseRadii(const std::string& text) {
  std::vector<double> out;
  size_t start = 0;
  while (start <= text.size()) {
    const size_t comma = text.find(',', start);
    const std::string item = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    double r = 0.0;
    if (item == "inf" || item == "straight") {
      r = std::numeric_limits<double>::infinity();
    } else {
      size_t used = 0;
      try {
        r = std::stod(item, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != item.size() || item.empty() || std::isnan(r)) {
        throw std::invalid_argument(fmt::format("--radius: '{}' is not a radius in m (e.g. 150, -600, inf)", item));
      }
    }
    out.push_back(r);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

int Run(const CurvingArgs& a) {
  const auto start = std::chrono::steady_clock::now();
  const bool embedded = a.deck.empty();
  core::PhaseTimings read;
  const general_vehicle::VehicleInputs inputs = read.Time("setup", [&] {
    return embedded ? ReadStabilityDefaultDeck() : general_vehicle::ReadVehicleDeck(a.deck);
  });
  // The curve: the command line, else the deck's CURVE card, else (embedded deck only) track
  // case 1's steady curve.
  studies::CurvingOptions o;
  const general_vehicle::VehicleCurveInput& card = inputs.curve;
  if (!a.radius.empty()) {
    o.radii_m = ParseRadii(a.radius);
  } else if (card.given) {
    o.radii_m = {card.radius_m};
  } else if (embedded) {
    o.radii_m = {150.0};
  } else {
    throw std::invalid_argument("give --radius R (m; a list R1,R2,... for a diagram) or a CURVE card");
  }
  o.cant_m = a.cant_given ? a.cant_m : card.given ? card.cant_m : embedded ? 0.1 : 0.0;
  o.rail_distance_m = a.rail_distance_given ? a.rail_distance : card.rail_distance_m;
  o.friction_coefficient = a.mu;
  o.creep_law = a.creep_law == "fastsim"  ? contact::CreepLaw::kFastsim
                : a.creep_law == "polach" ? contact::CreepLaw::kPolach
                                          : contact::CreepLaw::kShenHedrickElkins;
  o.fastsim_grid = a.fastsim_grid;
  if (!a.speed.empty()) {
    o.speeds_mps = ParseSpeedList(a.speed, "--speed");
  } else if (embedded) {
    o.speeds_mps = {4.4};
  } else if (inputs.design_speed_mps > 0.0) {
    o.speeds_mps = {inputs.design_speed_mps};
  } else {
    throw std::invalid_argument("give --speed V (the deck has no SPEED card)");
  }
  studies::CurvingRun run = studies::RunCurving(inputs, o);
  run.timings.Add("setup", read.Seconds("setup"));
  core::ScopedPhase output_phase(&run.timings, "output");
  studies::PrintCurvingReport(std::cout, run);
  const std::filesystem::path dir =
      !a.out_dir.empty() ? std::filesystem::path(a.out_dir)
      : embedded         ? std::filesystem::path(std::string(kStabilityDefaultDeckName) + "_curving.out")
                         : std::filesystem::path(std::filesystem::path(a.deck).stem().string() + ".out");
  std::vector<core::OutputFile> files = studies::CurvingOutputFiles(run);
  output_phase.Stop();
  run.timings.Add("total", SecondsSince(start));
  ReplaceFile(&files, "results.json", studies::CurvingResultsJson(run));
  core::WriteOutputFiles(files, dir);
  fmt::print(std::cout, "\nSUMMARY: {} curving case(s), {} without a steady state, largest Y/Q {:.3f}; outputs in {}/\n",
             run.cases.size(), run.failures.size(), studies::LargestYOverQ(run.cases.front()), dir.string());
  return 0;
}

}  // namespace

int CurvingCommand(int argc, char** argv) {
  CLI::App app{
      "Quasi-static curving of a general vehicle deck: the steady state of the nonlinear model "
      "(profile contact, gravity, static preload) in a circular curve of radius R and cant h at "
      "speed V; per wheelset the lateral shift and yaw, per wheel Q, Y, Y/Q, the contact angle, "
      "creepages and creep forces. Lists of radii and speeds give a curving diagram.",
      "railfreq-curving"};
  CurvingArgs args;
  app.add_option("deck", args.deck, "general vehicle deck with TYPE=PROFILE contacts (default: the embedded "
                                    "Manchester vehicle 1 in track case 1's curve)");
  app.add_option("--radius", args.radius, "curve radius in m, > 0 to the left, < 0 to the right, inf straight (overrides CURVE); "
                                          "a list R1,R2,... for a curving diagram");
  app.add_option("--cant", args.cant_m, "cant h of the outer rail (m, e.g. 0.1)")
      ->check(NonNegativeFinite())
      ->each([&](const std::string&) { args.cant_given = true; });
  app.add_option("--speed", args.speed, "speed(s): 4.4 (m/s), 16km/h, a list v1,v2,...; default the deck's SPEED");
  app.add_option("--mu", args.mu, "wheel-rail friction coefficient (default 0.4)")->check(FiniteRange(0.01, 1.5));
  app.add_option("--creep-law", args.creep_law, "fastsim (Kalker's FASTSIM with spin, default), she (Shen-Hedrick-Elkins) or polach (Polach 1999)")
      ->check(CLI::IsMember({"she", "fastsim", "polach"}));
  app.add_option("--fastsim-grid", args.fastsim_grid,
                 "FASTSIM's elements per strip and strips n (n x n; force error ~1/(2 n^2); default 20)")
      ->check(CLI::Range(1, 200));
  app.add_option("--rail-distance", args.rail_distance, "distance 2b over which the cant is measured (m, default 1.5)")
      ->check(FiniteRange(0.5, 3.0))
      ->each([&](const std::string&) { args.rail_distance_given = true; });
  app.add_option("--out,-o", args.out_dir, "output directory (default ./<deck-stem>.out)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return ParseErrorExit(app, e);
  }
  return RunReportingErrors("curving", [&]() -> int { return Run(args); });
}

}  // namespace railfreq::app
