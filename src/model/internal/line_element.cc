#include "model/internal/line_element.h"

#include <stdexcept>

#include <fmt/format.h>

namespace railfreq::model::internal {

LineMotion AlongLine(const Vehicle& vehicle, const Attachment& a, const Attachment& b,
                     const Eigen::Vector3d& n, const ElementState& state, bool with_curvature) {
  return {Relative(vehicle.Motion(a, state, with_curvature), vehicle.Motion(b, state, with_curvature)),
          n};
}

bool SparseAlongLine(const Vehicle& vehicle, const Attachment& a, const Attachment& b,
                     const Eigen::Vector3d& n, const ElementState& state, SparseLine* out) {
  out->n = n;
  return SparseMotion(vehicle, a, state, &out->a) && SparseMotion(vehicle, b, state, &out->b);
}

void AddLineForce(const LineMotion& line, double tension_n, Eigen::VectorXd* f) {
  line.ends.AddForce(-tension_n * line.n, f);
}

void AddLineJacobians(const LineMotion& line, double tension_n, double k, double c,
                      ForceJacobians* jac) {
  const Eigen::Matrix3d nn = line.n * line.n.transpose();
  line.ends.AddJacobians(-tension_n * line.n, -k * nn, -c * nn, jac);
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
