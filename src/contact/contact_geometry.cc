#include "railfreq/contact/contact_geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <exception>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

#include "railfreq/core/parallel_for.h"

#include "contact/internal/scalar_solvers.h"

namespace railfreq::contact {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
/// Sampled local minima within this of the smallest are all refined, m. The sampling
/// error of a minimum is ≤ (h/2)²·g''/2 ≈ 3e-8 m for h = 0.05 mm and g'' = 100 1/m
/// (a 10 mm relative radius), so no candidate for the global minimum is lost.
constexpr double kCandidateMargin = 1e-7;
/// Largest roll angle searched, rad.
constexpr double kMaxRoll = 0.1;

double SideSign(Side side) { return side == Side::kLeft ? 1.0 : -1.0; }

std::string ProfileName(const Profile& p, const char* role) {
  return p.name().empty() ? std::string(role) : fmt::format("{} ({})", role, p.name());
}

/// Samples of the vertical gap (with z = 0) along one wheel profile.
struct GapSamples {
  std::vector<double> s, g;   ///< g = +inf where the rail does not extend below s
};

struct SideMinimum {
  double m = kInf;      ///< min_s g(s) with z = 0
  double s = 0.0;       ///< where
  GapSamples samples;
};

}  // namespace

const char* ToString(Side side) { return side == Side::kLeft ? "left" : "right"; }

bool WheelsetTrackSetup::IsValid(std::string* why) const {
  auto fail = [&](std::string m) {
    if (why) *why = std::move(m);
    return false;
  };
  if (wheel_left.empty() || wheel_right.empty()) return fail("a wheel profile is missing");
  if (rail_left.empty() || rail_right.empty()) return fail("a rail profile is missing");
  if (!(std::abs(rail_inclination_rad) < 0.2)) {
    return fail(fmt::format("rail inclination must be below 0.2 rad in magnitude, got {} rad",
                            rail_inclination_rad));
  }
  if (!(track_gauge_m > 1.0 && track_gauge_m < 2.0)) {
    return fail(fmt::format("track gauge must be in (1, 2) m, got {} m", track_gauge_m));
  }
  if (gauge_reference_z_m && !std::isfinite(*gauge_reference_z_m)) {
    return fail("gauge reference height is not finite");
  }
  if (!(gauge_measuring_depth_m > 0.0 && gauge_measuring_depth_m <= 0.05)) {
    return fail(fmt::format("gauge measuring depth must be in (0, 0.05] m, got {} m",
                            gauge_measuring_depth_m));
  }
  if (!(back_to_back_m > 0.5 * track_gauge_m && back_to_back_m < track_gauge_m)) {
    return fail(fmt::format("back-to-back distance must be in (G/2, G) = ({}, {}) m, got {} m",
                            0.5 * track_gauge_m, track_gauge_m, back_to_back_m));
  }
  for (const auto& [fb, name] : {std::pair{flange_back_left_y_m, "left"},
                                 std::pair{flange_back_right_y_m, "right"}}) {
    if (fb && !(std::abs(*fb) < 0.3)) {
      return fail(fmt::format("{} flange back position must be within ±0.3 m of the profile "
                              "origin, got {} m",
                              name, *fb));
    }
  }
  for (const auto& [r, name] : {std::pair{nominal_radius_left_m, "left"},
                                std::pair{nominal_radius_right_m, "right"}}) {
    if (!(r > 0.1 && r < 1.0)) {
      return fail(fmt::format("{} nominal rolling radius must be in (0.1, 1) m, got {} m", name,
                              r));
    }
  }
  return true;
}

bool ContactSearchOptions::IsValid(std::string* why) const {
  auto fail = [&](std::string m) {
    if (why) *why = std::move(m);
    return false;
  };
  if (!(sample_step_m > 0.0 && sample_step_m <= 1e-3)) {
    return fail(fmt::format("sample step must be in (0, 1e-3] m, got {}", sample_step_m));
  }
  if (!(two_point_gap_tolerance_m >= 0.0) || !std::isfinite(two_point_gap_tolerance_m)) {
    return fail(fmt::format("two-point gap tolerance must be ≥ 0, got {}",
                            two_point_gap_tolerance_m));
  }
  if (!(roll_tolerance_m > 0.0) || !std::isfinite(roll_tolerance_m)) {
    return fail(fmt::format("roll tolerance must be > 0, got {}", roll_tolerance_m));
  }
  if (max_roll_iterations < 1) {
    return fail(fmt::format("max roll iterations must be ≥ 1, got {}", max_roll_iterations));
  }
  return true;
}

