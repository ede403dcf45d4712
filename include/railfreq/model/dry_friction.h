#pragma once
/// Regularised dry (Coulomb) friction, optionally in parallel with a linear spring, acting
/// along a fixed unit vector n between point A and point B (e.g. a friction-damped bogie
/// or a friction wedge):
///   s = nᵀ(d_B − d_A) (m),  v = nᵀ(ḋ_B − ḋ_A) (m/s),
///   F_B = −n (F0 tanh(v/v0) + k s),   F_A = −F_B,   Q = gᵀ(−F0 tanh(v/v0) − k s),
/// with g = nᵀ(Jq_B − Jq_A) (and g_u for track inputs). The regularisation: tanh(v/v0)
/// replaces sign(v); |F| reaches 0.76 F0 at |v| = v0 and 0.9993 F0 at 4 v0. There is no
/// true sticking: under a steady force P < F0 the ends creep at v = v0 atanh(P/F0).
/// Linearised (AddJacobians): K = k gᵀg and the tangent damping
///   c_t(v) = (F0/v0) sech²(v/v0),   c_t(0) = F0/v0,
/// so the linear analyses (at v = 0) see a viscous damper c = F0/v0 — large for a small v0
/// (F0 = 2 kN, v0 = 1 mm/s: 2e6 N·s/m), near-rigid at low frequency like a stuck friction
/// element, and nothing like the amplitude-dependent equivalent damping 4F0/(πωX) of a
/// slipping one. Ends: the ground, body points or track inputs, not an internal node.
#include <string>

#include <Eigen/Core>

#include "railfreq/model/attachment.h"
#include "railfreq/model/force_element.h"

namespace railfreq::model {

class DryFriction final : public ForceElement {
 public:
  /// Default regularisation velocity v0 (m/s): 1 mm/s.
  static constexpr double kDefaultRegularisationVelocityMps = 1e-3;

  /// @param direction  n (any length, normalised here).
  /// @param friction_force_n  F0 ≥ 0 (N), the sliding force.
  /// @param regularisation_velocity_mps  v0 > 0 (m/s).
  /// @param stiffness_n_per_m  k ≥ 0 of the parallel spring (N/m).
  /// @throws std::invalid_argument naming the element if a value is out of range or not
  ///   finite, the direction is zero, or an end is an internal node.
  DryFriction(std::string name, Attachment a, Attachment b, const Eigen::Vector3d& direction,
              double friction_force_n, double regularisation_velocity_mps,
              double stiffness_n_per_m = 0.0);

  /// The friction force F0 tanh(v/v0) (N), without the spring.
  double FrictionForce(double velocity_mps) const;
  /// c_t(v) = (F0/v0) sech²(v/v0) (N·s/m).
  double TangentDamping(double velocity_mps) const;
  const Eigen::Vector3d& direction() const { return n_; }

  const std::string& name() const override { return name_; }
  void AddForces(const Vehicle& vehicle, const ElementState& state,
                 Eigen::VectorXd* f) const override;
  /// Exact: ∂Q/∂q = −k gᵀg, ∂Q/∂u = −k gᵀg_u, ∂Q/∂q̇ = −c_t gᵀg, ∂Q/∂u̇ = −c_t gᵀg_u.
  bool AddJacobians(const Vehicle& vehicle, const ElementState& state,
                    ForceJacobians* jac) const override;

 private:
  std::string name_;
  Attachment a_, b_;
  Eigen::Vector3d n_;
  double f0_, v0_, k_;
};

}  // namespace railfreq::model
