#pragma once
/// railfreq-psd: the response of a general vehicle deck (general_vehicle/vehicle_deck.h) to random
/// track (after the TSC report's RAILPL and TRKVPSD, §3 and §8.4).
///
/// The track spectrum (PSD card or --track) supplies up to three uncorrelated components,
/// each one stationary random process along the track met by every wheelset with its delay
/// τ_j = (x_lead − x_j)/V (wheelbase filtering):
///   vertical    z_v, half-sum of the two rail heights (m)    → "<ws>.vertical" inputs,
///               through the wheelsets' contact springs (KN > 0, wheelset z or roll DOF);
///   alignment   y_a, half-sum of the rails' lateral positions (m) → "<ws>.alignment";
///   cross-level θ, track roll angle (rad) → "<ws>.cross_level" (it raises the rails ±ℓθ in
///               the contact springs and moves the contact by r0 θ laterally).
/// Gauge is not applied: a gauge variation has no first-order effect on a symmetric
/// wheelset with linear (conical) contact. A component the spectrum does not provide (e.g.
/// the cross-level of FRA's Hamid–Yang form) is left out with a note.
/// For an output y (a car-body point's vertical or lateral acceleration, or a DOF
/// displacement):  G_y(f) = Σ_c |H_y(f) a_c(f)|² S_c(f/V)/V  (analysis::SolveRandomResponse),
/// one-sided, per Hz. The system is linearised at V (linearize::Linearize), BLOCK DOFs
/// removed; the reference configuration is the static equilibrium (no preload).
/// Ride (psd/ride_indices.h): EN 12299 Wb/Wd weighted rms, N_MV estimate, Sperling Wz, EN
/// 14363 0.4–10 Hz rms against the passenger-coach limits, at each ride point.
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <Eigen/Core>

#include "railfreq/linearize/linear_system.h"
#include "railfreq/analysis/random_response.h"
#include "railfreq/core/phase_timings.h"
#include "railfreq/psd/ride_indices.h"
#include "railfreq/psd/track_spectrum.h"
#include "railfreq/report/results.h"
#include "railfreq/general_vehicle/general_vehicle.h"
#include "railfreq/general_vehicle/vehicle_inputs.h"

namespace railfreq::studies {

struct PsdOptions {
  std::optional<std::string> track_spec;   ///< overrides the PSD card
  std::optional<double> speed_mps;         ///< overrides SPEED
};

/// One irregularity component and whether it was applied.
struct PsdComponent {
  psd::Irregularity component = psd::Irregularity::kVertical;
  bool applied = false;
  std::string description;     ///< TrackSpectrum::description() when provided
  std::string note;            ///< why it is not applied, or "" when applied
  std::vector<double> temporal_psd;   ///< S_c(f/V)/V at each frequency (applied only)
  double track_rms = 0.0;      ///< √∫ S_t df over the run's band (m or rad)
};

/// A car-body point and its acceleration PSDs ((m/s²)²/Hz), total and by applied component.
struct PsdPoint {
  std::string name;
  std::string tag;             ///< file-name part, e.g. "centre", "bogie1"
  std::string body;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();   ///< vehicle frame
  std::vector<double> vertical, lateral;
  std::vector<std::vector<double>> vertical_by_component, lateral_by_component;  ///< [applied c][f]
  double vertical_rms = 0.0, lateral_rms = 0.0;   ///< over the run's band (m/s²)
  double vertical_band_rms = 0.0, lateral_band_rms = 0.0;   ///< over PSDBAND (m/s²)
};

struct PsdDofRms {
  std::string dof;
  std::string unit;            ///< "m" or "rad"
  double rms = 0.0;            ///< over the run's band
};

struct PsdRun {
  std::string title;
  std::string spec_text;
  double speed_mps = 0.0;
  std::vector<double> frequencies_hz;
  double octave_b = 3.0;
  double band_lo_hz = 0.4, band_hi_hz = 10.0;   ///< PSDBAND
  std::vector<PsdComponent> components;   ///< vertical, alignment, cross-level, gauge
  std::vector<int> applied;               ///< indices into components, in order
  std::vector<PsdPoint> points;
  std::vector<PsdDofRms> dof_rms;
  psd::RideTable ride;
  std::vector<std::string> warnings;
  std::string equilibrium_text;     ///< studies/equilibrium_summary.h: the echo block
  nlohmann::json equilibrium;       ///< … and results.json's `equilibrium`
  /// Wall seconds per phase (results.json `timings_s`, written by the program): "setup"
  /// (building the vehicle: contact tables, static equilibrium; the spectra and outputs),
  /// "linearisation" (the system at V), "eigen" (its stability check) and "solve" (the
  /// random response and ride values).
  core::PhaseTimings timings;
};

/// The linear problem of a run before it is solved: the system at V (BLOCK DOFs removed),
/// the outputs (per ride point vertical then lateral acceleration, then every rigid-body DOF
/// displacement, rows dof_rows of the system), the applied components and their spectra,
/// and `run` with everything but the PSDs filled in. For independent checks (the
/// time-domain realisation test) and other front-ends.
struct PsdProblem {
  linearize::LinearSystem system;
  std::vector<analysis::RandomOutput> outputs;
  std::vector<analysis::RandomComponent> components;   ///< applied, in run.applied order
  std::vector<psd::TrackSpectrum> spectra;             ///< of the applied components
  std::vector<int> dof_rows;
  PsdRun run;
};

/// @throws as RunPsd.
PsdProblem BuildPsdProblem(const general_vehicle::VehicleInputs& inputs, const PsdOptions& options = {});

/// @throws deck::DeckError for a bad PSD card spec or a missing speed/spectrum given in the
///   deck; std::invalid_argument for a bad --track or --speed; core::NumericalError if
///   the system is singular at a frequency.
PsdRun RunPsd(const general_vehicle::VehicleInputs& inputs, const PsdOptions& options = {});

/// The printed report: conventions, components, ride table, point rms, DOF rms.
void PrintPsdReport(std::ostream& out, const PsdRun& run);

/// results.json (extra "random_response" and "ride"), acceleration_psd.csv (and
/// acceleration_psd_by_component.csv, track_psd.csv), SVG plots, and per point and direction the n-th octave
/// mean squares <tag>_<vertical|lateral>_octaves.csv / .svg.
report::Results PsdResults(const PsdRun& run);

}  // namespace railfreq::studies