ContactGeometry::ContactGeometry(WheelsetTrackSetup setup) : setup_(std::move(setup)) {
  std::string why;
  if (!setup_.IsValid(&why)) throw std::invalid_argument("wheelset/track: " + why);
  const Profile* rails[2] = {&setup_.rail_left, &setup_.rail_right};
  const Profile* wheels[2] = {&setup_.wheel_left, &setup_.wheel_right};
  const std::optional<double> fbs[2] = {setup_.flange_back_left_y_m,
                                        setup_.flange_back_right_y_m};
  for (int i = 0; i < 2; ++i) {
    const char* side = i == 0 ? "left" : "right";
    rail_[i] = RotateProfile(*rails[i], setup_.rail_inclination_rad, /*rail=*/true);
    const Profile& p = rail_[i];
    // Top: the highest knot (neither interpolation overshoots its knots).
    const auto top = std::max_element(p.z().begin(), p.z().end());
    const std::size_t k_top = static_cast<std::size_t>(top - p.z().begin());
    rail_top_z_[i] = *top;
    const double reference = setup_.gauge_reference_z_m ? *setup_.gauge_reference_z_m : *top;
    if (reference > *top) {
      throw std::invalid_argument(fmt::format(
          "{} rail {}: the gauge reference height {} mm lies above the rail top ({} mm)", side,
          ProfileName(*rails[i], "profile"), reference * 1e3, *top * 1e3));
    }
    const double target = reference - setup_.gauge_measuring_depth_m;
    std::optional<double> q_gauge;
    for (std::size_t k = k_top; k > 0; --k) {
      if (p.z()[k - 1] <= target && p.z()[k] > target) {
        double lo = p.y()[k - 1], hi = p.y()[k];
        for (int it = 0; it < 200 && hi - lo > 1e-13; ++it) {
          const double mid = 0.5 * (lo + hi);
          (p.Height(mid) <= target ? lo : hi) = mid;
        }
        q_gauge = 0.5 * (lo + hi);
        break;
      }
    }
    if (!q_gauge) {
      throw std::invalid_argument(fmt::format(
          "{} rail {}: the profile does not reach z = {} mm ({} mm below {}) on the gauge side "
          "of its top (z = {} mm at y = {} mm), so the track gauge cannot be located on it",
          side, ProfileName(*rails[i], "profile"), target * 1e3,
          setup_.gauge_measuring_depth_m * 1e3,
          setup_.gauge_reference_z_m ? "the gauge reference height" : "the top", *top * 1e3,
          p.y()[k_top] * 1e3));
    }
    gauge_point_y_[i] = *q_gauge;
    rail_offset_[i] = 0.5 * setup_.track_gauge_m - *q_gauge;
    const double fb = fbs[i] ? *fbs[i] : wheels[i]->y_min();
    if (fb >= wheels[i]->y_max()) {
      throw std::invalid_argument(
          fmt::format("{} wheel {}: the flange back y = {} mm is not inside the profile", side,
                      ProfileName(*wheels[i], "profile"), fb * 1e3));
    }
    wheel_offset_[i] = 0.5 * setup_.back_to_back_m - fb;
  }
}

std::optional<ContactGeometry::WheelOverRail> ContactGeometry::Locate(Side side,
                                                                      double wheel_y_m,
                                                                      double y_m, double z_m,
                                                                      double roll_rad) const {
  std::size_t segments[2] = {0, 0};
  return Locate(side, wheel_y_m, y_m, z_m, std::cos(roll_rad), std::sin(roll_rad), segments);
}

