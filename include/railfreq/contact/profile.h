#pragma once
/// A 2-D wheel or rail profile: the height z(y) of the running surface as a function of
/// the lateral profile coordinate y, interpolated between measured points.
///
/// Profile frame (railfreq's convention for every profile, wheel or rail, left or right):
///   y  lateral, positive towards the FIELD side (away from the track centre), m;
///   z  vertical, positive UP, m;
///   origin: the profile's reference point as given by its file (wheel: usually the
///   tape circle / nominal rolling circle, 70 mm from the flange back for EN 13715
///   profiles; rail: the file's origin). The same profile serves the left and the right
///   side: ContactGeometry mirrors it into the track frame.
/// Wheel: the wheel's material lies above the curve, so the rolling radius at y is
///   r(y) = r0 − z(y)  (r0 the nominal radius at y = 0; the flange has z < 0).
/// Rail: the rail's material lies below the curve.
///
/// Interpolation between the knots (y_i, z_i), y strictly increasing:
///   kLinear         piecewise linear (slope piecewise constant, z'' = 0 between knots);
///   kMonotoneCubic  piecewise cubic Hermite, C¹, with knot slopes d_k from the parabola
///                   through the knots k−1, k, k+1 (second-order accurate, so a sampled
///                   circle keeps its curvature), limited by Hyman's monotonicity filter
///                   (J. M. Hyman, SIAM J. Sci. Stat. Comput. 4, 1983):
///                     chord slopes s_{k−1}, s_k of equal sign: |d_k| ≤ 3·min(|s_{k−1}|, |s_k|)
///                       (Fritsch–Carlson's condition: the interpolant is monotone on every
///                       interval whose neighbours are monotone the same way, no overshoot);
///                     s_{k−1} or s_k = 0: d_k = 0 (flat data stay flat);
///                     s_{k−1}·s_k < 0 (a data extremum, e.g. a rail's crown, a flange tip):
///                       the parabolic slope, unlimited — unlike MATLAB's pchip, whose d_k = 0
///                       there flattens the crown and makes its curvature wrong (5 instead of
///                       3.33 1/m on a 0.3 m crown sampled every 0.1 mm);
///                   ends: the shape-preserving non-centred three-point formula (pchip's).
/// Curvature of the curve (rotation invariant):
///   κ(y) = z''(y) / (1 + z'(y)²)^{3/2},  1/m;  κ > 0 where the curve is convex downwards
///   (valley-shaped seen from above): a wheel tread bulging towards the rail, a rail groove;
///   κ < 0 for a rail crown.
#include <stdexcept>
#include <string>
#include <vector>

namespace railfreq::contact {

enum class ProfileInterpolation { kLinear, kMonotoneCubic };

/// "linear" or "cubic".
const char* ToString(ProfileInterpolation interpolation);

/// z, dz/dy and d²z/dy² at one y.
struct ProfileSample {
  double z_m = 0.0;
  double slope = 0.0;               ///< dz/dy, dimensionless
  double second_derivative = 0.0;   ///< d²z/dy², 1/m
};

/// Smallest step y_{k+1} − y_k between knots, m (0.1 nm). Files give coordinates to at most
/// 1e-6 mm (1 nm); a smaller step is a rounding artefact or a corrupt file, and its chord
/// slope (Δz/Δy up to 0.5 m / 1e-300 m) overflows the cubic coefficients to inf and NaN.
inline constexpr double kMinProfileStepM = 1e-10;

class Profile {
 public:
  /// An empty profile (no knots); only assignment and empty() are meaningful.
  Profile() = default;

  /// @param y_m, z_m   knots in metres, same length ≥ 2, all finite, y increasing by at least
  ///                   kMinProfileStepM from knot to knot.
  /// @param name       for messages, e.g. the file name.
  /// @throws std::invalid_argument otherwise (naming the offending index).
  Profile(std::vector<double> y_m, std::vector<double> z_m,
          ProfileInterpolation interpolation = ProfileInterpolation::kMonotoneCubic,
          std::string name = "");

