#include "railfreq/model/profile_wheelset_contact.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <type_traits>

#include <fmt/format.h>
#include <unsupported/Eigen/AutoDiff>

#include "railfreq/contact/fastsim.h"
#include "railfreq/contact/polach.h"
#include "model/internal/gauge_table_blend.h"
#include "railfreq/model/vehicle.h"

namespace railfreq::model {

bool ProfileWheelsetContactParameters::IsValid(std::string* why) const {
  auto fail = [&](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (!(wheel_load_n > 0.0) || !std::isfinite(wheel_load_n)) return fail("wheel load Q must be > 0");
  if (!(friction_coefficient > 0.0) || !std::isfinite(friction_coefficient)) {
    return fail("friction coefficient must be > 0");
  }
  if (!(creep_factor > 0.0) || !std::isfinite(creep_factor)) return fail("creep factor must be > 0");
  if (!(edge_stiffness_n_per_m >= 0.0) || !std::isfinite(edge_stiffness_n_per_m)) {
    return fail("edge stiffness must be finite and >= 0");
  }
  if (!(spin_inertia_kg_m2 >= 0.0)) return fail("spin inertia must be >= 0");
  if (!(normal_contact_stiffness_n_per_m >= 0.0) ||
      !std::isfinite(normal_contact_stiffness_n_per_m)) {
    return fail("normal contact stiffness must be finite and >= 0");
  }
  if (law == contact::CreepLaw::kFastsim && !(fastsim_grid >= 1 && fastsim_grid <= contact::kFastsimMaxGrid)) {
    return fail("FASTSIM grid must be between 1 and 1000");
  }
  if (!(normal_contact_damping_n_s_per_m >= 0.0) ||
      !std::isfinite(normal_contact_damping_n_s_per_m)) {
    return fail("normal contact damping must be finite and >= 0");
  }
  return true;
}

ProfileWheelsetContact::ProfileWheelsetContact(
    std::string name, int wheelset, int alignment_input, int cross_level_input,
    std::shared_ptr<const contact::ContactLookupTable> table,
    const ProfileWheelsetContactParameters& p)
    : name_(std::move(name)), context_("profile wheelset contact '" + name_ + "'"),
      wheelset_(wheelset), alignment_(alignment_input),
      table_(std::move(table)), p_(p) {
  std::string why;
  if (!p_.IsValid(&why)) {
    throw std::invalid_argument("profile wheelset contact '" + name_ + "': " + why);
  }
  if (!table_) throw std::invalid_argument("profile wheelset contact '" + name_ + "': no table");
  if (table_->status() != core::SolveStatus::kSuccess) {
    throw std::invalid_argument("profile wheelset contact '" + name_ + "': the contact table failed (" +
                                table_->message() + ")");
  }
  r0_ = table_->CentredRollingRadius();
  l_ = table_->CentredContactHalfDistance();
  z_centre_ = table_->Evaluate(0.0).z_m;
  terms_.AddCrossLevel(cross_level_input, l_);
}

std::shared_ptr<ProfileWheelsetContact> ProfileWheelsetContact::FromGeometry(
    std::string name, int wheelset, int alignment_input, int cross_level_input,
    const contact::WheelsetTrackSetup& setup, const ProfileWheelsetContactParameters& parameters,
    const contact::ContactTableOptions& table_options) {
  auto table = std::make_shared<const contact::ContactLookupTable>(
      contact::ContactLookupTable::Compute(contact::ContactGeometry(setup), table_options));
  return std::make_shared<ProfileWheelsetContact>(std::move(name), wheelset, alignment_input,
                                                  cross_level_input, std::move(table), parameters);
}

std::shared_ptr<ProfileWheelsetContact> ProfileWheelsetContact::WithParameters(
    const ProfileWheelsetContactParameters& parameters) const {
  std::string why;
  if (!parameters.IsValid(&why)) throw std::invalid_argument(context_ + ": " + why);
  auto copy = std::make_shared<ProfileWheelsetContact>(*this);
  copy->p_ = parameters;
  return copy;
}

void ProfileWheelsetContact::SetVerticalRailInputs(int left_input, int right_input) {
  terms_.AddVerticalRails(left_input, right_input, l_);
}

void ProfileWheelsetContact::SetVerticalProfileInput(int input) { terms_.AddVerticalProfile(input); }

namespace {

// Forward-mode derivatives of the contact forces with respect to the element's local
// variables (Eigen's AutoDiffScalar, fixed size: no allocation).
enum Local : int {
  kYr, kVc, kPsi, kPsiD, kPsiR, kXd, kPitchD, kZ, kRoll, kRailL, kRailR,   // forces
  kYrD, kZd, kRollD, kRailLD, kRailRD,                                    // contact damping
  kNumLocal
};
using Gradient = Eigen::Matrix<double, kNumLocal, 1>;
using Ad = Eigen::AutoDiffScalar<Gradient>;

double Value(double x) { return x; }
double Value(const Ad& x) { return x.value(); }
// A tabulated channel at y_r: its value and, for Ad, slope · ∂y_r.
double Channel(double value, double, double) { return value; }
Ad Channel(double value, double slope, const Ad& y_r) {
  return Ad(value, Gradient(slope * y_r.derivatives()));
}
// (N/N_ref)^{2/3}: as ContactLookupTable::CreepCoefficientsAt for double.
double TwoThirdsPower(double ratio) { return std::cbrt(ratio * ratio); }
Ad TwoThirdsPower(const Ad& ratio) {
  const double v = TwoThirdsPower(ratio.value());
  return Ad(v, Gradient(ratio.derivatives() * (2.0 / 3.0 * v / ratio.value())));
}
// Shen–Hedrick–Elkins ε at the linear forces (F_x, F_t) and limit μN: the library function
// for double; its formula for Ad (at F_R = 0, ε = 1 with no gradient: F ε has slope ε dF).
double Saturation(double fx, double ft, double limit) {
  return limit > 0.0 ? contact::ShenHedrickElkinsFactor(std::hypot(fx, ft), limit) : 0.0;
}
Ad Saturation(const Ad& fx, const Ad& ft, const Ad& limit) {
  if (!(limit.value() > 0.0)) return Ad(0.0);
  if (fx.value() == 0.0 && ft.value() == 0.0) return Ad(1.0);
  const Ad f_r = sqrt(fx * fx + ft * ft);
  const Ad u = f_r / limit;
  if (u.value() >= 3.0) return limit / f_r;
  return 1.0 - u / 3.0 + u * u / 27.0;
}

template <class S>
struct LocalState {
  S y_r, v_c, psi, psi_d, psi_r, x_d, pitch_d, z, roll, rail[2];
  S y_r_d, z_d, roll_d, rail_d[2];   // rates for the contact damping: ẏ_r = v_c − δ̇_a
};

template <class S>
struct LocalForces {
  S q_y, q_yaw, q_x, q_pitch;
  S q_roll;    // Σ r_σ F_y,σ + (d_σ − s_σ ℓ) Q_σ: roll moment of the lateral forces (and lever)
  S load[2];   // Q_σ after the lift-off clamp
  S q_z_creep;   // Σ s_σ F_t,σ sin δ_σ: the creep forces' vertical components
};

struct Constants {
  const contact::ContactLookupTable& table;
  const ProfileWheelsetContactParameters& p;
  double r0, l, z_centre, speed;
  bool springs;
  double curvature = 0.0;   // κ of the wheelset's track frame: it turns at V κ
  double half_gauge_widening = 0.0;   // w/2: the left rail at +w/2, the right at −w/2 (m)
};

// The input of a nonlinear creep law (FastsimInput, PolachInput) for one wheel: the ellipse
// of the table at N_ref scaled to N (a, b ∝ N^{1/3}), the pair's combined G and ν (as
// KalkerCreepCoefficients) times the creep factor and Kalker factor (the linear limit is then
// the f_ij above), μ and the creepages.
template <class Input>
Input CreepLawInput(const Constants& c, const contact::WheelTableSample& t, double normal, double xi,
                    double eta, double phi) {
  const contact::KalkerCreepOptions& k = c.table.options().kalker;
  const contact::CombinedElasticity e = contact::CombinedElasticConstants(k);
  Input in;
  const double scale = std::cbrt(normal / c.table.reference_normal_load_n());
  in.a_m = t.hertz_a_m * scale;
  in.b_m = t.hertz_b_m * scale;
  in.normal_force_n = normal;
  in.friction_coefficient = c.p.friction_coefficient;
  in.shear_modulus_pa = e.shear_modulus_pa * k.kalker_factor * c.p.creep_factor;
  in.poisson_ratio = e.poisson_ratio;
  in.xi = xi;
  in.eta = eta;
  in.phi_per_m = phi;
  return in;
}

// FASTSIM (contact/fastsim.h) on CreepLawInput with the element's grid; *jacobian (if not
// null) gets its exact derivatives; *ellipse the a, b used.
contact::FastsimResult FastsimAt(const Constants& c, const contact::WheelTableSample& t, double normal, double xi,
                                 double eta, double phi, contact::FastsimJacobian* jacobian,
                                 contact::FastsimInput* input) {
  *input = CreepLawInput<contact::FastsimInput>(c, t, normal, xi, eta, phi);
  input->nx = input->ny = c.p.fastsim_grid;
  return contact::Fastsim(*input, jacobian);
}

// |F| over the linear |F| (1 at zero linear force).
double SaturationOf(double fx, double ft, double linear_fx, double linear_ft) {
  const double linear = std::hypot(linear_fx, linear_ft);
  return linear > 0.0 ? std::hypot(fx, ft) / linear : 1.0;
}

// FASTSIM in place of the linear forces of one wheel; *saturation gets |F| over the linear |F|.
void FastsimForces(const Constants& c, const contact::WheelTableSample& t, double normal, double xi,
                   double eta, double phi, double* fx, double* ft, double* mn, double* saturation) {
  contact::FastsimInput in;
  const contact::FastsimResult r = FastsimAt(c, t, normal, xi, eta, phi, nullptr, &in);
  *saturation = SaturationOf(r.fx_n, r.fy_n, *fx, *ft);
  *fx = r.fx_n;
  *ft = r.fy_n;
  *mn = r.mz_nm;
}

// FASTSIM for Ad: the forces at the values and their exact derivatives (fastsim.h's
// Jacobian) chained through ξ, η, ϕ, N and the ellipse a, b = a_ref(y_r), b_ref(y_r) ·
// (N/N_ref)^{1/3}.
void FastsimForces(const Constants& c, const contact::WheelTableSample& t, const Ad& y_r, const Ad& normal,
                   const Ad& xi, const Ad& eta, const Ad& phi, Ad* fx, Ad* ft, Ad* mn, Ad* saturation) {
  contact::FastsimInput in;
  contact::FastsimJacobian jac;
  const contact::FastsimResult r =
      FastsimAt(c, t, normal.value(), xi.value(), eta.value(), phi.value(), &jac, &in);
  const double scale = std::cbrt(normal.value() / c.table.reference_normal_load_n());
  // a = a_ref(y_r) s(N), s = (N/N_ref)^{1/3}: ∂a = s a_ref' ∂y_r + a/(3N) ∂N.
  const Gradient da = scale * t.d_hertz_a_dy * y_r.derivatives() + in.a_m / (3.0 * normal.value()) * normal.derivatives();
  const Gradient db = scale * t.d_hertz_b_dy * y_r.derivatives() + in.b_m / (3.0 * normal.value()) * normal.derivatives();
  auto row = [&](int i, double value) {
    const double* d = jac.d[i];
    return Ad(value, Gradient(d[contact::kFastsimXi] * xi.derivatives() + d[contact::kFastsimEta] * eta.derivatives() +
                              d[contact::kFastsimPhi] * phi.derivatives() +
                              d[contact::kFastsimNormal] * normal.derivatives() + d[contact::kFastsimA] * da +
                              d[contact::kFastsimB] * db));
  };
  *saturation = Ad(SaturationOf(r.fx_n, r.fy_n, fx->value(), ft->value()));
  *fx = row(0, r.fx_n);
  *ft = row(1, r.fy_n);
  *mn = row(2, r.mz_nm);
}

// Polach's method (contact/polach.h, the 1999 method: k_A = k_S = 1, constant μ) in place of
// the linear forces of one wheel, on CreepLawInput. Polach gives no spin moment: M_n is the
// linear one times *saturation = |F|/|F_linear| (as Shen–Hedrick–Elkins scales it), a choice
// of railfreq.
void PolachForces(const Constants& c, const contact::WheelTableSample& t, double normal, double xi,
                  double eta, double phi, double* fx, double* ft, double* mn, double* saturation) {
  contact::PolachInput in = CreepLawInput<contact::PolachInput>(c, t, normal, xi, eta, phi);
  in.speed_m_per_s = c.speed;
  const contact::PolachResult r = contact::Polach(in);
  *saturation = SaturationOf(r.fx_n, r.fy_n, *fx, *ft);
  *fx = r.fx_n;
  *ft = r.fy_n;
  *mn *= *saturation;
}

// u^{3/2} for u ≥ 0 (Ad through sqrt).
template <class S>
S ThreeHalvesPower(const S& u) {
  using std::sqrt;
  return u * sqrt(u);
}

// The weight of a valley h_k deep below the ridge: smoothstep 3x² − 2x³ of x = h_k /
// kTwoPointRidgeM, 0 at h_k = 0 (where a valley appears or vanishes), 1 from h = kTwoPointRidgeM.
double RidgeWeight(double x) { return x <= 0.0 ? 0.0 : x >= 1.0 ? 1.0 : x * x * (3.0 - 2.0 * x); }
Ad RidgeWeight(const Ad& x) {
  if (x.value() <= 0.0) return Ad(0.0);
  if (x.value() >= 1.0) return Ad(1.0);
  return x * x * (3.0 - 2.0 * x);
}

// Two-point contact: the wheel load Q (vertical) shared by the tread and flange patches k with
// vertical gaps g_k ≥ 0 at the rigid pose (the header's file comment). A common vertical
// approach p of the wheel gives each patch the normal approach (p − g_k) cos δ_k, so by Hertz
// (N = K δ^{3/2}), with the valley's weight w_k (RidgeWeight),
//   Q_k = C_k (p − g_k)_+^{3/2},   C_k = w_k K_k cos^{5/2} δ_k,   Σ Q_k = Q.
// p by Newton from above (Σ Q_k(p) is convex and increasing for p > min g_k; the start is the
// smallest p at which one patch alone carries Q); for Ad one more Newton step carries the
// derivatives (implicit function: ∂p = −∂F/F_p). A patch whose gap stays open carries nothing
// (exactly: a single patch keeps Q_k = Q); Q_k grows as (p − g_k)^{3/2} when it closes, so the
// forces are C¹ through the change from one to two points.
template <class S>
void SharedLoads(const std::array<contact::WheelTableSample, contact::kMaxPatches>& patch, int m,
                 const S& load, const S& y_r, S* patch_load) {
  using std::cos;
  using std::sqrt;
  constexpr int kMax = contact::kMaxPatches;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  for (int k = 0; k < m; ++k) patch_load[k] = S(0.0);
  const double q = Value(load);
  if (!(q > 0.0)) return;
  S gap[kMax], stiffness[kMax];
  double gv[kMax], cv[kMax];
  int first = -1, smallest_gap = 0;
  double p = kInf;
  for (int k = 0; k < m; ++k) {
    const contact::WheelTableSample& t = patch[k];
    gap[k] = Channel(t.gap_m, t.d_gap_dy, y_r);
    const S cos_d = cos(Channel(t.contact_angle_rad, t.d_contact_angle_dy, y_r));
    const S weight = RidgeWeight(S(Channel(t.prominence_m, t.d_prominence_dy, y_r) / contact::kTwoPointRidgeM));
    stiffness[k] = weight * Channel(t.hertz_constant, t.d_hertz_constant_dy, y_r) * cos_d * cos_d * sqrt(cos_d);
    gv[k] = Value(gap[k]);
    cv[k] = Value(stiffness[k]);
    if (gv[k] < gv[smallest_gap]) smallest_gap = k;
    const double alone = cv[k] > 0.0 ? gv[k] + std::cbrt((q / cv[k]) * (q / cv[k])) : kInf;
    if (alone < p) {
      p = alone;
      first = k;
    }
  }
  if (first < 0) {   // no valley weighs: the smallest gap carries Q
    patch_load[smallest_gap] = load;
    return;
  }
  auto active = [&](int k, double at) { return cv[k] > 0.0 && at > gv[k]; };
  int num_active = 0;
  for (int k = 0; k < m; ++k) num_active += active(k, p) ? 1 : 0;
  if (num_active <= 1) {   // the others' gaps stay open
    patch_load[first] = load;
    return;
  }
  double slope = 0.0;
  for (int it = 0; it < 60; ++it) {
    double f = -q;
    slope = 0.0;
    for (int k = 0; k < m; ++k) {
      if (!active(k, p)) continue;
      const double u = p - gv[k];
      f += cv[k] * u * std::sqrt(u);
      slope += 1.5 * cv[k] * std::sqrt(u);
    }
    const double step = f / slope;
    p -= step;
    if (!(std::abs(step) > 1e-16 + 1e-13 * std::abs(p))) break;
  }
  slope = 0.0;
  for (int k = 0; k < m; ++k) {
    if (active(k, p)) slope += 1.5 * cv[k] * std::sqrt(p - gv[k]);
  }
  S residual = -load;
  for (int k = 0; k < m; ++k) {
    if (active(k, p)) residual = residual + stiffness[k] * ThreeHalvesPower<S>(S(p) - gap[k]);
  }
  const S p_s = S(p) - residual / slope;
  for (int k = 0; k < m; ++k) {
    if (active(k, p)) patch_load[k] = stiffness[k] * ThreeHalvesPower<S>(p_s - gap[k]);
  }
}

// One contact patch's forces (the file comment's formulas with its own r, δ, d, f_ij and load
// Q_k), added to *f; *out (double only) gets its values.
template <class S>
void AddPatchForces(const Constants& c, const LocalState<S>& x, const contact::WheelTableSample& t,
                    const S& patch_q, double sign, const S& axle_y, const S& roll_rigid,
                    LocalForces<S>* out_forces, ProfileContactPatchState* out) {
  using std::cos;
  using std::sin;
  using std::tan;
  const ProfileWheelsetContactParameters& p = c.p;
  LocalForces<S>& f = *out_forces;
  const S delta = Channel(t.contact_angle_rad, t.d_contact_angle_dy, x.y_r);
  const S r = Channel(t.rolling_radius_m, t.d_rolling_radius_dy, x.y_r);
  const S cos_d = cos(delta), tan_d = tan(delta);
  const S lever = Channel(t.track_y_m, t.d_track_y_dy, x.y_r) - axle_y;   // d_σ
  const S normal = patch_q / cos_d;
  const S xi = (x.x_d - r * x.pitch_d - lever * x.psi_d) / c.speed - lever * c.curvature -
               (r - c.r0) / c.r0;
  // Lateral velocity of the wheel material at the contact point, r_σ below the axle: the
  // own roll rate φ̇ (0 without a roll DOF, when v_c carries r0 θ̇ instead).
  const S eta = ((x.v_c + r * x.roll_d) / c.speed - x.psi) / cos_d;
  S phi = x.psi_d * cos_d / c.speed + c.curvature * cos_d;
  // The spin Ω about the axle, rolled by the rigid pose φ0 relative to the track (the
  // track's own roll turns the normal and the axle alike): −s_σ sin(δ_σ − s_σ φ0)/r0.
  if (p.contact_angle_spin) phi = phi - sign * sin(delta - sign * roll_rigid) / c.r0;
  // Kalker at N: f11, f22 ∝ N^{2/3}, f23 ∝ N, f33 ∝ N^{4/3} (CreepCoefficientsAt).
  S f11(0.0), f22(0.0), f23(0.0), f33(0.0);
  if (Value(normal) > 0.0) {
    const S ratio = normal / c.table.reference_normal_load_n();
    const S s23 = TwoThirdsPower(ratio);
    f11 = Channel(t.creep.f11_n, t.d_creep_dy.f11_n, x.y_r) * s23;
    f22 = Channel(t.creep.f22_n, t.d_creep_dy.f22_n, x.y_r) * s23;
    f23 = Channel(t.creep.f23_nm, t.d_creep_dy.f23_nm, x.y_r) * ratio;
    f33 = Channel(t.creep.f33_nm2, t.d_creep_dy.f33_nm2, x.y_r) * s23 * s23;
  }
  const double cf = p.creep_factor;
  S fx = -cf * f11 * xi;
  S ft = -cf * (f22 * eta + f23 * phi);
  S mn = cf * (f23 * eta - f33 * phi);
  S saturation(1.0);
  if (p.law == contact::CreepLaw::kShenHedrickElkins) {
    saturation = Saturation(fx, ft, S(p.friction_coefficient * normal));
    fx = fx * saturation;
    ft = ft * saturation;
    mn = mn * saturation;
  }
  if (p.law == contact::CreepLaw::kFastsim && Value(normal) > 0.0) {
    if constexpr (std::is_same_v<S, double>) {
      FastsimForces(c, t, normal, xi, eta, phi, &fx, &ft, &mn, &saturation);
    } else {
      FastsimForces(c, t, x.y_r, normal, xi, eta, phi, &fx, &ft, &mn, &saturation);
    }
  }
  if constexpr (std::is_same_v<S, double>) {   // (AddJacobians differences Polach)
    if (p.law == contact::CreepLaw::kPolach && normal > 0.0) {
      PolachForces(c, t, normal, xi, eta, phi, &fx, &ft, &mn, &saturation);
    }
  }
  const S lateral = -sign * patch_q * tan_d + ft * cos_d;
  const S x_contact = -x.psi_r * (lever - sign * r * tan_d);
  f.q_y = f.q_y + lateral;
  f.q_yaw = f.q_yaw - lever * fx + x_contact * lateral + mn * cos_d;
  f.q_x = f.q_x + fx;
  f.q_pitch = f.q_pitch - r * fx;
  // Roll moment about the axle centre of the wheel's forces at the contact point (d_σ,
  // r_σ below the axle): the creep force's and the normal force's lateral components at
  // the lever r_σ, and the vertical load's lever d_σ beyond the ℓ of the loads' own term.
  // The creep force's vertical component s_σ F_t sin δ_σ acts on the wheel too (the
  // contact springs give the normal force's vertical part Q_σ = N cos δ): at a flange it
  // is μ tan δ of Q, the term of Nadal's (tan δ − μ)/(1 + μ tan δ); its moment has the
  // lever d_σ.
  const S vertical_creep = sign * ft * sin(delta);
  f.q_z_creep = f.q_z_creep + vertical_creep;
  f.q_roll = f.q_roll + r * ft * cos_d - sign * r * patch_q * tan_d +
             (lever - sign * c.l) * patch_q + lever * vertical_creep;
  if (out) {
    ProfileContactPatchState& pc = *out;
    pc.active = true;
    pc.wheel_load_n = Value(patch_q);
    pc.normal_force_n = Value(normal);
    pc.contact_angle_rad = Value(delta);
    pc.rolling_radius_m = Value(r);
    pc.lateral_position_m = t.track_y_m;
    pc.xi = Value(xi);
    pc.eta = Value(eta);
    pc.phi_per_m = Value(phi);
    pc.fx_n = Value(fx);
    pc.ft_n = Value(ft);
    pc.mn_nm = Value(mn);
    pc.saturation = Value(saturation);
    pc.lateral_force_n = Value(lateral);
    pc.vertical_force_n = Value(patch_q + vertical_creep);
  }
}

// The file comment's forces at the local state; *out (double only) gets the per-wheel values.
template <class S>
LocalForces<S> ContactForces(const Constants& c, const LocalState<S>& x,
                             ProfileContactEvaluation* out) {
  using std::cos;
  using std::sin;
  using std::tan;
  const ProfileWheelsetContactParameters& p = c.p;
  const contact::ContactTableSample g = c.table.Evaluate(Value(x.y_r));
  const double y_max = c.table.half_range_m();
  LocalForces<S> f;
  f.q_y = S(0.0);
  // A gauge widening w (track layouts): each wheel against its own rail, the left wheel's
  // quantities from the table at y_r − w/2, the right wheel's at y_r + w/2 (exact for the
  // wheel–rail pair; the rigid pose z0, φ0 is their mean), the edge spring per wheel.
  const double h = c.half_gauge_widening;
  const bool widened = h != 0.0;
  const contact::ContactTableSample gw[2] = {widened ? c.table.Evaluate(Value(x.y_r) - h) : g,
                                             widened ? c.table.Evaluate(Value(x.y_r) + h) : g};
  if (!widened && std::abs(Value(x.y_r)) > y_max) {   // −k_e (y_r − clamp(y_r, ±y_max))
    f.q_y = -p.edge_stiffness_n_per_m * (x.y_r - std::copysign(y_max, Value(x.y_r)));
  } else if (widened && Value(x.y_r) - h > y_max) {    // the left wheel's flange beyond the table
    f.q_y = -p.edge_stiffness_n_per_m * (x.y_r - h - y_max);
  } else if (widened && Value(x.y_r) + h < -y_max) {   // the right wheel's
    f.q_y = -p.edge_stiffness_n_per_m * (x.y_r + h + y_max);
  }
  if (out) {
    out->y_r_m = Value(x.y_r);
    out->inside_table = g.inside;
    out->edge_force_n = Value(f.q_y);
  }
  f.q_yaw = f.q_x = f.q_pitch = f.q_roll = f.q_z_creep = S(0.0);
  // Under a widening each wheel keeps the axle height its own sample gives at its own
  // plane, H_σ = z0 + s_σ ℓ φ0 (the other wheel's flange, in that sample, does not lift it):
  // z0 = (H_L + H_R)/2, φ0 = (H_L − H_R)/(2ℓ); both are the table's pose at w = 0.
  S z_rigid = Channel(g.z_m, g.d_z_dy, x.y_r), roll_rigid = Channel(g.roll_rad, g.d_roll_dy, x.y_r);
  if (widened) {
    const S h_left = Channel(gw[0].z_m, gw[0].d_z_dy, x.y_r) + c.l * Channel(gw[0].roll_rad, gw[0].d_roll_dy, x.y_r);
    const S h_right = Channel(gw[1].z_m, gw[1].d_z_dy, x.y_r) - c.l * Channel(gw[1].roll_rad, gw[1].d_roll_dy, x.y_r);
    z_rigid = 0.5 * (h_left + h_right);
    roll_rigid = (h_left - h_right) / (2.0 * c.l);
  }
  for (int w = 0; w < 2; ++w) {
    const double sign = w == 0 ? 1.0 : -1.0;
    const contact::ContactTableSample& gs = gw[w];
    const S axle_y = Channel(gs.axle_y_m, gs.d_axle_y_dy, x.y_r);
    S load = S(p.wheel_load_n);
    if (c.springs) {   // compression beyond the rigid pose
      const S pen = -(x.z - (z_rigid - c.z_centre)) - sign * c.l * (x.roll - roll_rigid) + x.rail[w];
      load = load + p.normal_contact_stiffness_n_per_m * pen;
      if (p.normal_contact_damping_n_s_per_m > 0.0) {
        const S z_slope = Channel(g.d_z_dy, g.d2_z_dy2, x.y_r);
        const S roll_slope = Channel(g.d_roll_dy, g.d2_roll_dy2, x.y_r);
        const S pen_rate = -(x.z_d - z_slope * x.y_r_d) - sign * c.l * (x.roll_d - roll_slope * x.y_r_d) +
                           x.rail_d[w];
        load = load + p.normal_contact_damping_n_s_per_m * pen_rate;
      }
      if (!(Value(load) > 0.0)) load = S(0.0);
    }
    f.load[w] = load;
    // The wheel's contacts: its one table contact, or the tread and flange patches sharing
    // the load Q_σ by their Hertz approach (SharedLoads).
    const bool two_point = p.two_point_contact && gs.num_patches[w] > 1;
    const contact::WheelTableSample* patch[contact::kMaxPatches] = {&gs.wheel[w]};
    S patch_load[contact::kMaxPatches];
    patch_load[0] = load;
    int num_patches = 1;
    if (two_point) {
      num_patches = gs.num_patches[w];
      for (int k = 0; k < num_patches; ++k) patch[k] = &gs.patch[w][k];
      SharedLoads(gs.patch[w], num_patches, load, x.y_r, patch_load);
    }
    ProfileWheelContactState* o = out ? &out->wheel[w] : nullptr;
    if (o) {
      *o = ProfileWheelContactState{};
      o->num_patches = num_patches;
    }
    double dominant = -1.0;
    for (int k = 0; k < num_patches; ++k) {
      const contact::WheelTableSample& t = *patch[k];
      const S patch_q = patch_load[k];
      // An open patch carries nothing (a lifted wheel keeps patch 0's zero-load entry).
      if (two_point && !(Value(patch_q) > 0.0) && (k > 0 || Value(load) > 0.0)) {
        if (o) o->patch[k].kind = k == 0 ? 0 : 1;   // open: no force
        continue;
      }
      AddPatchForces(c, x, t, patch_q, sign, axle_y, roll_rigid, &f, o ? &o->patch[k] : nullptr);
      if (o) {
        ProfileContactPatchState& pc = o->patch[k];
        pc.kind = two_point ? (k == 0 ? 0 : 1) : (std::abs(pc.contact_angle_rad) > kFlangePatchAngleRad ? 1 : 0);
        pc.gap_m = two_point ? t.gap_m : 0.0;
        pc.weight = two_point ? RidgeWeight(t.prominence_m / contact::kTwoPointRidgeM) : 1.0;
        o->wheel_load_n += pc.wheel_load_n;
        o->vertical_force_n += pc.vertical_force_n;
        o->normal_force_n += pc.normal_force_n;
        o->fx_n += pc.fx_n;
        o->mn_nm += pc.mn_nm;
        o->lateral_force_n += pc.lateral_force_n;
        if (pc.wheel_load_n > dominant) {   // the wheel's angle, radius, creepages: its main patch
          dominant = pc.wheel_load_n;
          o->contact_angle_rad = pc.contact_angle_rad;
          o->rolling_radius_m = pc.rolling_radius_m;
          o->xi = pc.xi;
          o->eta = pc.eta;
          o->phi_per_m = pc.phi_per_m;
          o->ft_n = pc.ft_n;
          o->saturation = pc.saturation;
        }
      }
    }
  }
  return f;
}


template <class S>
LocalForces<S> Blend(const LocalForces<S>& a, const LocalForces<S>& b, double wa, double wb) {
  LocalForces<S> f;
  f.q_y = wa * a.q_y + wb * b.q_y;
  f.q_yaw = wa * a.q_yaw + wb * b.q_yaw;
  f.q_x = wa * a.q_x + wb * b.q_x;
  f.q_pitch = wa * a.q_pitch + wb * b.q_pitch;
  f.q_roll = wa * a.q_roll + wb * b.q_roll;
  f.q_z_creep = wa * a.q_z_creep + wb * b.q_z_creep;
  for (int w = 0; w < 2; ++w) f.load[w] = wa * a.load[w] + wb * b.load[w];
  return f;
}

}  // namespace

void ProfileWheelsetContact::Prepare(const Vehicle& v, const ElementState& s, WheelsetDofs* ix,
                                     double* theta, double* theta_d) const {
  *ix = ResolveWheelsetDofs(v, wheelset_, context_);
  if (!(s.speed_mps > 0.0)) {
    throw std::invalid_argument(fmt::format(
        "profile wheelset contact '{}': creep forces need a forward speed V > 0, got {}", name_,
        s.speed_mps));
  }
  *theta = *theta_d = 0.0;
  for (const auto& [input, c] : terms_.roll) {
    *theta += c * s.u[input];
    *theta_d += c * s.ud[input];
  }
}

bool ProfileWheelsetContact::HasSprings(const WheelsetDofs& ix) const {
  return p_.normal_contact_stiffness_n_per_m > 0.0 && (ix.z >= 0 || ix.roll >= 0);
}

ProfileContactEvaluation ProfileWheelsetContact::Compute(const Vehicle& v, const ElementState& s,
                                                         Eigen::VectorXd* f) const {
  WheelsetDofs ix;
  double theta = 0.0, theta_d = 0.0;
  Prepare(v, s, &ix, &theta, &theta_d);
  const CurveBodyFrame& frame = v.Frame(wheelset_, s);
  const double speed = s.speed_mps;
  const double delta_a = alignment_ >= 0 ? s.u[alignment_] : 0.0;
  const double delta_a_d = alignment_ >= 0 ? s.ud[alignment_] : 0.0;
  LocalState<double> x;
  x.y_r = s.q[ix.y] + r0_ * theta - delta_a;
  x.v_c = s.qd[ix.y] + (ix.roll >= 0 ? 0.0 : r0_ * theta_d);   // the roll rate: in ContactForces
  x.psi = s.q[ix.yaw];
  x.psi_d = s.qd[ix.yaw];
  x.psi_r = x.psi - delta_a_d / speed;
  x.x_d = ValueOrZero(s.qd, ix.x);
  x.pitch_d = ValueOrZero(s.qd, ix.pitch);
  x.z = ValueOrZero(s.q, ix.z);
  x.roll = ValueOrZero(s.q, ix.roll);
  x.y_r_d = s.qd[ix.y] + r0_ * theta_d - delta_a_d;
  x.z_d = ValueOrZero(s.qd, ix.z);
  x.roll_d = ValueOrZero(s.qd, ix.roll);
  x.rail[0] = x.rail[1] = x.rail_d[0] = x.rail_d[1] = 0.0;
  const bool springs = HasSprings(ix);
  if (springs) {
    for (const WheelsetTrackTerms::RailTerm& t : terms_.rail) {
      x.rail[0] += t.left * s.u[t.input];
      x.rail[1] += t.right * s.u[t.input];
      x.rail_d[0] += t.left * s.ud[t.input];
      x.rail_d[1] += t.right * s.ud[t.input];
    }
  }
  const internal::TableBlend tb = internal::PickTables(*table_, gauge_tables_, frame.gauge_widening_m);
  auto constants = [&](int k) {
    return Constants{*tb.table[k], p_, r0_, l_, z_centre_, speed, springs, frame.curvature_1_per_m, tb.half_residual[k]};
  };
  ProfileContactEvaluation out;
  LocalForces<double> q = ContactForces(constants(0), x, &out);
  if (tb.n == 2) {
    ProfileContactEvaluation other;
    q = Blend(q, ContactForces(constants(1), x, &other), tb.weight[0], tb.weight[1]);
    out = internal::BlendEvaluations(out, other, tb.weight[0], tb.weight[1]);
  }
  if (f) {
    const double i0_omega = p_.spin_inertia_kg_m2 * speed / r0_;
    (*f)[ix.y] += q.q_y;
    (*f)[ix.yaw] += q.q_yaw - i0_omega * theta_d;
    if (ix.x >= 0) (*f)[ix.x] += q.q_x;
    if (ix.pitch >= 0) (*f)[ix.pitch] += q.q_pitch;
    if (springs || p_.supports_static_load) {
      // Total loads, or increments Q_σ − Q (the static Q cancels in the roll moment).
      const double q_static = p_.supports_static_load ? 0.0 : p_.wheel_load_n;
      if (ix.z >= 0) (*f)[ix.z] += q.load[0] + q.load[1] - 2.0 * q_static + q.q_z_creep;
      if (ix.roll >= 0) (*f)[ix.roll] += l_ * (q.load[0] - q.load[1]);
    }
    if (ix.roll >= 0) {
      (*f)[ix.yaw] += -i0_omega * s.qd[ix.roll];
      (*f)[ix.roll] += i0_omega * (x.psi_d + speed * frame.curvature_1_per_m) + q.q_roll;
    }
  }
  return out;
}

bool ProfileWheelsetContact::AddJacobians(const Vehicle& v, const ElementState& s,
                                          ForceJacobians* jac) const {
  if (p_.law == contact::CreepLaw::kPolach || !p_.analytic_jacobian) return false;   // differenced
  WheelsetDofs ix;
  double theta = 0.0, theta_d = 0.0;
  Prepare(v, s, &ix, &theta, &theta_d);
  const CurveBodyFrame& frame = v.Frame(wheelset_, s);
  const double speed = s.speed_mps;
  const double delta_a = alignment_ >= 0 ? s.u[alignment_] : 0.0;
  const double delta_a_d = alignment_ >= 0 ? s.ud[alignment_] : 0.0;
  const bool springs = HasSprings(ix);
  auto seed = [](double value, int k) { return Ad(value, kNumLocal, k); };
  LocalState<Ad> x;
  x.y_r = seed(s.q[ix.y] + r0_ * theta - delta_a, kYr);
  x.v_c = seed(s.qd[ix.y] + (ix.roll >= 0 ? 0.0 : r0_ * theta_d), kVc);
  x.psi = seed(s.q[ix.yaw], kPsi);
  x.psi_d = seed(s.qd[ix.yaw], kPsiD);
  x.psi_r = seed(s.q[ix.yaw] - delta_a_d / speed, kPsiR);
  x.x_d = seed(ValueOrZero(s.qd, ix.x), kXd);
  x.pitch_d = seed(ValueOrZero(s.qd, ix.pitch), kPitchD);
  x.z = seed(ValueOrZero(s.q, ix.z), kZ);
  x.roll = seed(ValueOrZero(s.q, ix.roll), kRoll);
  x.y_r_d = seed(s.qd[ix.y] + r0_ * theta_d - delta_a_d, kYrD);
  x.z_d = seed(ValueOrZero(s.qd, ix.z), kZd);
  x.roll_d = seed(ValueOrZero(s.qd, ix.roll), kRollD);
  double rail[2] = {0.0, 0.0}, rail_d[2] = {0.0, 0.0};
  if (springs) {
    for (const WheelsetTrackTerms::RailTerm& t : terms_.rail) {
      rail[0] += t.left * s.u[t.input];
      rail[1] += t.right * s.u[t.input];
      rail_d[0] += t.left * s.ud[t.input];
      rail_d[1] += t.right * s.ud[t.input];
    }
  }
  x.rail[0] = seed(rail[0], kRailL);
  x.rail[1] = seed(rail[1], kRailR);
  x.rail_d[0] = seed(rail_d[0], kRailLD);
  x.rail_d[1] = seed(rail_d[1], kRailRD);
  const internal::TableBlend tb = internal::PickTables(*table_, gauge_tables_, frame.gauge_widening_m);
  auto constants = [&](int k) {
    return Constants{*tb.table[k], p_, r0_, l_, z_centre_, speed, springs, frame.curvature_1_per_m, tb.half_residual[k]};
  };
  LocalForces<Ad> q = ContactForces(constants(0), x, nullptr);
  if (tb.n == 2) q = Blend(q, ContactForces(constants(1), x, nullptr), tb.weight[0], tb.weight[1]);
  // Chain rule from the local variables to q, q̇, u, u̇ (file comment: y_r, v_c, ψ_r).
  auto add = [&](int row, const Gradient& g) {
    jac->dq(row, ix.y) += g[kYr];
    jac->dqd(row, ix.y) += g[kVc] + g[kYrD];
    jac->dq(row, ix.yaw) += g[kPsi] + g[kPsiR];
    jac->dqd(row, ix.yaw) += g[kPsiD];
    if (ix.x >= 0) jac->dqd(row, ix.x) += g[kXd];
    if (ix.pitch >= 0) jac->dqd(row, ix.pitch) += g[kPitchD];
    if (ix.z >= 0) {
      jac->dq(row, ix.z) += g[kZ];
      jac->dqd(row, ix.z) += g[kZd];
    }
    if (ix.roll >= 0) {
      jac->dq(row, ix.roll) += g[kRoll];
      jac->dqd(row, ix.roll) += g[kRollD];
    }
    const double vc_theta = ix.roll >= 0 ? 0.0 : 1.0;   // ∂v_c/∂(r0 θ̇)
    for (const auto& [input, c] : terms_.roll) {
      jac->du(row, input) += g[kYr] * r0_ * c;
      jac->dud(row, input) += (vc_theta * g[kVc] + g[kYrD]) * r0_ * c;
    }
    if (alignment_ >= 0) {
      jac->du(row, alignment_) += -g[kYr];
      jac->dud(row, alignment_) += -g[kPsiR] / speed - g[kYrD];
    }
    if (springs) {
      for (const WheelsetTrackTerms::RailTerm& t : terms_.rail) {
        jac->du(row, t.input) += g[kRailL] * t.left + g[kRailR] * t.right;
        jac->dud(row, t.input) += g[kRailLD] * t.left + g[kRailRD] * t.right;
      }
    }
  };
  add(ix.y, q.q_y.derivatives());
  add(ix.yaw, q.q_yaw.derivatives());
  if (ix.x >= 0) add(ix.x, q.q_x.derivatives());
  if (ix.pitch >= 0) add(ix.pitch, q.q_pitch.derivatives());
  const Gradient dl = q.load[0].derivatives(), dr = q.load[1].derivatives();
  if ((springs || p_.supports_static_load) && ix.z >= 0) add(ix.z, dl + dr + q.q_z_creep.derivatives());
  if (ix.roll >= 0) add(ix.roll, (springs ? l_ * (dl - dr) : Gradient::Zero().eval()) + q.q_roll.derivatives());
  // Gyroscopic terms: Q_ψ −= I0 Ω (θ̇ + φ̇), Q_φ += I0 Ω ψ̇.
  const double i0_omega = p_.spin_inertia_kg_m2 * speed / r0_;
  for (const auto& [input, c] : terms_.roll) jac->dud(ix.yaw, input) += -i0_omega * c;
  if (ix.roll >= 0) {
    jac->dqd(ix.yaw, ix.roll) += -i0_omega;
    jac->dqd(ix.roll, ix.yaw) += i0_omega;
  }
  return true;
}

void ProfileWheelsetContact::SetGaugeWideningTables(std::vector<contact::GaugeWideningTable> tables) {
  std::sort(tables.begin(), tables.end(),
            [](const contact::GaugeWideningTable& a, const contact::GaugeWideningTable& b) {
              return a.widening_m < b.widening_m;
            });
  for (std::size_t k = 0; k < tables.size(); ++k) {
    const contact::GaugeWideningTable& g = tables[k];
    auto fail = [&](const std::string& why) {
      throw std::invalid_argument(fmt::format("{}: the table of the gauge widened by {:.4g} mm: {}", context_,
                                              1e3 * g.widening_m, why));
    };
    if (!std::isfinite(g.widening_m) || g.widening_m == 0.0) fail("the widening must be finite and not 0");
    if (k > 0 && g.widening_m == tables[k - 1].widening_m) fail("given twice");
    if (!g.table) fail("no table");
    if (g.table->status() != core::SolveStatus::kSuccess) fail("it failed (" + g.table->message() + ")");
    const contact::CombinedElasticity a = contact::CombinedElasticConstants(g.table->options().kalker),
                                      b = contact::CombinedElasticConstants(table_->options().kalker);
    if (g.table->reference_normal_load_n() != table_->reference_normal_load_n() ||
        g.table->options().kalker.kalker_factor != table_->options().kalker.kalker_factor ||
        a.shear_modulus_pa != b.shear_modulus_pa || a.poisson_ratio != b.poisson_ratio) {
      fail("its reference load or elastic constants differ from the nominal table's");
    }
  }
  gauge_tables_ = std::move(tables);
}

void ProfileWheelsetContact::AddForces(const Vehicle& v, const ElementState& s,
                                       Eigen::VectorXd* f) const {
  Compute(v, s, f);
}

ProfileContactEvaluation ProfileWheelsetContact::Evaluate(const Vehicle& v,
                                                          const ElementState& s) const {
  return Compute(v, s, nullptr);
}

}  // namespace railfreq::model
