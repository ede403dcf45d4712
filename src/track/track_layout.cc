#include "railfreq/track/track_layout.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace railfreq::track {
namespace {

// 16-point Gauss–Legendre nodes and weights on [−1, 1] (Newton on P_16, Golub–Welsch free).
struct GaussRule {
  std::array<double, 16> x{}, w{};
  GaussRule() {
    const int n = 16;
    for (int i = 0; i < n; ++i) {
      double z = std::cos(M_PI * (i + 0.75) / (n + 0.5)), dp = 0.0;
      for (int it = 0; it < 100; ++it) {
        double p0 = 1.0, p1 = 0.0;
        for (int j = 1; j <= n; ++j) {
          const double p2 = p1;
          p1 = p0;
          p0 = ((2.0 * j - 1.0) * z * p1 - (j - 1.0) * p2) / j;
        }
        dp = n * (z * p0 - p1) / (z * z - 1.0);
        const double dz = p0 / dp;
        z -= dz;
        if (std::abs(dz) < 1e-16) break;
      }
      x[i] = z;
      w[i] = 2.0 / ((1.0 - z * z) * dp * dp);
    }
  }
};

const GaussRule& Gauss() {
  static const GaussRule rule;
  return rule;
}

void RequireFinite(double v, const std::string& what) {
  if (!std::isfinite(v)) throw std::invalid_argument(fmt::format("track layout: {} must be finite", what));
}

}  // namespace

void RailIrregularity::At(double s, double* value, double* slope) const {
  *value = *slope = 0.0;
  const double x = s - start_m;
  const double a = amplitude_m, l = length_m;
  switch (shape) {
    case IrregularityShape::kSine:
      if (x < 0.0 || x > l) return;
      *value = a * std::sin(2.0 * M_PI * x / wavelength_m);
      *slope = a * 2.0 * M_PI / wavelength_m * std::cos(2.0 * M_PI * x / wavelength_m);
      return;
    case IrregularityShape::kDip:
      if (x < 0.0 || x > l) return;
      *value = a * (1.0 - std::abs(2.0 * x / l - 1.0));
      *slope = (2.0 * x < l ? 2.0 : -2.0) * a / l;
      return;
    case IrregularityShape::kRamp:
      if (x < 0.0) return;
      if (x >= l) {
        *value = a;
        return;
      }
      *value = a * x / l;
      *slope = a / l;
      return;
    case IrregularityShape::kCosineRamp:
      if (x < 0.0) return;
      if (x >= l) {
        *value = a;
        return;
      }
      *value = 0.5 * a * (1.0 - std::cos(M_PI * x / l));
      *slope = 0.5 * a * M_PI / l * std::sin(M_PI * x / l);
      return;
  }
}

