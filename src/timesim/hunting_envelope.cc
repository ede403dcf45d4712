#include "railfreq/timesim/hunting_envelope.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Dense>

namespace railfreq::timesim {
namespace {

struct Extremum {
  double t, y;
  bool maximum;
};

// Parabolic refinement of the sample i (an extremum of its neighbours).
Extremum Refine(const std::vector<double>& t, const std::vector<double>& y, size_t i, bool maximum) {
  if (i == 0 || i + 1 >= y.size()) return {t[i], y[i], maximum};
  const double d = y[i - 1] - 2 * y[i] + y[i + 1];
  double p = d != 0.0 ? 0.5 * (y[i - 1] - y[i + 1]) / d : 0.0;
  p = std::clamp(p, -1.0, 1.0);
  const double h = p >= 0 ? t[i + 1] - t[i] : t[i] - t[i - 1];
  return {t[i] + p * h, y[i] - 0.25 * (y[i - 1] - y[i + 1]) * p, maximum};
}

}  // namespace

std::vector<EnvelopeCycle> CycleEnvelope(const std::vector<double>& t, const std::vector<double>& y,
                                         const std::function<double(double)>& speed,
                                         double min_hysteresis) {
  if (t.size() != y.size()) throw std::invalid_argument("CycleEnvelope: t and y differ in size");
  std::vector<Extremum> ext;
  if (y.size() < 3) return {};
  // Alternating extrema with hysteresis h = max(h_min, 0.3 × the largest of the last four
  // swings), so that flange impacts and other modes' ripple do not split a cycle.
  bool up = y[1] >= y[0];   // looking for a maximum
  size_t best = 0;
  std::vector<double> swings;
  auto push = [&](size_t i, bool maximum) {
    ext.push_back(Refine(t, y, i, maximum));
    if (ext.size() >= 2) swings.push_back(std::abs(ext.back().y - ext[ext.size() - 2].y));
  };
  for (size_t i = 1; i < y.size(); ++i) {
    // After a sudden collapse no swing reaches the hysteresis of the large ones: when no
    // extremum has come for three half-cycles of the last ones, forget the recent swings.
    if (ext.size() >= 2 && !swings.empty()) {
      const double half = ext.back().t - ext[ext.size() - 2].t;
      if (t[i] - ext.back().t > 3.0 * half) swings.clear();
    }
    double recent = 0.0;
    for (size_t k = swings.size() > 4 ? swings.size() - 4 : 0; k < swings.size(); ++k) recent = std::max(recent, swings[k]);
    const double h = std::max(min_hysteresis, 0.3 * recent);
    if (up) {
      if (y[i] >= y[best]) best = i;
      else if (y[best] - y[i] > h) {
        push(best, true);
        up = false;
        best = i;
      }
    } else {
      if (y[i] <= y[best]) best = i;
      else if (y[i] - y[best] > h) {
        push(best, false);
        up = true;
        best = i;
      }
    }
  }
  // The first extremum may be the record's start (not a turning point): drop it.
  if (!ext.empty() && ext.front().t <= t.front()) ext.erase(ext.begin());
  std::vector<EnvelopeCycle> cycles;
  for (size_t k = 0; k + 2 < ext.size(); ++k) {
    if (!ext[k].maximum) continue;
    const Extremum &a = ext[k], &m = ext[k + 1], &b = ext[k + 2];
    EnvelopeCycle c;
    c.time_s = 0.5 * (a.t + b.t);
    c.frequency_hz = 1.0 / (b.t - a.t);
    c.amplitude = 0.5 * (0.5 * (a.y + b.y) - m.y);
    c.speed_mps = speed ? speed(c.time_s) : 0.0;
    cycles.push_back(c);
  }
  return cycles;
}

std::optional<double> EnvelopeMinimumTime(const std::vector<EnvelopeCycle>& cycles, double window) {
  if (cycles.size() < 5) return std::nullopt;
  size_t kmin = 0;
  for (size_t k = 1; k < cycles.size(); ++k) {
    if (cycles[k].amplitude < cycles[kmin].amplitude) kmin = k;
  }
  if (kmin < 2 || kmin + 2 >= cycles.size() || !(cycles[kmin].amplitude > 0.0)) return std::nullopt;
  const double lmin = std::log(cycles[kmin].amplitude);
  // The contiguous run of cycles around the minimum within the window.
  size_t lo = kmin, hi = kmin;
  while (lo > 0 && cycles[lo - 1].amplitude > 0 && std::log(cycles[lo - 1].amplitude) <= lmin + window) --lo;
  while (hi + 1 < cycles.size() && cycles[hi + 1].amplitude > 0 &&
         std::log(cycles[hi + 1].amplitude) <= lmin + window) {
    ++hi;
  }
  while (hi - lo + 1 < 5) {   // widen to at least 5 cycles
    if (lo > 0) --lo;
    if (hi - lo + 1 < 5 && hi + 1 < cycles.size()) ++hi;
    if (lo == 0 && hi + 1 == cycles.size()) break;
  }
  const int n = static_cast<int>(hi - lo + 1);
  if (n < 5) return std::nullopt;
  const double t0 = cycles[kmin].time_s;
  Eigen::MatrixXd a(n, 3);
  Eigen::VectorXd b(n);
  for (int i = 0; i < n; ++i) {
    const double dt = cycles[lo + i].time_s - t0;
    a(i, 0) = 1.0;
    a(i, 1) = dt;
    a(i, 2) = dt * dt;
    b[i] = std::log(cycles[lo + i].amplitude);
  }
  const Eigen::Vector3d c = a.colPivHouseholderQr().solve(b);
  if (!(c[2] > 0.0)) return std::nullopt;
  const double tv = t0 - c[1] / (2 * c[2]);
  if (tv < cycles[lo].time_s || tv > cycles[hi].time_s) return std::nullopt;
  return tv;
}

std::optional<size_t> LastCycleAbove(const std::vector<EnvelopeCycle>& cycles, double reference,
                                     double fraction, size_t from) {
  const double level = fraction * reference;
  std::optional<size_t> last;
  for (size_t k = from; k < cycles.size(); ++k) {
    if (cycles[k].amplitude >= level) last = k;
  }
  if (!last || *last + 1 >= cycles.size()) return std::nullopt;   // never fell below
  return last;
}

}  // namespace railfreq::timesim
