#pragma once
/// Nonlinear wheel–rail contact of one wheelset with profiled wheels and rails (table
/// look-up, contact_table.h), as a force element on the wheelset body's lateral (y) and
/// yaw DOFs (x, z, roll, pitch optional, as WheelsetContact), at forward speed V > 0.
/// Track inputs as WheelsetContact: alignment δ_a, cross-level θ (and vertical rail /
/// profile inputs for the contact springs). Frames and signs: contact_geometry.h (y left,
/// z up; contact angle δ_σ > 0 when the normal leans towards the track centre); side sign
/// s_σ = +1 left, −1 right; ψ > 0 nose to the left.
///
/// Geometry (rigid contact, table at y_r; r0, ℓ the centred mean rolling radius and half
/// contact distance, Ω = V/r0 the spin):
///   y_r = y + r0 θ − δ_a,   v_c = ẏ + r0 θ̇,   ψ_r = ψ − δ̇_a/V (yaw relative to the track);
///   r_σ, δ_σ, Y_σ = table(y_r);  d_σ = Y_σ − y_axle(y_r) (lateral lever arm, ≈ s_σ ℓ).
///   A yawed wheel touches a prismatic rail where its normal has no x component, which
///   moves the contact point along the wheel by r_σ tan δ_σ ψ_r (first order in ψ_r):
///   x_σ = −ψ_r (d_σ − s_σ r_σ tan δ_σ).
/// Normal forces: Q_σ (Q without contact springs, else the springs' load) is the normal
/// force's vertical part,
///   N_σ = Q_σ / cos δ_σ,   on the wheel along n_σ = (0, −s_σ sin δ_σ, cos δ_σ);
///   the creep force F_t along t_σ = (0, cos δ_σ, s_σ sin δ_σ) adds s_σ F_t sin δ_σ to the
///   wheel's vertical force (Q_z below), so Y/Q of a sliding flange is Nadal's.
///   Contact springs (only when the wheelset has a z or roll DOF and k_n > 0), p_σ the
///   compression beyond the rigid contact pose z0(y_r), φ0(y_r) of the table:
///   p_σ = −(z − z0(y_r) + z0(0)) − s_σ ℓ (φ − φ0(y_r)) + z_rail,σ,
///   Q_σ = max(0, Q + k_n p_σ + c_n ṗ_σ),   ṗ_σ = −(ż − z0' ẏ_r) − s_σ ℓ (φ̇ − φ0' ẏ_r) + ż_rail,σ,
///   ẏ_r = v_c − δ̇_a. Without damping (c_n = 0, the default) the wheelset's vertical and roll
///   modes on the contact springs (≈ 200 Hz for the Manchester wheelset, k_n = 1.44e9 N/m)
///   ring undamped after a jump of the rigid pose (a lateral track shift) and the wheels lift
///   off (Q_σ = 0, a kink in the force); c_n damps them (critical per wheel for the bounce
///   √(2 k_n m): 2.3e6 N·s/m there).
/// Creepages (contact frame x forward, t = n × x in the contact plane, n; wheel minus rail
/// over V; Kalker's signs, creep_coefficients.h):
///   ξ_σ = (ẋ − r_σ β̇ − d_σ ψ̇)/V − (r_σ − r0)/r0,
///   η_σ = (v_σ/V − ψ)/cos δ_σ      (rigid contact: the wheel slides along t, |v| = ẏ/cos δ;
///                                   the yaw term −Vψ with the vertical slip of the
///                                   shifted contact point is also along t),
///   ϕ_σ = ω·n_σ/V = ψ̇ cos δ_σ/V − s_σ sin(δ_σ − s_σ φ0)/r0   (ω = Ω (0, cos φ0, sin φ0)
///         + ψ̇ ẑ, the axle rolled by the table's rigid pose φ0(y_r) relative to the track,
///         the elastic roll left out; ψ̇ ẑ·n with the small-angle cos δ_σ; the second term,
///         the contact-angle spin, is switched by `contact_angle_spin`). For the LEFT wheel
///         the spin from the contact angle is −sin(δ − φ0)/r0, for the RIGHT +sin(δ + φ0)/r0:
///         a cone on knife-edge or crowned rails (δ_σ = γ + s_σ φ0) has a constant spin.
///   v_σ = v_c, or with a roll DOF v_σ = ẏ + r_σ φ̇: the wheel material at the contact point,
///         r_σ below the axle, moves laterally by r_σ φ̇ (φ̇ absolute; in rigid contact
///         φ̇ = θ̇ + φ0' ẏ_r, so the creepage gains r0 φ0' ẏ_r, 1.3 % of ẏ for S1002/UIC60).
/// In a steady curve (Vehicle::SetSteadyCurve, model/steady_curve.h) the DOFs are relative to
///   the wheelset's own track frame, which turns at the yaw rate V κ: ψ̇ + V κ replaces ψ̇ in ξ_σ
///   (the term −d_σ κ, the outer wheel's longer path), in ϕ_σ (+κ cos δ_σ) and in the
///   gyroscopic roll moment (I0 Ω (ψ̇ + V κ)). κ is that of the wheelset's own frame
///   (Vehicle::Frame): on a track layout (timesim/track_frames.h) it varies along the track.
/// A gauge widening w of the wheelset's frame (layouts: the rails' y_L − y_R) puts each wheel
///   against its own rail: the left wheel's table quantities (r, δ, d, f_ij, ellipse) at
///   y_r − w/2, the right wheel's at y_r + w/2 (w − w_j of the widened-gauge table j with
///   SetGaugeWideningTables); the rigid pose from the axle heights each
///   wheel's own sample gives at its plane, H_σ = z0 + s_σ ℓ φ0: z0 = (H_L + H_R)/2,
///   φ0 = (H_L − H_R)/(2ℓ) (the other wheel's flange in that sample does not lift it; exact
///   for each wheel–rail pair, the pose to the small-angle order); the edge spring acts per wheel,
///   the left beyond y_r − w/2 > y_max, the right beyond y_r + w/2 < −y_max.
/// Creep forces per wheel (Kalker, f_ij at N_σ from the table, ∝ N^{2/3}, N, N^{4/3}):
///   F_x = −f11 ξ,  F_t = −f22 η − f23 ϕ,  M_n = f23 η − f33 ϕ, all × ε of
///   Shen–Hedrick–Elkins with μ N_σ (creep_force_law.h) unless the law is linear; or, with
///   CreepLaw::kFastsim, Kalker's FASTSIM (contact/fastsim.h) on the table's Hertz ellipse
///   scaled to N_σ (a, b ∝ N^{1/3}), G × creep factor: the same F_x, F_t in the linear limit,
///   |F| → μ N_σ in full sliding, its own M_n (fastsim.h: not Kalker's exact linear one);
///   or, with CreepLaw::kPolach, Polach's method (contact/polach.h, 1999: k_A = k_S = 1,
///   constant μ) on the same ellipse and G: the same F_x, F_t in the linear limit, |F| → μ N_σ,
///   and, as Polach gives no M_n, the linear M_n × |F|/|F_linear|.
/// Resolution into the track frame (force on the wheel):
///   F_y,σ = −s_σ N_σ sin δ_σ + F_t,σ cos δ_σ = −s_σ Q_σ tan δ_σ + F_t,σ cos δ_σ,
///   Q_y = Σ F_y,σ − k_e (y_r − clamp(y_r, ±y_max)),
///   Q_ψ = Σ [ −d_σ F_x,σ + x_σ F_y,σ + M_n,σ cos δ_σ ] − I0 Ω θ̇,
///   Q_x = Σ F_x,σ,   Q_β = −Σ r_σ F_x,σ,   Q_z = Σ (Q_σ − Q + s_σ F_t,σ sin δ_σ),
///   Q_φ = ℓ Σ s_σ (Q_σ − Q) (Q_z = Σ (Q_σ + s_σ F_t,σ sin δ_σ), Q_φ = ℓ Σ s_σ Q_σ with
///   `supports_static_load`; Q_z with springs or `supports_static_load` only): the creep
///   force's vertical component s_σ F_t sin δ_σ (μ tan δ of Q at a sliding flange) on z;
///   with the gyroscopic I0 Ω terms of WheelsetContact (c) when roll is a DOF, and there the
///   roll moment about the axle centre of the lateral wheel forces at the contact points r_σ
///   below it and of the loads' lever d_σ beyond ℓ:
///     Q_φ += Σ [ r_σ F_y,σ + (d_σ − s_σ ℓ) Q_σ ],   r_σ F_y,σ = r_σ (F_t,σ cos δ_σ − s_σ Q_σ tan δ_σ)
///   plus the creep forces' vertical components at the lever d_σ, d_σ s_σ F_t sin δ_σ. The
///   normal force's lateral component at the rail loads the flanging wheel: with the lever ℓ
///   alone (before issue 17) a flange contact at δ = 55° unloaded it instead.
/// The table is indexed by y_r, the axle centre relative to the track, and its rigid pose
/// fixes the roll φ0(y_r): the own roll DOF enters the geometry only through the springs'
/// penetration p_σ, not y_r (the elastic roll φ − φ0 moves the contact points by a
/// contact-spring deflection; not modelled, README).
/// Consequences (tests/model/profile_wheelset_contact_test.cc):
///   k_g = −∂Q_y/∂y = Q d(tan δ_L − tan δ_R)/dy at y = 0, WheelsetContact's k_g of
///   linearize::QuasiLineariseContact (kTangent); the gravitational yaw stiffness comes
///   from x_σ F_y,σ: k_a = ∂Q_ψ/∂ψ|_N = 2 Q tan δ0 (ℓ − r0 tan δ0) (> 0, destabilising;
///   Wickens' −W ℓ λ for a cone on knife edges); with `contact_angle_spin` the static spin
///   ∓sin(δ ∓ φ0)/r0 adds, to first order, ∂Q_y/∂y ≈ +2 f23 cos² δ0 (dδ_L/dy − dφ0/dy)/r0
///   (a negative lateral stiffness) and ∂Q_ψ/∂y ≈ 2 f33 cos² δ0 (dδ_L/dy − dφ0/dy)/r0 (the
///   σ of WheelsetContact times cos δ0), plus the static spin ∓sin δ0/r0 times the y-slopes of
///   the per-wheel f23, f33 (their loads and ellipses change with y), besides the per-wheel
///   spin creep forces ±f23 sin δ0 cos δ0/r0 that cancel at y = 0 but load the friction.
/// Flange contact: the flange's large δ makes Q tan δ the flange force (steep growth
/// beyond the clearance); beyond the table's ±y_max the look-up is clamped at the edge and
/// a lateral spring k_e (default 1e8 N/m, of the order of a rail's lateral stiffness;
/// assumed) takes over, continuous in force at the edge.
/// Two-point contact (`two_point_contact`, default, where the table has patches:
///   contact_table.h; S1002/UIC60 has three per wheel, tread, flange root and flank): each
///   wheel has a tread patch and flange patches k, each with
///   its own r_k, δ_k, d_k, x_k, creepages, spin, Hertz ellipse and f_ij; every formula above
///   holds per patch with Q_k in place of Q_σ, and the wheel's forces are the patches' sums.
///   The wheel load Q_σ is shared by a common vertical approach p of the wheel below its rigid
///   pose, the patch's normal approach being (p − g_k) cos δ_k for its vertical gap g_k there:
///     Q_k = K_k cos^{5/2} δ_k (p − g_k)_+^{3/2},   Σ_k Q_k = Q_σ,   N_k = Q_k / cos δ_k,
///   K_k the Hertz constant of the patch (N = K δ^{3/2}). No load where the gap is open; a
///   closing gap adds load as (p − g_k)^{3/2}. A valley of the gap appears or vanishes with
///   depth h_k = 0 (its prominence, contact_table.h); where it is shallow the two valleys are
///   one interpenetration, not two Hertz contacts, so K_k is weighted by w_k = 3x² − 2x³,
///   x = min(1, h_k / contact::kTwoPointRidgeM) (ASSUMED: railfreq's choice, 0.1 mm,
///   the order of the Hertz approach under a wheel load). The forces are then continuous and
///   C¹ in y from one point to two and back (tests/model/profile_wheelset_contact_test.cc).
///   The rigid pose (z0, φ0, the lateral position y_r) is the table's, so the wheel does not
///   move laterally under the flange's elastic approach (the rigid-contact model's, as before).
///   Without patches (or `two_point_contact` false) the table's primary contact jumps from
///   tread to flange at the two-point y with a steep but continuous PCHIP transition.
/// Small-angle and simplifications: cos ψ = 1 in the creep-force directions; the contact
/// springs act at ±ℓ (their penetration), the loads' moment at d_σ (above);
/// the contact-point lever arms use the table's rigid pose (not the elastic roll).
#include <array>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "railfreq/contact/contact_table.h"
#include "railfreq/contact/creep_force_law.h"
#include "railfreq/contact/gauge_widening_tables.h"
#include "railfreq/model/force_element.h"
#include "railfreq/model/wheelset_track_terms.h"