TrackLayout::TrackLayout(std::vector<LayoutPoint> points, double rounding_m, double rail_distance_m)
    : points_(std::move(points)), rounding_m_(rounding_m), rail_distance_m_(rail_distance_m) {
  if (points_.empty()) throw std::invalid_argument("track layout: no points");
  if (!(rail_distance_m_ > 0.5 && rail_distance_m_ <= 3.0)) {
    throw std::invalid_argument(fmt::format("track layout: the rail distance must be in (0.5, 3] m, got {}", rail_distance_m_));
  }
  if (!(rounding_m_ >= 0.0) || !std::isfinite(rounding_m_)) {
    throw std::invalid_argument(fmt::format("track layout: the rounding length must be finite and >= 0, got {}", rounding_m_));
  }
  for (size_t i = 0; i < points_.size(); ++i) {
    const LayoutPoint& p = points_[i];
    RequireFinite(p.s_m, fmt::format("s of point {}", i + 1));
    RequireFinite(p.curvature_1_per_m, fmt::format("the curvature of point {}", i + 1));
    RequireFinite(p.cant_m, fmt::format("the cant of point {}", i + 1));
    if (i > 0 && !(p.s_m > points_[i - 1].s_m)) {
      throw std::invalid_argument(fmt::format("track layout: s must increase, point {} at {} m follows {} m", i + 1,
                                              p.s_m, points_[i - 1].s_m));
    }
    if (std::abs(p.curvature_1_per_m) > 1.0) {
      throw std::invalid_argument(fmt::format("track layout: point {}: |1/R| must be <= 1 1/m (R >= 1 m)", i + 1));
    }
    if (!(std::abs(p.cant_m) < 0.5 * rail_distance_m_)) {
      throw std::invalid_argument(fmt::format("track layout: point {}: the cant {} m must be below half the rail distance",
                                              i + 1, p.cant_m));
    }
  }
  for (int k = 0; k < 2; ++k) {
    cum_f_[k].assign(points_.size(), 0.0);
    cum_ff_[k].assign(points_.size(), 0.0);
    for (size_t i = 1; i < points_.size(); ++i) {
      const double h = points_[i].s_m - points_[i - 1].s_m;
      const double f0 = k == 0 ? points_[i - 1].curvature_1_per_m : points_[i - 1].cant_m;
      const double f1 = k == 0 ? points_[i].curvature_1_per_m : points_[i].cant_m;
      const double m = (f1 - f0) / h;
      cum_f_[k][i] = cum_f_[k][i - 1] + f0 * h + m * h * h / 2.0;
      cum_ff_[k][i] = cum_ff_[k][i - 1] + cum_f_[k][i - 1] * h + f0 * h * h / 2.0 + m * h * h * h / 6.0;
    }
  }
  heading_origin_ = 0.0;
  heading_origin_ = Heading(0.0);
}

void TrackLayout::Integrals(int k, double s, double* f, double* df, double* big_f, double* big_ff) const {
  auto value = [&](size_t i) { return k == 0 ? points_[i].curvature_1_per_m : points_[i].cant_m; };
  const double s0 = points_.front().s_m;
  if (s <= s0) {   // constant f_0 before the first point
    const double h = s - s0, f0 = value(0);
    *f = f0;
    *df = 0.0;
    *big_f = f0 * h;
    *big_ff = f0 * h * h / 2.0;
    return;
  }
  const auto it = std::upper_bound(points_.begin(), points_.end(), s,
                                   [](double x, const LayoutPoint& p) { return x < p.s_m; });
  const size_t i = static_cast<size_t>(it - points_.begin()) - 1;
  const double h = s - points_[i].s_m, fi = value(i);
  const double m = i + 1 < points_.size() ? (value(i + 1) - fi) / (points_[i + 1].s_m - points_[i].s_m) : 0.0;
  *f = fi + m * h;
  *df = m;
  *big_f = cum_f_[k][i] + fi * h + m * h * h / 2.0;
  *big_ff = cum_ff_[k][i] + cum_f_[k][i] * h + fi * h * h / 2.0 + m * h * h * h / 6.0;
}

double TrackLayout::Smoothed(int k, double s, double* d1, double* d2) const {
  double f, df, big_f, big_ff;
  if (rounding_m_ == 0.0) {
    Integrals(k, s, &f, &df, &big_f, &big_ff);
    *d1 = df;
    *d2 = 0.0;
    return f;
  }
  const double h = 0.5 * rounding_m_;
  double fp, dfp, bfp, bffp, fm, dfm, bfm, bffm;
  Integrals(k, s + h, &fp, &dfp, &bfp, &bffp);
  Integrals(k, s - h, &fm, &dfm, &bfm, &bffm);
  *d1 = (fp - fm) / rounding_m_;
  *d2 = (dfp - dfm) / rounding_m_;
  return (bfp - bfm) / rounding_m_;
}

double TrackLayout::Heading(double s) const {
  if (points_.empty()) return 0.0;
  double f, df, big_f, big_ff;
  if (rounding_m_ == 0.0) {
    Integrals(0, s, &f, &df, &big_f, &big_ff);
    return big_f - heading_origin_;
  }
  const double h = 0.5 * rounding_m_;
  double fp, dfp, bfp, bffp;
  Integrals(0, s + h, &fp, &dfp, &bfp, &bffp);
  Integrals(0, s - h, &f, &df, &big_f, &big_ff);
  return (bffp - big_ff) / rounding_m_ - heading_origin_;
}

