#pragma once
/// Rigid wheel–rail contact geometry of a wheelset on straight track, without yaw: for each
/// lateral displacement y the wheelset is lowered onto both rails, rolling so that both
/// wheels touch, and the contact points, rolling radii, contact angles and roll angle are
/// returned (the "contact geometry functions" of EN 15302 and of every vehicle-dynamics
/// code).
///
/// Frames.
///   Track frame: x forward, y to the LEFT, z UP (railfreq's vehicle frame); origin on the
///   track centre line at the height of the rail tops. Both rail tops (the highest point of
///   each canted rail profile) lie at z = 0; the gauge faces are ±G/2 apart, measured
///   horizontally at `gauge_measuring_depth_m` (14 mm, EN 13848-1) below the rail top
///   (or below `gauge_reference_z_m`, see WheelsetTrackSetup).
///   Profile frames (profile.h): y towards the field side, z up; a left-side profile maps
///   to the track by Y = +(a + y_p), a right-side one by Y = −(a + y_p).
///   Wheelset frame: origin at the axle centre (midway between the wheels on the axle
///   axis), axes parallel to the track frame when the roll angle is zero.
/// Placement.
///   Wheels: the flange back of each wheel profile (profile y = `flange_back_*_y_m`, by
///   default the profile's smallest y) lies `back_to_back_m`/2 from the wheelset centre,
///   so the profile origin is at a_w = B/2 − y_fb (750 mm for B = 1360 mm and EN profiles
///   with y_fb = −70 mm). Wheel point s (profile coordinate) of side σ (sσ = +1 left,
///   −1 right) in the wheelset frame: (sσ·(a_w + s), −r0σ + z_w(s)); its rolling radius is
///   r(s) = r0σ − z_w(s), r0σ the nominal radius at the profile origin.
///   Rails: each rail profile is first canted by `rail_inclination_rad` towards the track
///   centre (RotateProfile about its origin), then placed with its top at z = 0 and its
///   gauge point (the first point of the gauge side, from the top inwards, that lies
///   `gauge_measuring_depth_m` below the top, or below `gauge_reference_z_m` if set) at
///   |Y| = G/2: rail point q (canted profile coordinate) is at (sσ·(a_r + q),
///   z_r(q) − z_top), a_r = G/2 − q_gauge.
/// Wheelset pose: lateral displacement y_a of the axle centre (positive to the left), its
/// height z and the roll angle φ about x (positive: left wheel up):
///   Y = y_a + cos φ·y_W − sin φ·z_W,   Z = z + sin φ·y_W + cos φ·z_W.
/// The tabulated y is the displacement of a chosen wheelset point (LateralReference): by
/// default the point at rail level, y = y_a + r̄0·sin φ.
/// Contact condition (rigid, no penetration): on each side the vertical gap
///   g(s) = Z_wheel(s) − Z_rail(Y_wheel(s)) has minimum 0 over the wheel profile. Without
///   yaw the contact points lie in the plane x = 0 (the plane through the axle), where the
///   wheel's section is its profile, so this 2-D search is exact. At the minimum both
///   surfaces have the same slope, so the vertical gap gives the true contact point.
///   Solution: with m_σ(φ) the smallest gap of side σ for z = 0, the gaps are
///   m_σ(φ) + z; φ solves m_L(φ) = m_R(φ) (m_L − m_R increases with φ by ≈ 2·a_w per rad:
///   bracket, then Brent's root finder to |m_L − m_R| ≤ `roll_tolerance_m`; exact rotation,
///   no small-angle approximation), and z = −m_L. With RollTreatment::kIgnore, φ = 0 and
///   each wheel gets its own z = −m_σ. The minimum over s is found by sampling s with
///   `sample_step_m` and refining every sampled local minimum within 1e-7 m of the
///   smallest by golden-section/parabolic search (to 1e-11 m in s).
/// Outputs (all SI; sign conventions):
///   Δr = r_L − r_R (EN 15302's Δr = r_left − r_right with y to the left: Δr increases
///   with y, Δr > 0 when the wheelset is displaced to the left); contact angle δσ =
///   atan(dz_r/dy_p) at the contact point in the canted rail's profile frame, i.e. the
///   inclination of the common tangent plane to the track's horizontal, POSITIVE when the
///   contact normal leans towards the track centre (flange side): +atan(1/40) for a cone of
///   conicity 1/40 on the crown of a 1:40 canted rail; at the contact the wheel slope
///   satisfies δσ = atan(z_w'(s)) + sσ·φ. Curvatures are those of the profile curves
///   (profile.h): the wheel's transverse radius is 1/κ_w (+ convex towards the rail), the
///   rail's −1/κ_r (+ convex, a crown); the wheel's radius in the rolling direction, in
///   the contact plane, is r/cos δ.
/// Two-point contact: after the solution, every connected set of sampled wheel points
///   with g ≤ `two_point_gap_tolerance_m` that does not contain the contact point is a
///   candidate; the one with the smallest gap (refined) is reported as `secondary`.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "railfreq/core/solve_status.h"
#include "railfreq/contact/profile.h"