namespace railfreq::model {

struct ProfileWheelsetContactParameters {
  double wheel_load_n = 0.0;              ///< Q, static vertical load per wheel, > 0
  double friction_coefficient = 0.4;      ///< μ > 0
  contact::CreepLaw law = contact::CreepLaw::kShenHedrickElkins;
  /// kFastsim: FASTSIM's elements per strip and strips (nx = ny; force error ~1/(2 n²)),
  /// 1 … contact::kFastsimMaxGrid; its Jacobian is FASTSIM's exact one (fastsim.h) chained
  /// through the creepages, N and the ellipse.
  int fastsim_grid = 20;
  double creep_factor = 1.0;              ///< scales all f_ij (the deck's CREEP), > 0
  bool contact_angle_spin = true;         ///< include −s_σ sin δ_σ / r0 in ϕ_σ
  double edge_stiffness_n_per_m = 1e8;    ///< k_e beyond the table, ≥ 0
  double spin_inertia_kg_m2 = 0.0;        ///< I0 ≥ 0
  double normal_contact_stiffness_n_per_m = 0.0;   ///< k_n ≥ 0 per wheel (z/roll DOFs)
  double normal_contact_damping_n_s_per_m = 0.0;   ///< c_n ≥ 0 per wheel, with the springs
  /// false: Q_z, Q_φ get the load increments Q_σ − Q (the static load Q held elsewhere).
  /// true: they get the total loads Q_σ (Q_z = Σ Q_σ, Q_φ = ℓ Σ s_σ Q_σ; a lifted wheel
  /// carries nothing), so the contact holds the wheelset up against gravity. Q is constant:
  /// the Jacobians are the same.
  bool supports_static_load = false;
  /// Tread and flange patches where the table has them (the file comment's two-point contact);
  /// false: the table's one contact per wheel.
  bool two_point_contact = true;
  /// false: AddJacobians returns false, so the linearizer takes central differences of the
  /// forces (relative step 1e-6). Quasi-static curving's last resort with FASTSIM: its exact
  /// tangent is that of one smooth piece of forces that bend at every grid element switching
  /// between adhesion and sliding, and Newton can cycle among them where the differenced
  /// tangent, which spans many pieces, converges (curving_equilibrium.h).
  bool analytic_jacobian = true;
  bool IsValid(std::string* why) const;
};

/// A contact is reported as a flange contact (kind 1) when its angle exceeds this (rad) and the
/// table has no tread/flange patches (S1002's tread is below 0.1 rad, its flange root above 0.5).
inline constexpr double kFlangePatchAngleRad = 0.35;

/// One contact patch of a wheel (multi-point contact: patch 0 the tread, 1 … the flange root
/// and flank, contact_table.h).
struct ProfileContactPatchState {
  int kind = 0;                   ///< 0 tread, 1 flange (root or flank)
  bool active = false;            ///< carries load (the gap closed)
  double gap_m = 0.0;             ///< g_k at the rigid pose
  double weight = 1.0;            ///< w_k of the valley's depth (1: a full Hertz contact)
  double wheel_load_n = 0.0;      ///< Q_k = N_k cos δ_k
  double vertical_force_n = 0.0;  ///< Q_k + s_σ F_t,k sin δ_k
  double normal_force_n = 0.0;    ///< N_k
  double contact_angle_rad = 0.0, rolling_radius_m = 0.0;
  double lateral_position_m = 0.0;   ///< Y_k, contact point in the track frame
  double xi = 0.0, eta = 0.0, phi_per_m = 0.0;
  double fx_n = 0.0, ft_n = 0.0, mn_nm = 0.0, saturation = 1.0;
  double lateral_force_n = 0.0;   ///< F_y,k in the track frame
};

/// Per-wheel quantities of one evaluation (for reports and tests), indexed by contact::Side.
/// With two patches: the loads and forces (Q, vertical, N, F_x, M_n, F_y) are the patches'
/// sums; the angle, radius, creepages, F_t and ε those of the patch carrying more load.
struct ProfileWheelContactState {
  double wheel_load_n = 0.0;      ///< Q_σ (the normal force's vertical part, N cos δ)
  double vertical_force_n = 0.0;  ///< Q_σ + s_σ F_t sin δ_σ: the rail's whole vertical force
  double normal_force_n = 0.0;    ///< N_σ
  double contact_angle_rad = 0.0, rolling_radius_m = 0.0;
  double xi = 0.0, eta = 0.0, phi_per_m = 0.0;       ///< creepages
  double fx_n = 0.0, ft_n = 0.0, mn_nm = 0.0;        ///< creep forces (after saturation)
  double saturation = 1.0;        ///< ε
  double lateral_force_n = 0.0;   ///< F_y,σ in the track frame
  int num_patches = 1;            ///< the table's patches (contact_table.h) with multi-point contact
  std::array<ProfileContactPatchState, contact::kMaxPatches> patch;
};

struct ProfileContactEvaluation {
  std::array<ProfileWheelContactState, 2> wheel;
  double y_r_m = 0.0;
  bool inside_table = true;
  double edge_force_n = 0.0;      ///< −k_e (y_r − clamp(y_r))
  /// The rail's lateral force on wheel `side` (0 left, 1 right) in the track frame (N, + left):
  /// F_y,σ, plus the edge spring's force when that wheel's flange is beyond the table (the
  /// right one for y_r < −y_max, where the edge force is > 0). The two sides sum to Q_y.
  double LateralForceOnWheel(int side) const {
    const bool carries_edge = side == 1 ? edge_force_n > 0.0 : edge_force_n < 0.0;
    return wheel[side].lateral_force_n + (carries_edge ? edge_force_n : 0.0);
  }
};

class ProfileWheelsetContact final : public ForceElement {
 public:
  /// @param wheelset body with active y and yaw DOFs (optionally x, z, roll, pitch).
  /// @param alignment_input, cross_level_input  track input indices, −1 for none.
  /// @param table  shared by all wheelsets with the same profiles.
  /// @throws std::invalid_argument on invalid parameters, a null table or a table whose
  ///         Compute failed (the builder checks ContactLookupTable::status() first).
  ProfileWheelsetContact(std::string name, int wheelset, int alignment_input,
                         int cross_level_input,
                         std::shared_ptr<const contact::ContactLookupTable> table,
                         const ProfileWheelsetContactParameters& parameters);

