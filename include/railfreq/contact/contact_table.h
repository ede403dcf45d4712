#pragma once
/// Tabulated contact geometry of a profile pair for nonlinear (time-domain) contact: the
/// rigid ContactGeometry solved once on a uniform grid y_i = i·h, |y_i| ≤ y_max, and
/// interpolated between the nodes. (The class is ContactLookupTable because
/// contact::ContactTable, contact_geometry.h, already names the raw table of states.)
///
/// Tabulated per node (SI, the signs of contact_geometry.h): roll φ, axle height z and axle
/// lateral position; per side σ: rolling radius r_σ, contact angle δ_σ (+ towards the
/// flange), contact point (Y_σ, Z_σ) in the track frame, the profile curvatures κ_w, κ_r,
/// and the Hertz ellipse and Kalker coefficients at the reference normal load N_ref:
///   A = ½ cos δ / r,   B = ½ (κ_w − κ_r)  (hertz.h: wheel radius r/cos δ in the rolling
///   direction, profile radii transversally, as linearize::QuasiLineariseContact),
///   a_ref, b_ref = SolveHertz(A, max(B, B_min), N_ref),  f_ij,ref = Kalker (creep_coefficients.h).
/// B is clamped to B_min where the profiles are (nearly) conformal or concave-on-convex
/// (flange root), where the Hertz point contact does not exist; `num_clamped_curvatures()`
/// counts those nodes.
/// Load scaling at fixed curvatures (exact for Hertz): a, b ∝ N^{1/3}, so
///   f11, f22 ∝ N^{2/3},  f23 ∝ N,  f33 ∝ N^{4/3}      (CreepCoefficientsAt).
///
/// Interpolation: monotone piecewise cubic Hermite with Steffen's node slopes (M. Steffen,
/// "A simple method for monotonic interpolation in one dimension", A&A 239, 1990; uniform
/// grid): the central difference (m_{i−1} + m_i)/2 of the neighbouring secants, limited to
/// 2·min(|m_{i−1}|, |m_i|) and 0 where they differ in sign; end slopes one-sided
/// (1.5 m_0 − 0.5 m_1, limited as PCHIP). C¹, reproduces the nodes, stays between the node
/// values of every interval (no overshoot), so a contact-point jump between two nodes gives
/// a steep but bounded transition and no ringing. Where unlimited the slope is the central
/// difference, so at y = 0 it is exactly the tangent of linearize::QuasiLineariseContact
/// with the same step (Fritsch–Carlson's harmonic mean differs from it by (Δm/m)², 0.3 %
/// for S1002/UIC60 at the centre, which is why it is not used).
/// Multi-point contact (`two_point`, default on): on each wheel, every jump of the primary
/// contact point along the wheel profile between two nodes by more than kTwoPointJumpM onto
/// a contact angle above kFlangeSplitAngleRad, between two valleys of the gap (both sides of
/// the jump's middle have one of their own at both nodes), cuts the profile at the middle of
/// the jump, at most kMaxPatches − 1 cuts (the largest jumps). S1002/UIC60: one cut, tread →
/// flange root at y = 5.35 mm (δ 0.13 → 0.29 rad); its root → flank jump at 6.95 mm (0.51 →
/// 1.22 rad) is one valley sweeping 6 mm across the profile in 0.1 mm of y and is not cut. Each part's own
/// valley of the gap (ContactGeometry::RegionContacts at the rigid pose, ridge scale
/// kTwoPointRidgeM) is a patch, tabulated at every node: the quantities of the primary
/// contact plus
///   g_k ≥ 0, its vertical gap (0 for the valley holding the rigid contact),
///   K_k = N_ref / δ_ref^{3/2}, its Hertz constant (N = K δ^{3/2}, δ the normal approach),
///   h_k ≥ 0, its depth (prominence), at most 0.01 m.
/// A part without a valley of its own (the gap falls towards a cut: one valley only) gets the
/// primary's geometry with g = 0.01 m and h = 0 (g = 0, h = 0.01 m if it holds the contact).
/// A valley appears or vanishes with h = 0 (a saddle-node of the gap), which is what makes the
/// load sharing of ProfileWheelsetContact continuous there. Jumps on the tread (δ below
/// kFlangeSplitAngleRad; S1002/UIC60 at y = 0.55 mm) are not cut: there the table keeps its
/// one contact and the steep PCHIP transition, so the centred wheelset's tangent stays that
/// of the rigid contact geometry (linearize::QuasiLineariseContact). `num_patches(side)` is 0
/// for a wheel without a cut.
/// Outside [−y_max, y_max]: the edge values are returned and `inside` is false; the
/// caller (ProfileWheelsetContact) adds its stiff edge spring. Derivatives d/dy outside are 0,
/// except those of the positions that keep moving with y there (axle and contact-point y: 1).
/// Evaluate computes the interval and its Hermite basis once for all channels.
#include <array>
#include <string>
#include <vector>

