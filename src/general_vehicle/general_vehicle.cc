#include "railfreq/general_vehicle/general_vehicle.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <memory>
#include <stdexcept>

#include <fmt/format.h>

#include "railfreq/contact/contact_geometry.h"
#include "railfreq/contact/creep_coefficients.h"
#include "railfreq/contact/hertz.h"
#include "railfreq/core/numerical_error.h"
#include "railfreq/deck/deck_error.h"
#include "railfreq/model/profile_wheelset_contact.h"
#include "railfreq/general_vehicle/vehicle_equilibrium.h"

namespace railfreq::general_vehicle {
namespace {

using model::Axis;

analysis::BodyRole Role(VehicleBodyRole r) {
  switch (r) {
    case VehicleBodyRole::kCarBody: return analysis::BodyRole::kCarBody;
    case VehicleBodyRole::kBogie: return analysis::BodyRole::kBogie;
    case VehicleBodyRole::kWheelset: return analysis::BodyRole::kWheelset;
    case VehicleBodyRole::kOther: return analysis::BodyRole::kOther;
  }
  return analysis::BodyRole::kOther;
}

// The contact parameters of one specification at wheel load q.
GeneralContact ResolveContact(const VehicleContactInput& ci, double q, bool from_masses,
                              const GeneralVehicleOptions& options) {
  GeneralContact gc;
  gc.name = ci.name;
  gc.wheel_load_n = q;
  gc.load_from_masses = from_masses;
  model::WheelsetContactParameters& p = gc.parameters;
  double approach_m = 0.0;
  if (ci.type == VehicleContactInput::Type::kConical) {
    p.rolling_radius_m = ci.rolling_radius_m;
    p.conicity = ci.conicity;
    p.contact_half_distance_m = ci.contact_half_distance_m;
    contact::ContactRadii radii;
    radii.wheel_rolling_radius_m = ci.rolling_radius_m;
    radii.rail_profile_radius_m = ci.rail_head_radius_m;
    const contact::HertzContact hz =
        contact::SolveHertz(contact::RelativeCurvaturesFromRadii(radii), q);
    approach_m = hz.approach_m;
    if (ci.f11_n) {
      p.f11_n = *ci.f11_n;
      p.f22_n = *ci.f22_n;
      p.f23_nm = ci.f23_nm.value_or(0.0);
      p.f33_nm2 = ci.f33_nm2.value_or(0.0);
      gc.description = fmt::format("conical wheels, λ = {:.4g} given; creep coefficients given",
                                   ci.conicity);
    } else {
      const contact::CreepCoefficients f = contact::KalkerCreepCoefficients(hz);
      p.f11_n = f.f11_n;
      p.f22_n = f.f22_n;
      p.f23_nm = f.f23_nm;
      p.f33_nm2 = f.f33_nm2;
      gc.description = fmt::format(
          "conical wheels, λ = {:.4g} given; Kalker's creep coefficients for the Hertz ellipse "
          "a = {:.2f} mm, b = {:.2f} mm (wheel radius {:.3g} m on a rail crown of {:.3g} m, "
          "Q = {:.1f} kN)",
          ci.conicity, hz.a_m * 1e3, hz.b_m * 1e3, ci.rolling_radius_m, ci.rail_head_radius_m,
          q * 1e-3);
    }
    p.gravitational_stiffness_n_per_m = ci.gravitational_stiffness_n_per_m.value_or(0.0);
  } else {
    const linearize::ProfileContactSettings& pc = *ci.profile;
    linearize::QuasiLinearContactOptions o;
    o.method = pc.method;
    o.amplitude_m = pc.amplitude_m;
    o.vertical_wheel_load_n = q;
    o.threads = options.contact_table_threads;
    o.table_cache = options.contact_table_cache;
    gc.quasi_linear = linearize::QuasiLineariseContact(contact::ContactGeometry(pc.setup), o);
    if (gc.quasi_linear->status != core::SolveStatus::kSuccess) {
      throw core::NumericalError(gc.quasi_linear->status, gc.quasi_linear->message);
    }
    p = gc.quasi_linear->parameters;
    approach_m = 0.5 * (gc.quasi_linear->patch[0].approach_m + gc.quasi_linear->patch[1].approach_m);
    gc.description = gc.quasi_linear->description;
  }
  p.f11_n *= ci.creep_factor;
  p.f22_n *= ci.creep_factor;
  p.f23_nm *= ci.creep_factor;
  p.f33_nm2 *= ci.creep_factor;
  if (ci.creep_factor != 1.0) {
    gc.description += fmt::format("; creep coefficients × {:.4g}", ci.creep_factor);
  }
  p.gravitational_yaw_stiffness_nm_per_rad = ci.gravitational_yaw_stiffness_nm_per_rad;
  // Hertz: δ ∝ N^(2/3), so dN/dδ = 1.5 N/δ.
  p.normal_contact_stiffness_n_per_m =
      ci.normal_stiffness_n_per_m.value_or(approach_m > 0.0 ? 1.5 * q / approach_m : 0.0);
  p.normal_contact_damping_n_s_per_m = ci.normal_damping_n_s_per_m;
  // The contact-angle spin σ (model/wheelset_contact.h): 0 for a cone on knife-edge rails,
  // from the table for profiles; SPINCREEP=OFF removes it.
  gc.contact_angle_spin = ci.contact_angle_spin;
  if (!ci.contact_angle_spin) {
    p.contact_angle_spin_slope_per_m2 = 0.0;
    gc.description += "; contact-angle spin off (SPINCREEP=OFF)";
  } else if (ci.type == VehicleContactInput::Type::kProfile) {
    gc.description += fmt::format("; contact-angle spin sigma = {:.4g} 1/m2",
                                  p.contact_angle_spin_slope_per_m2);
  } else {
    gc.description += "; contact-angle spin: none for a cone on knife-edge rails";
  }
  return gc;
}

// The nominal rolling radius of a contact specification (m), without linearising it.
double NominalRadius(const VehicleContactInput& ci) {
  if (ci.type == VehicleContactInput::Type::kConical) return ci.rolling_radius_m;
  return 0.5 * (ci.profile->setup.nominal_radius_left_m + ci.profile->setup.nominal_radius_right_m);
}

const std::vector<Axis> kAllAxes = {Axis::kX, Axis::kY, Axis::kZ, Axis::kRoll, Axis::kPitch, Axis::kYaw};

class Builder {
 public:
  /// static_model: every body with all six axes, no contact elements, no BLOCK (the static
  /// model of vehicle_equilibrium.h); otherwise the analysis model, at `equilibrium` if given.
  Builder(const VehicleInputs& in, const GeneralVehicleOptions& options, bool static_model,
          const VehicleEquilibrium* equilibrium)
      : in_(in), options_(options), static_model_(static_model), eq_(equilibrium) {}