namespace railfreq::contact {

enum class Side { kLeft = 0, kRight = 1 };
const char* ToString(Side side);  ///< "left" / "right"

/// The wheelset and track: profiles (profile frame) and their placement.
struct WheelsetTrackSetup {
  Profile wheel_left, wheel_right;
  Profile rail_left, rail_right;   ///< as in their files, before the cant below
  /// Cant of both rails towards the track centre, rad, |α| < 0.2: atan(1/40) for "1:40";
  /// 0 for rail profiles that are already canted (EN 15302's S-UIC519-A is drawn canted
  /// 1:20, CONTACT's MBench_UIC60_v3 1:40).
  double rail_inclination_rad = 0.0;
  double track_gauge_m = 1.435;            ///< G, (1, 2) m
  double gauge_measuring_depth_m = 0.014;  ///< below the reference height, (0, 0.05] m
  /// Height (canted rail profile frame) from which the measuring depth is counted; unset:
  /// the rail top (EN 13848-1). EN 15302's benchmark counts it from the rail profile's
  /// origin, z = 0, which for S-UIC519-A is the nominal contact point 0.49 mm below the
  /// top of the canted rail: its gauge point is then the file's first point
  /// (−32.5, −14) mm, and G = 1435.16 mm puts the rail origins 750.08 mm from the track
  /// centre.
  std::optional<double> gauge_reference_z_m;
  double back_to_back_m = 1.360;           ///< B, (0.5·G, G) m
  /// Profile y of each wheel's flange back; unset: the profile's smallest y.
  std::optional<double> flange_back_left_y_m, flange_back_right_y_m;
  double nominal_radius_left_m = 0.46;   ///< r0 at the wheel profile origin, (0.1, 1) m
  double nominal_radius_right_m = 0.46;

  /// False (with the reason in *why) if a profile is empty or a value is out of range.
  bool IsValid(std::string* why) const;
};

enum class RollTreatment {
  kSolve,   ///< roll φ so that both wheels touch (default)
  kIgnore,  ///< φ = 0, each wheel lowered onto its rail separately (z = mean of both)
};

/// Which point of the wheelset the lateral displacement y refers to (they differ by
/// r̄0·sin φ, r̄0 = (r0L + r0R)/2).
enum class LateralReference {
  /// The wheelset point r̄0 below the axle centre on its symmetry axis: at the rail tops for
  /// the centred wheelset, so y is the lateral shift of the wheels relative to the rails at
  /// the contact level and rolling does not move the contact points sideways (default;
  /// with it the roll-solved Δr of the EN 15302 reference profiles agrees best with the
  /// Standard's).
  kRailLevel,
  /// The axle centre: a roll φ then also shifts the wheel treads by r0·φ (≈ 1.1 mm for
  /// φ = 2.5 mrad), raising the slope of Δr(y) by about 1 + r0·tanγ/e0 (6 % at
  /// tanγ = 0.1).
  kAxleCentre,
};

/// Most samples of one wheel profile in one contact search (its y span / sample_step_m):
/// 1e5 is 35 times the default (a 140 mm profile every 0.05 mm: 2,800 samples), a step of
/// 1.4 µm whose sampling error (h/2)²·g''/2 ≈ 3e-11 m is below anything the results
/// resolve. Every lateral position samples both wheels once per roll iteration, so more
/// would only take minutes (and a profile in µm read as mm would need 2.8e6).
inline constexpr double kMaxWheelSamples = 1e5;

struct ContactSearchOptions {
  RollTreatment roll = RollTreatment::kSolve;
  LateralReference lateral_reference = LateralReference::kRailLevel;
  double sample_step_m = 5e-5;               ///< wheel sampling step, (0, 1e-3] m
  double two_point_gap_tolerance_m = 5e-5;   ///< ≥ 0, m
  double roll_tolerance_m = 1e-12;           ///< |m_L − m_R| at convergence, > 0, m
  int max_roll_iterations = 200;
  bool IsValid(std::string* why) const;
};

/// Samples the contact search takes on the wider wheel profile of `setup`:
/// ⌈y span / sample_step⌉ + 1, as a double (a tiny step must not overflow an integer).
/// Compare with kMaxWheelSamples; the wheel profiles must not be empty.
double WheelSampleCount(const WheelsetTrackSetup& setup, double sample_step_m);

/// One contact point (see the file comment for frames and signs).
struct ContactPoint {
  double wheel_y_m = 0.0;   ///< on the wheel profile (profile frame)
  double rail_y_m = 0.0;    ///< on the canted rail profile (profile frame of RotateProfile's result)
  double track_y_m = 0.0;   ///< position in the track frame
  double track_z_m = 0.0;
  double rolling_radius_m = 0.0;      ///< r = r0 − z_w(wheel_y)
  double contact_angle_rad = 0.0;     ///< δ, + towards the flange
  double wheel_curvature_per_m = 0.0; ///< κ_w of the wheel profile at wheel_y
  double rail_curvature_per_m = 0.0;  ///< κ_r of the canted rail profile at rail_y
  double gap_m = 0.0;                 ///< vertical gap: 0 at the contact, > 0 for `secondary`
};

struct WheelContact {
  ContactPoint primary;
  std::optional<ContactPoint> secondary;  ///< two-point contact (see the file comment)
};

struct ContactState {
  double y_m = 0.0;      ///< lateral displacement of the wheelset (LateralReference), + left
  double axle_y_m = 0.0; ///< lateral displacement of the axle centre
  double roll_rad = 0.0; ///< φ, + left wheel up
  double z_m = 0.0;      ///< height of the axle centre above the rail tops
  std::array<WheelContact, 2> wheel;   ///< indexed by Side
  int roll_iterations = 0;
  core::SolveStatus status = core::SolveStatus::kSuccess;
  std::string message;   ///< why, if status != kSuccess