std::optional<ContactGeometry::WheelOverRail> ContactGeometry::Locate(
    Side side, double wheel_y_m, double y_m, double z_m, double cos_roll, double sin_roll,
    std::size_t segments[2]) const {
  const Profile& w = wheel(side);
  if (!w.Contains(wheel_y_m)) return std::nullopt;
  const int i = Index(side);
  const double sg = SideSign(side);
  const double yw = sg * (wheel_offset_[i] + wheel_y_m);
  const double zw = -nominal_radius_m(side) + w.Evaluate(wheel_y_m, &segments[0]).z_m;
  const double c = cos_roll, s = sin_roll;
  WheelOverRail out;
  out.track_y_m = y_m + c * yw - s * zw;
  out.wheel_z_m = z_m + s * yw + c * zw;
  out.rail_y_m = sg * out.track_y_m - rail_offset_[i];
  if (!rail_[i].Contains(out.rail_y_m)) return std::nullopt;
  out.rail_z_m = rail_[i].Evaluate(out.rail_y_m, &segments[1]).z_m - rail_top_z_[i];
  return out;
}

namespace {

/// The gap function of one side for a fixed pose, with z = 0.
class GapFunction {
 public:
  /// y: lateral displacement of the axle centre.
  GapFunction(const ContactGeometry& g, Side side, double y, double roll)
      : g_(g), side_(side), y_(y), cos_(std::cos(roll)), sin_(std::sin(roll)) {}
  double operator()(double s) const {
    const auto p = g_.Locate(side_, s, y_, 0.0, cos_, sin_, segments_);
    return p ? p->wheel_z_m - p->rail_z_m : kInf;
  }

 private:
  const ContactGeometry& g_;
  Side side_;
  double y_, cos_, sin_;
  mutable std::size_t segments_[2] = {0, 0};  // profile intervals of the last call
};

/// Refines a sampled minimum at index k of (s, g): golden-section/parabolic search over the
/// neighbouring finite samples. Returns {s, g}.
std::pair<double, double> Refine(const GapFunction& f, const GapSamples& smp, std::size_t k,
                                 std::size_t lo_limit, std::size_t hi_limit) {
  std::size_t lo = k, hi = k;
  if (k > lo_limit && std::isfinite(smp.g[k - 1])) lo = k - 1;
  if (k + 1 <= hi_limit && std::isfinite(smp.g[k + 1])) hi = k + 1;
  if (lo == hi) return {smp.s[k], smp.g[k]};
  const auto r = internal::MinimizeScalar(f, smp.s[lo], smp.s[hi], 1e-11);
  if (r.second <= smp.g[k]) return r;
  return {smp.s[k], smp.g[k]};
}

SideMinimum MinimizeSide(const ContactGeometry& geometry, Side side, double y, double roll,
                         double step) {
  const Profile& w = geometry.wheel(side);
  const GapFunction f(geometry, side, y, roll);
  SideMinimum out;
  const double span = w.y_max() - w.y_min();
  const std::size_t n = std::max<std::size_t>(2, static_cast<std::size_t>(std::ceil(span / step)));
  out.samples.s.resize(n + 1);
  out.samples.g.resize(n + 1);
  double g_min = kInf;
  for (std::size_t k = 0; k <= n; ++k) {
    const double s = k == n ? w.y_max() : w.y_min() + span * static_cast<double>(k) / n;
    out.samples.s[k] = s;
    out.samples.g[k] = f(s);
    g_min = std::min(g_min, out.samples.g[k]);
  }
  if (!std::isfinite(g_min)) return out;  // no overlap
  const auto& g = out.samples.g;
  for (std::size_t k = 0; k <= n; ++k) {
    if (!(g[k] <= g_min + kCandidateMargin)) continue;
    const bool left_ok = k == 0 || g[k] <= g[k - 1];
    const bool right_ok = k == n || g[k] <= g[k + 1];
    if (!left_ok || !right_ok) continue;
    const auto [s, v] = Refine(f, out.samples, k, 0, n);
    if (v < out.m) {
      out.m = v;
      out.s = s;
    }
  }
  return out;
}

ContactPoint MakePoint(const ContactGeometry& geometry, Side side, double s, double y,
                       double z, double roll, double gap) {
  const auto p = geometry.Locate(side, s, y, z, roll);
  ContactPoint c;
  c.wheel_y_m = s;
  c.rail_y_m = p->rail_y_m;
  c.track_y_m = p->track_y_m;
  c.track_z_m = p->rail_z_m;
  c.rolling_radius_m = geometry.nominal_radius_m(side) - geometry.wheel(side).Height(s);
  const Profile& rail = geometry.canted_rail(side);
  c.contact_angle_rad = std::atan(rail.Slope(p->rail_y_m));
  c.wheel_curvature_per_m = geometry.wheel(side).Curvature(s);
  c.rail_curvature_per_m = rail.Curvature(p->rail_y_m);
  c.gap_m = gap;
  return c;
}

/// The secondary contact: the best refined minimum of the sampled gap (relative to the
/// contact, i.e. g − m) over the connected runs with gap ≤ tol that do not contain s_contact.
std::optional<std::pair<double, double>> SecondaryMinimum(const ContactGeometry& geometry,
                                                          Side side, double y, double roll,
                                                          const SideMinimum& side_min,
                                                          double tol) {
  const auto& smp = side_min.samples;
  const GapFunction f(geometry, side, y, roll);
  const std::size_t n = smp.s.size();
  std::optional<std::pair<double, double>> best;
  std::size_t k = 0;
  while (k < n) {
    if (!(smp.g[k] - side_min.m <= tol)) {
      ++k;
      continue;
    }
    std::size_t e = k;
    while (e + 1 < n && smp.g[e + 1] - side_min.m <= tol) ++e;
    // Run [k, e]; it holds the contact if s_contact lies within its sample bracket.
    const double s_lo = k > 0 ? smp.s[k - 1] : smp.s[k];
    const double s_hi = e + 1 < n ? smp.s[e + 1] : smp.s[e];
    const bool holds_contact = side_min.s >= s_lo && side_min.s <= s_hi;
    if (!holds_contact) {
      std::size_t km = k;
      for (std::size_t j = k; j <= e; ++j) {
        if (smp.g[j] < smp.g[km]) km = j;
      }
      const std::size_t lo_limit = k > 0 ? k - 1 : 0;
      const std::size_t hi_limit = std::min(e + 1, n - 1);
      auto [s, v] = Refine(f, smp, km, lo_limit, hi_limit);
      const double gap = std::max(0.0, v - side_min.m);
      if (!best || gap < best->second) best = std::pair{s, gap};
    }
    k = e + 1;
  }
  return best;
}

}  // namespace

