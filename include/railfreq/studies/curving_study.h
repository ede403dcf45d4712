#pragma once
/// railfreq-curving's run: quasi-static curving (general_vehicle/curving_equilibrium.h) of a
/// general vehicle deck, at one curve or over a grid of radii × speeds (the curving diagram),
/// the cant fixed. The vehicle is built once with the nonlinear profile contact (μ given) at
/// its static equilibrium under gravity; each case starts from straight track.
/// Outputs (SI inside; the file columns say their units):
///   results.json      radius_m, cant_m, speed_mps, cant_deficiency_mm and wheelsets [...] of
///                     the first case (issue 17's layout), and every case under "cases";
///   wheels.csv        one row per case, wheelset and wheel: shift, yaw, Q, Y, Y/Q, forces,
///                     the contact's angle, creepages, spin, creep forces;
///   curving_diagram.csv / curving_yq.svg   per case: cant deficiency, the largest Y/Q,
///                     ΣY of the leading wheelset, the leading wheelset's shift and yaw, the
///                     traction (only with more than one case).
/// A case without a steady state (no convergence) is listed in `failures` and in the report;
/// the run fails (core::NumericalError) only when no case has one.
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "railfreq/contact/creep_force_law.h"
#include "railfreq/core/atomic_output.h"
#include "railfreq/core/phase_timings.h"
#include "railfreq/general_vehicle/curving_equilibrium.h"
#include "railfreq/general_vehicle/vehicle_inputs.h"

namespace railfreq::studies {

/// At most this many cases (radii × speeds) in one run.
inline constexpr int kMaxCurvingCases = 10000;

struct CurvingOptions {
  std::vector<double> radii_m;       ///< each |R| ≥ 1 m (+ left, − right), or 0 / inf (straight)
  double cant_m = 0.0;               ///< h ≥ 0
  std::vector<double> speeds_mps;    ///< each > 0
  double friction_coefficient = 0.4;   ///< μ of the creep-force saturation
  contact::CreepLaw creep_law = contact::CreepLaw::kFastsim;   ///< FASTSIM (default), SHE or Polach
  int fastsim_grid = 20;             ///< FASTSIM's n × n elements (--fastsim-grid)
  double rail_distance_m = 1.5;      ///< 2b of the cant
};

struct CurvingRun {
  std::string title, deck;
  double friction_coefficient = 0.4;
  contact::CreepLaw creep_law = contact::CreepLaw::kFastsim;
  std::vector<general_vehicle::CurvingEquilibrium> cases;
  std::vector<std::pair<general_vehicle::CurveCase, std::string>> failures;
  core::PhaseTimings timings;
  double wall_time_s = 0.0;
};

/// @throws std::invalid_argument for bad options (an empty or too large grid, a bad value);
///         deck::DeckError / core::NumericalError from building the vehicle; core::NumericalError
///         when no case has a steady state.
CurvingRun RunCurving(const general_vehicle::VehicleInputs& inputs, const CurvingOptions& options);

void PrintCurvingReport(std::ostream& out, const CurvingRun& run);
std::string CurvingResultsJson(const CurvingRun& run);
std::vector<core::OutputFile> CurvingOutputFiles(const CurvingRun& run);

/// The largest Y/Q over a case's wheels (Y/Q of the wheel where it is largest).
double LargestYOverQ(const general_vehicle::CurvingEquilibrium& c);

}  // namespace railfreq::studies
