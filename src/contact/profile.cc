#include "railfreq/contact/profile.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

namespace railfreq::contact {
namespace {

double Sign(double v) { return (v > 0.0) - (v < 0.0); }

/// Shape-preserving three-point end derivative (Moler, "Numerical Computing with
/// MATLAB", pchip): h0, h1 the first two intervals, s0, s1 their chord slopes.
double EndSlope(double h0, double h1, double s0, double s1) {
  double d = ((2.0 * h0 + h1) * s0 - h0 * s1) / (h0 + h1);
  if (Sign(d) != Sign(s0)) {
    d = 0.0;
  } else if (Sign(s0) != Sign(s1) && std::abs(d) > std::abs(3.0 * s0)) {
    d = 3.0 * s0;
  }
  return d;
}

std::string Label(const std::string& name) {
  return name.empty() ? std::string("profile") : fmt::format("profile {}", name);
}

}  // namespace

const char* ToString(ProfileInterpolation interpolation) {
  switch (interpolation) {
    case ProfileInterpolation::kLinear:
      return "linear";
    case ProfileInterpolation::kMonotoneCubic:
      return "cubic";
  }
  return "?";
}

Profile::Profile(std::vector<double> y_m, std::vector<double> z_m,
                 ProfileInterpolation interpolation, std::string name)
    : y_(std::move(y_m)), z_(std::move(z_m)), interpolation_(interpolation),
      name_(std::move(name)) {
  if (y_.size() != z_.size()) {
    throw std::invalid_argument(fmt::format("{}: {} y values but {} z values", Label(name_),
                                            y_.size(), z_.size()));
  }
  if (y_.size() < 2) {
    throw std::invalid_argument(
        fmt::format("{}: needs at least 2 points, got {}", Label(name_), y_.size()));
  }
  for (std::size_t i = 0; i < y_.size(); ++i) {
    if (!std::isfinite(y_[i]) || !std::isfinite(z_[i])) {
      throw std::invalid_argument(
          fmt::format("{}: point {} is not finite ({}, {})", Label(name_), i, y_[i], z_[i]));
    }
    if (i > 0 && !(y_[i] > y_[i - 1])) {
      throw std::invalid_argument(fmt::format(
          "{}: y must be strictly increasing, but y[{}] = {} m follows y[{}] = {} m",
          Label(name_), i, y_[i], i - 1, y_[i - 1]));
    }
    if (i > 0 && !(y_[i] - y_[i - 1] >= kMinProfileStepM)) {
      throw std::invalid_argument(fmt::format(
          "{}: y[{}] = {} m lies only {} m after y[{}] = {} m, closer than {} m",
          Label(name_), i, y_[i], y_[i] - y_[i - 1], i - 1, y_[i - 1], kMinProfileStepM));
    }
  }
  const std::size_t n = y_.size();
  std::vector<double> h(n - 1), s(n - 1);
  for (std::size_t k = 0; k + 1 < n; ++k) {
    h[k] = y_[k + 1] - y_[k];
    s[k] = (z_[k + 1] - z_[k]) / h[k];
  }
  d_.assign(n, 0.0);
  if (interpolation_ == ProfileInterpolation::kLinear || n == 2) {
    for (std::size_t k = 0; k + 1 < n; ++k) d_[k] = s[k];
    d_[n - 1] = s[n - 2];
    if (interpolation_ == ProfileInterpolation::kMonotoneCubic) d_[0] = d_[1] = s[0];
    return;
  }
  for (std::size_t k = 1; k + 1 < n; ++k) {
    // Parabola through the three knots (second-order accurate).
    const double p = (h[k] * s[k - 1] + h[k - 1] * s[k]) / (h[k - 1] + h[k]);
    if (s[k - 1] == 0.0 || s[k] == 0.0) {
      d_[k] = 0.0;  // a flat interval stays flat
    } else if (s[k - 1] * s[k] < 0.0) {
      d_[k] = p;    // a data extremum: keep its curvature
    } else {
      // Hyman's filter: |d| ≤ 3·min(|s_{k-1}|, |s_k|) keeps both intervals monotone
      // (Fritsch–Carlson's sufficient condition).
      const double limit = 3.0 * std::min(std::abs(s[k - 1]), std::abs(s[k]));
      d_[k] = Sign(p) != Sign(s[k]) ? 0.0 : std::copysign(std::min(std::abs(p), limit), s[k]);
    }
  }
  d_[0] = EndSlope(h[0], h[1], s[0], s[1]);
  d_[n - 1] = EndSlope(h[n - 2], h[n - 3], s[n - 2], s[n - 3]);
}

ProfileSample Profile::Evaluate(double y_m) const {
  std::size_t segment = 0;
  return Evaluate(y_m, &segment);
}

ProfileSample Profile::Evaluate(double y_m, std::size_t* segment) const {
  if (!Contains(y_m)) {
    throw std::out_of_range(fmt::format("{}: y = {} m is outside [{}, {}] m", Label(name_), y_m,
                                        empty() ? 0.0 : y_.front(),
                                        empty() ? 0.0 : y_.back()));
  }
  // The interval k of the binary search below: y_k ≤ y < y_{k+1}, the last one for y_max.
  const std::size_t last = y_.size() - 2;
  std::size_t k = *segment;
  const bool hint_holds =
      k <= last && y_[k] <= y_m && (y_m < y_[k + 1] || (k == last && y_m == y_[k + 1]));
  if (!hint_holds) {
    k = static_cast<std::size_t>(std::upper_bound(y_.begin(), y_.end(), y_m) - y_.begin());
    k = std::min(k == 0 ? 0 : k - 1, last);
  }
  *segment = k;
  const double h = y_[k + 1] - y_[k];
  const double t = y_m - y_[k];
  const double s = (z_[k + 1] - z_[k]) / h;
  ProfileSample out;
  if (interpolation_ == ProfileInterpolation::kLinear) {
    out.z_m = z_[k] + s * t;
    out.slope = s;
    out.second_derivative = 0.0;
    return out;
  }
  const double d0 = d_[k], d1 = d_[k + 1];
  const double c2 = (3.0 * s - 2.0 * d0 - d1) / h;
  const double c3 = (d0 + d1 - 2.0 * s) / (h * h);
  out.z_m = z_[k] + t * (d0 + t * (c2 + t * c3));
  out.slope = d0 + t * (2.0 * c2 + 3.0 * c3 * t);
  out.second_derivative = 2.0 * c2 + 6.0 * c3 * t;
  return out;
}

double Profile::Curvature(double y_m) const {
  const ProfileSample p = Evaluate(y_m);
  return p.second_derivative / std::pow(1.0 + p.slope * p.slope, 1.5);
}

VisiblePart VisibleProfilePart(const std::vector<double>& y_in, const std::vector<double>& z_in,
                               bool rail) {
  if (y_in.size() != z_in.size()) {
    throw std::invalid_argument("VisibleProfilePart: y and z differ in length");
  }
  // Exact repeats of the previous point are dropped silently.
  std::vector<double> y, z;
  std::vector<int> index;
  for (std::size_t i = 0; i < y_in.size(); ++i) {
    if (!std::isfinite(y_in[i]) || !std::isfinite(z_in[i])) {
      throw ProfileShapeError(fmt::format("point {} is not finite ({}, {})", i, y_in[i], z_in[i]),
                              static_cast<int>(i), -1);
    }
    if (!y.empty() && y_in[i] == y.back() && z_in[i] == z.back()) continue;
    y.push_back(y_in[i]);
    z.push_back(z_in[i]);
    index.push_back(static_cast<int>(i));
  }
  const int n = static_cast<int>(y.size());
  if (n < 2) {
    throw ProfileShapeError(fmt::format("needs at least 2 distinct points, got {}", n),
                            n > 0 ? index.back() : 0, -1);
  }
  // Extreme point: highest (rail) / lowest (wheel); the first one on ties.
  int e = 0;
  for (int i = 1; i < n; ++i) {
    if (rail ? z[i] > z[e] : z[i] < z[e]) e = i;
  }
  // Orientation of the input along y: from the neighbours of the extreme point.
  int dir = 0;  // +1: y increases with the index
  if (e + 1 < n && y[e + 1] != y[e]) {
    dir = y[e + 1] > y[e] ? 1 : -1;
  } else if (e > 0 && y[e] != y[e - 1]) {
    dir = y[e] > y[e - 1] ? 1 : -1;
  } else {
    throw ProfileShapeError(
        fmt::format("the extreme point (index {}) lies on a vertical segment", index[e]),
        index[e], -1);
  }
  // Walk away from e while y moves monotonically (strictly).
  int lo = e, hi = e;
  while (lo > 0 && dir * (y[lo] - y[lo - 1]) > 0.0) --lo;
  while (hi + 1 < n && dir * (y[hi + 1] - y[hi]) > 0.0) ++hi;
  if (hi - lo < 1) {
    throw ProfileShapeError(
        fmt::format("fewer than 2 points form a function z(y) around index {}", index[e]),
        index[e], -1);
  }
  VisiblePart out;
  for (int i = lo; i <= hi; ++i) {
    out.y_m.push_back(y[i]);
    out.z_m.push_back(z[i]);
    out.index.push_back(index[i]);
  }
  if (dir < 0) {
    std::reverse(out.y_m.begin(), out.y_m.end());
    std::reverse(out.z_m.begin(), out.z_m.end());
    std::reverse(out.index.begin(), out.index.end());
  }
  for (std::size_t k = 1; k < out.y_m.size(); ++k) {
    const double step = out.y_m[k] - out.y_m[k - 1];
    if (step >= kMinProfileStepM) continue;
    throw ProfileShapeError(
        fmt::format("the point y = {:g} mm lies only {:g} mm in y from its neighbour y = {:g} mm, "
                    "closer than {:g} mm: the slope between them is not defined to double "
                    "precision (a rounding artefact or a corrupt file?)",
                    out.y_m[k] * 1e3, step * 1e3, out.y_m[k - 1] * 1e3, kMinProfileStepM * 1e3),
        out.index[k], -1);
  }
  // The dropped points must be hidden behind the kept curve.
  const Profile kept(out.y_m, out.z_m, ProfileInterpolation::kLinear);
  const double tol = 1e-9;  // m
  auto check = [&](int i, int fold_at) {
    double bound;
    if (kept.Contains(y[i])) {
      bound = kept.Height(y[i]);
    } else {
      bound = y[i] < kept.y_min() ? out.z_m.front() : out.z_m.back();
    }
    const bool hidden = rail ? z[i] <= bound + tol : z[i] >= bound - tol;
    if (!hidden) {
      throw ProfileShapeError(
          fmt::format("the curve is not a function z(y): it turns back or runs vertically at "
                      "point {}, and point {} (y = {} mm, z = {} mm) lies {} the part kept",
                      index[fold_at], index[i], y[i] * 1e3, z[i] * 1e3,
                      rail ? "above" : "below"),
          index[i], index[fold_at]);
    }
  };
  for (int i = lo - 1; i >= 0; --i) check(i, lo);
  for (int i = hi + 1; i < n; ++i) check(i, hi);
  out.dropped_before = index[lo];
  out.dropped_after = static_cast<int>(y_in.size()) - 1 - index[hi];
  return out;
}

Profile RotateProfile(const Profile& profile, double angle_rad, bool rail) {
  if (!(std::abs(angle_rad) < 0.5)) {
    throw std::invalid_argument(
        fmt::format("RotateProfile: |angle| must be below 0.5 rad, got {}", angle_rad));
  }
  if (angle_rad == 0.0) return profile;
  const double c = std::cos(angle_rad), s = std::sin(angle_rad);
  std::vector<double> y(profile.y().size()), z(profile.y().size());
  for (std::size_t i = 0; i < y.size(); ++i) {
    y[i] = c * profile.y()[i] - s * profile.z()[i];
    z[i] = s * profile.y()[i] + c * profile.z()[i];
  }
  VisiblePart part = VisibleProfilePart(y, z, rail);
  return Profile(std::move(part.y_m), std::move(part.z_m), profile.interpolation(),
                 profile.name());
}

}  // namespace railfreq::contact
