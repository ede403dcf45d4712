#include "railfreq/model/axial_spring_damper.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "model/internal/point_combination.h"
#include "railfreq/model/sparse_point_motion.h"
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
  AxialSpringDamper rod(std::move(name), a, b, pb - pa, k, c);
  rod.follows_ends_ = true;
  rod.reference_delta_ = pb - pa;
  return rod;
}

struct AxialSpringDamper::Line {
  internal::PointCombination ends;   // d_B − d_A
  Eigen::Vector3d n;                 // current direction
  double length = 0.0;               // current length L (follows_ends_)
  double tension = 0.0;              // T
};

AxialSpringDamper::Line AxialSpringDamper::Evaluate(const Vehicle& vehicle,
                                                    const ElementState& s) const {
  Line line{internal::Relative(vehicle.Motion(a_, s), vehicle.Motion(b_, s)), n_};
  const Eigen::Vector3d d = line.ends.Displacement(), v = line.ends.Velocity();
  if (follows_ends_) {
    const Eigen::Vector3d delta = reference_delta_ + d;
    line.length = delta.norm();
    if (!(line.length > 0.0)) {
      throw std::invalid_argument(
          fmt::format("axial spring-damper '{}': the two ends have met", name_));
    }
    line.n = delta / line.length;
    line.tension = k_ * (line.length - reference_delta_.norm()) + c_ * line.n.dot(v);
  } else {
    line.tension = k_ * n_.dot(d) + c_ * n_.dot(v);
  }
  return line;
}

double AxialSpringDamper::Tension(const Vehicle& vehicle, const ElementState& s) const {
  return Evaluate(vehicle, s).tension;
}

void AxialSpringDamper::AddForces(const Vehicle& vehicle, const ElementState& s,
                                  Eigen::VectorXd* f) const {
  // The force path without num_dofs-wide Jacobians (sparse_point_motion.h): Evaluate's n
  // and T from the same d_B − d_A, v_B − v_A.
  SparsePointMotion a, b;
  if (SparseMotion(vehicle, a_, s, &a) && SparseMotion(vehicle, b_, s, &b)) {
    const Eigen::Vector3d d = b.d - a.d, v = b.v - a.v;
    Eigen::Vector3d n = n_;
    double tension = 0.0;
    if (follows_ends_) {
      const Eigen::Vector3d delta = reference_delta_ + d;
      const double length = delta.norm();
      if (!(length > 0.0)) {
        throw std::invalid_argument(
            fmt::format("axial spring-damper '{}': the two ends have met", name_));
      }
      n = delta / length;
      tension = k_ * (length - reference_delta_.norm()) + c_ * n.dot(v);
    } else {
      tension = k_ * n_.dot(d) + c_ * n_.dot(v);
    }
    const Eigen::Vector3d f_b = -tension * n;
    b.AddForce(f_b, 1.0, f);
    a.AddForce(f_b, -1.0, f);
    return;
  }
  const Line line = Evaluate(vehicle, s);
  line.ends.AddForce(-line.tension * line.n, f);
}

bool AxialSpringDamper::AddJacobians(const Vehicle& vehicle, const ElementState& s,
                                     ForceJacobians* jac) const {
  const Line line = Evaluate(vehicle, s);
  const Eigen::Matrix3d nn = line.n * line.n.transpose();
  Eigen::Matrix3d kd = -k_ * nn;
  if (follows_ends_) {
    const Eigen::Matrix3d transverse = Eigen::Matrix3d::Identity() - nn;
    const Eigen::Vector3d rate_gradient = transverse * line.ends.Velocity() / line.length;
    kd += -c_ * line.n * rate_gradient.transpose() - (line.tension / line.length) * transverse;
  }
  line.ends.AddJacobians(-line.tension * line.n, kd, -c_ * nn, jac);
  return true;
}

}  // namespace railfreq::model