double WheelSampleCount(const WheelsetTrackSetup& setup, double sample_step_m) {
  const double span = std::max(setup.wheel_left.y_max() - setup.wheel_left.y_min(),
                               setup.wheel_right.y_max() - setup.wheel_right.y_min());
  return std::max(2.0, std::ceil(span / sample_step_m)) + 1.0;
}

namespace {

// The options of Solve and RegionContacts: valid, and a wheel sampling within kMaxWheelSamples
// (checked before anything is allocated). @throws std::invalid_argument prefixed by `who`.
void CheckSearchOptions(const WheelsetTrackSetup& setup, const ContactSearchOptions& options, const char* who) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument(std::string(who) + ": " + why);
  if (const double samples = WheelSampleCount(setup, options.sample_step_m); !(samples <= kMaxWheelSamples)) {
    throw std::invalid_argument(fmt::format(
        "{}: sampling the wheel profile every {:g} mm needs {:.3g} samples per wheel, more than the limit {:g}",
        who, options.sample_step_m * 1e3, samples, kMaxWheelSamples));
  }
}

}  // namespace

ContactState ContactGeometry::Solve(double y_m, const ContactSearchOptions& options) const {
  CheckSearchOptions(setup_, options, "contact search");
  if (!std::isfinite(y_m)) throw std::invalid_argument("contact search: y is not finite");
  ContactState state;
  state.y_m = y_m;
  auto fail = [&](core::SolveStatus status, std::string message) {
    state.status = status;
    state.message = fmt::format("y = {} mm: {}", y_m * 1e3, message);
    return state;
  };
  const double step = options.sample_step_m;
  // Lateral position of the axle centre for roll φ (see LateralReference).
  const double r_ref = 0.5 * (setup_.nominal_radius_left_m + setup_.nominal_radius_right_m);
  auto axle_y = [&](double phi) {
    return options.lateral_reference == LateralReference::kRailLevel ? y_m - r_ref * std::sin(phi)
                                                                      : y_m;
  };
  SideMinimum left, right;
  double roll = 0.0;
  state.axle_y_m = y_m;
  if (options.roll == RollTreatment::kSolve) {
    int evaluations = 0;
    auto h = [&](double phi) {
      ++evaluations;
      left = MinimizeSide(*this, Side::kLeft, axle_y(phi), phi, step);
      right = MinimizeSide(*this, Side::kRight, axle_y(phi), phi, step);
      return left.m - right.m;
    };
    double h0 = h(0.0);
    if (!std::isfinite(h0)) {
      return fail(core::SolveStatus::kNoConvergence,
                  fmt::format("the {} wheel does not lie over its rail profile",
                              std::isfinite(left.m) ? "right" : "left"));
    }
    if (std::abs(h0) > options.roll_tolerance_m) {
      // Bracket: m_L − m_R grows by about (a_wL + a_wR) per radian.
      const double slope = wheel_offset_[0] + wheel_offset_[1];
      double a = 0.0, fa = h0;
      double b = -h0 / slope, fb = h(b);
      int expand = 0;
      while (std::isfinite(fb) && fa * fb > 0.0 && expand < 30) {
        a = b;
        fa = fb;
        b = std::clamp(2.0 * b, -kMaxRoll, kMaxRoll);
        fb = h(b);
        ++expand;
        if (std::abs(a) >= kMaxRoll) break;
      }
      if (!std::isfinite(fb) || fa * fb > 0.0) {
        return fail(core::SolveStatus::kNoConvergence,
                    fmt::format("no roll angle within ±{} rad lets both wheels touch", kMaxRoll));
      }
      const auto root = internal::FindRoot(h, a, fa, b, fb, options.roll_tolerance_m, 1e-15,
                                           options.max_roll_iterations);
      if (!root.converged) {
        return fail(core::SolveStatus::kNoConvergence,
                    fmt::format("roll iteration did not converge in {} steps (|m_L − m_R| = {} m)",
                                options.max_roll_iterations, std::abs(root.f)));
      }
      roll = root.x;
      h(roll);  // leave left/right at the solution
    }
    state.roll_iterations = evaluations;
    state.roll_rad = roll;
    state.axle_y_m = axle_y(roll);
    state.z_m = -0.5 * (left.m + right.m);
    const SideMinimum* mins[2] = {&left, &right};
    for (int i = 0; i < 2; ++i) {
      const Side side = i == 0 ? Side::kLeft : Side::kRight;
      // m_L and m_R agree to the roll tolerance; the contact gap is ±that, reported as 0.
      state.wheel[i].primary =
          MakePoint(*this, side, mins[i]->s, state.axle_y_m, state.z_m, roll, 0.0);
      if (const auto sec = SecondaryMinimum(*this, side, state.axle_y_m, roll, *mins[i],
                                            options.two_point_gap_tolerance_m)) {
        state.wheel[i].secondary =
            MakePoint(*this, side, sec->first, state.axle_y_m, state.z_m, roll, sec->second);
      }
    }
    return state;
  }
  // Roll ignored: each wheel lowered onto its rail separately.
  left = MinimizeSide(*this, Side::kLeft, y_m, 0.0, step);
  right = MinimizeSide(*this, Side::kRight, y_m, 0.0, step);
  if (!std::isfinite(left.m) || !std::isfinite(right.m)) {
    return fail(core::SolveStatus::kNoConvergence,
                fmt::format("the {} wheel does not lie over its rail profile",
                            std::isfinite(left.m) ? "right" : "left"));
  }
  state.z_m = -0.5 * (left.m + right.m);
  const SideMinimum* mins[2] = {&left, &right};
  for (int i = 0; i < 2; ++i) {
    const Side side = i == 0 ? Side::kLeft : Side::kRight;
    state.wheel[i].primary = MakePoint(*this, side, mins[i]->s, y_m, -mins[i]->m, 0.0, 0.0);
    if (const auto sec = SecondaryMinimum(*this, side, y_m, 0.0, *mins[i],
                                          options.two_point_gap_tolerance_m)) {
      state.wheel[i].secondary =
          MakePoint(*this, side, sec->first, y_m, -mins[i]->m, 0.0, sec->second);
    }
  }
  return state;
}

