// FRICTION: card, reader, builder (model::DryFriction) and report description.
#include "railfreq/general_vehicle/elements/friction.h"

#include <fmt/format.h>

#include "general_vehicle/internal/element_kind.h"
#include "railfreq/model/dry_friction.h"

namespace railfreq::general_vehicle {
namespace {

using units::Quantity;

void ReadFriction(const internal::ElementCard& k, VehicleElementInput* e) {
  auto p = std::make_shared<FrictionParameters>();
  e->point_m = k.Point();
  p->line = k.AxisOrLine(e->point_m);
  p->friction_force_n = k.Required("F0", Quantity::kForce, "sliding friction force");
  k.CheckNonNegative("F0", p->friction_force_n);
  // V0: a velocity, US in/s (the length unit per second); default 1 mm/s.
  p->regularisation_velocity_mps = k.RealOr("V0", Quantity::kLengthInches, 1e-3);
  k.CheckPositive("V0", p->regularisation_velocity_mps);
  p->stiffness_n_per_m = k.RealOr("K", Quantity::kStiffness, 0.0);
  k.CheckNonNegative("K", p->stiffness_n_per_m);
  k.CheckCoefficient("K", p->stiffness_n_per_m);
  e->parameters = std::move(p);
}

}  // namespace

std::shared_ptr<const ElementParameters> FrictionParameters::Mirrored() const {
  auto m = std::make_shared<FrictionParameters>(*this);
  m->line = line.Mirrored();
  return m;
}

void FrictionParameters::Build(const VehicleElementInput& e, const ElementBuildContext& c) const {
  c.vehicle().AddElement(std::make_shared<model::DryFriction>(
      e.name, c.At(e.body_a, e.point_m), c.At(e.body_b, line.point_b_m), line.direction,
      friction_force_n, regularisation_velocity_mps, stiffness_n_per_m));
  c.Note(fmt::format(
      "FRICTION {}: the linear analyses see the regularised friction F0 tanh(v/v0) as a "
      "viscous damper c = F0/v0 = {:.6g} N s/m (F0 = {:.6g} N, v0 = {:.6g} m/s), a stuck "
      "(near-rigid) element, not a slipping one; railfreq-timesim integrates the "
      "friction itself",
      e.name, friction_force_n / regularisation_velocity_mps, friction_force_n,
      regularisation_velocity_mps));
}

std::string FrictionParameters::Describe() const {
  using internal::DescribeValue;
  std::string s = fmt::format("dry friction F0 {} N, v0 {} m/s (linear: c = F0/v0 = {} N s/m)",
                              DescribeValue(friction_force_n),
                              DescribeValue(regularisation_velocity_mps),
                              DescribeValue(friction_force_n / regularisation_velocity_mps));
  if (stiffness_n_per_m != 0.0) {
    s += fmt::format(", parallel k {} N/m", DescribeValue(stiffness_n_per_m));
  }
  return s;
}

namespace internal {

const ElementKind& FrictionKind() {
  static const ElementKind kind = MakeElementKind(
      "FRICTION", "regularised dry friction (+ parallel spring) along an axis or a line",
      {"A", "B", "X", "Y", "Z", "XB", "YB", "ZB", "AXIS", "F0", "V0", "K", "MIRROR"}, false,
      ReadFriction);
  return kind;
}

}  // namespace internal
}  // namespace railfreq::general_vehicle
