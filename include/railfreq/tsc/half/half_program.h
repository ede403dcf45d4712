#pragma once
/// Program HALF (TSC report §7): vertical wheel–rail forces and track deflections of a
/// half car and one truck on a flexible track, under a sinusoidal surface irregularity.
/// Model (upward positive, SI):
///   y1 half car body M1 = W1/g, on the secondary K1, C1 = 2β sqrt(K1 M1) (eq. 7-6);
///   y2 truck M2 = W2/g, whose primary K2 acts on the mean of the two wheelsets through an
///      equalizer bar: force K2 (y2 − (y3 + y4)/2) (eq. 7-8; model::EqualizerSpringDamper);
///   y3 front (leading) and y4 rear wheelset, mass m = W/g each, on the rail;
///   the rail: one rail on a visco-elastic foundation (K, ζ, ρt = rail + ties, EI), whose
///      compliances G11 (point) and G12 (at the wheelbase ℓ) couple the two contacts
///      (track::ExactTrackCompliance; the corrected closed form 7-9…7-19 of
///      track::TscTrackCompliance gives the same numbers, and the run reports the largest
///      difference between the two over its frequencies);
///   contacts: y3 = v1 − δ1, y4 = v2 − δ2, δ = (G/2) F (eqs. 7-1…7-4 with our signs, see
///      below for the 1/2), F the dynamic wheel–rail forces. Solved by analysis::SolveCoupledFrequencyResponse: the
///      eight unknowns y1…y4, F1, F2 (δ1, δ2 follow) per unit irregularity v0.
/// Irregularity: the front wheel meets it first, the rear one ℓ/V later (v̂2 = e^{−iωℓ/V});
/// the report's v2 = v0 sin(2π(x + ℓ)/λ) labels the leading wheel 2 — only the labels differ.
/// Full-car extension (A2, RHO): car body 2·M1 with pitch inertia 2·M1·RHO² on two trucks at
/// ±A2/2, four wheelsets, the 4 × 4 compliance G_ij = α(|x_i − x_j|)/2 of the same rail (every
/// wheel loads the rail under every other), inputs delayed by their distance from the leader.
/// Rails: K, ρt, EI, ζ are single-rail values (Table 7-1; K is the US track modulus per
/// rail); each wheelset stands on two identical rails in parallel, so a wheelset force F
/// deflects each rail by G·F/2: the contacts see G/2. F1, F2 are per wheelset (each wheel
/// carries half); δ1, δ2 and G11, G12 are those of one rail (the report's Figure 7-6).
#include <ostream>
#include <vector>

#include "railfreq/analysis/complex_modes.h"
#include "railfreq/linearize/linear_system.h"
#include "railfreq/analysis/track_coupled_response.h"
#include "railfreq/model/vehicle.h"
#include "railfreq/tsc/half/half_inputs.h"
#include "railfreq/report/results.h"
#include "railfreq/track/tsc_track_compliance.h"

namespace railfreq::tsc {

struct HalfModel {
  model::Vehicle vehicle;
  int body = -1;                  ///< DOF of the (half) car body bounce y1
  int pitch = -1;                 ///< car body pitch DOF (full-car extension only, else −1)
  std::vector<int> trucks;        ///< truck bounce DOFs, front first (one for HALF)
  std::vector<int> wheels;        ///< wheelset DOFs, front first (two for HALF)
  std::vector<double> wheel_x_m;  ///< wheelset positions (x forward)
  double secondary_damping_ns_per_m = 0.0;   ///< C1
  track::TscTrack track;                     ///< K, ρt, EI, ζ
};

HalfModel BuildHalfModel(const HalfInputs& inputs);

struct HalfRun {
  HalfModel model;
  linearize::LinearSystem system;              ///< vehicle alone (4 DOFs)
  analysis::ModesResult rigid_track_modes;    ///< body and truck modes with the wheelsets on rigid track
  analysis::CoupledFrequencyResponse response;
  std::vector<track::TrackCompliance> compliance;   ///< G11, G12 per frequency
  double closed_form_max_relative_difference = 0.0; ///< |TSC closed form − exact| / |exact|
  report::Results results;
};

/// @throws core::NumericalError if the vehicle–track system is singular.
HalfRun RunHalf(const HalfInputs& inputs);

void PrintHalfReport(std::ostream& out, const HalfInputs& inputs, const HalfRun& run);

}  // namespace railfreq::tsc
