#pragma once
/// Program FULL (TSC report §4): rigid car body (bounce z2, pitch φ) on two
/// trucks (bounce and pitch each), primary springs k1/2 at each wheel to the
/// rigid track, secondary spring k2 and damper c2 per truck; six coordinates
/// equivalent to (z2, φ, v1, v2, v3, v4) of eqs. 4-1a…f. Built from the
/// general model and linearised; responses to a sinusoidal vertical track
/// irregularity met with the wheel-spacing delays of eqs. 4-10.
///
/// Geometry (vehicle frame, x forward): truck 1 (wheels 1, 2) leads at x = +a,
/// truck 2 at x = −a; wheels at ±a ± L/2. The report's φ is our pitch (nose
/// down positive), so the car moves by z2 − aφ over truck 1 and z2 + aφ over
/// truck 2: the report's "(z2 + aφ)" response is over the trailing truck.
/// Damping: c2 = 2 β sqrt(k2 m2) (TSC: β = c2 / (2 m2 ω2), ω2² = k2/m2).
#include <array>
#include <ostream>
#include <vector>

#include "railfreq/analysis/complex_modes.h"
#include "railfreq/linearize/linear_system.h"
#include "railfreq/model/vehicle.h"
#include "railfreq/tsc/full/full_inputs.h"
#include "railfreq/report/results.h"

namespace railfreq::tsc {

struct FullModel {
  model::Vehicle vehicle;
  int car_z = -1, car_pitch = -1;       ///< DOF indices
  std::array<int, 2> truck_z{}, truck_pitch{};
  std::array<int, 4> wheel{};           ///< input indices, wheel 1 leading
  double half_wheelbase_m = 0.0;        ///< a
  double secondary_damping_ns_per_m = 0.0;  ///< c2
};

/// @throws std::invalid_argument on an inconsistent model (inputs are assumed validated).
FullModel BuildFullModel(const FullInputs& inputs, double damping_ratio);

/// Per damping ratio: the linear system, its modes and the complex responses.
struct FullCase {
  double beta = 0.0;
  linearize::LinearSystem system;
  analysis::ModesResult modes;
  Eigen::MatrixXcd q_track;   ///< q̂ per unit v0 (num_dofs × num_frequencies)
};

struct FullRun {
  std::vector<FullCase> cases;
  report::Results results;    ///< the eleven Table 4-3 responses per β, wheel inputs, modes
};

/// Runs FULL over all damping ratios and frequencies.
/// @throws core::NumericalError if a solve fails (singular system, no convergence).
FullRun RunFull(const FullInputs& inputs);

/// Printed output in the spirit of the report: input echo, natural frequencies,
/// one table per β (and M, C, K and solution vectors when PRINT is set).
void PrintFullReport(std::ostream& out, const FullInputs& inputs, const FullRun& run);

}  // namespace railfreq::tsc