  /// The element of a PROFILE contact card: tabulates `setup` (ContactLookupTable with
  /// `table_options`; its Kalker options there) and builds the element. Wiring into
  /// general_vehicle::BuildGeneralVehicle is this one call (r0 comes from the setup's nominal
  /// radii through the table's centred contact).
  /// @throws as the constructor (also when the table could not be computed) and
  ///         ContactLookupTable::Compute.
  static std::shared_ptr<ProfileWheelsetContact> FromGeometry(
      std::string name, int wheelset, int alignment_input, int cross_level_input,
      const contact::WheelsetTrackSetup& setup, const ProfileWheelsetContactParameters& parameters,
      const contact::ContactTableOptions& table_options = {});

  /// Tables of the same profile pair at widened gauges G + w_j (contact/gauge_widening_tables.h)
  /// for frames with a gauge widening w. Without them every w is met by the nominal table,
  /// each wheel at y_r ∓ w/2 (file comment), which holds while that stays within the table and
  /// the other wheel's flange does not roll the sample's pose. With them, w between two
  /// tabulated widenings w_j ≤ w ≤ w_{j+1} (the nominal one is w = 0) gives the forces
  ///   f = (1 − t) f_j + t f_{j+1},   t = (w − w_j)/(w_{j+1} − w_j),
  /// f_j those of table j with the residual widening w − w_j (each wheel at ∓(w − w_j)/2 from
  /// its node, at most kGaugeTableStepM/2); exactly table j's at a node, the end table's
  /// beyond the range. Continuous in w and in the state; Jacobians blended alike. Evaluate
  /// blends the per-wheel values the same way; the patches where both tables have as many,
  /// else those of the table with the larger weight.
  /// @throws std::invalid_argument if a widening is 0 or repeated or not finite, a table is
  ///         null or failed, or its Kalker options or reference load differ from the nominal table's.
  void SetGaugeWideningTables(std::vector<contact::GaugeWideningTable> tables);
  /// The widened-gauge tables, sorted by widening (the nominal table not among them).
  const std::vector<contact::GaugeWideningTable>& gauge_widening_tables() const { return gauge_tables_; }