CentreLinePoint TrackLayout::At(double s) const {
  CentreLinePoint p;
  if (points_.empty()) return p;
  double d2 = 0.0;
  p.curvature_1_per_m = Smoothed(0, s, &p.curvature_slope, &d2);
  p.heading_rad = Heading(s);
  double c1 = 0.0, c2 = 0.0;
  p.cant_m = Smoothed(1, s, &c1, &c2);
  const double u = p.cant_m / rail_distance_m_, u1 = c1 / rail_distance_m_, u2 = c2 / rail_distance_m_;
  p.roll_rad = std::asin(u);
  const double c = std::cos(p.roll_rad);
  p.roll_slope = u1 / c;
  p.roll_curvature = (u2 + u * p.roll_slope * p.roll_slope) / c;
  return p;
}

Eigen::Vector2d TrackLayout::RelativePosition(double s0, double s1) const {
  if (points_.empty()) return {s1 - s0, 0.0};
  const GaussRule& g = Gauss();
  const double psi0 = Heading(s0), half = 0.5 * (s1 - s0), mid = 0.5 * (s1 + s0);
  Eigen::Vector2d p = Eigen::Vector2d::Zero();
  for (int i = 0; i < 16; ++i) {
    const double a = Heading(mid + half * g.x[i]) - psi0;
    p += g.w[i] * half * Eigen::Vector2d(std::cos(a), std::sin(a));
  }
  return p;
}

void TrackLayout::AddIrregularity(const RailIrregularity& r) {
  RequireFinite(r.amplitude_m, "an irregularity's amplitude");
  RequireFinite(r.start_m, "an irregularity's start");
  if (!(r.length_m > 0.0) || !std::isfinite(r.length_m)) {
    throw std::invalid_argument(fmt::format("track layout: an irregularity's length must be > 0, got {}", r.length_m));
  }
  if (r.shape == IrregularityShape::kSine && (!(r.wavelength_m > 0.0) || !std::isfinite(r.wavelength_m))) {
    throw std::invalid_argument(fmt::format("track layout: a sine's wavelength must be > 0, got {}", r.wavelength_m));
  }
  irregularities_.push_back(r);
}

void TrackLayout::SetRailTable(RailTable t) {
  if (t.s_m.size() != t.offsets_m.size()) throw std::invalid_argument("track layout: rail table sizes differ");
  if (t.s_m.size() < 2) throw std::invalid_argument("track layout: the rail table needs at least 2 rows");
  for (size_t i = 0; i < t.s_m.size(); ++i) {
    if (!std::isfinite(t.s_m[i]) || !t.offsets_m[i].allFinite()) {
      throw std::invalid_argument(fmt::format("track layout: rail table row {} is not finite", i + 1));
    }
    if (i > 0 && !(t.s_m[i] > t.s_m[i - 1])) {
      throw std::invalid_argument(fmt::format("track layout: rail table row {}: s must increase", i + 1));
    }
  }
  table_ = std::move(t);
}

RailOffsets TrackLayout::Rails(double s) const {
  RailOffsets o;
  for (const RailIrregularity& r : irregularities_) {
    double v, d;
    r.At(s, &v, &d);
    const int axis = r.direction == RailDirection::kLateral ? 0 : 1;
    switch (r.rail) {
      case RailSide::kLeft: o.value[axis] += v; o.slope[axis] += d; break;
      case RailSide::kRight: o.value[2 + axis] += v; o.slope[2 + axis] += d; break;
      case RailSide::kBoth:
        o.value[axis] += v; o.slope[axis] += d;
        o.value[2 + axis] += v; o.slope[2 + axis] += d;
        break;
      case RailSide::kGauge:
        o.value[axis] += 0.5 * v; o.slope[axis] += 0.5 * d;
        o.value[2 + axis] -= 0.5 * v; o.slope[2 + axis] -= 0.5 * d;
        break;
    }
  }
  const std::vector<double>& ts = table_.s_m;
  if (ts.size() >= 2 && s >= ts.front() && s <= ts.back()) {
    const auto it = std::upper_bound(ts.begin(), ts.end(), s);
    const size_t i = std::min(static_cast<size_t>(it - ts.begin()), ts.size() - 1) - 1;
    const double h = ts[i + 1] - ts[i], w = (s - ts[i]) / h;
    o.value += (1.0 - w) * table_.offsets_m[i] + w * table_.offsets_m[i + 1];
    o.slope += (table_.offsets_m[i + 1] - table_.offsets_m[i]) / h;
  }
  return o;
}