  GeneralVehicle Build() {
    int num_wheelsets = 0;
    for (const VehicleBodyInput& b : in_.bodies) {
      out_.total_mass_kg += b.mass_kg;
      if (b.role == VehicleBodyRole::kWheelset) ++num_wheelsets;
    }
    const double q_masses =
        num_wheelsets > 0 ? in_.gravity_mps2 * out_.total_mass_kg / (2.0 * num_wheelsets) : 0.0;
    std::map<std::string, int> contact_index;
    if (!static_model_) ResolveContacts(q_masses, &contact_index);
    model::Vehicle& v = out_.vehicle;
    for (size_t i = 0; i < in_.bodies.size(); ++i) {
      const VehicleBodyInput& b = in_.bodies[i];
      Eigen::Vector3d pos = eq_ ? eq_->body_position_m.at(i) : b.position_m;
      GeneralContact* gc = nullptr;
      if (b.role == VehicleBodyRole::kWheelset) {
        if (static_model_) {
          if (std::isnan(pos.z())) pos.z() = NominalRadius(ContactInput(b.contact));
        } else {
          gc = &out_.contacts.at(contact_index.at(ContactKey(b)));
          if (std::isnan(pos.z())) pos.z() = gc->parameters.rolling_radius_m;
        }
      }
      int index = 0;
      try {
        index = v.AddRigidBody(b.name, b.mass_kg, b.inertia_kg_m2, pos,
                               static_model_ ? kAllAxes : b.dofs);
        if (!b.products_kg_m2.isZero(0.0)) v.SetInertiaProducts(index, b.products_kg_m2);
        if (b.role == VehicleBodyRole::kWheelset) v.SetSpinningAxle(index);
      } catch (const std::invalid_argument& e) {
        throw deck::DeckError(b.where, b.role == VehicleBodyRole::kWheelset ? "WHEELSET" : "BODY",
                              "", e.what());
      }
      body_[b.name] = index;
      out_.body_index.push_back(index);
      if (static_model_ && b.role == VehicleBodyRole::kWheelset) {
        for (int a = 0; a < 6; ++a) out_.wheelset_dofs.push_back(v.BodyDof(index, static_cast<Axis>(a)));
      }
      if (gc) {
        gc->wheelsets.push_back(b.name);
        model::WheelsetContactParameters p = gc->parameters;
        if (eq_) p.static_wheel_load_n = StaticWheelLoads(i, p.contact_half_distance_m);
        p.spin_inertia_kg_m2 = b.spin_inertia_kg_m2 >= 0.0 ? b.spin_inertia_kg_m2 : b.inertia_kg_m2.y();
        const bool has_lateral = v.BodyDof(index, Axis::kY) >= 0 && v.BodyDof(index, Axis::kYaw) >= 0;
        if (!has_lateral) {
          throw deck::DeckError(b.where, "WHEELSET", "DOF",
                                "a wheelset needs its lateral (y) and yaw DOFs for the contact");
        }
        try {
          GeneralWheelsetInputs ti;
          ti.wheelset = b.name;
          ti.x_m = pos.x();
          ti.vertical = v.AddTrackInput(b.name + ".vertical", pos.x(), Axis::kZ);
          ti.alignment = v.AddTrackInput(b.name + ".alignment", pos.x(), Axis::kY);
          ti.cross_level = v.AddTrackInput(b.name + ".cross_level", pos.x(), Axis::kRoll);
          ti.vertical_acts = p.normal_contact_stiffness_n_per_m > 0.0 &&
                             (v.BodyDof(index, Axis::kZ) >= 0 || v.BodyDof(index, Axis::kRoll) >= 0);
          out_.track_inputs.push_back(ti);
          const VehicleContactInput& ci = ContactInput(b.contact);
          if (options_.nonlinear_profile_contact && ci.type == VehicleContactInput::Type::kProfile) {
            if (!gc->table) {
              gc->table = std::make_shared<const contact::ContactLookupTable>(
                  contact::ContactLookupTable::Compute(contact::ContactGeometry(ci.profile->setup)));
              if (gc->table->status() != core::SolveStatus::kSuccess) {
                throw core::NumericalError(gc->table->status(), gc->table->message());
              }
            }
            const bool widened = options_.min_gauge_widening_m != 0.0 || options_.max_gauge_widening_m != 0.0;
            if (widened && gc->gauge_tables.empty()) {
              gc->gauge_tables = contact::ComputeGaugeWideningTables(
                  ci.profile->setup, std::min(0.0, options_.min_gauge_widening_m),
                  std::max(0.0, options_.max_gauge_widening_m), gc->table->options(),
                  options_.contact_table_threads);
            }
            model::ProfileWheelsetContactParameters np;
            np.wheel_load_n = gc->wheel_load_n;
            np.friction_coefficient = options_.friction_coefficient;
            np.law = options_.creep_law;
            np.fastsim_grid = options_.fastsim_grid;
            np.creep_factor = ci.creep_factor;
            np.contact_angle_spin = options_.contact_angle_spin && ci.contact_angle_spin;
            np.spin_inertia_kg_m2 = p.spin_inertia_kg_m2;
            np.normal_contact_stiffness_n_per_m = p.normal_contact_stiffness_n_per_m;
            np.normal_contact_damping_n_s_per_m = p.normal_contact_damping_n_s_per_m;
            np.supports_static_load = eq_ != nullptr;
            np.two_point_contact = ci.two_point;
            auto contact = std::make_shared<model::ProfileWheelsetContact>(
                b.name + ".contact", index, ti.alignment, ti.cross_level, gc->table, np);
            contact->SetVerticalProfileInput(ti.vertical);
            if (!gc->gauge_tables.empty()) contact->SetGaugeWideningTables(gc->gauge_tables);
            v.AddElement(contact);
          } else {
            auto contact = std::make_shared<model::WheelsetContact>(
                b.name + ".contact", index, ti.alignment, ti.cross_level, p);
            contact->SetVerticalProfileInput(ti.vertical);
            v.AddElement(contact);
          }
        } catch (const std::invalid_argument& e) {
          throw deck::DeckError(b.contact_where, "WHEELSET", "CONTACT", e.what());
        }
        for (int a = 0; a < 6; ++a) {
          const int d = v.BodyDof(index, static_cast<Axis>(a));
          if (d >= 0) out_.wheelset_dofs.push_back(d);
        }
      }
    }
    for (const VehicleElementInput& e : in_.elements) AddElement(e);
    if (static_model_) {
      v.SetGravity(in_.gravity_mps2);
      return std::move(out_);
    }
    if (eq_) ApplyEquilibrium();
    for (const VehicleBlockInput& b : in_.blocks) {
      const int body = body_.at(b.body);
      for (Axis a : b.axes) {
        const int d = v.BodyDof(body, a);
        if (d < 0) {
          throw deck::DeckError(b.where, "BLOCK", "",
                                fmt::format("body '{}' has no active {} DOF to block", b.body,
                                            model::AxisName(a)));
        }
        if (std::find(out_.blocked_dofs.begin(), out_.blocked_dofs.end(), d) == out_.blocked_dofs.end()) {
          out_.blocked_dofs.push_back(d);
        }
      }
      if (static_cast<int>(out_.blocked_dofs.size()) == v.num_dofs()) {
        // Nothing would be left to analyse or integrate (an empty system has no modes,
        // responses or states): refused at the card that removed the last DOF.
        throw deck::DeckError(b.where, "BLOCK", "",
                              fmt::format("this BLOCK removes {}: nothing is left to analyse "
                                          "(unblock at least one)",
                                          v.num_dofs() == 1 ? std::string("the model's only DOF")
                                                            : fmt::format("the last of the model's {} DOFs",
                                                                          v.num_dofs())));
      }
    }
    BuildLabeling();
    return std::move(out_);
  }

