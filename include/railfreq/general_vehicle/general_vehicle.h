#pragma once
/// The general 3-D vehicle (general_vehicle/vehicle_deck.h) built as a model::Vehicle:
///   BODY, WHEELSET   rigid bodies with the active axes (reference point = CoM), the full
///                    inertia tensor on the active rotations;
///   track inputs     per wheelset "<ws>.vertical" (m, half-sum of the rail heights),
///                    "<ws>.alignment" (m, half-sum of the rails' lateral positions) and
///                    "<ws>.cross_level" (rad, track roll) at the wheelset's x, in the
///                    WheelsetContact (the vertical one through the contact springs only);
///   CONTACT          per wheelset a WheelsetContact (creep, conicity, k_g, k_a, spin,
///                    normal contact stiffness): conical as given (creep coefficients not
///                    given: Kalker's for the Hertz ellipse of a cone on a crowned rail at
///                    the wheel load), or from profiles by linearize::QuasiLineariseContact;
///                    creep coefficients × CREEP;
///   SPRING           model::Bushing at the point; ANTIROLL RotationalSpringDamper (roll);
///   SERIES           AddSeriesSpringDamper (a massless node, a first-order state);
///   ROD              model::AxialSpringDamper along the line of its two points;
///   BUMPSTOP         model::Bumpstop (tangent zero inside the clearance);
///   DAMPER           model::TabulatedDamper (force–velocity table, tangent c at v = 0 from
///                    above: a note when the slope changes at 0);
///   FRICTION         model::DryFriction (F0 tanh(v/v0) + k s; linearised as the viscous
///                    c = F0/v0: a note per element);
///   BLOCK            the DOFs listed in blocked_dofs (eliminated by the analyses).
/// Gravity (VehicleInputs::static_equilibrium, on by default): the vehicle is built at its
/// static equilibrium (general_vehicle/vehicle_equilibrium.h): gravity on every body, the
/// static poses and node values, every element preloaded by its static deflection, the
/// contacts' parameters at the equilibrium wheel loads and the rails' static reactions on the
/// wheelsets; the DOFs measure motion from it. Off (EQUILIBRIUM OFF, --no-gravity): no
/// gravity, no preload, wheel loads g·M/(2 n_wheelsets), the reference configuration taken as
/// the static equilibrium.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "railfreq/linearize/linear_system.h"
#include "railfreq/analysis/mode_labels.h"
#include "railfreq/contact/contact_table.h"
#include "railfreq/contact/gauge_widening_tables.h"
#include "railfreq/contact/creep_force_law.h"
#include "railfreq/linearize/quasi_linear_contact.h"
#include "railfreq/model/vehicle.h"
#include "railfreq/model/wheelset_contact.h"
#include "railfreq/general_vehicle/vehicle_equilibrium.h"
#include "railfreq/general_vehicle/vehicle_inputs.h"

