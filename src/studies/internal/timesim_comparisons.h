#pragma once
// The comparisons of railfreq-timesim against the linear analyses of the same model
// (studies/timesim_study.h: --compare-frf, --compare-psd, --compare-decay).
#include <string>

#include <Eigen/Core>

#include "railfreq/analysis/complex_modes.h"
#include "railfreq/general_vehicle/general_vehicle.h"
#include "railfreq/general_vehicle/vehicle_inputs.h"
#include "railfreq/linearize/linear_system.h"
#include "railfreq/studies/timesim_study.h"
#include "railfreq/timesim/integrator.h"
#include "studies/internal/timesim_track.h"

namespace railfreq::studies::internal {

/// --compare-frf: per frequency of o.compare_frf_hz, the harmonic steady state of the car
/// body's lateral or vertical displacement from rest against the transfer function of the
/// model linearised at `speed`; into run->frf and run->frf_output.
/// @throws std::invalid_argument (options, no car body, unstable system), core::NumericalError.
void RunFrfComparison(const general_vehicle::VehicleInputs& in, const TimesimOptions& o,
                      const general_vehicle::GeneralVehicle& gv, double speed,
                      const timesim::IntegratorOptions& io, TimesimRun* run);

/// --compare-psd: the car body's y and z rms and Welch PSD of the recorded run against the
/// frequency-domain PSD over the realised band; into run->psd.
void ComparePsd(const general_vehicle::VehicleInputs& in, const general_vehicle::GeneralVehicle& gv,
                const Track& track, TimesimRun* run);

/// The start of --compare-decay: the least-damped oscillatory mode below FMAX (label
/// containing o.decay_mode_filter) of the model linearised at the speed.
struct DecayStart {
  analysis::Mode mode;
  linearize::LinearSystem system;   ///< the linearised model of the comparison
  std::string label;
};

/// Finds the mode and sets the initial state to o.decay_amplitude × (Re φ, Re λφ).
/// @throws std::invalid_argument on a speed ramp or when no mode qualifies.
DecayStart PrepareDecay(const general_vehicle::VehicleInputs& in, const TimesimOptions& o,
                        const general_vehicle::GeneralVehicle& gv, double speed, Eigen::VectorXd* q0,
                        Eigen::VectorXd* qd0);

/// Measures the recorded decay of the mode's dominant DOF into run->decay (warnings when
/// it is not a single-mode decay).
void CompareDecay(const DecayStart& start, const TimesimOptions& o, TimesimRun* run);

}  // namespace railfreq::studies::internal
