#pragma once
/// The HTML linear stability report (report/stability_report.h) of a stability run:
/// model summary (bodies, suspension), the contact inputs that decide the critical speed
/// (conicity and how it was obtained, creep coefficients, wheel load), the eigenvalue table
/// at the design speed with labels and the real roots apart, the sweep plots, the critical
/// speed with its crossings and the mode shape at onset in plan view, and the statement
/// that this is the LINEAR critical speed, with what a nonlinear check would add.
#include <filesystem>

#include "railfreq/studies/stability_study.h"
#include "railfreq/report/stability_report.h"

namespace railfreq::studies {

report::StabilityReport MakeStabilityReport(const StabilityRun& run);

/// Adds the time-domain comparison (railfreq-timesim --critical-ramp) to the report's
/// critical-speed section: from `timesim_results` (its results.json, "critical_ramp") the
/// Hopf point of the ramp up and the nonlinear critical speed of the ramp down against the
/// linearised time-domain model's and this run's linear critical speeds, with the hunting
/// frequencies and the limit cycle; the amplitude-against-speed figure from ramp_cycles.csv
/// beside it when present. A title different from the run's deck is stated.
/// @throws std::invalid_argument if the file cannot be read, is not JSON or has no
///   "critical_ramp".
void AddTimeDomainCriticalSpeed(const std::filesystem::path& timesim_results, const StabilityRun& run,
                                report::StabilityReport* report);

/// The plan view of a mode shape: each body at its position with its outline, displaced by
/// the shape's lateral and yaw components (zero for bodies without those DOFs).
std::vector<report::PlanViewBody> PlanViewOf(const StabilityRun& run, const analysis::Mode& mode);

}  // namespace railfreq::studies
