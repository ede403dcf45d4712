#include "railfreq/model/rotational_spring_damper.h"

#include <cmath>
#include <stdexcept>

#include "model/internal/relative_spring_damper.h"
#include "railfreq/model/sparse_point_motion.h"
#include "railfreq/model/vehicle.h"

namespace railfreq::model {
RotationalSpringDamper::RotationalSpringDamper(std::string name, int body_a, int body_b,
                                               const Eigen::Vector3d& k, const Eigen::Vector3d& c)
    : name_(std::move(name)), a_(body_a), b_(body_b), k_(k), c_(c) {
  internal::CheckSpringDamperCoefficients(name_, k_, c_);
}

RotationalSpringDamper RotationalSpringDamper::Yaw(std::string name, int body_a, int body_b,
                                                   double k, double c) {
  return RotationalSpringDamper(std::move(name), body_a, body_b, Eigen::Vector3d(0, 0, k),
                                Eigen::Vector3d(0, 0, c));
}

void RotationalSpringDamper::AddForces(const Vehicle& v, const ElementState& s,
                                       Eigen::VectorXd* f) const {
  SparsePointMotion a, b;   // the force path (sparse_point_motion.h): the same θ, θ̇
  SparseAngularMotion(v, a_, s, &a);
  SparseAngularMotion(v, b_, s, &b);
  const Eigen::Vector3d m_b = -k_.cwiseProduct(b.d - a.d) - c_.cwiseProduct(b.v - a.v);
  b.AddForce(m_b, 1.0, f);
  a.AddForce(m_b, -1.0, f);
}

bool RotationalSpringDamper::AddJacobians(const Vehicle& v, const ElementState& s,
                                          ForceJacobians* jac) const {
  internal::AddRelativeSpringDamperJacobians(v.AngularMotion(a_, s), v.AngularMotion(b_, s), k_, c_,
                                             jac);
  return true;
}

}  // namespace railfreq::model
