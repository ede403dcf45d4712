#include "railfreq/track/speed_profile.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

namespace railfreq::track {
namespace {

// The time to run from s = a to s = b on a piece where V is linear, V(a) = va, V(b) = vb.
double PieceTime(double a, double b, double va, double vb) {
  if (va == vb) return (b - a) / va;
  const double k = (vb - va) / (b - a);
  return std::log(vb / va) / k;
}

}  // namespace

SpeedProfile::SpeedProfile(std::vector<double> s_m, std::vector<double> v_mps)
    : s_(std::move(s_m)), v_(std::move(v_mps)) {
  if (s_.empty()) throw std::invalid_argument("speed profile: no point");
  if (s_.size() != v_.size()) throw std::invalid_argument("speed profile: as many positions as speeds are needed");
  for (std::size_t i = 0; i < s_.size(); ++i) {
    if (!std::isfinite(s_[i])) throw std::invalid_argument(fmt::format("speed profile point {}: s must be finite", i + 1));
    if (!(v_[i] > 0.0) || !std::isfinite(v_[i])) {
      throw std::invalid_argument(fmt::format("speed profile point {}: V must be finite and > 0, got {}", i + 1, v_[i]));
    }
    if (i > 0 && !(s_[i] > s_[i - 1])) {
      throw std::invalid_argument(fmt::format("speed profile point {}: s = {} m does not increase", i + 1, s_[i]));
    }
  }
  // t_i = t(s_i) with t(0) = 0: from 0 to s_0 at the speed V(s) of the pieces between.
  const double v0 = SpeedAt(0.0);
  const int p0 = PieceOfS(0.0);
  t_.assign(s_.size(), 0.0);
  // Points ahead of the start, then behind it (each from its neighbour towards s = 0).
  for (int i = std::max(p0 + 1, 0); i < static_cast<int>(s_.size()); ++i) {
    const double a = i == p0 + 1 ? 0.0 : s_[i - 1];
    const double va = i == p0 + 1 ? v0 : v_[i - 1];
    const double ta = i == p0 + 1 ? 0.0 : t_[i - 1];
    t_[i] = ta + PieceTime(a, s_[i], va, v_[i]);
  }
  for (int i = std::min(p0, static_cast<int>(s_.size()) - 1); i >= 0; --i) {
    const double b = i == p0 ? 0.0 : s_[i + 1];
    const double vb = i == p0 ? v0 : v_[i + 1];
    const double tb = i == p0 ? 0.0 : t_[i + 1];
    t_[i] = tb - PieceTime(s_[i], b, v_[i], vb);
  }
}

int SpeedProfile::PieceOfS(double s) const {
  if (s < s_.front()) return -1;
  return static_cast<int>(std::upper_bound(s_.begin(), s_.end(), s) - s_.begin()) - 1;
}

int SpeedProfile::PieceOfT(double t) const {
  if (t < t_.front()) return -1;
  return static_cast<int>(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin()) - 1;
}

double SpeedProfile::Slope(int piece) const {
  if (piece < 0 || piece + 1 >= static_cast<int>(s_.size())) return 0.0;
  return (v_[piece + 1] - v_[piece]) / (s_[piece + 1] - s_[piece]);
}

double SpeedProfile::SpeedAt(double s) const {
  const int i = PieceOfS(s);
  if (i < 0) return v_.front();
  return v_[i] + Slope(i) * (s - s_[i]);
}

double SpeedProfile::TimeAt(double s) const {
  const int i = PieceOfS(s);
  if (i < 0) return t_.front() - (s_.front() - s) / v_.front();
  return t_[i] + PieceTime(s_[i], s, v_[i], SpeedAt(s));
}

double SpeedProfile::Path(double t) const {
  const int i = PieceOfT(t);
  if (i < 0) return s_.front() - v_.front() * (t_.front() - t);
  const double k = Slope(i), dt = t - t_[i];
  if (k == 0.0) return s_[i] + v_[i] * dt;
  return s_[i] + v_[i] / k * std::expm1(k * dt);
}

double SpeedProfile::Speed(double t) const {
  const int i = PieceOfT(t);
  if (i < 0) return v_.front();
  return v_[i] * std::exp(Slope(i) * (t - t_[i]));
}

double SpeedProfile::Acceleration(double t) const {
  const int i = PieceOfT(t);
  return i < 0 ? 0.0 : Slope(i) * Speed(t);
}

double SpeedProfile::min_speed_mps() const { return *std::min_element(v_.begin(), v_.end()); }
double SpeedProfile::max_speed_mps() const { return *std::max_element(v_.begin(), v_.end()); }

}  // namespace railfreq::track