 private:
  const VehicleContactInput& ContactInput(const std::string& name) const {
    for (const VehicleContactInput& ci : in_.contacts) {
      if (ci.name == name) return ci;
    }
    throw std::out_of_range("no contact '" + name + "'");
  }

  // The mean static wheel load of wheelset body i (N): from the equilibrium, or the masses.
  double EquilibriumLoad(size_t i) const {
    const WheelsetStaticLoad& w = eq_->wheelsets.at(wheelset_slot_.at(i));
    return 0.5 * (w.wheel_load_n[0] + w.wheel_load_n[1]);
  }

  std::array<double, 2> StaticWheelLoads(size_t i, double half_distance_m) const {
    const WheelsetStaticLoad& w = eq_->wheelsets.at(wheelset_slot_.at(i));
    const double mean = 0.5 * w.reaction[2], split = w.reaction[3] / (2.0 * half_distance_m);
    return {mean + split, mean - split};
  }

  // A contact specification per distinct wheel load: the deck's name when every wheelset of
  // it carries the same load (or LOAD is given), "<name>@<wheelset>" otherwise.
  std::string ContactKey(const VehicleBodyInput& b) const { return contact_key_.at(b.name); }

  void ResolveContacts(double q_masses, std::map<std::string, int>* index) {
    size_t slot = 0;
    for (size_t i = 0; i < in_.bodies.size(); ++i) {
      if (in_.bodies[i].role == VehicleBodyRole::kWheelset) wheelset_slot_[i] = slot++;
    }
    for (const VehicleContactInput& ci : in_.contacts) {
      std::vector<std::pair<size_t, double>> loads;   // wheelset body, load
      for (size_t i = 0; i < in_.bodies.size(); ++i) {
        const VehicleBodyInput& b = in_.bodies[i];
        if (b.role != VehicleBodyRole::kWheelset || b.contact != ci.name) continue;
        loads.emplace_back(i, ci.wheel_load_n.value_or(eq_ ? EquilibriumLoad(i) : q_masses));
      }
      bool same = true;
      for (const auto& [i, q] : loads) same = same && std::abs(q - loads.front().second) <= 1e-9 * std::abs(q);
      if (loads.empty() || same) {
        const double q = loads.empty() ? ci.wheel_load_n.value_or(q_masses) : loads.front().second;
        (*index)[ci.name] = static_cast<int>(out_.contacts.size());
        out_.contacts.push_back(ResolveContact(ci, q, !ci.wheel_load_n.has_value(), options_));
        if (eq_ && !ci.wheel_load_n) {
          out_.contacts.back().load_from_masses = false;
          out_.contacts.back().load_from_equilibrium = true;
        }
        for (const auto& l : loads) contact_key_[in_.bodies[l.first].name] = ci.name;
        continue;
      }
      for (const auto& [i, q] : loads) {
        const std::string key = ci.name + "@" + in_.bodies[i].name;
        (*index)[key] = static_cast<int>(out_.contacts.size());
        out_.contacts.push_back(ResolveContact(ci, q, false, options_));
        out_.contacts.back().name = key;
        out_.contacts.back().load_from_equilibrium = !ci.wheel_load_n.has_value();
        contact_key_[in_.bodies[i].name] = key;
      }
    }
  }

