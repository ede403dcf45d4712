#include "model/internal/line_element.h"

#include <stdexcept>

#include <fmt/format.h>

namespace railfreq::model::internal {

LineGradients AlongLine(const Vehicle& vehicle, const Attachment& a, const Attachment& b,
                        const Eigen::Vector3d& n) {
  const PointKinematics ka = vehicle.Kinematics(a), kb = vehicle.Kinematics(b);
  return {n.transpose() * (kb.Jq - ka.Jq), n.transpose() * (kb.Ju - ka.Ju)};
}

void AddLineJacobians(const LineGradients& line, double k, double c, ForceJacobians* jac) {
  jac->dq -= k * line.g.transpose() * line.g;
  jac->du -= k * line.g.transpose() * line.gu;
  jac->dqd -= c * line.g.transpose() * line.g;
  jac->dud -= c * line.g.transpose() * line.gu;
}

Eigen::Vector3d UnitLineDirection(const std::string& what, const std::string& name,
                                  const Eigen::Vector3d& direction, const Attachment& a,
                                  const Attachment& b) {
  auto fail = [&](const std::string& why) {
    throw std::invalid_argument(fmt::format("{} '{}': {}", what, name, why));
  };
  const double length = direction.norm();
  if (!direction.allFinite() || !(length > 0.0)) fail("direction must be finite and non-zero");
  if (a.kind == Attachment::Kind::kInternalNode || b.kind == Attachment::Kind::kInternalNode) {
    fail("an end cannot be an internal node (the massless nodes must stay affine)");
  }
  return direction / length;
}

}  // namespace railfreq::model::internal