void TrackLayout::GaugeWideningBounds(double* min_m, double* max_m) const {
  double lo = 0.0, hi = 0.0;
  for (const RailIrregularity& r : irregularities_) {
    if (r.direction != RailDirection::kLateral || r.rail == RailSide::kBoth) continue;
    const double c = r.rail == RailSide::kRight ? -1.0 : 1.0;
    const double a = c * r.amplitude_m;
    if (r.shape == IrregularityShape::kSine) {
      lo -= std::abs(a);
      hi += std::abs(a);
    } else {
      lo += std::min(0.0, a);
      hi += std::max(0.0, a);
    }
  }
  double table_lo = 0.0, table_hi = 0.0;
  for (const Eigen::Vector4d& o : table_.offsets_m) {
    table_lo = std::min(table_lo, o[0] - o[2]);
    table_hi = std::max(table_hi, o[0] - o[2]);
  }
  *min_m = lo + table_lo;
  *max_m = hi + table_hi;
}

std::string TrackLayout::Describe() const {
  std::string out;
  for (size_t i = 0; i + 1 < points_.size(); ++i) {
    const LayoutPoint& a = points_[i];
    const LayoutPoint& b = points_[i + 1];
    const bool straight = a.curvature_1_per_m == 0.0 && b.curvature_1_per_m == 0.0 && a.cant_m == 0.0 && b.cant_m == 0.0;
    const bool constant = a.curvature_1_per_m == b.curvature_1_per_m && a.cant_m == b.cant_m;
    auto radius = [](double k) { return k == 0.0 ? std::string("inf") : fmt::format("{:.6g}", 1.0 / k); };
    out += fmt::format("  s {:.6g} to {:.6g} m: {}", a.s_m, b.s_m,
                       straight  ? std::string("straight")
                       : constant ? fmt::format("curve R = {} m, cant {:.4g} mm", radius(a.curvature_1_per_m), 1e3 * std::abs(a.cant_m))
                                  : fmt::format("transition R = {} to {} m, cant {:.4g} to {:.4g} mm", radius(a.curvature_1_per_m),
                                                radius(b.curvature_1_per_m), 1e3 * std::abs(a.cant_m), 1e3 * std::abs(b.cant_m)));
    out += "\n";
  }
  static const char* kSides[] = {"left rail", "right rail", "both rails", "gauge"};
  static const char* kShapes[] = {"sine", "dip", "ramp", "cosine ramp"};
  for (const RailIrregularity& r : irregularities_) {
    out += fmt::format("  {} {} {}: {:.4g} mm from s = {:.6g} m over {:.6g} m", kSides[static_cast<int>(r.rail)],
                       r.direction == RailDirection::kLateral ? "lateral" : "vertical", kShapes[static_cast<int>(r.shape)],
                       1e3 * r.amplitude_m, r.start_m, r.length_m);
    if (r.shape == IrregularityShape::kSine) out += fmt::format(", wavelength {:.6g} m", r.wavelength_m);
    out += "\n";
  }
  if (!table_.s_m.empty()) {
    out += fmt::format("  rail table: {} rows from s = {:.6g} to {:.6g} m\n", table_.s_m.size(), table_.s_m.front(),
                       table_.s_m.back());
  }
  return out;
}

}  // namespace railfreq::track
