// ROD: card, reader, builder (model::AxialSpringDamper) and report description.
#include "railfreq/general_vehicle/elements/rod.h"

#include <tuple>

#include <fmt/format.h>

#include "general_vehicle/internal/element_kind.h"
#include "railfreq/model/axial_spring_damper.h"

namespace railfreq::general_vehicle {
namespace {

using units::Quantity;

void ReadRod(const internal::ElementCard& k, VehicleElementInput* e) {
  auto p = std::make_shared<RodParameters>();
  e->point_m = k.Point();
  p->point_b_m = k.Point("XB", "YB", "ZB", e->point_m + Eigen::Vector3d(1.0, 0.0, 0.0));
  if ((p->point_b_m - e->point_m).norm() < 1e-9) {
    throw k.CardError("the rod's two points coincide (give XB= YB= ZB= apart from X= Y= Z=)");
  }
  std::tie(p->stiffness_n_per_m, p->damping_n_s_per_m) =
      k.StiffnessAndDamping(Quantity::kStiffness, Quantity::kDamping, "axial stiffness");
  e->parameters = std::move(p);
}

}  // namespace

std::shared_ptr<const ElementParameters> RodParameters::Mirrored() const {
  auto m = std::make_shared<RodParameters>(*this);
  m->point_b_m.y() = -point_b_m.y();
  return m;
}

void RodParameters::Build(const VehicleElementInput& e, const ElementBuildContext& c) const {
  c.vehicle().AddElement(std::make_shared<model::AxialSpringDamper>(
      e.name, c.At(e.body_a, e.point_m), c.At(e.body_b, point_b_m), point_b_m - e.point_m,
      stiffness_n_per_m, damping_n_s_per_m));
}

std::string RodParameters::Describe() const {
  return fmt::format("axial k {} N/m, c {} N s/m", internal::DescribeValue(stiffness_n_per_m),
                     internal::DescribeValue(damping_n_s_per_m));
}

namespace internal {

const ElementKind& RodKind() {
  static const ElementKind kind = MakeElementKind(
      "ROD", "axial spring–damper between two points (traction rod)",
      {"A", "B", "X", "Y", "Z", "XB", "YB", "ZB", "K", "C", "MIRROR"}, false, ReadRod);
  return kind;
}

}  // namespace internal
}  // namespace railfreq::general_vehicle
