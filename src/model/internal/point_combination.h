#pragma once
// A weighted sum of attachment-point motions, Σ_j c_j d_j (d_B − d_A: c = +1 for B, −1 for A;
// an equalizer: d_A − Σ w_i d_Bi), and the generalised force of a force f acting on it:
//   Q = Σ_j c_j J_jᵀ f   (f on the point with c = +1, the reaction on the others).
// For a force law f(d, v) with the tangents K_d = ∂f/∂d and K_v = ∂f/∂v (3 × 3):
//   ∂Q/∂q = Jᵀ (K_d J + K_v ∂v/∂q) + Σ_j c_j A_jᵀ (Σ_i f_i H_ij) A_j,   ∂Q/∂q̇ = Jᵀ K_v J,
// and the same with J_u, A_u for the inputs (model/point_motion.h): the last term is the
// geometric stiffness of the load f through the rotation of the bodies.
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "railfreq/model/force_element.h"
#include "railfreq/model/point_motion.h"

namespace railfreq::model::internal {

class PointCombination {
 public:
  void Add(double weight, PointMotion motion) { terms_.emplace_back(weight, std::move(motion)); }
  Eigen::Vector3d Displacement() const;
  Eigen::Vector3d Velocity() const;
  Eigen::MatrixXd Jq() const;
  Eigen::MatrixXd Ju() const;
  /// Q += Σ c_j J_jᵀ f.
  void AddForce(const Eigen::Vector3d& f, Eigen::VectorXd* q) const;
  /// ∂v/∂q and ∂v/∂u of the combination (zero unless a body turns).
  void VelocityGradients(Eigen::MatrixXd* vq, Eigen::MatrixXd* vu) const;
  /// The geometric stiffness of a load f alone: dq += Σ c_j A_jᵀ (Σ_i f_i H_ij) A_j, du likewise.
  void AddGeometricJacobians(const Eigen::Vector3d& f, ForceJacobians* jac) const;
  /// The Jacobians of the file comment.
  void AddJacobians(const Eigen::Vector3d& f, const Eigen::Matrix3d& kd, const Eigen::Matrix3d& kv,
                    ForceJacobians* jac) const;

 private:
  std::vector<std::pair<double, PointMotion>> terms_;
};

/// d_B − d_A.
PointCombination Relative(PointMotion a, PointMotion b);

/// m += scale · aᵀ b for point Jacobians a, b (the same number of rows, 3 or 6; num_dofs or
/// num_inputs columns of which a body point has a few non-zero): summed over the non-zero
/// columns of a (rows of m) and of b (columns of m) only, O(nnz_a nnz_b) instead of the
/// O(cols_a cols_b) of the dense product (the same 3- or 6-term sums per entry).
void AddTransposeProduct(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, double scale,
                         Eigen::MatrixXd* m);

}  // namespace railfreq::model::internal