  bool empty() const { return y_.empty(); }
  const std::string& name() const { return name_; }
  ProfileInterpolation interpolation() const { return interpolation_; }
  const std::vector<double>& y() const { return y_; }
  const std::vector<double>& z() const { return z_; }
  double y_min() const { return y_.front(); }
  double y_max() const { return y_.back(); }
  /// y_min ≤ y ≤ y_max.
  bool Contains(double y_m) const { return !empty() && y_m >= y_.front() && y_m <= y_.back(); }

  /// z, z', z'' at y (one-sided at knots: the interval to the right, the last one at y_max).
  /// @throws std::out_of_range if !Contains(y).
  ProfileSample Evaluate(double y_m) const;
  /// The same, bit for bit, with the knot interval of the previous call in *segment (any
  /// value on the first call): sampling along y costs O(1) per point instead of a binary
  /// search. *segment is updated to the interval used.
  ProfileSample Evaluate(double y_m, std::size_t* segment) const;
  double Height(double y_m) const { return Evaluate(y_m).z_m; }
  double Slope(double y_m) const { return Evaluate(y_m).slope; }
  /// κ (see the file comment), 1/m.
  double Curvature(double y_m) const;

  /// The knot derivatives the cubic uses (kLinear: the chord slope of the interval to the
  /// right; the last knot: of the last interval).
  const std::vector<double>& knot_slopes() const { return d_; }

 private:
  std::vector<double> y_, z_, d_;
  ProfileInterpolation interpolation_ = ProfileInterpolation::kMonotoneCubic;
  std::string name_;
};

/// The profile rotated by `angle_rad` about its origin, counter-clockwise in the profile
/// frame (y to the field side, z up): a point (y, z) goes to
///   (y cos α − z sin α,  y sin α + z cos α).
/// A positive α tilts a rail's head towards the track centre: the rail cant ("inclination
/// 1/40" is α = atan(1/40)), after which the crown's surface slope is +tan α and a conical
/// wheel of conicity tan α sits on it centrally. The knots are rotated and interpolated
/// again with the same method; where the rotation makes the curve fold back (a vertical
/// side becoming an undercut), the hidden part is dropped as VisibleProfilePart does.
/// @param rail  true: keep the part visible from above (rail), false: from below (wheel).
/// @throws std::invalid_argument if |α| ≥ 0.5 rad or what VisibleProfilePart throws.
Profile RotateProfile(const Profile& profile, double angle_rad, bool rail);

/// Knots of a profile curve as read (any order along the curve) reduced to the part that
/// is a function z(y) and can touch the counterpart: starting at the extreme point
/// (highest for a rail, lowest for a wheel) the curve is followed in both directions while
/// y keeps strictly increasing (resp. decreasing); it stops at a vertical step or where the
/// curve folds back (undercut). The points beyond must be hidden: below the kept curve
/// for a rail (above for a wheel), or beyond its ends and below (above) the end point.
struct VisiblePart {
  std::vector<double> y_m, z_m;   ///< ascending y
  std::vector<int> index;         ///< index of each kept point in the input
  int dropped_before = 0;         ///< points dropped at the start of the input
  int dropped_after = 0;          ///< and at its end
};
/// Thrown by VisibleProfilePart: `point_index` is the input index of the offending point,
/// `fold_index` the one where the kept part ends (−1 if not applicable).
class ProfileShapeError : public std::invalid_argument {
 public:
  ProfileShapeError(const std::string& message, int point_index, int fold_index)
      : std::invalid_argument(message), point_index_(point_index), fold_index_(fold_index) {}
  int point_index() const { return point_index_; }
  int fold_index() const { return fold_index_; }

 private:
  int point_index_;
  int fold_index_;
};

/// @throws ProfileShapeError if a dropped point is not hidden (the curve is not a function
///         of y where it can be touched), if the extreme point lies on a vertical segment,
///         if fewer than 2 points remain, if two kept points lie closer than
///         kMinProfileStepM in y, or on non-finite input.
VisiblePart VisibleProfilePart(const std::vector<double>& y_m, const std::vector<double>& z_m,
                               bool rail);

}  // namespace railfreq::contact
