#pragma once
/// Quasi-static curving of a general vehicle (issue 17): the steady state of the nonlinear
/// model (BuildGeneralVehicle with nonlinear_profile_contact) running at a constant speed V in
/// a circular curve of radius R and cant h (model/steady_curve.h), measured from the static
/// equilibrium under gravity:
///   f(q, q̇; V) = 0,   q̇ = 0 except the wheelsets' pitch rates β̇ (free rolling: Σ r_σ F_x,σ = 0),
/// solved by linearize::SolveStaticEquilibrium (Newton on the analytic tangent). The speed is
/// held: the car body's (or heaviest body's) longitudinal DOF is held, and its reaction is the
/// traction that keeps V against the curving resistance. Blocked DOFs (BLOCK) stay at rest.
/// When the direct solve fails, the curvature and the unbalanced acceleration are raised in
/// steps from straight track (continuation), each step starting from the last.
/// Per wheel: the vertical load Q and the longitudinal force; per contact patch carrying load
/// (tread and flange in two-point contact, model/profile_wheelset_contact.h) the normal force
/// N along its normal, the contact angle, the creepages (ξ, η, ϕ), the creep forces (F_x along
/// the track, F_t in the contact plane); and the lateral force Y of the wheel ON THE RAIL, positive towards the field side
/// of that rail (outwards from the track centre), so a flanging wheel has Y > 0 and Y/Q its
/// derailment quotient. ΣY per wheelset: the force of the wheelset on the track along the
/// outside of the curve (to the right on straight track). A patch is the "flange" or "tread" one
/// of two-point contact; a table without patches calls its one contact "flange" when its
/// contact angle exceeds kFlangeContactAngleRad (S1002's tread is below 0.1 rad, its flange
/// root above 0.5 rad). SI units throughout.
#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "railfreq/general_vehicle/general_vehicle.h"
#include "railfreq/general_vehicle/vehicle_system.h"
#include "railfreq/linearize/linear_system.h"
#include "railfreq/model/profile_wheelset_contact.h"
#include "railfreq/model/steady_curve.h"

namespace railfreq::general_vehicle {

/// The contact angle above which a wheel's contact is reported as a flange contact (rad).
inline constexpr double kFlangeContactAngleRad = model::kFlangePatchAngleRad;

struct CurveCase {
  double radius_m = 0.0;        ///< R > 0 for a left curve, < 0 right; 0 or ±inf: straight
  double cant_m = 0.0;          ///< h ≥ 0, outer rail raised (m)
  double speed_mps = 0.0;       ///< V > 0
  double rail_distance_m = 1.5; ///< 2b over which the cant is measured (m)
  /// A Newton start at the full curve (q, q̇ of the vehicle's DOFs, e.g. the state of another
  /// creep law: studies/curving_study.h), tried before the continuation from straight track;
  /// empty: none.
  Eigen::VectorXd q_start, qd_start;
  model::SteadyCurve Curve() const;
};

struct CurvingContact {
  std::string kind;                    ///< "tread" or "flange"
  double normal_n = 0.0;               ///< N along the contact normal
  double contact_angle_rad = 0.0;      ///< δ (track frame, > 0 leaning towards the track centre)
  double rolling_radius_m = 0.0;
  double creepage_long = 0.0, creepage_lat = 0.0, spin_1_per_m = 0.0;   ///< ξ, η, ϕ
  double creep_long_n = 0.0, creep_lat_n = 0.0;   ///< F_x, F_t on the wheel (after saturation)
  double saturation = 1.0;             ///< Shen–Hedrick–Elkins ε (1 = linear)
};

struct CurvingWheel {
  std::string side;          ///< "left" / "right" in the direction of travel
  bool outer = false;        ///< on the outer rail of the curve
  double q_n = 0.0;          ///< vertical wheel load Q
  double y_n = 0.0;          ///< Y, wheel on rail, towards the field side
  double longitudinal_n = 0.0;   ///< F_x on the wheel, forward
  double lateral_on_wheel_n = 0.0;   ///< F_y of the rail on the wheel, track frame (+ left)
  std::vector<CurvingContact> contacts;   ///< the patches carrying load (at least one)
};

struct CurvingWheelset {
  std::string name;
  double x_m = 0.0;                 ///< arc position relative to the vehicle's x = 0
  double lateral_shift_m = 0.0;     ///< y relative to the track centre line (+ left)
  double yaw_rad = 0.0;             ///< ψ relative to the track tangent (+ nose left)
  double pitch_rate_rad_s = 0.0;    ///< the steady β̇ (spin perturbation)
  std::array<CurvingWheel, 2> wheels;   ///< left, right
  double sum_y_n = 0.0;             ///< ΣY, towards the outside of the curve
};

struct CurvingEquilibrium {
  CurveCase curve;
  double cant_deficiency_m = 0.0;
  double lateral_acceleration_mps2 = 0.0;   ///< a_y of the track plane (+ left)
  int iterations = 0, continuation_steps = 1;
  double residual = 0.0;                    ///< max |f| over the free DOFs (N, N·m)
  Eigen::VectorXd q, qd;                    ///< over the vehicle's DOFs, from the static state
  std::vector<CurvingWheelset> wheelsets;
  std::vector<std::pair<std::string, Eigen::Vector2d>> body_shift;   ///< name, (y m, yaw rad) per body
  std::string held_dof;                     ///< the longitudinal DOF holding the speed ("" none)
  double traction_n = 0.0;                  ///< its reaction (N, forward)
  double friction_coefficient = 0.0;       ///< μ of the contacts
  /// Beyond-limit states flagged: a lifted wheel (overturning), a flange contact above
  /// Nadal's limit (tan δ − μ)/(1 + μ tan δ) (flange climbing), a shift beyond the table.
  std::vector<std::string> notes;
};

/// The longitudinal DOF that holds the speed (the heaviest body's x that is not a wheelset's),
/// or −1 when no body has one.
int SpeedHoldingDof(const GeneralVehicle& vehicle);

/// The vehicle in the curve (a copy with model::Vehicle::SetSteadyCurve).
model::Vehicle VehicleInCurve(const GeneralVehicle& vehicle, const CurveCase& curve);

/// The linear system about the curving state at curve.speed_mps (issue 17 item 5): the
/// nonlinear model's tangent (creep coefficients, contact angles and radii at the displaced
/// contact points, the loads of the curve) at q, q̇ of SolveCurvingEquilibrium, reduced as
/// vehicle_system.h. *state (if given) gets the state. @throws as SolveCurvingEquilibrium
/// and ReduceSystem.
linearize::LinearSystem LinearSystemInCurve(const GeneralVehicle& vehicle, const CurveCase& curve,
                                            const SystemReduction& reduction = {},
                                            CurvingEquilibrium* state = nullptr);

/// @param vehicle built with GeneralVehicleOptions::nonlinear_profile_contact (every contact
///        TYPE=PROFILE).
/// @throws std::invalid_argument for an invalid case or a vehicle without profile contacts;
///         core::NumericalError when no steady state is found.
CurvingEquilibrium SolveCurvingEquilibrium(const GeneralVehicle& vehicle, const CurveCase& curve);

}  // namespace railfreq::general_vehicle
