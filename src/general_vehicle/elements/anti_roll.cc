// ANTIROLL: card, reader, builder (model::RotationalSpringDamper) and report description.
#include "railfreq/general_vehicle/elements/anti_roll.h"

#include <tuple>

#include <fmt/format.h>

#include "general_vehicle/internal/element_kind.h"
#include "railfreq/model/rotational_spring_damper.h"

namespace railfreq::general_vehicle {
namespace {

using units::Quantity;

void ReadAntiRoll(const internal::ElementCard& k, VehicleElementInput* e) {
  auto p = std::make_shared<AntiRollParameters>();
  e->has_point = false;
  std::tie(p->roll_stiffness_nm_per_rad, p->roll_damping_nms_per_rad) = k.StiffnessAndDamping(
      Quantity::kRotationalStiffness, Quantity::kRotationalDamping, "roll stiffness");
  e->parameters = std::move(p);
}

}  // namespace

std::shared_ptr<const ElementParameters> AntiRollParameters::Mirrored() const {
  return std::make_shared<AntiRollParameters>(*this);
}

void AntiRollParameters::Build(const VehicleElementInput& e, const ElementBuildContext& c) const {
  c.vehicle().AddElement(std::make_shared<model::RotationalSpringDamper>(
      e.name, c.BodyOrGround(e.body_a), c.BodyOrGround(e.body_b),
      Eigen::Vector3d(roll_stiffness_nm_per_rad, 0, 0),
      Eigen::Vector3d(roll_damping_nms_per_rad, 0, 0)));
}

std::string AntiRollParameters::Describe() const {
  using internal::DescribeValue;
  std::string s = fmt::format("k roll {} N m/rad", DescribeValue(roll_stiffness_nm_per_rad));
  if (roll_damping_nms_per_rad != 0.0) {
    s += fmt::format(", c roll {} N m s/rad", DescribeValue(roll_damping_nms_per_rad));
  }
  return s;
}

namespace internal {

const ElementKind& AntiRollKind() {
  static const ElementKind kind =
      MakeElementKind("ANTIROLL", "relative roll stiffness and damping", {"A", "B", "K", "C"},
                      false, ReadAntiRoll);
  return kind;
}

}  // namespace internal
}  // namespace railfreq::general_vehicle
