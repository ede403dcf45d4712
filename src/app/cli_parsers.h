#pragma once
/// The command-line string parsers of the study programs (railfreq-stability, -psd,
/// -timesim): speeds with units, speed ranges and ramps, initial displacements. Each throws
/// std::invalid_argument with a message naming the option; the programs turn that into
/// exit code 1 (app::RunReportingErrors).
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

#include "railfreq/studies/critical_ramp.h"
#include "railfreq/studies/speed_range.h"

namespace railfreq::app {

/// The usage-error exit of every program (README: exit 1 for usage errors): --help and
/// --version print and return 0; any other CLI11 parse error prints
/// "railfreq-<name>: error: <message>" and "Run with --help for the options." on stderr and
/// returns 1 (not CLI11's own codes 104-114).
int ParseErrorExit(const CLI::App& app, const CLI::ParseError& error);

/// Validators with short messages: a finite number > 0 (or >= 0), or one in [lo, hi] printed
/// with %g (CLI11's own print the bound of a double with 300 digits or 1e-12 as 0.000000).
CLI::Validator PositiveFinite();
CLI::Validator NonNegativeFinite();
CLI::Validator FiniteRange(double lo, double hi);

/// "55", "55m/s", "198km/h", "125mph" → m/s. @throws std::invalid_argument naming `what`.
double ParseSpeedWithUnit(const std::string& text, const std::string& what);

/// Parses "V1:V2:dV" or, when !require_step, also "V1:V2" (step left at 1 m/s) in m/s:
/// 0 < V1 < V2 <= analysis::kMaxPlausibleSpeedMps, dV > 0, at most
/// analysis::kMaxCriticalScanPoints speeds. @throws std::invalid_argument "<what> …".
studies::SpeedRange ParseSpeedRange(const std::string& text, bool require_step,
                                    const std::string& what);

/// "V1:V2:dV" (checked as ParseSpeedRange; the speeds of a uniform critical-speed scan,
/// analysis::ScanSpeeds: V1, V1 + dV, … below V2, and V2) or a list "v1,v2,…" (units as
/// ParseSpeedWithUnit, each at most analysis::kMaxPlausibleSpeedMps) → the speeds in m/s.
/// @throws std::invalid_argument "<what> …".
std::vector<double> ParseSpeedList(const std::string& text, const std::string& what);

/// "V0:V1" or "V0:V1:T" → (V0, V1) in m/s (units as ParseSpeedWithUnit); T (s, > 0), the
/// ramp's duration, into *duration_s when given. @throws std::invalid_argument.
std::pair<double, double> ParseSpeedRamp(const std::string& text,
                                         std::optional<double>* duration_s = nullptr);

/// "VMIN:VUP:VMAX" → the ramp speeds (units as ParseSpeedWithUnit). @throws std::invalid_argument.
void ParseRampSpeeds(const std::string& text, studies::CriticalRampOptions* ramp);

/// "NAME=VALUE" → (NAME upper-cased up to the axis, VALUE). @throws std::invalid_argument.
std::pair<std::string, double> ParseInitial(const std::string& text);

}  // namespace railfreq::app
