#include "railfreq/model/dry_friction.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "model/internal/line_element.h"
#include "railfreq/model/vehicle.h"

namespace railfreq::model {

DryFriction::DryFriction(std::string name, Attachment a, Attachment b,
                         const Eigen::Vector3d& direction, double friction_force_n,
                         double regularisation_velocity_mps, double stiffness_n_per_m)
    : name_(std::move(name)),
      a_(a),
      b_(b),
      f0_(friction_force_n),
      v0_(regularisation_velocity_mps),
      k_(stiffness_n_per_m) {
  auto fail = [&](const std::string& why) {
    throw std::invalid_argument(fmt::format("dry friction '{}': {}", name_, why));
  };
  n_ = internal::UnitLineDirection("dry friction", name_, direction, a_, b_);
  if (!(f0_ >= 0.0) || !std::isfinite(f0_)) fail("the friction force F0 must be finite and >= 0");
  if (!(v0_ > 0.0) || !std::isfinite(v0_)) {
    fail("the regularisation velocity v0 must be finite and > 0");
  }
  if (!(k_ >= 0.0) || !std::isfinite(k_)) fail("the stiffness must be finite and >= 0");
}

double DryFriction::FrictionForce(double v) const { return f0_ * std::tanh(v / v0_); }

double DryFriction::TangentDamping(double v) const {
  const double sech = 1.0 / std::cosh(v / v0_);   // cosh overflows to inf far out: sech → 0
  return f0_ / v0_ * sech * sech;
}

void DryFriction::AddForces(const Vehicle& vehicle, const ElementState& s,
                            Eigen::VectorXd* f) const {
  internal::SparseLine sparse;
  if (internal::SparseAlongLine(vehicle, a_, b_, n_, s, &sparse)) {
    sparse.AddForce(FrictionForce(sparse.Rate()) + k_ * sparse.Elongation(), f);
    return;
  }
  const internal::LineMotion line = internal::AlongLine(vehicle, a_, b_, n_, s, false);
  internal::AddLineForce(line, FrictionForce(line.Rate()) + k_ * line.Elongation(), f);
}

bool DryFriction::AddJacobians(const Vehicle& vehicle, const ElementState& s,
                               ForceJacobians* jac) const {
  const internal::LineMotion line = internal::AlongLine(vehicle, a_, b_, n_, s);
  internal::AddLineJacobians(line, FrictionForce(line.Rate()) + k_ * line.Elongation(), k_,
                             TangentDamping(line.Rate()), jac);
  return true;
}

}  // namespace railfreq::model
