#pragma once
/// Plausibility and size limits of a time-domain run (railfreq-timesim, the critical ramps),
/// checked before anything is allocated or integrated; the errors name the card or option,
/// the value or size it needs and the limit.

#include "railfreq/analysis/plausible_speed.h"

namespace railfreq::timesim {

/// 1e6 output times per record: 2000 s at the default 2 ms output step, ~10x the longest
/// committed run (the Manchester critical ramp, ~2e4 output times per ramp); one record of a
/// 30-DOF vehicle at this size holds ~0.5 GB of states.
constexpr double kMaxOutputTimes = 1e6;

/// The one speed limit of every program (analysis/plausible_speed.h, 1000 m/s): a speed the
/// linear analyses accept can also be simulated.
constexpr double kMaxSpeedMps = analysis::kMaxPlausibleSpeedMps;

/// 0.1 m: about ten times a wheelset's flange clearance (±8-10 mm); a larger lateral shift
/// (SHIFT AMPLITUDE=) puts the track beside the vehicle.
constexpr double kMaxShiftAmplitudeM = 0.1;

/// 1 m or 1 rad: the largest initial displacement (INITIAL, STATIC, --initial). A hunting
/// wheelset reaches ~10 mm, a car body on its secondary springs ~0.2 m; beyond 1 m or 1 rad
/// the start is not a vehicle on a track (1e300 overflowed the first step and ended in an
/// integrator failure, exit 3, instead of an input error).
constexpr double kMaxInitialDisplacement = 1.0;

/// 1e6 m (or rad, m/s, rad/s): a state component beyond this (in an accepted step or a
/// trial state of CVODE's Newton iteration) is a blow-up, not vehicle motion: a hunting
/// wheelset without flange contact reaches ~1 m, a wheel's spin rate ~650 rad/s at 300 m/s.
/// Without it an overflowing model takes ever smaller steps and never ends.
constexpr double kMaxStateMagnitude = 1e6;

/// 1e-12 s: the integrator's step-size floor, 1e-8 of the shortest period a vehicle model
/// has (~1e-4 s: wheel on a 1e9 N/m contact spring); a run that needs smaller steps has an
/// input or force out of range (a 1e308 m shift took steps of 1e-150 s and never ended).
constexpr double kMinStepS = 1e-12;

}  // namespace railfreq::timesim