#include "railfreq/contact/contact_geometry.h"
#include "railfreq/contact/creep_coefficients.h"

namespace railfreq::contact {

struct ContactTableOptions {
  double half_range_m = 0.012;              ///< y_max, (0, 0.05] m
  double step_m = 1e-4;                     ///< h, (0, 1e-3] m; y_max/h an integer
  double reference_normal_load_n = 1e5;     ///< N_ref > 0, N
  double min_lateral_curvature_per_m = 0.5; ///< B_min > 0, 1/m (relative radius ≤ 1 m)
  KalkerCreepOptions kalker;
  ContactSearchOptions search;
  bool two_point = true;                    ///< tabulate tread and flange patches (above)
  bool IsValid(std::string* why) const;
};

/// A primary contact point that moves along the wheel profile by more than this between two
/// table nodes marks the tread → flange jump of two-point contact (m).
inline constexpr double kTwoPointJumpM = 2e-3;
/// A cut is made only where the contact jumps onto an angle above this (rad; the flange).
inline constexpr double kFlangeSplitAngleRad = 0.2;
/// Most patches per wheel (tread, flange root, flank).
inline constexpr int kMaxPatches = 3;

/// The valley depth below which a two-point patch's Hertz constant is faded out (m;
/// model/profile_wheelset_contact.h); also the ridge scale of the valley ranking.
inline constexpr double kTwoPointRidgeM = 1e-4;

/// The interpolated geometry of one wheel's contact (or contact patch) at y.
struct WheelTableSample {
  double rolling_radius_m = 0.0;     ///< r_σ
  double contact_angle_rad = 0.0;    ///< δ_σ
  double track_y_m = 0.0;            ///< Y_σ, contact point in the track frame
  double track_z_m = 0.0;            ///< Z_σ
  double wheel_curvature_per_m = 0.0;
  double rail_curvature_per_m = 0.0;
  double hertz_a_m = 0.0;            ///< a at N_ref (rolling direction)
  double hertz_b_m = 0.0;            ///< b at N_ref
  double d_hertz_a_dy = 0.0, d_hertz_b_dy = 0.0;   ///< their slopes (1)
  CreepCoefficients creep;           ///< f_ij at N_ref
  double d_rolling_radius_dy = 0.0;  ///< dr_σ/dy of the interpolant
  double d_contact_angle_dy = 0.0;   ///< dδ_σ/dy, 1/m
  double d_track_y_dy = 0.0;         ///< dY_σ/dy
  CreepCoefficients d_creep_dy;      ///< df_ij/dy at N_ref (per m)
  // Patches only (ContactTableSample::patch):
  double gap_m = 0.0;                ///< g_k, vertical gap at the rigid pose, ≥ 0
  double d_gap_dy = 0.0;
  double hertz_constant = 0.0;       ///< K_k, N/m^1.5 (N = K δ^1.5)
  double d_hertz_constant_dy = 0.0;
  double prominence_m = 0.0;         ///< h_k, the valley's depth (prominence), ≥ 0
  double d_prominence_dy = 0.0;
};

struct ContactTableSample {
  double y_m = 0.0;        ///< the y asked for
  bool inside = true;      ///< false: |y| > y_max, edge values returned
  double roll_rad = 0.0;   ///< φ(y), + left wheel up
  double z_m = 0.0;        ///< axle height above the rail tops
  double axle_y_m = 0.0;   ///< lateral position of the axle centre
  double d_roll_dy = 0.0, d_z_dy = 0.0, d_axle_y_dy = 0.0;   ///< their d/dy (rad/m, 1, 1)
  double d2_roll_dy2 = 0.0, d2_z_dy2 = 0.0;   ///< d²/dy² (piecewise linear; rad/m², 1/m)
  std::array<WheelTableSample, 2> wheel;   ///< indexed by Side
  /// patch[side][k], k < num_patches[side]: 0 the tread, then towards the flange (file comment).
  std::array<std::array<WheelTableSample, kMaxPatches>, 2> patch;
  std::array<int, 2> num_patches{0, 0};
  double DeltaR() const { return wheel[0].rolling_radius_m - wheel[1].rolling_radius_m; }
};

class ContactLookupTable {
 public:
  /// Solves the geometry at every node.
  /// @throws std::invalid_argument if !options.IsValid().
  /// A contact search failing at a node or a failed Hertz solution is returned as status()
  /// with message() naming y (core/solve_status.h: the error rule); such a table has no
  /// values and Evaluate throws std::logic_error.
  static ContactLookupTable Compute(const ContactGeometry& geometry,
                                    const ContactTableOptions& options = {});

