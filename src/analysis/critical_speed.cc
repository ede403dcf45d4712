#include "railfreq/analysis/critical_speed.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <utility>

#include "railfreq/analysis/mode_tracking.h"
#include "railfreq/core/solve_status.h"

namespace railfreq::analysis {
namespace {

/// Bisection steps beyond ⌈log2(bracket / tolerance)⌉: round-off in the halving.
constexpr int kBisectionMargin = 4;

bool IsOscillatory(const Mode& mode, double min_frequency_hz, double max_frequency_hz) {
  return mode.damped_frequency_hz > min_frequency_hz && mode.damped_frequency_hz <= max_frequency_hz;
}

// Modes at one speed, or the failure message.
struct Evaluation {
  bool ok = false;
  std::string message;
  std::vector<Mode> all;
  std::vector<int> oscillatory;  // indices into all
};

Evaluation Evaluate(const LinearSystemBuilder& builder, double speed_mps,
                    const CriticalSpeedOptions& o) {
  Evaluation e;
  const ModesResult r = ComputeModes(builder(speed_mps));
  if (!r.ok()) {
    std::ostringstream os;
    os << "ComputeModes failed at V = " << speed_mps << " m/s: " << ToString(r.status)
       << (r.message.empty() ? "" : ": ") << r.message;
    e.message = os.str();
    return e;
  }
  e.ok = true;
  e.all = r.modes;
  for (int i = 0; i < static_cast<int>(e.all.size()); ++i) {
    if (IsOscillatory(e.all[i], o.min_frequency_hz, o.max_frequency_hz)) e.oscillatory.push_back(i);
  }
  return e;
}

std::vector<Mode> Select(const Evaluation& e) {
  std::vector<Mode> out;
  out.reserve(e.oscillatory.size());
  for (int i : e.oscillatory) out.push_back(e.all[i]);
  return out;
}

std::vector<double> ScanSpeeds(const CriticalSpeedOptions& o) {
  std::vector<double> speeds;
  const double span = o.v_max_mps - o.v_min_mps;
  const int n = static_cast<int>(std::ceil(span / o.v_step_mps - 1e-9));
  for (int k = 0; k < n; ++k) speeds.push_back(o.v_min_mps + k * o.v_step_mps);
  speeds.push_back(o.v_max_mps);
  return speeds;
}

// Bisection of ζ(V) − ζ* of one tracked mode on [lo, hi]; `lo_mode` is the mode at lo.
// Returns false (with *message) on numerical failure or a lost mode.
bool Refine(const LinearSystemBuilder& builder, const CriticalSpeedOptions& o, double lo,
            double hi, Mode lo_mode, ThresholdCrossing* crossing, std::string* message) {
  const bool lo_above = lo_mode.damping_ratio - o.damping_threshold > 0.0;
  auto tracked_at = [&](double v, const Mode& reference, Mode* out) {
    const Evaluation e = Evaluate(builder, v, o);
    if (!e.ok) {
      *message = e.message;
      return false;
    }
    const std::vector<Mode> osc = Select(e);
    const int j = MatchModes({reference}, osc)[0];
    if (j < 0) {
      std::ostringstream os;
      os << "tracked mode (track " << crossing->track_id << ") lost at V = " << v
         << " m/s: no oscillatory mode";
      *message = os.str();
      return false;
    }
    *out = osc[j];
    return true;
  };
  const int max_steps =
      static_cast<int>(std::ceil(std::log2(std::max(1.0, (hi - lo) / o.tolerance_mps)))) +
      kBisectionMargin;
  int steps = 0;
  while (hi - lo > o.tolerance_mps) {
    const double mid = 0.5 * (lo + hi);
    if (++steps > max_steps || !(mid > lo && mid < hi)) {
      std::ostringstream os;
      os << "critical-speed bisection (track " << crossing->track_id << ") did not converge to "
         << o.tolerance_mps << " m/s in " << max_steps << " steps: bracket [" << lo << ", " << hi
         << "] m/s";
      *message = os.str();
      return false;
    }
    Mode m;
    if (!tracked_at(mid, lo_mode, &m)) return false;
    if ((m.damping_ratio - o.damping_threshold > 0.0) == lo_above) {
      lo = mid;
      lo_mode = m;
    } else {
      hi = mid;
    }
  }
  crossing->speed_mps = 0.5 * (lo + hi);
  return tracked_at(crossing->speed_mps, lo_mode, &crossing->mode);
}

}  // namespace

bool CriticalSpeedOptions::IsValid(std::string* why) const {
  auto fail = [&](const std::string& reason) {
    if (why != nullptr) *why = reason;
    return false;
  };
  if (!std::isfinite(v_min_mps) || !std::isfinite(v_max_mps) || !std::isfinite(v_step_mps) ||
      !std::isfinite(damping_threshold) || !std::isfinite(tolerance_mps)) {
    return fail("options must be finite");
  }
  if (v_min_mps < 0.0) return fail("v_min_mps must be >= 0");
  if (!(min_frequency_hz >= 0.0) || !std::isfinite(min_frequency_hz)) {
    return fail("min_frequency_hz must be >= 0 and finite");
  }
  if (!(max_frequency_hz > min_frequency_hz)) {
    return fail("max_frequency_hz must be greater than min_frequency_hz");
  }
  if (!(v_max_mps > v_min_mps)) return fail("v_max_mps must be > v_min_mps");
  if (!(v_step_mps > 0.0)) return fail("v_step_mps must be > 0");
  const double points = CriticalScanPointCount(*this);
  if (points > kMaxCriticalScanPoints) {
    std::ostringstream os;
    os << "the step " << v_step_mps << " m/s gives " << points << " speeds from " << v_min_mps
       << " to " << v_max_mps << " m/s, above the limit of " << kMaxCriticalScanPoints
       << " speeds: use a coarser step";
    return fail(os.str());
  }
  if (!(damping_threshold > -1.0 && damping_threshold < 1.0)) {
    return fail("damping_threshold must be in (-1, 1)");
  }
  if (!(tolerance_mps > 0.0)) return fail("tolerance_mps must be > 0");
  if (tolerance_mps < kMinRelativeCriticalTolerance * v_max_mps) {
    std::ostringstream os;
    os << "the tolerance " << tolerance_mps << " m/s is below what double precision resolves at "
       << v_max_mps << " m/s: at least " << kMinRelativeCriticalTolerance * v_max_mps << " m/s ("
       << kMinRelativeCriticalTolerance << " x the highest speed)";
    return fail(os.str());
  }
  return true;
}

double CriticalScanPointCount(const CriticalSpeedOptions& o) {
  if (!(o.v_step_mps > 0.0) || !std::isfinite(o.v_step_mps)) {
    return std::numeric_limits<double>::infinity();
  }
  return std::max(0.0, std::ceil((o.v_max_mps - o.v_min_mps) / o.v_step_mps - 1e-9)) + 1.0;
}

double CriticalScanBytes(const CriticalSpeedOptions& o, int num_dofs) {
  const double n = std::max(1, num_dofs);
  return CriticalScanPointCount(o) * 2.0 * n * (16.0 * n + 128.0);
}

const char* ToString(CriticalSpeedStatus status) {
  switch (status) {
    case CriticalSpeedStatus::kFound: return "found";
    case CriticalSpeedStatus::kNotFoundInRange: return "not found in range";
    case CriticalSpeedStatus::kBelowThresholdAtMinimum: return "below threshold at v_min";
    case CriticalSpeedStatus::kNumericalFailure: return "numerical failure";
    case CriticalSpeedStatus::kInvalidOptions: return "invalid options";
  }
  return "unknown";
}

CriticalSpeedResult FindCriticalSpeed(const LinearSystemBuilder& builder,
                                      const CriticalSpeedOptions& options) {
  CriticalSpeedResult result;
  std::string why;
  if (!options.IsValid(&why)) {
    result.status = CriticalSpeedStatus::kInvalidOptions;
    result.message = why;
    return result;
  }
  auto fail = [&](const std::string& message) {
    result.status = CriticalSpeedStatus::kNumericalFailure;
    result.message = message;
    return result;
  };

  // (1)+(2) Scan and track.
  int next_track_id = 0;
  std::vector<Mode> previous_osc;
  std::vector<int> previous_ids;
  for (double v : ScanSpeeds(options)) {
    const Evaluation e = Evaluate(builder, v, options);
    if (!e.ok) return fail(e.message);
    if (result.scan.empty() && !e.all.empty()) {
      // The first speed gives the system's size: the scan's memory is checked before the
      // rest is computed.
      const double bytes = CriticalScanBytes(options, static_cast<int>(e.all.front().shape.size()));
      if (bytes > kMaxCriticalScanBytes) {
        std::ostringstream os;
        os << "the scan of " << CriticalScanPointCount(options) << " speeds would keep about "
           << bytes / 1e9 << " GB of mode shapes (" << e.all.front().shape.size()
           << " DOFs), above the limit of " << kMaxCriticalScanBytes / 1e9
           << " GB: use a coarser step";
        result.status = CriticalSpeedStatus::kInvalidOptions;
        result.message = os.str();
        return result;
      }
    }
    const std::vector<Mode> osc = Select(e);
    std::vector<int> ids(osc.size(), -1);
    const std::vector<int> match = MatchModes(previous_osc, osc);
    for (size_t i = 0; i < match.size(); ++i) {
      if (match[i] >= 0) ids[match[i]] = previous_ids[i];
    }
    for (int& id : ids) {
      if (id < 0) id = next_track_id++;
    }
    ScanPoint point;
    point.speed_mps = v;
    point.modes = e.all;
    point.track_ids.assign(e.all.size(), -1);
    for (size_t k = 0; k < ids.size(); ++k) point.track_ids[e.oscillatory[k]] = ids[k];
    result.scan.push_back(std::move(point));
    previous_osc = osc;
    previous_ids = ids;
  }

  // (3) Bracket each sign change of ζ − ζ* of each track, then bisect.
  const double threshold = options.damping_threshold;
  for (size_t s = 0; s + 1 < result.scan.size(); ++s) {
    const ScanPoint& a = result.scan[s];
    const ScanPoint& b = result.scan[s + 1];
    std::map<int, const Mode*> at_b;
    for (size_t k = 0; k < b.modes.size(); ++k) {
      if (b.track_ids[k] >= 0) at_b[b.track_ids[k]] = &b.modes[k];
    }
    for (size_t k = 0; k < a.modes.size(); ++k) {
      const int id = a.track_ids[k];
      if (id < 0) continue;
      const auto it = at_b.find(id);
      if (it == at_b.end()) continue;
      const bool above_a = a.modes[k].damping_ratio - threshold > 0.0;
      const bool above_b = it->second->damping_ratio - threshold > 0.0;
      if (above_a == above_b) continue;
      ThresholdCrossing crossing;
      crossing.track_id = id;
      crossing.direction =
          above_a ? CrossingDirection::kDestabilising : CrossingDirection::kRestabilising;
      std::string message;
      if (!Refine(builder, options, a.speed_mps, b.speed_mps, a.modes[k], &crossing, &message)) {
        return fail(message);
      }
      result.crossings.push_back(std::move(crossing));
    }
  }
  std::stable_sort(result.crossings.begin(), result.crossings.end(),
                   [](const ThresholdCrossing& x, const ThresholdCrossing& y) {
                     return x.speed_mps < y.speed_mps;
                   });

  // Status: already below ζ* at v_min, else the first destabilising crossing.
  const ScanPoint& first = result.scan.front();
  int least = -1;
  for (size_t k = 0; k < first.modes.size(); ++k) {
    if (first.track_ids[k] < 0) continue;
    if (least < 0 || first.modes[k].damping_ratio < first.modes[least].damping_ratio) {
      least = static_cast<int>(k);
    }
  }
  if (least >= 0 && first.modes[least].damping_ratio <= threshold) {
    result.status = CriticalSpeedStatus::kBelowThresholdAtMinimum;
    result.critical_speed_mps = first.speed_mps;
    result.critical_mode = first.modes[least];
    result.critical_track_id = first.track_ids[least];
    std::ostringstream os;
    os << "damping ratio " << first.modes[least].damping_ratio << " <= threshold " << threshold
       << " already at v_min = " << first.speed_mps << " m/s";
    result.message = os.str();
    return result;
  }
  for (const ThresholdCrossing& c : result.crossings) {
    if (c.direction != CrossingDirection::kDestabilising) continue;
    result.status = CriticalSpeedStatus::kFound;
    result.critical_speed_mps = c.speed_mps;
    result.critical_mode = c.mode;
    result.critical_track_id = c.track_id;
    return result;
  }
  result.status = CriticalSpeedStatus::kNotFoundInRange;
  result.message = "every tracked oscillatory mode keeps its damping ratio above the threshold";
  return result;
}

}  // namespace railfreq::analysis