  const WheelContact& left() const { return wheel[0]; }
  const WheelContact& right() const { return wheel[1]; }
  /// Δr = r_L − r_R, m.
  double DeltaR() const {
    return wheel[0].primary.rolling_radius_m - wheel[1].primary.rolling_radius_m;
  }
  bool TwoPoint() const { return wheel[0].secondary.has_value() || wheel[1].secondary.has_value(); }
};

/// A wheelset on a track, placed as described in the file comment.
class ContactGeometry {
 public:
  /// @throws std::invalid_argument if !setup.IsValid(), or if a rail profile does not reach
  ///         the gauge measuring depth on its gauge side, or a wheel's flange back lies
  ///         outside its profile (message names the side and profile).
  explicit ContactGeometry(WheelsetTrackSetup setup);

  const WheelsetTrackSetup& setup() const { return setup_; }
  /// Canted rail profile (profile frame; its top at z = rail_top_z_m).
  const Profile& canted_rail(Side side) const { return rail_[Index(side)]; }
  double rail_top_z_m(Side side) const { return rail_top_z_[Index(side)]; }
  /// Canted-profile y of the gauge point.
  double gauge_point_y_m(Side side) const { return gauge_point_y_[Index(side)]; }
  /// a_r: |Y| of the canted rail profile's origin.
  double rail_offset_m(Side side) const { return rail_offset_[Index(side)]; }
  /// a_w: lateral distance of the wheel profile origin from the axle centre.
  double wheel_offset_m(Side side) const { return wheel_offset_[Index(side)]; }
  const Profile& wheel(Side side) const {
    return side == Side::kLeft ? setup_.wheel_left : setup_.wheel_right;
  }
  double nominal_radius_m(Side side) const {
    return side == Side::kLeft ? setup_.nominal_radius_left_m : setup_.nominal_radius_right_m;
  }
  /// e0 = (a_w,L + a_w,R)/2: half the lateral distance of the nominal rolling circles.
  double HalfNominalContactDistance() const {
    return 0.5 * (wheel_offset_[0] + wheel_offset_[1]);
  }

  /// The contact state at lateral displacement y (axle centre, + left). Numerical
  /// trouble (no overlap of wheel and rail, roll not bracketed or not converged) is a
  /// non-success status with a message, never an exception.
  /// @throws std::invalid_argument if !options.IsValid(), y is not finite, or a wheel
  ///         profile would need more than kMaxWheelSamples samples (WheelSampleCount).
  ///         Callers with a user's step check WheelSampleCount first and name their option.
  ContactState Solve(double y_m, const ContactSearchOptions& options = {}) const;


