#include "app/program_main.h"

#include <chrono>
#include <iostream>
#include <set>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ostream.h>

#include "app/cli_parsers.h"
#include "app/run_timings.h"
#include "railfreq/core/numerical_error.h"
#include "railfreq/deck/deck_error.h"

namespace railfreq::app {

int ProgramMain(int argc, char** argv, const ProgramSpec& spec) {
  CLI::App app{spec.description, "railfreq-" + spec.name};
  std::string deck;
  std::string out_dir;
  auto* deck_option = app.add_option(
      "deck", deck,
      spec.default_deck_name.empty()
          ? "input deck (card format, see README)"
          : fmt::format("input deck (card format, see README); without it the embedded "
                        "default deck '{}' is run",
                        spec.default_deck_name));
  if (spec.default_deck_name.empty()) deck_option->required();
  app.add_option("--out,-o", out_dir,
                 "output directory for results.json, *.csv, *.svg (default ./<deck-stem>.out)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return ParseErrorExit(app, e);
  }
  const std::optional<std::filesystem::path> deck_path =
      deck.empty() ? std::nullopt : std::optional<std::filesystem::path>(deck);
  const std::string stem = deck_path ? deck_path->stem().string() : spec.default_deck_name;
  const std::filesystem::path dir =
      out_dir.empty() ? std::filesystem::path(stem + ".out") : std::filesystem::path(out_dir);
  try {
    const auto start = std::chrono::steady_clock::now();
    core::PhaseTimings timings;
    const report::Results results = spec.run(deck_path, std::cout, &timings);
    for (const std::string& w : results.warnings) {
      fmt::print(std::cerr, "railfreq-{}: warning: {}\n", spec.name, w);
    }
    WriteTimedResults(results, timings, start, dir);
    std::set<std::string> csv, svg;
    for (const auto& r : results.responses) {
      csv.insert(r.family);
      if (!r.figure.empty()) svg.insert(r.figure);
    }
    fmt::print(std::cout,
               "\nSUMMARY: {} responses at {} frequencies, {} modes; outputs in {}/ "
               "(results.json, {} CSV, {} SVG)\n",
               results.responses.size(), results.frequencies_hz.size(), results.modes.size(),
               dir.string(), csv.size(), svg.size());
    return 0;
  } catch (const deck::DeckError& e) {
    fmt::print(std::cerr, "{}\n", e.what());
    return 2;
  } catch (const core::NumericalError& e) {
    fmt::print(std::cerr, "railfreq-{}: numerical error: {}\n", spec.name, e.what());
    return 3;
  } catch (const std::exception& e) {
    fmt::print(std::cerr, "railfreq-{}: error: {}\n", spec.name, e.what());
    return 1;
  }
}

int RunReportingErrors(const std::string& name, const std::function<int()>& body) {
  try {
    return body();
  } catch (const deck::DeckError& e) {
    fmt::print(std::cerr, "{}\n", e.what());
    return 2;
  } catch (const core::NumericalError& e) {
    fmt::print(std::cerr, "railfreq-{}: numerical error: {}\n", name, e.what());
    return 3;
  } catch (const std::invalid_argument& e) {
    // One form for every usage error: "railfreq-<name>: error: <option>: …".
    fmt::print(std::cerr, "railfreq-{}: error: {}\n", name, e.what());
    return 1;
  } catch (const std::exception& e) {
    fmt::print(std::cerr, "railfreq-{}: error: {}\n", name, e.what());
    return 1;
  }
}

}  // namespace railfreq::app
