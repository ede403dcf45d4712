#pragma once
/// The cycle-by-cycle amplitude of an oscillating signal under a slowly varying speed, and
/// the two speeds read from it by the ramp method of the nonlinear critical speed (issue 7):
///
/// Cycles: the signal's alternating extrema with hysteresis (an extremum counts once the
/// signal has moved back from it by h = max(h_min, 0.3 × the largest of the last four
/// swings), so flange impacts and ripple of other modes do not split a cycle; the swings are
/// forgotten when no extremum comes for three half-cycles, so a sudden collapse of the
/// oscillation is followed by its small cycles); positions of the extrema refined by the parabola
/// through the three samples. Cycle k spans two successive maxima t_a < t_b with the minimum
/// between them:
///   A_k = ((y_a + y_b)/2 − y_min)/2 (half the peak-to-peak swing; m or rad),
///   f_k = 1/(t_b − t_a),  t_k = (t_a + t_b)/2,  V_k = V(t_k).
/// Half the peak-to-peak swing is used rather than a peak, because a hunting wheelset in
/// flange contact oscillates about an offset mean.
///
/// Ramp up from a small perturbation (linear regime): for a slowly varying linear system
/// d ln A/dt = σ(V(t)) + O(dV/dt), σ = Re λ of the least-damped mode, so the envelope's
/// minimum marks σ = 0: the Hopf point, i.e. the linear critical speed, seen in the time
/// domain. Read as the vertex of the least-squares parabola through ln A_k against t_k over
/// the cycles with ln A_k ≤ ln A_min + window (default 1, a factor e; at least 5 cycles).
/// Ramp down from a limit cycle: the nonlinear critical speed is the speed of the last cycle
/// whose amplitude is still ≥ fraction × A_ref (A_ref the amplitude at the start of the
/// ramp): where the last limit cycle is lost (a small fraction, 0.1 in critical_ramp.h, so
/// that a smaller limit cycle left after the large one, e.g. tread hunting after flange
/// hunting, counts too). The collapse after the fold takes a few
/// cycles of decay, so the value is biased low by (ramp rate) × (collapse time): halve the
/// rate to see it.
#include <functional>
#include <optional>
#include <vector>

namespace railfreq::timesim {

struct EnvelopeCycle {
  double time_s = 0.0;       ///< t_k (mid-cycle)
  double speed_mps = 0.0;    ///< V(t_k)
  double amplitude = 0.0;    ///< A_k (m or rad)
  double frequency_hz = 0.0; ///< f_k
};

/// @param t uniform or not, strictly increasing; @param y same size; @param speed V(t).
/// @param min_hysteresis h_min (signal units), ≥ 0.
/// @throws std::invalid_argument if the sizes differ.
std::vector<EnvelopeCycle> CycleEnvelope(const std::vector<double>& t, const std::vector<double>& y,
                                         const std::function<double(double)>& speed,
                                         double min_hysteresis = 0.0);

/// The time of the envelope's minimum (parabola vertex of ln A, file comment), or nullopt
/// if the minimum is within two cycles of either end, fewer than 5 cycles qualify, or the
/// fitted parabola is not convex.
std::optional<double> EnvelopeMinimumTime(const std::vector<EnvelopeCycle>& cycles,
                                          double window = 1.0);

/// The index of the last cycle at or after `from` whose amplitude ≥ fraction × reference
/// before the amplitude stays below it to the end of the record; nullopt if the
/// amplitude never falls below (the limit cycle persists).
std::optional<size_t> LastCycleAbove(const std::vector<EnvelopeCycle>& cycles, double reference,
                                     double fraction = 0.5, size_t from = 0);

}  // namespace railfreq::timesim