  /// As WheelsetContact::SetVerticalRailInputs / SetVerticalProfileInput.
  void SetVerticalRailInputs(int left_input, int right_input);
  void SetVerticalProfileInput(int input);

  const std::string& name() const override { return name_; }
  /// @throws std::invalid_argument if the speed is not > 0 or the wheelset lacks y/yaw.
  void AddForces(const Vehicle& vehicle, const ElementState& state,
                 Eigen::VectorXd* f) const override;
  /// Analytic ∂f/∂q, ∂f/∂q̇, ∂f/∂u, ∂f/∂u̇ of AddForces (unless `analytic_jacobian` is false): forward-mode derivatives of the same
  /// computation (the C¹ table interpolant's slopes, the saturation's derivative; at F_R = 0
  /// the slope of F ε is ε = 1), exact where the forces are differentiable (not at lift-off
  /// Q_σ = 0 or at the table edge, where it is one-sided); FASTSIM's through its exact
  /// Jacobian (one-sided where an element switches between adhesion and sliding). Returns
  /// true, false with Polach's method or without `analytic_jacobian` (the caller differences it).
  /// @throws as AddForces.
  bool AddJacobians(const Vehicle& vehicle, const ElementState& state,
                    ForceJacobians* jac) const override;

  /// The per-wheel quantities at a state (same computation as AddForces).
  ProfileContactEvaluation Evaluate(const Vehicle& vehicle, const ElementState& state) const;