  /// The contact patches of side σ at the solved pose of `state` (status kSuccess), for
  /// multi-point contact (contact_table.h): the wheel profile is cut at `splits` (profile y,
  /// descending) into parts k = 0 … splits.size(), part k holding splits[k] ≤ s < splits[k−1]
  /// (part 0 the tread side, the last the flange's), and on each part a valley of the
  /// vertical gap (an interior local minimum within 1 mm of the contact) is refined as in
  /// Solve, with gap_m = g(s) − g_min ≥ 0 (0 for the one holding the contact).
  /// depth_m: the valley's depth h below the lower of the highest gaps on the way, each side,
  /// to a lower gap (its topographic prominence; +∞ for the contact's own valley), and at
  /// most the ridge between it and any other valley (the highest sampled gap between them)
  /// minus its gap, so two valleys have the same depth where both gaps are 0. Of several
  /// valleys on one part the one with the smallest g + (ridge_scale_m − h)_+ (a shallow one,
  /// e.g. a wiggle of a measured profile, ranks as farther). nullopt where the part has no
  /// valley of its own (its gap falls towards a cut or an end) or lies off the rail.
  /// @throws std::invalid_argument as Solve (options, sample count).
  struct ContactPatches {
    std::vector<std::optional<ContactPoint>> patch;
    std::vector<double> depth_m;
  };
  ContactPatches RegionContacts(Side side, const ContactState& state, const std::vector<double>& splits,
                                double ridge_scale_m, const ContactSearchOptions& options = {}) const;

  /// Wheel point s of side σ in the track frame for the pose (y_a = y_m of the axle centre,
  /// z, φ), and the rail height
  /// (track frame) below it; for tests and plots. nullopt if s or the rail point below it
  /// is outside its profile.
  struct WheelOverRail {
    double track_y_m, wheel_z_m, rail_z_m, rail_y_m;
  };
  std::optional<WheelOverRail> Locate(Side side, double wheel_y_m, double y_m, double z_m,
                                      double roll_rad) const;
  /// Locate with cos φ, sin φ given and the profile intervals of the previous call kept in
  /// segments[0] (wheel) and segments[1] (rail): the same result bit for bit, for sampling
  /// a gap along the wheel.
  std::optional<WheelOverRail> Locate(Side side, double wheel_y_m, double y_m, double z_m,
                                      double cos_roll, double sin_roll,
                                      std::size_t segments[2]) const;

 private:
  static int Index(Side side) { return side == Side::kLeft ? 0 : 1; }
  WheelsetTrackSetup setup_;
  std::array<Profile, 2> rail_;
  std::array<double, 2> rail_top_z_{}, gauge_point_y_{}, rail_offset_{}, wheel_offset_{};
};

/// The tabulated contact geometry functions.
struct ContactTable {
  std::vector<ContactState> states;   ///< ascending y
  core::SolveStatus status = core::SolveStatus::kSuccess;
  std::string message;                ///< the first failure, if any

  std::vector<double> Y() const;              ///< y, m
  std::vector<double> DeltaR() const;         ///< r_L − r_R, m
  std::vector<double> Roll() const;           ///< φ, rad
  std::vector<double> ContactAngle(Side side) const;       ///< δ, rad
  std::vector<double> RollingRadius(Side side) const;      ///< m
  std::vector<double> WheelContactY(Side side) const;      ///< m, wheel profile frame
  std::vector<double> RailContactY(Side side) const;       ///< m, canted rail profile frame
};

/// y = i·step for i = −N … N, N = round(y_max/step).
/// @throws std::invalid_argument unless 0 < step ≤ y_max, both finite, and y_max/step is an
///         integer within 1e-6, N ≤ 100000.
std::vector<double> SymmetricGrid(double y_max_m, double step_m);

/// Solves at every y (ascending, finite). On the first failure the table holds the states
/// solved so far, and status/message say where and why. The y are independent: `threads`
/// (≥ 1) share them, each taking the next unsolved y, with the same result for any count.
/// @throws std::invalid_argument as ContactGeometry::Solve, or if y is not ascending (the
///         exception of the lowest y that throws).
ContactTable ComputeContactTable(const ContactGeometry& geometry, const std::vector<double>& y_m,
                                 const ContactSearchOptions& options = {}, int threads = 1);

}  // namespace railfreq::contact
