#pragma once
/// A track layout for the time domain (issue 17): the centre line's curvature and cant along
/// the arc length s, and the rails' irregularities.
///
/// Centre line: points (s_i, κ_i, c_i) with κ (1/m, > 0 to the LEFT) and the signed cant c
/// (m, > 0 raises the LEFT rail: a left curve's cant h is c = −h) linear between them and
/// constant beyond the ends: straights (κ = c = 0), circular curves (κ, c constant) and
/// transitions (clothoids, κ linear in s, with a linear cant ramp). The kinks at the points
/// are rounded by a moving average over the rounding length l (m):
///   f̄(s) = (1/l) ∫_{s−l/2}^{s+l/2} f,   f̄' = (f(s + l/2) − f(s − l/2))/l,
///   f̄'' = (f'(s + l/2) − f'(s − l/2))/l,
/// exact from the piecewise-quadratic and -cubic integrals of f (l = 0: no rounding, f̄ = f and
/// f̄'' = 0, which drops the impulses of the track frame's roll rate at the kinks). The
/// averages keep the straights, the curves and the middle of the transitions unchanged away
/// from the kinks by more than l/2, and their integrals (the heading) exactly.
///   heading ψ(s) = ∫_0^s κ̄ (rad),   roll θ(s) = asin(c̄(s)/2b) (rad, + lifts the left rail),
///   θ' = u'/cos θ, θ'' = (u'' + sin θ θ'²)/cos θ, u = c̄/2b,
/// 2b the distance between the rails' contact points (m, 1.5 for standard gauge, EN 13803).
/// The centre line lies in a plane (no vertical curves); RelativePosition integrates
/// (cos(ψ − ψ(s0)), sin(ψ − ψ(s0))) by 16-point Gauss–Legendre.
///
/// Rails (m, in the track frame at s: y to the left, z up): per rail a lateral and a vertical
/// offset from its nominal place, the sum of irregularities of simple shapes and of a
/// tabulated file (linear between its rows, zero outside):
///   kSine:       a sin(2π (s − s0)/λ) on s0 ≤ s ≤ s0 + L,
///   kDip:        a (1 − |2 (s − s0)/L − 1|) on s0 ≤ s ≤ s0 + L (linear to a at the middle and
///                back: a < 0 for a dip),
///   kRamp:       a (s − s0)/L on the ramp, a beyond it (linear),
///   kCosineRamp: a (1 − cos(π (s − s0)/L))/2 on the ramp, a beyond it;
/// RailSide::kBoth moves both rails by the value; kGauge moves the left rail by +value/2 and
/// the right rail by −value/2 (a gauge widening of `value`).
#include <string>
#include <vector>

#include <Eigen/Core>

