#include "railfreq/contact/contact_table.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <utility>
#include <stdexcept>

#include <fmt/format.h>

#include "railfreq/contact/hertz.h"

namespace railfreq::contact {

bool ContactTableOptions::IsValid(std::string* why) const {
  auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (!(half_range_m > 0.0 && half_range_m <= 0.05)) return fail("half range must be in (0, 50 mm]");
  if (!(step_m > 0.0 && step_m <= 1e-3)) return fail("table step must be in (0, 1 mm]");
  const double n = half_range_m / step_m;
  if (std::abs(n - std::round(n)) > 1e-6) return fail("half range must be a multiple of the step");
  if (!(reference_normal_load_n > 0.0) || !std::isfinite(reference_normal_load_n)) {
    return fail("reference normal load must be > 0");
  }
  if (!(min_lateral_curvature_per_m > 0.0) || !std::isfinite(min_lateral_curvature_per_m)) {
    return fail("minimum lateral curvature must be > 0");
  }
  std::string sub;
  if (!kalker.IsValid(&sub)) return fail("Kalker options: " + sub);
  if (!search.IsValid(&sub)) return fail("contact search options: " + sub);
  return true;
}

namespace {

// The gap given to a patch whose part of the wheel profile lies off the rail (m).
constexpr double kOpenGapM = 0.01;

// Steffen's slope from the two neighbouring secants (uniform grid): the central difference
// (m0 + m1)/2, limited to 2·min(|m0|, |m1|), 0 at a local extremum of the data.
double InteriorSlope(double m0, double m1) {
  if (m0 * m1 <= 0.0) return 0.0;
  const double p = 0.5 * (m0 + m1);
  return std::copysign(std::min({std::abs(p), 2.0 * std::abs(m0), 2.0 * std::abs(m1)}), p);
}

// One-sided three-point end slope, limited so that the end interval stays monotone.
double EndSlope(double m0, double m1) {
  double d = 1.5 * m0 - 0.5 * m1;
  if (d * m0 <= 0.0) return 0.0;
  if (m0 * m1 <= 0.0 && std::abs(d) > 3.0 * std::abs(m0)) d = 3.0 * m0;
  return d;
}

}  // namespace

void ContactLookupTable::Finish(Channel* c) const {
  const std::size_t n = c->f.size();
  c->d.assign(n, 0.0);
  if (n < 3) return;
  std::vector<double> m(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) m[i] = (c->f[i + 1] - c->f[i]) / step_;
  for (std::size_t i = 1; i + 1 < n; ++i) c->d[i] = InteriorSlope(m[i - 1], m[i]);
  c->d[0] = EndSlope(m[0], m[1]);
  c->d[n - 1] = EndSlope(m[n - 2], m[n - 3]);
}

ContactLookupTable ContactLookupTable::Compute(const ContactGeometry& geometry,
                                               const ContactTableOptions& o) {
  std::string why;
  if (!o.IsValid(&why)) throw std::invalid_argument("contact lookup table: " + why);
  ContactLookupTable t;
  t.options_ = o;
  t.step_ = o.step_m;
  t.y_ = SymmetricGrid(o.half_range_m, o.step_m);
  auto failed = [&t](core::SolveStatus status, std::string message) {
    t.status_ = status;
    t.message_ = std::move(message);
    t.channels_.clear();
    return t;
  };
  const ContactTable raw = ComputeContactTable(geometry, t.y_, o.search);
  if (raw.status != core::SolveStatus::kSuccess) {
    return failed(raw.status,
                  fmt::format("contact lookup table: contact search failed at y = {:.4g} mm: {}",
                              1e3 * t.y_[raw.states.size()], raw.message));
  }
  const std::size_t n = t.y_.size();
  t.channels_.assign(PatchBase(2, 0), Channel{std::vector<double>(n), {}});   // all patches
  auto common = [&](int q) -> std::vector<double>& { return t.channels_[q].f; };
  // Fills the block at `base` (primary or patch) at node i from a contact point; false with
  // *message if its Hertz solution fails.
  auto fill = [&](int base, std::size_t i, int side, const ContactPoint& p, bool patch,
                  std::string* message) {
    auto ch = [&](int q) -> double& { return t.channels_[base + q].f[i]; };
    ch(kRadius) = p.rolling_radius_m;
    ch(kAngle) = p.contact_angle_rad;
    ch(kTrackY) = p.track_y_m;
    ch(kTrackZ) = p.track_z_m;
    ch(kWheelCurv) = p.wheel_curvature_per_m;
    ch(kRailCurv) = p.rail_curvature_per_m;
    RelativeCurvatures c;
    c.a_per_m = 0.5 * std::cos(p.contact_angle_rad) / p.rolling_radius_m;
    c.b_per_m = 0.5 * (p.wheel_curvature_per_m - p.rail_curvature_per_m);
    if (!(c.b_per_m >= o.min_lateral_curvature_per_m)) {
      c.b_per_m = o.min_lateral_curvature_per_m;
      if (!patch) ++t.num_clamped_;
    }
    HertzContact h;
    try {
      h = SolveHertz(c, o.reference_normal_load_n, o.kalker.wheel, o.kalker.rail);
    } catch (const std::invalid_argument& e) {
      *message = fmt::format("contact lookup table: Hertz at y = {:.4g} mm, {} wheel{}: {}",
                             1e3 * t.y_[i], ToString(static_cast<Side>(side)),
                             patch ? " (a two-point patch)" : "", e.what());
      return false;
    }
    const CreepCoefficients f = KalkerCreepCoefficients(h, o.kalker);
    ch(kA) = h.a_m;
    ch(kB) = h.b_m;
    ch(kF11) = f.f11_n;
    ch(kF22) = f.f22_n;
    ch(kF23) = f.f23_nm;
    ch(kF33) = f.f33_nm2;
    if (patch) {
      ch(kGap) = p.gap_m;
      ch(kHertzConstant) = o.reference_normal_load_n / std::pow(h.approach_m, 1.5);
    }
    return true;
  };
  std::string message;
  for (std::size_t i = 0; i < n; ++i) {
    const ContactState& s = raw.states[i];
    common(kRoll)[i] = s.roll_rad;
    common(kZ)[i] = s.z_m;
    common(kAxleY)[i] = s.axle_y_m;
    if (s.TwoPoint()) ++t.num_two_point_;
    for (int side = 0; side < 2; ++side) {
      if (!fill(WheelBase(side), i, side, s.wheel[side].primary, false, &message)) {
        return failed(core::SolveStatus::kInvalidInput, message);
      }
    }
  }
  // Multi-point patches: cut each wheel's profile in the middle of its jumps onto the flange.
  for (int side = 0; o.two_point && side < 2; ++side) {
    std::vector<std::pair<double, double>> jumps;   // (size, cut)
    for (std::size_t i = 0; i + 1 < n; ++i) {
      const ContactPoint& a = raw.states[i].wheel[side].primary;
      const ContactPoint& b = raw.states[i + 1].wheel[side].primary;
      if (!(std::abs(b.wheel_y_m - a.wheel_y_m) > kTwoPointJumpM &&
            std::max(a.contact_angle_rad, b.contact_angle_rad) > kFlangeSplitAngleRad)) {
        continue;
      }
      // A jump between two valleys of the gap (both sides of the cut have their own at both
      // nodes), not one valley sweeping fast across the profile.
      const double cut = 0.5 * (a.wheel_y_m + b.wheel_y_m);
      bool two_valleys = true;
      for (std::size_t j : {i, i + 1}) {
        const ContactGeometry::ContactPatches v = geometry.RegionContacts(
            static_cast<Side>(side), raw.states[j], {cut}, kTwoPointRidgeM, o.search);
        two_valleys = two_valleys && v.patch[0] && v.patch[1];
      }
      if (two_valleys) jumps.push_back({std::abs(b.wheel_y_m - a.wheel_y_m), cut});
    }
    std::sort(jumps.begin(), jumps.end(), [](const auto& x, const auto& y) { return x.first > y.first; });
    if (jumps.size() > static_cast<std::size_t>(kMaxPatches - 1)) jumps.resize(kMaxPatches - 1);
    std::vector<double>& cuts = t.splits_[side];
    for (const auto& j : jumps) cuts.push_back(j.second);
    std::sort(cuts.begin(), cuts.end(), std::greater<double>());
    if (cuts.empty()) continue;
    const int parts = static_cast<int>(cuts.size()) + 1;
    for (std::size_t i = 0; i < n; ++i) {
      const ContactState& s = raw.states[i];
      const ContactGeometry::ContactPatches two = geometry.RegionContacts(
          static_cast<Side>(side), s, cuts, kTwoPointRidgeM, o.search);
      const double held = s.wheel[side].primary.wheel_y_m;
      int holder = 0;
      while (holder < parts - 1 && held < cuts[holder]) ++holder;
      for (int k = 0; k < parts; ++k) {
        // No valley of its own: the primary contact's geometry, with gap 0 and a deep valley
        // for the part holding the contact, else a gap no load closes and no depth.
        ContactPoint p = two.patch[k] ? *two.patch[k] : s.wheel[side].primary;
        double prominence = std::min(two.depth_m[k], kOpenGapM);
        if (!two.patch[k]) {
          p.gap_m = k == holder ? 0.0 : kOpenGapM;
          prominence = k == holder ? kOpenGapM : 0.0;
        }
        if (!fill(PatchBase(side, k), i, side, p, true, &message)) {
          return failed(core::SolveStatus::kInvalidInput, message);
        }
        t.channels_[PatchBase(side, k) + kProminence].f[i] = prominence;
      }
    }
  }
  if (t.splits_[0].empty() && t.splits_[1].empty()) t.channels_.resize(PatchBase(0, 0));
  for (Channel& c : t.channels_) t.Finish(&c);
  return t;
}

ContactTableSample ContactLookupTable::Evaluate(double y_m) const {
  if (status_ != core::SolveStatus::kSuccess) {
    throw std::logic_error("contact lookup table: evaluated after a failed Compute: " + message_);
  }
  if (!std::isfinite(y_m)) throw std::invalid_argument("contact lookup table: y is not finite");
  ContactTableSample s;
  s.y_m = y_m;
  const double y_max = y_.back();
  double y = y_m;
  if (std::abs(y) > y_max) {
    s.inside = false;
    y = std::copysign(y_max, y);
  }
  const int last = static_cast<int>(y_.size()) - 2;
  const int i = std::clamp(static_cast<int>(std::floor((y - y_.front()) / step_)), 0, last);
  // Cubic Hermite on [y_i, y_i+1], t ∈ [0, 1]: basis and its derivative, once for all channels.
  const double t = std::clamp((y - y_[i]) / step_, 0.0, 1.0);
  const double t2 = t * t, t3 = t2 * t;
  const double h00 = 2 * t3 - 3 * t2 + 1, h10 = (t3 - 2 * t2 + t) * step_, h01 = -2 * t3 + 3 * t2,
               h11 = (t3 - t2) * step_;
  // Slopes (1/step_ of d/dt); zero outside the table.
  const double inside = s.inside ? 1.0 : 0.0;
  const double g00 = inside * (6 * t2 - 6 * t) / step_, g10 = inside * (3 * t2 - 4 * t + 1),
               g01 = -g00, g11 = inside * (3 * t2 - 2 * t);
  auto value = [&](const Channel& c, double* slope) {
    const double f0 = c.f[i], f1 = c.f[i + 1], d0 = c.d[i], d1 = c.d[i + 1];
    *slope = g00 * f0 + g10 * d0 + g01 * f1 + g11 * d1;
    return h00 * f0 + h10 * d0 + h01 * f1 + h11 * d1;
  };
  s.roll_rad = value(channels_[kRoll], &s.d_roll_dy);
  s.z_m = value(channels_[kZ], &s.d_z_dy);
  // Second derivatives of the cubic (for the rate of the rigid pose, ProfileWheelsetContact).
  const double k00 = inside * (12 * t - 6) / (step_ * step_), k10 = inside * (6 * t - 4) / step_,
               k11 = inside * (6 * t - 2) / step_;
  auto second = [&](const Channel& c) {
    return k00 * (c.f[i] - c.f[i + 1]) + k10 * c.d[i] + k11 * c.d[i + 1];
  };
  s.d2_roll_dy2 = second(channels_[kRoll]);
  s.d2_z_dy2 = second(channels_[kZ]);
  s.axle_y_m = value(channels_[kAxleY], &s.d_axle_y_dy);
  if (!s.inside) {   // the axle keeps moving with y beyond the edge
    s.axle_y_m += y_m - y;
    s.d_axle_y_dy = 1.0;
  }
  double unused = 0.0;
  auto sample = [&](int base, WheelTableSample* w, bool patch) {
    auto ch = [&](int q) -> const Channel& { return channels_[base + q]; };
    w->rolling_radius_m = value(ch(kRadius), &w->d_rolling_radius_dy);
    w->contact_angle_rad = value(ch(kAngle), &w->d_contact_angle_dy);
    w->track_y_m = value(ch(kTrackY), &w->d_track_y_dy);
    if (!s.inside) {
      w->track_y_m += y_m - y;
      w->d_track_y_dy = 1.0;
    }
    w->track_z_m = value(ch(kTrackZ), &unused);
    w->wheel_curvature_per_m = value(ch(kWheelCurv), &unused);
    w->rail_curvature_per_m = value(ch(kRailCurv), &unused);
    w->hertz_a_m = value(ch(kA), &w->d_hertz_a_dy);
    w->hertz_b_m = value(ch(kB), &w->d_hertz_b_dy);
    w->creep.f11_n = value(ch(kF11), &w->d_creep_dy.f11_n);
    w->creep.f22_n = value(ch(kF22), &w->d_creep_dy.f22_n);
    w->creep.f23_nm = value(ch(kF23), &w->d_creep_dy.f23_nm);
    w->creep.f33_nm2 = value(ch(kF33), &w->d_creep_dy.f33_nm2);
    if (patch) {
      w->gap_m = std::max(0.0, value(ch(kGap), &w->d_gap_dy));
      w->hertz_constant = value(ch(kHertzConstant), &w->d_hertz_constant_dy);
      w->prominence_m = std::max(0.0, value(ch(kProminence), &w->d_prominence_dy));
    }
  };
  for (int side = 0; side < 2; ++side) {
    sample(WheelBase(side), &s.wheel[side], false);
    s.num_patches[side] = num_patches(side);
    for (int k = 0; k < s.num_patches[side]; ++k) sample(PatchBase(side, k), &s.patch[side][k], true);
  }
  return s;
}

CreepCoefficients ContactLookupTable::CreepCoefficientsAt(const WheelTableSample& w,
                                                          double normal_load_n) const {
  CreepCoefficients f;
  if (!(normal_load_n > 0.0)) return f;   // wheel lifted: no creep forces
  const double ratio = normal_load_n / options_.reference_normal_load_n;
  const double s23 = std::cbrt(ratio * ratio);   // (ab) ∝ N^{2/3}
  f.f11_n = w.creep.f11_n * s23;
  f.f22_n = w.creep.f22_n * s23;
  f.f23_nm = w.creep.f23_nm * ratio;
  f.f33_nm2 = w.creep.f33_nm2 * s23 * s23;
  return f;
}

double ContactLookupTable::CentredRollingRadius() const {
  const std::size_t mid = y_.size() / 2;
  return 0.5 * (WheelChannel(0, kRadius).f[mid] + WheelChannel(1, kRadius).f[mid]);
}

double ContactLookupTable::CentredContactHalfDistance() const {
  const std::size_t mid = y_.size() / 2;
  return 0.5 * std::abs(WheelChannel(0, kTrackY).f[mid] - WheelChannel(1, kTrackY).f[mid]);
}

}  // namespace railfreq::contact
