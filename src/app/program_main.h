#pragma once
/// The program contract shared by every front-end (railfreq-full, -flex, …):
///   railfreq-<program> [DECK] [--out DIR]
/// reads the deck (or the program's embedded default deck when DECK is omitted
/// and the program has one), runs the analysis, prints the report to stdout,
/// then writes results.json (with `timings_s`, wall seconds per phase), <family>.csv and
/// <figure>.svg into DIR (default ./<deck-stem>.out/), atomically.
/// Exit codes: 0 success; 1 usage or I/O error; 2 deck error (file:line:column
/// message on stderr, nothing written); 3 numerical failure (singular system,
/// no convergence; nothing written).
#include <filesystem>
#include <functional>
#include <optional>
#include <ostream>
#include <string>

#include "railfreq/core/phase_timings.h"
#include "railfreq/report/results.h"

namespace railfreq::app {

struct ProgramSpec {
  std::string name;          ///< "full"
  std::string description;   ///< one paragraph for --help
  std::string default_deck_name;   ///< e.g. "intercity_1970s" (empty: a DECK is required)
  std::string default_deck_text;
  /// Reads the deck (path, or nullopt for the embedded default), runs, prints to
  /// `out` and returns the results to write, recording results.json's `timings_s` phases
  /// in `timings` (app/run_timings.h): "setup" (the deck), "solve" (the analysis) and
  /// "output" (the printed report); ProgramMain adds the rest of "output" and "total".
  std::function<report::Results(const std::optional<std::filesystem::path>& deck,
                                std::ostream& out, core::PhaseTimings* timings)>
      run;
};

int ProgramMain(int argc, char** argv, const ProgramSpec& spec);

/// The exit-code contract for a program with its own command line: runs `body` and maps
/// deck::DeckError to 2 (its located message on stderr), core::NumericalError to 3
/// ("railfreq-<name>: numerical error: …"), std::invalid_argument to 1
/// ("railfreq-<name>: …") and any other std::exception to 1 ("railfreq-<name>: error: …");
/// otherwise returns what `body` returns.
int RunReportingErrors(const std::string& name, const std::function<int()>& body);

}  // namespace railfreq::app