namespace railfreq::track {

struct LayoutPoint {
  double s_m = 0.0;                 ///< arc length (m), increasing
  double curvature_1_per_m = 0.0;   ///< κ, > 0 to the left
  double cant_m = 0.0;              ///< signed cant c (m), > 0 raises the left rail
};

enum class RailSide { kLeft, kRight, kBoth, kGauge };
enum class RailDirection { kLateral, kVertical };
enum class IrregularityShape { kSine, kDip, kRamp, kCosineRamp };

struct RailIrregularity {
  RailSide rail = RailSide::kBoth;
  RailDirection direction = RailDirection::kLateral;
  IrregularityShape shape = IrregularityShape::kSine;
  double amplitude_m = 0.0;    ///< a (m)
  double start_m = 0.0;        ///< s0 (m)
  double length_m = 0.0;       ///< L > 0 (m)
  double wavelength_m = 0.0;   ///< λ > 0 (m), kSine only
  /// The value and slope d/ds at s (m, m/m).
  void At(double s, double* value, double* slope) const;
};

/// Rows s, y_L, z_L, y_R, z_R (m), s strictly increasing.
struct RailTable {
  std::vector<double> s_m;
  std::vector<Eigen::Vector4d> offsets_m;
};

/// (y_L, z_L, y_R, z_R) offsets of the rails at s (m) and their slopes (m/m).
struct RailOffsets {
  Eigen::Vector4d value = Eigen::Vector4d::Zero();
  Eigen::Vector4d slope = Eigen::Vector4d::Zero();
  double alignment() const { return 0.5 * (value[0] + value[2]); }      ///< (y_L + y_R)/2
  double gauge_widening() const { return value[0] - value[2]; }         ///< y_L − y_R
  double vertical() const { return 0.5 * (value[1] + value[3]); }       ///< (z_L + z_R)/2
};

/// The centre line at s (file comment).
struct CentreLinePoint {
  double curvature_1_per_m = 0.0;    ///< κ̄
  double curvature_slope = 0.0;      ///< κ̄' (1/m²)
  double heading_rad = 0.0;          ///< ψ
  double roll_rad = 0.0;             ///< θ
  double roll_slope = 0.0;           ///< θ' (rad/m)
  double roll_curvature = 0.0;       ///< θ'' (rad/m²)
  double cant_m = 0.0;               ///< c̄
};

class TrackLayout {
 public:
  /// Straight track, no irregularities.
  TrackLayout() = default;
  /// @throws std::invalid_argument naming the point or value: fewer than 1 point, s not
  ///   strictly increasing or not finite, |κ| > 1 1/m, |c| ≥ 2b/2 (30°), l < 0 or not finite,
  ///   2b not in (0.5, 3] m.
  TrackLayout(std::vector<LayoutPoint> points, double rounding_m, double rail_distance_m = 1.5);

  /// @throws std::invalid_argument: L ≤ 0, λ ≤ 0 for a sine, non-finite values.
  void AddIrregularity(const RailIrregularity& irregularity);
  /// @throws std::invalid_argument: sizes differ, fewer than 2 rows, s not increasing, non-finite.
  void SetRailTable(RailTable table);

  CentreLinePoint At(double s_m) const;
  /// The centre line at s1 in the frame of s0 (its heading; planar, m).
  Eigen::Vector2d RelativePosition(double s0_m, double s1_m) const;
  RailOffsets Rails(double s_m) const;
  /// Bounds of the gauge widening y_L − y_R over all s (m; min ≤ 0 ≤ max): the sums of each
  /// lateral irregularity's own extremes (a sine ±|a|, the other shapes between 0 and a; a
  /// LEFT one counts +1, a RIGHT one −1, GAUGE +1, BOTH 0) and of the file's rows (0 outside
  /// them). Sound (never narrower than the true range) and exact for one shape at a time.
  void GaugeWideningBounds(double* min_m, double* max_m) const;

  bool HasCentreLine() const { return !points_.empty(); }
  bool HasRails() const { return !irregularities_.empty() || !table_.s_m.empty(); }
  double rail_distance_m() const { return rail_distance_m_; }
  double rounding_m() const { return rounding_m_; }
  const std::vector<LayoutPoint>& points() const { return points_; }
  const std::vector<RailIrregularity>& irregularities() const { return irregularities_; }
  /// One line per section and irregularity, for the reports.
  std::string Describe() const;

 private:
  // f, F = ∫f, FF = ∫F of the piecewise-linear channel k (0: κ, 1: c) at s.
  void Integrals(int k, double s, double* f, double* df, double* big_f, double* big_ff) const;
  double Smoothed(int k, double s, double* d1, double* d2) const;
  double Heading(double s) const;

  std::vector<LayoutPoint> points_;
  std::vector<double> cum_f_[2], cum_ff_[2];   // F and FF at the points (from s_0)
  double rounding_m_ = 0.0;
  double rail_distance_m_ = 1.5;
  double heading_origin_ = 0.0;                 // ψ unshifted at s = 0
  std::vector<RailIrregularity> irregularities_;
  RailTable table_;
};

}  // namespace railfreq::track
