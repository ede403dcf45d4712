#pragma once
/// The general 3-D vehicle of a stability deck (general_vehicle/vehicle_deck.h), in SI, with
/// every sub-assembly already placed: names are full ("bogie1.frame"), positions are in
/// the vehicle frame (x forward, y left, z up from the rail top, m).
/// Filled by ReadVehicleDeck; consumed by BuildGeneralVehicle (general_vehicle/general_vehicle.h).
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "railfreq/deck/source_location.h"
#include "railfreq/general_vehicle/element_input.h"
#include "railfreq/linearize/profile_contact_settings.h"
#include "railfreq/model/dof.h"
#include "railfreq/track/track_layout.h"
#include "railfreq/units/quantity.h"

namespace railfreq::general_vehicle {

/// What a body is, for mode labels and the report (BODY ROLE=, WHEELSET).
enum class VehicleBodyRole { kCarBody, kBogie, kWheelset, kOther };

/// "car body", "bogie", "wheelset", "other" (the deck's ROLE= keywords in words), for the
/// printed model summary and the HTML report alike.
const char* ToString(VehicleBodyRole role);

/// A rigid body (BODY card) or a wheelset (WHEELSET card).
struct VehicleBodyInput {
  std::string name;
  deck::SourceLocation where;
  VehicleBodyRole role = VehicleBodyRole::kOther;
  double mass_kg = 0.0;
  Eigen::Vector3d inertia_kg_m2 = Eigen::Vector3d::Zero();     ///< Ixx, Iyy, Izz about the CoM
  Eigen::Vector3d products_kg_m2 = Eigen::Vector3d::Zero();    ///< tensor entries Ixy, Ixz, Iyz
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();        ///< centre of mass
  std::vector<model::Axis> dofs;                               ///< active axes
  double length_m = 0.0, width_m = 0.0;                        ///< plan-view outline (report)
  std::string instance;          ///< the PLACE instance holding it ("" at top level)
  // Wheelsets only.
  std::string contact;           ///< CONTACT name
  deck::SourceLocation contact_where;
  double spin_inertia_kg_m2 = -1.0;   ///< < 0: the wheelset's Iyy
};

/// A wheel–rail contact specification (CONTACT card), shared by wheelsets.
struct VehicleContactInput {
  enum class Type { kConical, kProfile };
  std::string name;
  deck::SourceLocation where;
  Type type = Type::kConical;
  // kConical
  double conicity = 0.0;                  ///< λ
  double rolling_radius_m = 0.0;          ///< r0
  double contact_half_distance_m = 0.0;   ///< ℓ
  std::optional<double> f11_n, f22_n, f23_nm, f33_nm2;   ///< given creep coefficients
  std::optional<double> gravitational_stiffness_n_per_m; ///< k_g given
  // kProfile: profiles, gauge, cant, back-to-back, radius, method, ŷ (kalker_factor unused)
  std::optional<linearize::ProfileContactSettings> profile;
  // Both
  double creep_factor = 1.0;                          ///< CREEP: scales f11…f33
  double gravitational_yaw_stiffness_nm_per_rad = 0.0;   ///< KA
  std::optional<double> normal_stiffness_n_per_m;     ///< KN per wheel; absent: Hertz, 1.5 N/δ
  double normal_damping_n_s_per_m = 0.0;              ///< CDAMP per wheel, with KN (default 0)
  std::optional<double> wheel_load_n;                 ///< LOAD per wheel; absent: from the masses
  double rail_head_radius_m = 0.3;                    ///< RRAIL, conical Hertz/Kalker only
  /// SPINCREEP=ON|OFF (default ON): the spin from the contact angles in the linear contact (σ of
  /// model/wheelset_contact.h; 0 for a cone on knife-edge rails either way).
  bool contact_angle_spin = true;
  /// TWOPOINT=ON|OFF (default ON), profiles: tread and flange patches in the nonlinear contact
  /// (model/profile_wheelset_contact.h); OFF: the table's one contact per wheel.
  bool two_point = true;
};

/// DOFs removed by elimination (BLOCK card): the body is held at its reference position
/// along those axes, exactly as an infinitely stiff spring to the ground would hold it.
struct VehicleBlockInput {
  std::string body;
  std::vector<model::Axis> axes;
  deck::SourceLocation where;
};

/// A car-body point of the random response (RIDEPOINT card), vehicle frame (m).
struct VehicleRidePointInput {
  std::string name;
  std::string body;               ///< full body name; "" = the first ROLE=CARBODY body
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  deck::SourceLocation where;
};

/// The random-response cards of railfreq-psd (ignored by the other programs).
struct VehiclePsdInput {
  std::string spec;               ///< PSD: track spec text (psd/track_spectrum_spec.h); "" = none
  deck::SourceLocation spec_where;
  double min_frequency_hz = 0.1, max_frequency_hz = 100.0;   ///< PSDFREQ f1 f2 [n]
  int num_frequencies = 1000;     ///< log-spaced
  double octave_b = 3.0;          ///< OCTAVE 1/b (1, 3/4, 2/3, 1/2, 1/3, 1/4)
  double band_lo_hz = 0.4, band_hi_hz = 10.0;   ///< PSDBAND: the chosen band of the band rms
  std::vector<VehicleRidePointInput> ride_points;
};

/// CURVE RADIUS= CANT= [RAILDISTANCE=]: the steady curve of railfreq-curving and of
/// railfreq-stability's linearisation in a curve (model/steady_curve.h); the command lines'
/// --radius / --cant override it. RADIUS in m (ft in US decks), + left, − right; CANT and
/// RAILDISTANCE in m (in).
struct VehicleCurveInput {
  bool given = false;
  double radius_m = 0.0;
  double cant_m = 0.0;
  double rail_distance_m = 1.5;
  deck::SourceLocation where;
};

/// The track layout of railfreq-timesim (track/track_layout.h), from the cards
///   LAYOUT [ROUNDING=l] [RAILDISTANCE=2b] [START=s0] [FILE=path]   (once; m, in in US decks)
///   SECTION STRAIGHT|TRANSITION|CURVE LENGTH=L [RADIUS=R] [CANT=h]   (repeatable, in order)
///   RAIL SIDE=LEFT|RIGHT|BOTH|GAUGE DIRECTION=LATERAL|VERTICAL SHAPE=SINE|DIP|RAMP|COSINE
///        AMPLITUDE=a START=s0 LENGTH=L [WAVELENGTH=λ]   or   RAIL FILE=path   (repeatable)
/// Sections follow each other from START (default 0, the leading wheelset's position at
/// t = 0); a CURVE has RADIUS (+ left, − right) and CANT h ≥ 0 on the outer rail; a
/// TRANSITION runs linearly in curvature and cant from the section before to the one after
/// (straight track at either end of the layout). LAYOUT FILE: CSV rows s_m,
/// curvature_1_per_m, crosslevel_m (+ raises the left rail) in place of SECTION cards;
/// RAIL FILE: rows s_m, y_left_m, z_left_m, y_right_m, z_right_m. Files relative to the deck.
struct VehicleLayoutInput {
  bool given = false;                 ///< any LAYOUT, SECTION or RAIL card
  double rounding_m = 2.0;            ///< ROUNDING: the kinks' moving average (m)
  double rail_distance_m = 1.5;       ///< RAILDISTANCE 2b (m)
  double start_m = 0.0;               ///< START of the first section (m)
  std::string file;                   ///< LAYOUT FILE= (resolved against the deck's folder)
  deck::SourceLocation where, file_where;
  struct Section {
    enum class Kind { kStraight, kTransition, kCurve } kind = Kind::kStraight;
    double length_m = 0.0;
    double curvature_1_per_m = 0.0;   ///< 1/R, + left (CURVE)
    double cant_m = 0.0;              ///< h ≥ 0 (CURVE)
    deck::SourceLocation where;
  };
  std::vector<Section> sections;
  std::vector<track::RailIrregularity> rails;
  std::vector<deck::SourceLocation> rails_where;   ///< the RAIL card of each of `rails`
  std::string rail_file;              ///< RAIL FILE= (resolved against the deck's folder)
  deck::SourceLocation rail_file_where;
};

/// The time-domain cards of railfreq-timesim (ignored by the other programs).
struct VehicleTimesimInput {
  double duration_s = 0.0;              ///< DURATION (0: not given)
  double output_step_s = 0.0;           ///< OUTPUTSTEP (0: default 0.002 s)
  struct Initial {
    std::string dof;                    ///< full DOF name, e.g. BOGIE1.WS1.y
    double value = 0.0;                 ///< m or rad (SI)
    deck::SourceLocation where;
  };
  std::vector<Initial> initial;         ///< INITIAL name value … (repeatable)
  /// SHIFT AMPLITUDE= START= LENGTH=: a lateral track shift (alignment) of AMPLITUDE (m)
  /// from track position START to START + LENGTH (m, of the leading wheelset's path).
  bool has_shift = false;
  double shift_amplitude_m = 0.0, shift_start_m = 0.0, shift_length_m = 0.0;
  deck::SourceLocation shift_where;
  long seed = 1;                        ///< SEED of a random realisation (PSD card)
  /// SPEEDPOINT S= V= (repeatable, S increasing; SI here): the leading wheelset's speed V at its
  /// track position S (track/speed_profile.h), the plain run's speed unless --speed or
  /// --speed-ramp is given.
  std::vector<double> speed_profile_s_m, speed_profile_v_mps;
  deck::SourceLocation speed_profile_where;   ///< the last SPEEDPOINT card
  /// RAMP [VMAX=] [VMIN=] [VUP=] [RATE=] [HOLD=] [DOWN=] [UP=] [SIGNAL=]: run the critical-speed
  /// ramps (studies/critical_ramp.h; unset fields take its defaults). SI.
  struct Ramp {
    bool given = false;
    std::optional<double> v_max_mps, v_min_mps, v_up_start_mps, rate_mps2, hold_s,
        down_amplitude_m, up_amplitude_m;
    std::string signal;
    deck::SourceLocation where;
  } ramp;
};

struct VehicleInputs {
  std::string title;
  std::string deck_file;
  /// Where an error about the deck as a whole ("no SPEED card") is reported: the last line
  /// of the top-level file, column 1, as the schema's missing cards (deck::Deck::end).
  deck::SourceLocation deck_end;
  units::UnitSystem units = units::UnitSystem::kSi;
  double gravity_mps2 = 9.81;                 ///< GRAVITY
  /// EQUILIBRIUM ON|OFF (--no-gravity): build the vehicle at its static equilibrium under
  /// gravity (general_vehicle/vehicle_equilibrium.h); off: no gravity, no preload.
  bool static_equilibrium = true;
  /// EQUILIBRIUM CHECK: the static state is the one the STATIC cards give (the rest of the
  /// axes at the deck's geometry): its residual is reported, not solved for.
  bool equilibrium_check = false;
  /// STATIC BODY.axis value … (m or rad, SI): the given static state (the Newton start with
  /// EQUILIBRIUM ON, the state checked with EQUILIBRIUM CHECK).
  std::vector<VehicleTimesimInput::Initial> static_state;
  double design_speed_mps = 0.0;              ///< SPEED (0: not given)
  double critical_min_mps = 1.0, critical_max_mps = 100.0, critical_step_mps = 1.0;  ///< CRITICAL
  bool has_critical_range = false;
  double damping_threshold = 0.0;             ///< THRESHOLD ζ*
  double tolerance_mps = 0.01;                ///< TOLERANCE of the critical speed
  /// The CRITICAL card's step field and the TOLERANCE card's value (empty file: not given),
  /// where the critical-speed search reports a step or tolerance it cannot use.
  deck::SourceLocation critical_step_where, tolerance_where;
  double max_mode_frequency_hz = 30.0;        ///< FMAX: modes tracked for the critical speed
  std::vector<VehicleBodyInput> bodies;       ///< deck order (placement order)
  std::vector<VehicleContactInput> contacts;
  std::vector<VehicleElementInput> elements;   ///< general_vehicle/element_input.h
  std::vector<VehicleBlockInput> blocks;
  VehiclePsdInput psd;                        ///< PSD, PSDFREQ, OCTAVE, RIDEPOINT
  VehicleTimesimInput timesim;                ///< DURATION, OUTPUTSTEP, INITIAL, SHIFT, SEED
  VehicleCurveInput curve;                    ///< CURVE
  VehicleLayoutInput layout;                  ///< LAYOUT, SECTION, RAIL
};

}  // namespace railfreq::general_vehicle
