#pragma once
/// The output files of a sweep (or one shard of it), reading them back, and merging shards.
///
/// results.csv (RFC 4180, '\n' line ends, UTF-8): header
///   point,<param1>,<param2>,…,<quantity> [<unit>],status,mode,frequency_hz,message
/// then one row per point in ascending point index; numbers in shortest round-trip form
/// ("0.1", "1e+06"), an empty cell for NaN; fields with ',', '"', CR or LF are quoted.
///
/// results.json:
///   {program: "SWEEP", deck, quantity, unit,
///    parameters: [{name, spacing: "linear"|"log"|"list", values: [], texts: []}],
///    shard: {index, count},
///    points: [{point, params: {name: value, …}, value (null when NaN), status, mode,
///              frequency_hz (null when NaN), message}],
///    timings_s: {phase: wall seconds} (only when SweepResults::timings has phases)}
/// (texts: the PARAM text each value was passed to the deck as).
///
/// Plot (only for a complete sweep, shard 1/1; a shard's plot would have holes):
///   one parameter:  sweep.svg, report::RenderSvg of the value against the parameter (points
///                   sorted by it; log x for a :log range, linear y; non-ok points break the
///                   line), and a horizontal line at the boundary when one is set;
///   two parameters: heat_map.svg, report::RenderHeatMap with x the first parameter, y the
///                   second (each sorted; log axes for :log ranges), the contour at the
///                   boundary when one is set;
///   three or more:  no plot.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "railfreq/core/atomic_output.h"
#include "railfreq/sweep/sweep_runner.h"

namespace railfreq::sweep {

/// The default stability boundary of a quantity: 0 for "min_damping@V" (ζ = 0), none for
/// "critical_speed".
std::optional<double> DefaultBoundary(const std::string& quantity);

/// The CSV text (scheme above).
std::string RenderCsv(const SweepResults& results);

/// The results.json document (scheme above).
nlohmann::ordered_json ToJson(const SweepResults& results);
/// Its text as written: two-space indent, invalid UTF-8 as U+FFFD, final newline.
std::string RenderJson(const SweepResults& results);

/// Inverse of ToJson (total_points recomputed from the parameters). Optional when reading:
/// a parameter's "spacing" (default "list") and "texts" (default: FormatNumber of the
/// values), a point's "mode", "message" (default "") and "frequency_hz" (default null).
/// @throws std::runtime_error "<where>: …" naming the missing or malformed member.
SweepResults FromJson(const nlohmann::ordered_json& json, const std::string& where);

/// FromJson of DIR/results.json.
/// @throws std::runtime_error if it cannot be read or parsed (message names the file).
SweepResults ReadSweepResults(const std::filesystem::path& dir);

/// "sweep.svg", "heat_map.svg", or "" when no plot is drawn.
std::string PlotFileName(const SweepResults& results);
/// Why no plot is drawn (e.g. "no plot: 3 parameters (plots are drawn for one or two)"),
/// or "" when one is.
std::string NoPlotReason(const SweepResults& results);

/// results.csv, results.json and the plot (if any), contents ready to write.
/// @throws std::runtime_error if the plot cannot be rendered.
std::vector<core::OutputFile> RenderSweepOutputs(const SweepResults& results,
                                                   std::optional<double> boundary);

/// Writes RenderSweepOutputs into `dir` atomically (core::WriteOutputFiles: staged in a
/// sibling directory and moved into place when complete). Returns the file names written.
/// @throws std::runtime_error on I/O failure.
std::vector<std::string> WriteSweepOutputs(const SweepResults& results,
                                           const std::filesystem::path& dir,
                                           std::optional<double> boundary);

/// The stdout table: one row per point (point, parameter values, value, status).
std::string RenderTable(const SweepResults& results);

/// "SUMMARY: 12 points (shard 1/1 of 12), 10 ok, 2 not_found; least 41.5 m/s at point 3,
/// greatest 77 m/s at point 8; outputs in DIR/ (results.csv, results.json, heat_map.svg)".
std::string SummaryLine(const SweepResults& results, const std::filesystem::path& dir,
                        const std::vector<std::string>& files);

/// Merges the results of shards of one sweep (e.g. ReadSweepResults of each --merge DIR);
/// `names` (same length) label them in messages. The result is shard 1/1 with every point.
/// @throws std::runtime_error if the shards differ in deck, quantity, unit, shard count N or
///         parameters (names, spacing, values, texts), if a point is not of its shard (p mod N ≠ i − 1), if a point index is out of range or its parameter
///         values are not the plan's, if a point appears in two shards ("point 7 is in both A
///         and B"), or if points are missing ("missing points: 3, 5-9 (6 of 12)").
SweepResults MergeShards(const std::vector<SweepResults>& shards,
                         const std::vector<std::string>& names);

}  // namespace railfreq::sweep