  // Gravity, the static poses and node values of the equilibrium.
  void ApplyEquilibrium() {
    model::Vehicle& v = out_.vehicle;
    v.SetGravity(eq_->gravity_mps2);
    for (size_t i = 0; i < in_.bodies.size(); ++i) v.SetStaticPose(out_.body_index[i], eq_->body_pose.at(i));
    for (const auto& [name, value] : eq_->dof_static_values) {
      const int d = FindDofIgnoringCase(v, name);
      if (d >= 0 && v.dofs()[d].kind != model::DofKind::kRigid) v.SetStaticValue(d, value);
    }
  }

  // The element's kind builds it (general_vehicle/elements/).
  void AddElement(const VehicleElementInput& e) {
    const ElementBuildContext context(&out_.vehicle, &body_, &out_.linearisation_notes);
    try {
      e.parameters->Build(e, context);
    } catch (const std::invalid_argument& ex) {
      throw deck::DeckError(e.where, e.card, "", ex.what());
    }
  }

  void BuildLabeling() {
    const model::Vehicle& v = out_.vehicle;
    analysis::ModeLabeling& l = out_.labeling;
    std::map<analysis::BodyRole, std::vector<int>> by_role;
    for (size_t i = 0; i < in_.bodies.size(); ++i) {
      const VehicleBodyInput& b = in_.bodies[i];
      analysis::LabelBody lb;
      lb.name = b.name;
      lb.role = Role(b.role);
      const Eigen::Vector3d& p = v.bodies()[out_.body_index[i]].position_m;
      lb.x_m = p.x();
      lb.z_m = p.z();
      l.bodies.push_back(lb);
      by_role[lb.role].push_back(static_cast<int>(i));
    }
    for (auto& [role, list] : by_role) {
      std::stable_sort(list.begin(), list.end(),
                       [&](int a, int b) { return l.bodies[a].x_m > l.bodies[b].x_m; });
      for (size_t k = 0; k < list.size(); ++k) l.bodies[list[k]].ordinal = static_cast<int>(k) + 1;
    }
    // A wheelset belongs to the bogie placed in the same instance, else to none.
    for (size_t i = 0; i < in_.bodies.size(); ++i) {
      if (in_.bodies[i].role != VehicleBodyRole::kWheelset || in_.bodies[i].instance.empty()) continue;
      for (size_t j = 0; j < in_.bodies.size(); ++j) {
        if (in_.bodies[j].role == VehicleBodyRole::kBogie &&
            in_.bodies[j].instance == in_.bodies[i].instance) {
          l.bodies[i].bogie = l.bodies[j].ordinal;
        }
      }
    }
    std::map<int, int> input_of_body;
    for (size_t i = 0; i < out_.body_index.size(); ++i) input_of_body[out_.body_index[i]] = static_cast<int>(i);
    for (const model::Dof& d : v.dofs()) {
      analysis::LabelDof ld;
      ld.name = d.name;
      ld.axis = d.axis;
      ld.rigid = d.kind == model::DofKind::kRigid;
      ld.body = d.body >= 0 ? input_of_body.at(d.body) : -1;
      l.dofs.push_back(ld);
    }
  }