namespace railfreq::general_vehicle {

/// A contact specification as used.
struct GeneralContact {
  std::string name;
  model::WheelsetContactParameters parameters;   ///< creep scaled; spin inertia per wheelset is set on each element
  std::string description;        ///< how λ and the creep coefficients were obtained
  double wheel_load_n = 0.0;      ///< Q per wheel
  bool load_from_masses = true;   ///< Q = g·M/(2 n_wheelsets) (else LOAD given or equilibrium)
  bool load_from_equilibrium = false;   ///< Q from the static equilibrium (vehicle_equilibrium.h)
  std::optional<linearize::QuasiLinearContact> quasi_linear;   ///< profile contacts
  std::shared_ptr<const contact::ContactLookupTable> table;    ///< nonlinear profile contacts
  /// Their tables at widened gauges (GeneralVehicleOptions::{min,max}_gauge_widening_m).
  std::vector<contact::GaugeWideningTable> gauge_tables;
  std::vector<std::string> wheelsets;
  bool contact_angle_spin = true;   ///< the CONTACT's SPINCREEP (σ = 0 when false)
};

/// The track inputs of one wheelset (indices into the vehicle's inputs).
struct GeneralWheelsetInputs {
  std::string wheelset;
  double x_m = 0.0;
  int vertical = -1, alignment = -1, cross_level = -1;
  /// The vertical profile reaches the vehicle only through the contact springs: KN > 0 and
  /// a z or roll DOF on the wheelset.
  bool vertical_acts = false;
};

struct GeneralVehicle {
  model::Vehicle vehicle;
  std::vector<int> body_index;          ///< vehicle body of each VehicleInputs::bodies entry
  analysis::ModeLabeling labeling;      ///< over the vehicle's DOFs
  std::vector<int> blocked_dofs;        ///< BLOCK cards
  std::vector<int> wheelset_dofs;       ///< every DOF of every wheelset (--block-wheelsets)
  std::vector<GeneralContact> contacts;
  std::vector<GeneralWheelsetInputs> track_inputs;   ///< one per wheelset, deck order
  double total_mass_kg = 0.0;
  /// The static equilibrium the vehicle is built at (absent: gravity off).
  std::optional<VehicleEquilibrium> equilibrium;
  /// What the linear analyses see of the nonlinear elements (FRICTION: c = F0/v0; DAMPER:
  /// a slope change at v = 0): the linear programs print these as warnings.
  std::vector<std::string> linearisation_notes;
};

/// How the wheel–rail contact is modelled.
struct GeneralVehicleOptions {
  /// false: every contact is the (quasi-)linear WheelsetContact of the linear analyses.
  /// true: TYPE=PROFILE contacts become model::ProfileWheelsetContact (tabulated profile
  /// geometry, normal forces along the contact normals, Shen–Hedrick–Elkins saturation):
  /// the nonlinear model of railfreq-timesim; conical contacts stay linear.
  bool nonlinear_profile_contact = false;
  double friction_coefficient = 0.4;   ///< μ of the saturation
  /// The creep law of the nonlinear profile contact: Shen–Hedrick–Elkins (default) or
  /// Kalker's FASTSIM (--creep-law fastsim).
  contact::CreepLaw creep_law = contact::CreepLaw::kShenHedrickElkins;
  /// FASTSIM's grid n (n × n elements; force error ~1/(2 n²)), --fastsim-grid.
  int fastsim_grid = 20;
  /// The contact-angle spin −s sin(δ − s φ0)/r0 of the nonlinear element, on by default as
  /// the linear WheelsetContact's σ; a CONTACT's SPINCREEP=OFF turns it off for that contact
  /// (with it on, the centred S1002/UIC60 wheelset's lateral stiffness falls ~80 %).
  bool contact_angle_spin = true;
  /// The quasi-linear contacts' tables: computed on `contact_table_threads` threads (0: the
  /// hardware's, at most 8), or taken from `contact_table_cache` (not owned; nullptr: none)
  /// when an earlier build had equal contact inputs. The model is the same either way.
  int contact_table_threads = 0;
  contact::ContactTableCache* contact_table_cache = nullptr;
  /// The range of the track's gauge widening (m, track::TrackLayout::GaugeWideningBounds) that
  /// the nonlinear profile contacts must meet: beyond 0 they get the tables of the widened
  /// gauges (contact/gauge_widening_tables.h, ProfileWheelsetContact::SetGaugeWideningTables).
  double min_gauge_widening_m = 0.0;
  double max_gauge_widening_m = 0.0;
};

/// @throws deck::DeckError for inconsistencies found only when building (a BLOCK of an
///         inactive axis, an element that the model rejects) at the card;
///         core::NumericalError if a profile contact cannot be linearised.
GeneralVehicle BuildGeneralVehicle(const VehicleInputs& inputs,
                                   const GeneralVehicleOptions& options = {});

/// The static model of vehicle_equilibrium.h: every body with its six axes (the wheelsets'
/// listed in wheelset_dofs, to be held), gravity, no contact elements, no BLOCK.
GeneralVehicle BuildStaticModel(const VehicleInputs& inputs);

/// The labeling of a system whose DOFs are a subset of the vehicle's (matched by name).
/// The index of the DOF named `name` ("BODY.axis", any case: decks write BOGIE1.WS1.Y or
/// bogie1.ws1.y), or −1.
int FindDofIgnoringCase(const model::Vehicle& vehicle, const std::string& name);

analysis::ModeLabeling LabelingFor(const GeneralVehicle& vehicle,
                                   const linearize::LinearSystem& system);

}  // namespace railfreq::general_vehicle
