#pragma once
/// The result set every program writes: results.json, one CSV per response
/// family, one SVG log-log plot per response figure.
///
/// CSV scheme (<family>.csv): RFC 4180, '\n' line ends, UTF-8. Header line
///   frequency_hz,<variable> [<unit>] beta=<β> magnitude,<variable> beta=<β> phase_deg,...
/// with, for each curve of the family in Results::responses order, a magnitude column
/// and, only if its phase_deg is non-empty, a phase column right after it. " beta=<β>"
/// is left out when the curve has no beta; β is written in shortest round-trip form
/// ("0.1", "0.25"). Header fields containing ',', '"', CR or LF are quoted ("" inside).
/// Then one row per frequency: numbers in shortest round-trip form (fmt "{}", e.g.
/// "0.1", "1e-05", "12.566370614359172"), so strtod gives back the same double.
/// Example:  frequency_hz,z2/v_bar [1] beta=0.1 magnitude,z2/v_bar beta=0.1 phase_deg
///           0.1,1.0000452,-0.2739
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "railfreq/core/atomic_output.h"
#include "railfreq/report/svg_plot.h"

namespace railfreq::report {

/// One frequency response curve, sampled at Results::frequencies_hz.
struct ResponseCurve {
  std::string family;    ///< CSV file stem grouping curves, e.g. "displacement"
  std::string figure;    ///< SVG file stem, one plot per figure, e.g. "fig4-6_car_center_displacement"; empty: not plotted
  std::string title;     ///< verbatim report title, e.g. "Vertical Transmissibility"
  std::string variable;  ///< dependent variable, e.g. "z2/v_bar"
  std::string unit;      ///< unit of magnitude, e.g. "1", "g/m", "rad/m"
  std::optional<double> beta;          ///< damping ratio, where it applies (legend entry)
  std::vector<double> magnitude;       ///< |H|, same length as frequencies_hz
  std::vector<double> phase_deg;       ///< arg H in degrees (empty if not meaningful)
};

struct ModeSummary {
  double frequency_hz = 0.0;    ///< damped natural frequency |Im λ|/2π
  double damping_ratio = 0.0;   ///< −Re λ / |λ|
  std::optional<double> beta;   ///< the damping-ratio case it belongs to, if any
  std::string label;            ///< e.g. "car bounce" (optional)
};

struct Results {
  std::string program;                 ///< e.g. "FULL"
  std::string title;
  nlohmann::json inputs = nlohmann::json::object();  ///< card name -> SI value(s)
  std::vector<double> frequencies_hz;
  std::vector<ResponseCurve> responses;
  std::vector<ModeSummary> modes;
  std::vector<std::string> warnings;
  nlohmann::json extra = nlohmann::json::object();   ///< program-specific additions (e.g. FM, FW)
  /// Lines written on every plot; when empty, DefaultPlotNotes(*this) (the inputs).
  std::vector<std::string> plot_notes;
  /// Further files written beside the others (e.g. octave-band tables and bar graphs):
  /// plain names, not clashing with results.json or the family and figure files.
  std::vector<core::OutputFile> extra_files;
};

/// Checks everything WriteResults relies on:
///  - frequencies_hz, magnitudes, phases, betas, mode values and every number inside
///    `inputs` and `extra` are finite;
///  - each curve's magnitude has frequencies_hz.size() values, phase_deg that many or none;
///  - family and figure are usable file stems: non-empty, at most 200 bytes, no '/', '\\',
///    control characters or leading '.';
///  - column names within a family are distinct (see the CSV scheme above);
///  - `extra` is an object (or null) whose keys do not collide with the standard keys.
/// @throws std::runtime_error naming the response (index, title, variable, β) and the
///         offending array index, e.g. "response 2 (\"Vertical Transmissibility\",
///         z2/v_bar, beta=0.1): magnitude[17] is not finite (nan)".
void ValidateResults(const Results& results);

/// Builds the results.json document:
/// {program, title, inputs, frequencies_hz, responses:[{title, variable, unit, beta?,
///  magnitude[], phase_deg[], family, figure}], modes:[{frequency_hz, damping_ratio, beta?, label?}],
///  warnings[], ...extra}. "beta" appears only when set, "label" only when non-empty;
/// "phase_deg" is always present (possibly empty).
/// @throws std::runtime_error if ValidateResults does (never writes NaN as null).
nlohmann::json ToJson(const Results& results);

/// Distinct families / figures in order of first appearance in `responses`.
std::vector<std::string> Families(const Results& results);
std::vector<std::string> Figures(const Results& results);

/// The CSV column names of one curve (unquoted): magnitude, then phase if it has one.
std::vector<std::string> CsvColumns(const ResponseCurve& curve);

/// The CSV text of one family (scheme above).
/// @throws std::runtime_error if ValidateResults does or no curve has that family.
std::string RenderCsv(const Results& results, const std::string& family);

/// Legend form of a damping ratio: at least two decimals, more only where the value
/// needs them for round trip: 0.1 → "0.10", 0.125 → "0.125", 1 → "1.00".
std::string FormatBeta(double beta);

/// "KEY = value" for each entry of `inputs` (key order), numbers as "{:.6g}", arrays
/// comma-separated; {value(s), unit} objects as "value unit".
std::vector<std::string> DefaultPlotNotes(const Results& results);

/// The plot of one figure: its curves in `responses` order, legend "β = 0.10" (prefixed
/// by the variable when the figure holds several variables; the variable alone when the
/// curve has no beta), title of the first curve, subtitle "<program>: <title>",
/// x-label "Frequency (Hz)", y-label "<variable> (<unit>)" (several variables:
/// "v1, v2 (unit)" or, with different units, "v1 (u1), v2 (u2)"), log-log,
/// notes = plot_notes or DefaultPlotNotes, id "railfreq-<figure>" (other characters
/// than letters, digits, '-', '_' replaced by '_').
/// @throws std::runtime_error if no curve has that figure.
PlotSpec FigurePlot(const Results& results, const std::string& figure);

/// results.json's text: ToJson, two-space indent, invalid UTF-8 as U+FFFD, final newline.
/// @throws std::runtime_error if ValidateResults does.
std::string RenderResultsJson(const Results& results);

/// Every file WriteResults writes, rendered and validated, nothing written: results.json
/// first, then <family>.csv, <figure>.svg and the extra files.
/// @throws std::runtime_error as WriteResults does before touching the file system.
std::vector<core::OutputFile> RenderResultFiles(const Results& results);

/// Writes results.json, <family>.csv and <figure>.svg into `dir` atomically:
/// everything is written to a sibling staging directory first and moved into
/// place only when complete, so a failure leaves no half-written output.
/// Existing files in `dir` with the same names are replaced; other files are kept.
///  - All contents are generated and validated (ValidateResults) before the file
///    system is touched.
///  - The staging directory ".<dir name>.staging-<random>" is created next to `dir`
///    (same file system, so the moves are renames). If `dir` does not exist, the staging
///    directory itself is renamed to `dir` (one atomic step); otherwise each file is
///    renamed into `dir` after checking that no destination is a directory.
///  - On any exception the staging directory and any parent directories this call
///    created are removed; `dir` is left untouched (except if a rename in the final
///    per-file step fails, when files moved before it stay replaced).
/// @throws std::runtime_error (std::filesystem::filesystem_error is one) on I/O failure
///         or anything ValidateResults rejects.
void WriteResults(const Results& results, const std::filesystem::path& dir);

}  // namespace railfreq::report
