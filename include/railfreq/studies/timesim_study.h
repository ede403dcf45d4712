#pragma once
/// railfreq-timesim: time integration of the general vehicle deck's nonlinear model
/// (timesim::VehicleOde, CVODE) on straight track with irregularities, and its comparison
/// with the linear analyses.
///
/// Track (each optional, summed): a lateral shift of the alignment (SHIFT card: cosine ramp
///   δ(s) = A (1 − cos(π (s − s0)/L))/2 on s0 ≤ s ≤ s0 + L, A beyond; the smooth ramp keeps
///   δ' continuous for the integrator), and a random realisation of the PSD card's (or
///   --track's) vertical, alignment and cross-level components (psd::TrackRealisation, 2000
///   harmonics over the spec's LAMBDA range or 1–200 m, seeds SEED, SEED+1, SEED+2).
///   s is the path of the leading wheelset, s(t) = ∫ V dt; wheelset j meets s − (x_lead − x_j).
///   A track layout (LAYOUT, SECTION, RAIL cards; track/track_layout.h) adds curves,
///   transitions and cant through the moving frames of timesim/track_frames.h (the vehicle
///   from its straight-track equilibrium at s = 0, the car body's x held), and the rails'
///   offsets: their alignment, vertical and cross-level to the inputs, their gauge widening
///   to the profile contacts. With a layout a CURVE card is left to railfreq-curving.
/// Speed: constant (SPEED / --speed) or a linear ramp V0 → V1 over the duration (--speed-ramp).
/// Initial state: INITIAL cards / --initial NAME=VALUE (m or rad, at rest otherwise).
/// Outputs: every rigid DOF against time, the lateral positions of every body relative to the
/// track centre line (y − δ at the body's x), integrator statistics and wall time.
/// Contact: TYPE=PROFILE contacts are the nonlinear model::ProfileWheelsetContact (tables,
/// μ = 0.4, contact-angle spin off, see GeneralVehicleOptions) unless --linear-contact.
/// --compare-decay: the least-damped oscillatory mode below FMAX of the same model linearised
/// at V (central differences of the nonlinear contact at the centred wheelset) is the
/// initial state (amplitude × Re φ, Re(λφ)); frequency and damping measured from the
/// decay of its dominant DOF (successive maxima) against the eigenvalue.
#include <complex>
#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "railfreq/analysis/en14363_assessment.h"
#include "railfreq/contact/creep_force_law.h"
#include "railfreq/studies/critical_ramp.h"
#include "railfreq/general_vehicle/vehicle_inputs.h"
#include "railfreq/core/atomic_output.h"
#include "railfreq/core/phase_timings.h"
#include "railfreq/timesim/integrator.h"

