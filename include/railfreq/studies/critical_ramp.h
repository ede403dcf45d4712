#pragma once
/// The nonlinear critical speed of a general vehicle deck by the ramp method, next
/// to the linear critical speed of the same model linearised at the centred wheelset.
///
/// Linear: analysis::FindCriticalSpeed on general_vehicle::LinearSystemAt(model, V) (BLOCK removed), ζ* = 0,
///   over the deck's CRITICAL range (else 10–150 m/s in 2 m/s steps), modes up to FMAX: the
///   time-domain model linearised at the centred wheelset (for profile contact the tangent
///   of the tables, λ(0)). When the model has the nonlinear profile contact, the deck's own
///   linear critical speed (railfreq-stability's quasi-linear contact, e.g. the equivalent
///   conicity at YHAT) is found too and reported beside it.
/// Ramp down (from a hunting limit cycle): signal DOF displaced by `down_amplitude`, held at
///   V_max for `hold` s, then V(t) = V_max − a (t − hold) down to V_min (stopped early once
///   the signal's peak-to-peak over 2 s is below 2 % of the initial displacement). The
///   nonlinear critical speed is where the last limit cycle is lost: the speed of the last
///   cycle whose amplitude is ≥ 0.1 of the mean amplitude A_LC of the last five cycles of the
///   hold (timesim::LastCycleAbove); the hunting frequency is the mean of the three cycles
///   up to it. A warning if A_LC differs by more than 10 % from the five cycles before.
/// Ramp up (from a perturbed state): the critical mode's shape at V_c (largest component
///   `up_amplitude`; the signal DOF alone if there is no linear critical speed) at V_up, then
///   V(t) = V_up + a t up to V_max. The envelope's minimum is where the least-damped mode's
///   σ = Re λ crosses 0 (timesim::EnvelopeMinimumTime): the Hopf point of the nonlinear model
///   in the time domain, which must equal the linear critical speed when the amplitude there
///   is small; the speed where the amplitude first reaches ½ of the limit cycle's is the
///   jump to hunting.
/// Defaults from the linear critical speed V_c: V_max = 1.15 V_c, V_min = 0.5 V_c, V_up the
///   speed from which the critical mode decays by a factor 1000 on the way up to V_c
///   (∫ σ dV / a = −ln 1000 over the linear scan; ≥ 0.5 V_c); a = 1 m/s², hold 5 s, amplitudes 5 mm (down) and 0.5 mm (up); the
///   signal is the lateral displacement of the leading wheelset. Track: straight and perfect.
/// Both ramps are biased by the rate (the collapse after the fold takes a few cycles; the
/// envelope minimum moves by O(a)); halving a shows the size of the bias.
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "railfreq/general_vehicle/general_vehicle.h"
#include "railfreq/general_vehicle/vehicle_inputs.h"
#include "railfreq/timesim/hunting_envelope.h"
#include "railfreq/timesim/integrator.h"

namespace railfreq::studies {

struct CriticalRampOptions {
  std::optional<double> v_max_mps, v_min_mps, v_up_start_mps;
  std::optional<double> rate_mps2;        ///< a > 0
  std::optional<double> hold_s;           ///< ≥ 0
  std::optional<double> down_amplitude_m, up_amplitude_m;
  std::string signal;                     ///< DOF name; empty: leading wheelset's y
  /// Range of the linear critical-speed search (m/s) instead of the deck's CRITICAL card.
  std::optional<double> linear_min_mps, linear_max_mps, linear_step_mps;
  bool run_down = true, run_up = true;
};

/// One ramp: the signal against time and speed, and its cycles.
struct RampRecord {
  std::vector<double> times_s, speeds_mps, signal;
  std::vector<timesim::EnvelopeCycle> cycles;
  timesim::IntegratorStats stats;
  double wall_time_s = 0.0;
  double atol_m = 0.0;
};

struct CriticalRampComparison {
  std::string signal;
  double rate_mps2 = 0.0, hold_s = 0.0, down_amplitude_m = 0.0, up_amplitude_m = 0.0;
  double v_max_mps = 0.0, v_min_mps = 0.0, v_up_start_mps = 0.0;
  // Linear.
  std::optional<double> linear_critical_mps;
  double linear_frequency_hz = 0.0;
  std::string linear_mode;
  /// The deck's own linear analysis (railfreq-stability: the quasi-linear contact of each
  /// CONTACT card, e.g. an equivalent conicity at an amplitude) when it differs from the
  /// time-domain model's linearisation (nonlinear profile contact).
  std::optional<double> deck_linear_critical_mps;
  double deck_linear_frequency_hz = 0.0;
  std::string deck_linear_contact;
  // Ramp down.
  std::optional<RampRecord> down;
  double limit_cycle_amplitude_m = 0.0, limit_cycle_frequency_hz = 0.0;   ///< at V_max, end of hold
  std::optional<double> nonlinear_critical_mps;
  double nonlinear_frequency_hz = 0.0;
  // Ramp up.
  std::optional<RampRecord> up;
  std::optional<double> hopf_mps;          ///< envelope minimum
  double hopf_frequency_hz = 0.0, hopf_amplitude_m = 0.0;
  std::optional<double> jump_mps;          ///< amplitude first ≥ ½ limit-cycle amplitude
  std::vector<std::string> warnings;
};

/// A ramp whose record (hold + |V1 − V0|/rate at the output step) would exceed
/// timesim::kMaxOutputTimes; what() gives the times, the step and the limit.
class RampSizeError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// @throws std::invalid_argument (options, no linear critical speed and no V_max given,
///   unknown signal), RampSizeError (checked before integrating), core::NumericalError
///   (eigenvalues, integration).
/// @param deck_linear  the deck's linear model (quasi-linear contact) when `model` has the
///   nonlinear profile contact, else null.
CriticalRampComparison RunCriticalRamp(const general_vehicle::VehicleInputs& inputs, const general_vehicle::GeneralVehicle& model,
                                       const general_vehicle::GeneralVehicle* deck_linear,
                                       const CriticalRampOptions& options,
                                       const timesim::IntegratorOptions& integrator,
                                       const timesim::OutputCallback& progress = {});

}  // namespace railfreq::studies