  /// Interpolated geometry at y (m); see the file comment for outside the table.
  /// @throws std::invalid_argument if y is not finite.
  ContactTableSample Evaluate(double y_m) const;

  /// f_ij at normal load N > 0 from the reference values (load scaling, file comment).
  CreepCoefficients CreepCoefficientsAt(const WheelTableSample& wheel, double normal_load_n) const;

  const std::vector<double>& y() const { return y_; }
  double half_range_m() const { return y_.back(); }
  double step_m() const { return step_; }
  double reference_normal_load_n() const { return options_.reference_normal_load_n; }
  const ContactTableOptions& options() const { return options_; }
  int num_clamped_curvatures() const { return num_clamped_; }
  int num_two_point_nodes() const { return num_two_point_; }
  /// The patches of wheel `side` (0 left, 1 right; 0: none), and the cuts between them
  /// (profile y, m, descending).
  int num_patches(int side) const { return static_cast<int>(splits_[side].empty() ? 0 : splits_[side].size() + 1); }
  const std::vector<double>& patch_splits_m(int side) const { return splits_[side]; }
  /// kSuccess, or why the table could not be computed (message() says where).
  core::SolveStatus status() const { return status_; }
  const std::string& message() const { return message_; }
  /// Mean rolling radius and half the contact-point distance of the centred wheelset (y = 0).
  double CentredRollingRadius() const;
  double CentredContactHalfDistance() const;

 private:
  // One tabulated quantity and its PCHIP node slopes.
  struct Channel {
    std::vector<double> f, d;
  };
  enum Quantity : int {
    kRoll, kZ, kAxleY, kNumCommon
  };
  enum WheelQuantity : int {
    kRadius, kAngle, kTrackY, kTrackZ, kWheelCurv, kRailCurv, kA, kB, kF11, kF22, kF23, kF33,
    kNumWheel,
    kGap = kNumWheel, kHertzConstant, kProminence, kNumPatch   // patches only
  };
  void Finish(Channel* c) const;
  // First channel of wheel `side`'s primary block, and of its patch k.
  static int WheelBase(int side) { return kNumCommon + side * kNumWheel; }
  static int PatchBase(int side, int k) { return kNumCommon + 2 * kNumWheel + (kMaxPatches * side + k) * kNumPatch; }
  const Channel& WheelChannel(int side, int q) const { return channels_[WheelBase(side) + q]; }

  ContactTableOptions options_;
  std::vector<double> y_;
  double step_ = 0.0;
  std::vector<Channel> channels_;
  int num_clamped_ = 0, num_two_point_ = 0;
  std::array<std::vector<double>, 2> splits_;
  core::SolveStatus status_ = core::SolveStatus::kSuccess;
  std::string message_;
};

}  // namespace railfreq::contact
