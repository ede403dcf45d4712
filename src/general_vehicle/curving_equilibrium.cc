#include "railfreq/general_vehicle/curving_equilibrium.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "railfreq/core/numerical_error.h"
#include "railfreq/linearize/linearize.h"
#include "railfreq/linearize/static_equilibrium.h"
#include "railfreq/model/profile_wheelset_contact.h"

namespace railfreq::general_vehicle {
namespace {

using model::Axis;

struct ContactOf {
  const model::ProfileWheelsetContact* element;
  int body;
  std::array<double, 2> flange_angle_rad;   // each wheel's steepest contact angle in the table
};

std::vector<ContactOf> ProfileContacts(const model::Vehicle& v) {
  std::vector<ContactOf> out;
  for (const auto& e : v.elements()) {
    const auto* c = dynamic_cast<const model::ProfileWheelsetContact*>(e.get());
    if (!c) continue;
    ContactOf k{c, c->wheelset(), {0.0, 0.0}};
    const double y_max = c->table().half_range_m();
    for (int i = 0; i <= 400; ++i) {
      const contact::ContactTableSample t = c->table().Evaluate(-y_max + 2.0 * y_max * i / 400.0);
      for (int side = 0; side < 2; ++side) {
        k.flange_angle_rad[side] = std::max(k.flange_angle_rad[side], t.wheel[side].contact_angle_rad);
      }
    }
    out.push_back(k);
  }
  return out;
}

CurvingContact ContactOfPatch(const model::ProfileContactPatchState& w) {
  CurvingContact c;
  c.kind = w.kind == 1 ? "flange" : "tread";
  c.normal_n = w.normal_force_n;
  c.contact_angle_rad = w.contact_angle_rad;
  c.rolling_radius_m = w.rolling_radius_m;
  c.creepage_long = w.xi;
  c.creepage_lat = w.eta;
  c.spin_1_per_m = w.phi_per_m;
  c.creep_long_n = w.fx_n;
  c.creep_lat_n = w.ft_n;
  c.saturation = w.saturation;
  return c;
}

void FillWheelsets(const model::Vehicle& v, const std::vector<ContactOf>& contacts,
                   const linearize::StaticEquilibrium& eq, CurvingEquilibrium* out) {
  const Eigen::VectorXd u = Eigen::VectorXd::Zero(v.num_inputs());
  const model::ElementState s{eq.q, eq.qd, u, u, out->curve.speed_mps};
  const double kappa = v.curvature_1_per_m();
  for (const ContactOf& c : contacts) {
    const model::ProfileContactEvaluation e = c.element->Evaluate(v, s);
    CurvingWheelset w;
    w.name = v.body(c.body).name;
    w.x_m = v.body(c.body).position_m.x();
    w.lateral_shift_m = e.y_r_m;
    w.yaw_rad = eq.q[v.BodyDof(c.body, Axis::kYaw)];
    const int pitch = v.BodyDof(c.body, Axis::kPitch);
    w.pitch_rate_rad_s = pitch >= 0 ? eq.qd[pitch] : 0.0;
    double sum_fy = 0.0;
    for (int side = 0; side < 2; ++side) {
      const model::ProfileWheelContactState& ws = e.wheel[side];
      const double sign = side == 0 ? 1.0 : -1.0;
      CurvingWheel& wheel = w.wheels[side];
      wheel.side = side == 0 ? "left" : "right";
      wheel.outer = (kappa > 0.0 && side == 1) || (kappa < 0.0 && side == 0);
      wheel.q_n = ws.vertical_force_n;   // the rail's whole vertical force on the wheel
      wheel.lateral_on_wheel_n = e.LateralForceOnWheel(side);
      wheel.y_n = -sign * wheel.lateral_on_wheel_n;
      wheel.longitudinal_n = ws.fx_n;
      for (int k = 0; k < ws.num_patches; ++k) {   // the patches carrying load
        if (ws.patch[k].active && (ws.patch[k].wheel_load_n > 0.0 || ws.num_patches == 1)) {
          wheel.contacts.push_back(ContactOfPatch(ws.patch[k]));
        }
      }
      if (wheel.contacts.empty()) wheel.contacts.push_back(ContactOfPatch(ws.patch[0]));   // lifted
      sum_fy += wheel.lateral_on_wheel_n;
    }
    // The force on the track is −Σ F_y; the outside is −y in a left curve (and on straight
    // track), +y in a right one.
    w.sum_y_n = kappa < 0.0 ? -sum_fy : sum_fy;
    for (int side = 0; side < 2; ++side) {
      const CurvingWheel& h = w.wheels[side];
      if (!(h.q_n > 0.0)) {
        out->notes.push_back(fmt::format("{} {} wheel lifted (Q = 0): beyond this the vehicle overturns; "
                                         "the state is not physical", w.name, h.side));
        continue;
      }
      // Nadal's flange-climb limit at the flange's steepest contact angle (at a smaller angle
      // a flange root contact always has Y/Q above Nadal's value of its own angle).
      const double flange = c.flange_angle_rad[side];
      const double t = std::tan(flange), mu = out->friction_coefficient;
      const double nadal = (t - mu) / (1.0 + mu * t);
      if (h.y_n / h.q_n > nadal) {
        out->notes.push_back(fmt::format("{} {} wheel: Y/Q = {:.3f} above Nadal's limit {:.3f} (flange angle {:.1f} "
                                         "deg, mu = {:.2f}): the flange would climb (derailment)",
                                         w.name, h.side, h.y_n / h.q_n, nadal, flange * 180.0 / M_PI, mu));
      }
    }
    if (!e.inside_table) {
      out->notes.push_back(fmt::format("{}: lateral shift {:.2f} mm beyond the contact table; the "
                                       "edge spring carries {:.3g} N",
                                       w.name, 1e3 * e.y_r_m, e.edge_force_n));
    }
    out->wheelsets.push_back(w);
  }
}

}  // namespace

// The heaviest body's x that is not a wheelset's.
int SpeedHoldingDof(const GeneralVehicle& gv) {
  const model::Vehicle& v = gv.vehicle;
  int best = -1;
  double mass = 0.0;
  for (int b = 0; b < static_cast<int>(v.bodies().size()); ++b) {
    const int x = v.BodyDof(b, Axis::kX);
    if (x < 0) continue;
    if (std::find(gv.wheelset_dofs.begin(), gv.wheelset_dofs.end(), x) != gv.wheelset_dofs.end()) continue;
    if (v.body(b).mass_kg > mass) {
      mass = v.body(b).mass_kg;
      best = x;
    }
  }
  return best;
}

model::SteadyCurve CurveCase::Curve() const {
  model::SteadyCurve c;
  c.curvature_1_per_m = (radius_m == 0.0 || std::isinf(radius_m)) ? 0.0 : 1.0 / radius_m;
  c.cant_m = cant_m;
  c.rail_distance_m = rail_distance_m;
  return c;
}

model::Vehicle VehicleInCurve(const GeneralVehicle& vehicle, const CurveCase& curve) {
  model::Vehicle v = vehicle.vehicle;
  v.SetSteadyCurve(curve.Curve());
  return v;
}

CurvingEquilibrium SolveCurvingEquilibrium(const GeneralVehicle& gv, const CurveCase& curve) {
  if (!(curve.speed_mps > 0.0) || !std::isfinite(curve.speed_mps)) {
    throw std::invalid_argument(fmt::format("curving: the speed must be > 0, got {}", curve.speed_mps));
  }
  if (std::isnan(curve.radius_m) || (curve.radius_m != 0.0 && std::abs(curve.radius_m) < 1.0)) {
    throw std::invalid_argument(fmt::format("curving: the radius must be at least 1 m, got {}", curve.radius_m));
  }
  const char* why = "";
  if (!curve.Curve().IsValid(&why)) throw std::invalid_argument(fmt::format("curving: {}", why));
  CurvingEquilibrium out;
  out.curve = curve;
  const model::Vehicle straight = gv.vehicle;
  const std::vector<ContactOf> contacts = ProfileContacts(straight);
  if (!contacts.empty()) out.friction_coefficient = contacts.front().element->parameters().friction_coefficient;
  if (contacts.empty()) {
    throw std::invalid_argument(
        "curving needs the nonlinear profile contact: give every wheelset a CONTACT of TYPE=PROFILE");
  }
  linearize::StaticEquilibriumOptions o;
  o.speed_mps = curve.speed_mps;
  o.held_dofs = gv.blocked_dofs;
  const int speed_dof = SpeedHoldingDof(gv);
  if (speed_dof >= 0) {
    o.held_dofs.push_back(speed_dof);
    out.held_dof = straight.dofs()[speed_dof].name;
  }
  for (const ContactOf& c : contacts) {
    const int pitch = straight.BodyDof(c.body, Axis::kPitch);
    if (pitch >= 0) o.rate_dofs.push_back(pitch);
  }
  const model::SteadyCurve target = curve.Curve();
  linearize::StaticEquilibrium eq;
  model::Vehicle v = straight;
  // A given start at the full curve first; then continuation: 1, 4, 16 steps from straight.
  auto solve = [&](const model::Vehicle& base) {
    v = base;
    if (curve.q_start.size() == base.num_dofs() && curve.qd_start.size() == base.num_dofs()) {
      o.q_start = curve.q_start;
      o.qd_start = curve.qd_start;
      v.SetSteadyCurve(target);
      eq = linearize::SolveStaticEquilibrium(v, o);
      out.continuation_steps = 0;
      if (eq.status == core::SolveStatus::kSuccess) return;
    }
    for (int steps : {1, 4, 16}) {
      o.q_start = Eigen::VectorXd();
      o.qd_start = Eigen::VectorXd();
      bool ok = true;
      for (int k = 1; k <= steps && ok; ++k) {
        model::SteadyCurve c = target;
        c.curvature_1_per_m = target.curvature_1_per_m * k / steps;
        c.cant_m = target.cant_m * k / steps;
        v.SetSteadyCurve(c);
        eq = linearize::SolveStaticEquilibrium(v, o);
        ok = eq.status == core::SolveStatus::kSuccess;
        o.q_start = eq.q;
        o.qd_start = eq.qd;
      }
      out.continuation_steps = steps;
      if (ok) return;
    }
  };
  solve(straight);
  // The last resort with FASTSIM: its contacts' tangents by central differences
  // (ProfileWheelsetContactParameters::analytic_jacobian says why); the forces are the same.
  if (eq.status != core::SolveStatus::kSuccess) {
    model::Vehicle differenced = straight;
    bool any = false;
    for (std::size_t i = 0; i < straight.elements().size(); ++i) {
      const auto* c = dynamic_cast<const model::ProfileWheelsetContact*>(straight.elements()[i].get());
      if (!c || c->parameters().law != contact::CreepLaw::kFastsim || !c->parameters().analytic_jacobian) continue;
      model::ProfileWheelsetContactParameters p = c->parameters();
      p.analytic_jacobian = false;
      differenced.ReplaceElement(i, c->WithParameters(p));
      any = true;
    }
    if (any) {
      const std::string first = eq.message;
      solve(differenced);
      if (eq.status == core::SolveStatus::kSuccess) {
        out.notes.push_back(fmt::format(
            "Newton converged with the FASTSIM contacts' tangents by central differences (with FASTSIM's "
            "exact tangent: {})", first));
      }
    }
  }
  if (eq.status != core::SolveStatus::kSuccess) {
    throw core::NumericalError(
        eq.status, fmt::format("no quasi-static curving state at R = {} m, h = {} m, V = {} m/s (cant "
                               "deficiency {:.0f} mm, lateral acceleration {:.3g} m/s2; beyond the "
                               "creep forces' saturation a wheelset slides and nothing holds it): {}",
                               curve.radius_m, curve.cant_m, curve.speed_mps,
                               1e3 * target.CantDeficiencyM(curve.speed_mps, straight.gravity_mps2()),
                               target.Acceleration(curve.speed_mps, straight.gravity_mps2())[0], eq.message));
  }
  out.iterations = eq.iterations;
  out.residual = eq.residual_norm;
  out.q = eq.q;
  out.qd = eq.qd;
  out.cant_deficiency_m = target.CantDeficiencyM(curve.speed_mps, v.gravity_mps2());
  out.lateral_acceleration_mps2 = target.Acceleration(curve.speed_mps, v.gravity_mps2())[0];
  if (speed_dof >= 0) out.traction_n = -eq.residual[speed_dof];
  for (int b = 0; b < static_cast<int>(v.bodies().size()); ++b) {
    const int y = v.BodyDof(b, Axis::kY), yaw = v.BodyDof(b, Axis::kYaw);
    out.body_shift.emplace_back(v.body(b).name, Eigen::Vector2d(y >= 0 ? eq.q[y] : 0.0,
                                                                yaw >= 0 ? eq.q[yaw] : 0.0));
  }
  for (const linearize::UnsupportedDirection& u : eq.unsupported) {
    out.notes.push_back(fmt::format("{}: no stiffness and no load (neutral, left at rest)",
                                    v.dofs()[u.dof].name));
  }
  FillWheelsets(v, contacts, eq, &out);
  return out;
}

linearize::LinearSystem LinearSystemInCurve(const GeneralVehicle& vehicle, const CurveCase& curve,
                                            const SystemReduction& reduction, CurvingEquilibrium* state) {
  CurvingEquilibrium eq = SolveCurvingEquilibrium(vehicle, curve);
  linearize::LinearizeOptions o = linearize::LinearizeOptions::AtSpeed(curve.speed_mps);
  o.q0 = eq.q;
  o.qd0 = eq.qd;
  linearize::LinearSystem s = ReduceSystem(vehicle, linearize::Linearize(VehicleInCurve(vehicle, curve), o), reduction);
  if (state) *state = std::move(eq);
  return s;
}

}  // namespace railfreq::general_vehicle