namespace railfreq::studies {

struct TimesimOptions {
  std::optional<double> speed_mps;                     ///< --speed
  std::optional<std::pair<double, double>> speed_ramp; ///< --speed-ramp V0:V1 (over the duration)
  std::optional<double> duration_s;                    ///< --duration
  std::optional<std::string> track_spec;               ///< --track (random realisation)
  std::map<std::string, double> initial;               ///< --initial NAME=VALUE (SI)
  std::optional<double> relative_tolerance;            ///< --tolerance
  std::optional<double> absolute_tolerance_m;          ///< --atol (positions, m or rad; default 1e-7)
  timesim::Method method = timesim::Method::kBdf;      ///< --method bdf|adams (Adams: non-stiff models)
  bool compare_decay = false;                          ///< --compare-decay
  /// --linear-contact: keep the quasi-linear contact of the linear analyses; default: the
  /// nonlinear profile contact (GeneralVehicleOptions::nonlinear_profile_contact) for
  /// TYPE=PROFILE contacts.
  bool linear_contact = false;
  /// --compare-frf f1,f2,…: sinusoidal irregularity of `frf_component` (amplitude
  /// frf_amplitude, m or rad) met by every wheelset with its delay; the steady-state harmonic
  /// of the car body's lateral (alignment, cross-level) or vertical displacement against the
  /// transfer function of the same model linearised at V.
  std::vector<double> compare_frf_hz;
  std::string frf_component = "alignment";
  /// --compare-psd: after the run on random track (PSD card / --track), the car body's lateral
  /// and vertical displacement rms and Welch PSD (after the first tenth of the record, the
  /// spin-up) against the frequency-domain PSD of the same model linearised at V over the
  /// realised band.
  bool compare_psd = false;
  double frf_amplitude = 1e-3;
  double friction_coefficient = 0.4;                   ///< --mu
  contact::CreepLaw creep_law = contact::CreepLaw::kFastsim;   ///< --creep-law (FASTSIM default)
  int fastsim_grid = 20;                               ///< --fastsim-grid n (n × n elements)
  double decay_amplitude = 1e-3;                       ///< largest component of the mode (m or rad)
  std::string decay_mode_filter;                       ///< --mode: label must contain this (case-insensitive)
  /// --critical-ramp (or a RAMP card): the ramp method of studies/critical_ramp.h; `ramp`
  /// holds the command line's values, which override the RAMP card's.
  bool critical_ramp = false;
  CriticalRampOptions ramp;
};

/// Frequency and damping from a decaying oscillation, against the eigenvalue.
struct DecayComparison {
  std::string mode_label;
  std::string dof;                 ///< the signal measured
  double linear_frequency_hz = 0.0, linear_damping_ratio = 0.0;
  double measured_frequency_hz = 0.0, measured_damping_ratio = 0.0;
  int cycles = 0;                  ///< maxima used
  double amplitude = 0.0;
};

/// One frequency of --compare-frf.
struct FrfComparison {
  double frequency_hz = 0.0;
  std::complex<double> linear, time_domain;   ///< output per unit input amplitude
  double wall_time_s = 0.0;
  int spin_up_periods = 0;
};

/// One output of --compare-psd.
struct PsdComparison {
  std::string output;              ///< DOF name
  double rms_linear = 0.0, rms_time = 0.0;   ///< m, over the realised band
  double gaussian_rms_se = 0.0;    ///< relative standard error of the rms of a Gaussian record
  double welch_mean_ratio = 0.0;   ///< mean of P_Welch / S_linear over the bins with S ≥ 1 % of its peak
  int welch_bins = 0;
  double welch_dof = 0.0;
};

struct TimesimRun {
  std::string title;
  std::string equilibrium_text;   ///< the static equilibrium it starts from (equilibrium_summary.h)
  nlohmann::json equilibrium;     ///< … as results.json's `equilibrium`
  double speed_start_mps = 0.0, speed_end_mps = 0.0;
  double duration_s = 0.0, output_step_s = 0.0;
  timesim::IntegratorOptions integrator;
  std::string track_description;
  std::string contact_description;
  std::vector<std::string> dof_names;            ///< columns of q (rigid and modal DOFs)
  std::vector<double> times_s;
  Eigen::MatrixXd q;                             ///< dof_names × times
  /// Wheel–rail quantities per wheel (nonlinear profile contact only), names
  /// "<wheelset>.left"/".right"; rows of each matrix per wheel × times:
  ///   Y: lateral force of the wheel on the rail in the track frame (N, + left),
  ///   Q: vertical wheel load (N), Y/Q, creepages ξ, η (–) and ϕ (1/m), the contact angle δ
  ///   (rad; of the patch carrying more load), and the normal forces of the tread and flange
  ///   patches (N; two-point contact, model/profile_wheelset_contact.h; a table without
  ///   patches puts its one contact under flange above kFlangeContactAngleRad, 0.35 rad).
  std::vector<std::string> wheel_names;
  Eigen::MatrixXd wheel_y, wheel_q, wheel_xi, wheel_eta, wheel_phi, wheel_delta;
  Eigen::MatrixXd wheel_tread_n, wheel_flange_n;
  /// Per wheelset: ΣY (N) over time, and the Prud'homme limit 10 kN + P/3 (P = 2 Q0 the
  /// static axle load, N) against which its maximum is reported.
  std::vector<std::string> axle_names;
  Eigen::MatrixXd axle_sum_y;
  std::vector<double> prudhomme_limit_n;
  std::vector<double> static_wheel_load_n;       ///< Q0 per wheelset (N)
  /// The EN 14363 running-safety quantities of the wheel–rail histories
  /// (analysis/en14363_assessment.h; passenger vehicle, the layout's smallest radius or the
  /// CURVE card's, straight otherwise); empty when the run is too short or not uniform (a
  /// warning says why).
  std::optional<analysis::En14363Assessment> en14363;
  /// A track layout run (LAYOUT, SECTION, RAIL cards): the leading wheelset's position s (m)
  /// at each output time (the x of wheel_rail.csv's column s_m and of the force plots).
  bool layout_run = false;
  std::vector<double> path_m;
  std::vector<std::string> lateral_names;        ///< bodies
  Eigen::MatrixXd lateral_relative;              ///< y − δ(track at the body) per body × times
  timesim::IntegratorStats stats;
  double wall_time_s = 0.0;
  std::optional<DecayComparison> decay;
  std::vector<FrfComparison> frf;
  std::vector<PsdComparison> psd;
  double psd_band_lo_hz = 0.0, psd_band_hi_hz = 0.0;
  std::string frf_output;                        ///< e.g. "CAR.y per unit alignment (m/m)"
  std::optional<CriticalRampComparison> critical_ramp;
  std::vector<std::string> warnings;
  /// Wall seconds per phase (results.json `timings_s`): RunTimesim records "setup" (building
  /// the vehicle: contact tables, static equilibrium; the track and the initial state),
  /// "linearisation" (--compare-decay: the linear modes), "integration" (the time
  /// integration and its records; the --compare-frf runs; the critical ramps) and
  /// "comparison" (--compare-psd, --compare-decay); the program adds the deck reading to
  /// "setup", and "output" and "total" (app/run_timings.h).
  core::PhaseTimings timings;
};

/// @throws deck::DeckError (deck values), std::invalid_argument (options, unknown DOF),
///   core::NumericalError (integration failure).
TimesimRun RunTimesim(const general_vehicle::VehicleInputs& inputs, const TimesimOptions& options = {},
                      const timesim::OutputCallback& progress = {});

void PrintTimesimReport(std::ostream& out, const TimesimRun& run);
/// results.json, dofs.csv, lateral.csv, lateral_positions.svg, with the profile contact
/// wheel_rail.csv (Y, Q, Y/Q, ξ, η, ϕ per wheel, ΣY per wheelset; with a layout also s_m) and
/// y_over_q.svg, with a layout wheel_y.svg and wheel_q.svg against s; with the critical ramp
/// ramp_down.csv, ramp_up.csv (t, V, signal), ramp_cycles.csv (per cycle: t, V, amplitude,
/// frequency) and critical_ramp.svg (amplitude against speed, both ramps).
std::vector<core::OutputFile> TimesimOutputFiles(const TimesimRun& run);

/// The text of results.json alone (as in TimesimOutputFiles), `timings_s` from run.timings.
std::string TimesimResultsJson(const TimesimRun& run);

/// Frequency (Hz) and damping ratio of a decaying oscillation y(t) (uniform samples) from
/// its successive maxima (parabolic refinement): f = 1/mean period, logarithmic decrement
/// δ = ln(a_1/a_n)/(n − 1), ζ = δ/√(4π² + δ²). @returns false if fewer than 3 maxima.
bool MeasureDecay(const std::vector<double>& t, const std::vector<double>& y, double* frequency_hz,
                  double* damping_ratio, int* cycles);

}  // namespace railfreq::studies