  const VehicleInputs& in_;
  const GeneralVehicleOptions& options_;
  const bool static_model_;
  const VehicleEquilibrium* eq_;
  GeneralVehicle out_;
  std::map<std::string, int> body_;
  std::map<size_t, size_t> wheelset_slot_;           // body input index → wheelset number
  std::map<std::string, std::string> contact_key_;   // wheelset name → contact entry
};

}  // namespace

GeneralVehicle BuildGeneralVehicle(const VehicleInputs& inputs, const GeneralVehicleOptions& options) {
  if (!inputs.static_equilibrium || !(inputs.gravity_mps2 > 0.0)) {
    return Builder(inputs, options, false, nullptr).Build();
  }
  VehicleEquilibrium eq = SolveVehicleEquilibrium(inputs);
  GeneralVehicle gv = Builder(inputs, options, false, &eq).Build();
  // The linearisation point's residual (creep forces at rest need a speed: 1 m/s).
  const model::Vehicle& v = gv.vehicle;
  const Eigen::VectorXd zn = Eigen::VectorXd::Zero(v.num_dofs()), zm = Eigen::VectorXd::Zero(v.num_inputs());
  eq.analysis_residual = v.Forces({zn, zn, zm, zm, 1.0}).cwiseAbs().maxCoeff();
  // Split each wheelset's reaction into its wheels with the contact's ℓ.
  for (WheelsetStaticLoad& w : eq.wheelsets) {
    for (const GeneralContact& c : gv.contacts) {
      if (std::find(c.wheelsets.begin(), c.wheelsets.end(), w.wheelset) == c.wheelsets.end()) continue;
      const double split = w.reaction[3] / (2.0 * c.parameters.contact_half_distance_m);
      w.wheel_load_n = {0.5 * w.reaction[2] + split, 0.5 * w.reaction[2] - split};
    }
  }
  gv.equilibrium = std::move(eq);
  return gv;
}

GeneralVehicle BuildStaticModel(const VehicleInputs& inputs) {
  return Builder(inputs, {}, true, nullptr).Build();
}

analysis::ModeLabeling LabelingFor(const GeneralVehicle& gv, const linearize::LinearSystem& system) {
  analysis::ModeLabeling l;
  l.bodies = gv.labeling.bodies;
  for (const std::string& name : system.dof_names) {
    l.dofs.push_back(gv.labeling.dofs.at(gv.vehicle.DofIndex(name)));
  }
  return l;
}

int FindDofIgnoringCase(const model::Vehicle& v, const std::string& name) {
  auto upper = [](std::string t) {
    for (char& c : t) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return t;
  };
  const std::string u = upper(name);
  for (int i = 0; i < v.num_dofs(); ++i) {
    if (upper(v.dofs()[i].name) == u) return i;
  }
  return -1;
}

}  // namespace railfreq::general_vehicle