ContactGeometry::ContactPatches ContactGeometry::RegionContacts(Side side, const ContactState& state,
                                                                const std::vector<double>& splits,
                                                                double ridge_scale_m,
                                                                const ContactSearchOptions& options) const {
  CheckSearchOptions(setup_, options, "contact regions");
  const SideMinimum sampled =
      MinimizeSide(*this, side, state.axle_y_m, state.roll_rad, options.sample_step_m);
  const GapSamples& smp = sampled.samples;
  const GapFunction f(*this, side, state.axle_y_m, state.roll_rad);
  // The gap relative to this side's smallest; −m is the side's axle height (state.z_m with
  // the roll solved).
  const double z = -sampled.m;
  const std::size_t parts = splits.size() + 1;
  ContactPatches out;
  out.patch.resize(parts);
  out.depth_m.assign(parts, 0.0);
  const std::size_t n = smp.s.size();
  std::vector<std::size_t> where(parts, n);
  // Depth of the sampled local minimum k: below the lower of the highest gaps met walking each
  // way until the gap falls below g_k again (a wall to the profile's end counts as infinite).
  auto depth = [&](std::size_t k) {
    double walls[2] = {kInf, kInf};
    for (int dir = 0; dir < 2; ++dir) {
      double top = smp.g[k];
      for (std::size_t j = k;;) {
        if (dir == 0 ? j == 0 : j + 1 >= n) break;
        j = dir == 0 ? j - 1 : j + 1;
        if (!std::isfinite(smp.g[j])) break;
        if (smp.g[j] < smp.g[k]) {
          walls[dir] = top;
          break;
        }
        top = std::max(top, smp.g[j]);
      }
    }
    return std::min(walls[0], walls[1]) - smp.g[k];
  };
  for (std::size_t region = 0; region < parts; ++region) {
    const double lo = region < splits.size() ? splits[region] : -kInf;
    const double hi = region > 0 ? splits[region - 1] : kInf;
    auto inside = [&](std::size_t k) { return k < n && smp.s[k] >= lo && smp.s[k] < hi; };
    // The interior local minima (both neighbours in the part, finite, not lower) within 1 mm
    // of the contact; of those the one with the smallest gap + (ridge_scale − depth)_+ (a
    // shallow valley ranks as a farther one).
    std::size_t best = n;
    double best_rank = kInf, best_depth = 0.0;
    for (std::size_t k = 1; k + 1 < n; ++k) {
      if (!inside(k) || !inside(k - 1) || !inside(k + 1) || !std::isfinite(smp.g[k])) continue;
      if (!std::isfinite(smp.g[k - 1]) || !std::isfinite(smp.g[k + 1])) continue;
      if (!(smp.g[k] <= smp.g[k - 1] && smp.g[k] <= smp.g[k + 1])) continue;
      if (smp.g[k] - sampled.m > 1e-3) continue;
      const double d = depth(k);
      const double rank = smp.g[k] + std::max(0.0, ridge_scale_m - d);
      if (rank < best_rank) {
        best = k;
        best_rank = rank;
        best_depth = d;
      }
    }
    if (best == n) continue;
    const auto [s_min, g_min] = Refine(f, smp, best, best - 1, best + 1);
    out.patch[region] = MakePoint(*this, side, s_min, state.axle_y_m, z, state.roll_rad,
                                  std::max(0.0, g_min + z));
    out.depth_m[region] = best_depth;
    where[region] = best;
  }
  // Each valley no deeper than the ridge between it and any other, so two valleys have the
  // same depth where both gaps are 0 (the contact changes valley there).
  for (std::size_t a = 0; a < parts; ++a) {
    for (std::size_t b = a + 1; b < parts; ++b) {
      if (where[a] == n || where[b] == n) continue;
      double ridge = -kInf;
      for (std::size_t k = std::min(where[a], where[b]); k <= std::max(where[a], where[b]); ++k) {
        if (std::isfinite(smp.g[k])) ridge = std::max(ridge, smp.g[k]);
      }
      for (std::size_t r : {a, b}) {
        out.depth_m[r] = std::max(0.0, std::min(out.depth_m[r], ridge - smp.g[where[r]]));
      }
    }
  }
  return out;
}