  /// A copy with other parameters (the same tables, inputs and name).
  /// @throws std::invalid_argument as the constructor.
  std::shared_ptr<ProfileWheelsetContact> WithParameters(const ProfileWheelsetContactParameters& parameters) const;

  const contact::ContactLookupTable& table() const { return *table_; }
  int wheelset() const { return wheelset_; }   ///< the wheelset body's index
  const ProfileWheelsetContactParameters& parameters() const { return p_; }
  double rolling_radius_m() const { return r0_; }
  double contact_half_distance_m() const { return l_; }

 private:
  ProfileContactEvaluation Compute(const Vehicle& vehicle, const ElementState& state,
                                   Eigen::VectorXd* f) const;
  // Checks the speed and DOFs; track roll θ and its rate from the inputs.
  void Prepare(const Vehicle& vehicle, const ElementState& state, WheelsetDofs* ix,
               double* theta, double* theta_d) const;
  bool HasSprings(const WheelsetDofs& ix) const;
  std::string name_;
  std::string context_;   // "profile wheelset contact '<name>'" for messages (built once)
  int wheelset_, alignment_;
  std::shared_ptr<const contact::ContactLookupTable> table_;
  ProfileWheelsetContactParameters p_;
  double r0_ = 0.0, l_ = 0.0, z_centre_ = 0.0;
  WheelsetTrackTerms terms_;
  std::vector<contact::GaugeWideningTable> gauge_tables_;   // sorted by widening, no w = 0
};

}  // namespace railfreq::model
