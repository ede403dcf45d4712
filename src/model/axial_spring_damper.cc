#include "railfreq/model/axial_spring_damper.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "model/internal/line_element.h"
#include "railfreq/model/vehicle.h"

namespace railfreq::model {
namespace {

Eigen::Vector3d Position(const Vehicle& v, const std::string& name, const Attachment& a) {
  switch (a.kind) {
    case Attachment::Kind::kGround: return a.r_BoP_B;
    case Attachment::Kind::kBody: return v.body(a.index).position_m + a.r_BoP_B;
    default:
      throw std::invalid_argument(fmt::format(
          "axial spring-damper '{}': a track input or internal node end has no position", name));
  }
}

}  // namespace

AxialSpringDamper::AxialSpringDamper(std::string name, Attachment a, Attachment b,
                                     const Eigen::Vector3d& direction, double k, double c)
    : name_(std::move(name)), a_(a), b_(b), k_(k), c_(c) {
  const double length = direction.norm();
  if (!direction.allFinite() || !(length > 0.0) || !std::isfinite(length)) {
    throw std::invalid_argument(
        fmt::format("axial spring-damper '{}': direction must be finite and non-zero", name_));
  }
  if (!(k >= 0.0) || !std::isfinite(k) || !(c >= 0.0) || !std::isfinite(c)) {
    throw std::invalid_argument(fmt::format(
        "axial spring-damper '{}': stiffness and damping must be finite and >= 0", name_));
  }
  n_ = direction / length;
}

AxialSpringDamper AxialSpringDamper::BetweenPoints(std::string name, const Vehicle& vehicle,
                                                   Attachment a, Attachment b, double k,
                                                   double c) {
  const Eigen::Vector3d pa = Position(vehicle, name, a), pb = Position(vehicle, name, b);
  if (!((pb - pa).norm() > 0.0)) {
    throw std::invalid_argument(
        fmt::format("axial spring-damper '{}': the two ends coincide", name));
  }
  return AxialSpringDamper(std::move(name), a, b, pb - pa, k, c);
}

void AxialSpringDamper::AddForces(const Vehicle& vehicle, const ElementState& s,
                                  Eigen::VectorXd* f) const {
  // The elongation e = nᵀ(d_B − d_A) = g q + g_u u.
  const internal::LineGradients line = internal::AlongLine(vehicle, a_, b_, n_);
  const double force = -k_ * line.Elongation(s) - c_ * line.Rate(s);
  *f += line.g.transpose() * force;
}

bool AxialSpringDamper::AddJacobians(const Vehicle& vehicle, const ElementState& /*s*/,
                                     ForceJacobians* jac) const {
  internal::AddLineJacobians(internal::AlongLine(vehicle, a_, b_, n_), k_, c_, jac);
  return true;
}

}  // namespace railfreq::model
