#include "railfreq/model/linear_spring_damper.h"

#include <cmath>
#include <stdexcept>

#include "model/internal/relative_spring_damper.h"
#include "railfreq/model/sparse_point_motion.h"
#include "railfreq/model/vehicle.h"

namespace railfreq::model {

LinearSpringDamper::LinearSpringDamper(std::string name, Attachment a, Attachment b,
                                       const Eigen::Vector3d& stiffness_n_per_m,
                                       const Eigen::Vector3d& damping_ns_per_m)
    : name_(std::move(name)), a_(a), b_(b), k_(stiffness_n_per_m), c_(damping_ns_per_m) {
  internal::CheckSpringDamperCoefficients(name_, k_, c_);
}

LinearSpringDamper LinearSpringDamper::Vertical(std::string name, Attachment a, Attachment b,
                                                double stiffness_n_per_m,
                                                double damping_ns_per_m) {
  return LinearSpringDamper(std::move(name), a, b, Eigen::Vector3d(0, 0, stiffness_n_per_m),
                            Eigen::Vector3d(0, 0, damping_ns_per_m));
}

void LinearSpringDamper::AddForces(const Vehicle& vehicle, const ElementState& s,
                                   Eigen::VectorXd* f) const {
  // The force path without num_dofs-wide Jacobians (sparse_point_motion.h): f_B = −k ⊙ d
  // − c ⊙ v of relative_spring_damper.h, Q = J_Bᵀ f_B − J_Aᵀ f_B.
  SparsePointMotion a, b;
  if (SparseMotion(vehicle, a_, s, &a) && SparseMotion(vehicle, b_, s, &b)) {
    const Eigen::Vector3d f_b = -k_.cwiseProduct(b.d - a.d) - c_.cwiseProduct(b.v - a.v);
    b.AddForce(f_b, 1.0, f);
    a.AddForce(f_b, -1.0, f);
    return;
  }
  internal::AddRelativeSpringDamperForces(vehicle.Motion(a_, s, false), vehicle.Motion(b_, s, false),
                                          k_, c_, f);
}

bool LinearSpringDamper::AddJacobians(const Vehicle& vehicle, const ElementState& s,
                                      ForceJacobians* jac) const {
  internal::AddRelativeSpringDamperJacobians(vehicle.Motion(a_, s), vehicle.Motion(b_, s), k_, c_,
                                             jac);
  return true;
}

}  // namespace railfreq::model