std::vector<double> ContactTable::Y() const {
  std::vector<double> v;
  for (const auto& s : states) v.push_back(s.y_m);
  return v;
}
std::vector<double> ContactTable::DeltaR() const {
  std::vector<double> v;
  for (const auto& s : states) v.push_back(s.DeltaR());
  return v;
}
std::vector<double> ContactTable::Roll() const {
  std::vector<double> v;
  for (const auto& s : states) v.push_back(s.roll_rad);
  return v;
}
std::vector<double> ContactTable::ContactAngle(Side side) const {
  std::vector<double> v;
  for (const auto& s : states) v.push_back(s.wheel[static_cast<int>(side)].primary.contact_angle_rad);
  return v;
}
std::vector<double> ContactTable::RollingRadius(Side side) const {
  std::vector<double> v;
  for (const auto& s : states) v.push_back(s.wheel[static_cast<int>(side)].primary.rolling_radius_m);
  return v;
}
std::vector<double> ContactTable::WheelContactY(Side side) const {
  std::vector<double> v;
  for (const auto& s : states) v.push_back(s.wheel[static_cast<int>(side)].primary.wheel_y_m);
  return v;
}
std::vector<double> ContactTable::RailContactY(Side side) const {
  std::vector<double> v;
  for (const auto& s : states) v.push_back(s.wheel[static_cast<int>(side)].primary.rail_y_m);
  return v;
}

