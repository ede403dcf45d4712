#pragma once
/// results.json's `timings_s` (issue 16) in the program front-ends: wall seconds per phase
/// (core::PhaseTimings, std::chrono::steady_clock). Every program records "setup" (reading
/// the deck or files, building the model), its computing phases, "output" (the printed
/// report and the rendering of every output file, results.json once without its timings)
/// and "total" (from the start of the run to the end of "output"). Writing the files to
/// disk comes after the clock stops and is in no phase.
#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "railfreq/core/atomic_output.h"
#include "railfreq/core/phase_timings.h"
#include "railfreq/report/results.h"

namespace railfreq::app {

/// {phase: seconds} of every recorded phase.
nlohmann::json TimingsJson(const core::PhaseTimings& timings);

/// Wall seconds since `start`.
double SecondsSince(std::chrono::steady_clock::time_point start);

/// Replaces the content of the file named `name` in `files`.
/// @throws std::logic_error if there is no such file.
void ReplaceFile(std::vector<core::OutputFile>* files, const std::string& name,
                 std::string content);

/// report::WriteResults with `timings_s`: renders every file within the phase "output" of
/// `timings`, adds "total" (seconds since `start`), renders results.json again with
/// extra["timings_s"] = TimingsJson(timings) and writes the files atomically into `dir`.
/// @throws as report::WriteResults.
void WriteTimedResults(report::Results results, core::PhaseTimings timings,
                       std::chrono::steady_clock::time_point start,
                       const std::filesystem::path& dir);

}  // namespace railfreq::app