std::vector<double> SymmetricGrid(double y_max_m, double step_m) {
  if (!(step_m > 0.0) || !std::isfinite(step_m) || !std::isfinite(y_max_m) ||
      !(y_max_m >= step_m)) {
    throw std::invalid_argument(fmt::format(
        "lateral grid: need 0 < step ≤ y_max, got step {} mm, y_max {} mm", step_m * 1e3,
        y_max_m * 1e3));
  }
  const double ratio = y_max_m / step_m;
  const double n = std::round(ratio);
  if (std::abs(ratio - n) > 1e-6 * std::max(1.0, n) || n > 100000) {
    throw std::invalid_argument(fmt::format(
        "lateral grid: y_max ({} mm) must be a whole multiple of the step ({} mm), at most "
        "100000 steps",
        y_max_m * 1e3, step_m * 1e3));
  }
  const int N = static_cast<int>(n);
  std::vector<double> y;
  for (int i = -N; i <= N; ++i) y.push_back(i * step_m);
  return y;
}

ContactTable ComputeContactTable(const ContactGeometry& geometry, const std::vector<double>& y_m,
                                 const ContactSearchOptions& options, int threads) {
  for (std::size_t i = 0; i < y_m.size(); ++i) {
    if (!std::isfinite(y_m[i]) || (i > 0 && !(y_m[i] > y_m[i - 1]))) {
      throw std::invalid_argument("contact table: y must be finite and strictly ascending");
    }
  }
  const std::size_t n = y_m.size();
  std::vector<ContactState> states(n);
  std::vector<std::exception_ptr> errors(n);
  // A failure stops only the claiming of new indices (core/parallel_for.h), so every y
  // below the first failure is solved, as in a sequential run.
  core::ParallelForUntil(n, threads, [&](std::size_t i) {
    try {
      states[i] = geometry.Solve(y_m[i], options);
      return states[i].status == core::SolveStatus::kSuccess;
    } catch (...) {
      errors[i] = std::current_exception();
      return false;
    }
  });
  ContactTable table;
  for (std::size_t i = 0; i < n; ++i) {
    if (errors[i]) std::rethrow_exception(errors[i]);
    if (states[i].status != core::SolveStatus::kSuccess) {
      table.status = states[i].status;
      table.message = states[i].message;
      return table;
    }
    table.states.push_back(std::move(states[i]));
  }
  return table;
}

}  // namespace railfreq::contact
