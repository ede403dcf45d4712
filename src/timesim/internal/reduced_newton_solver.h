#pragma once
// Direct solver for CVODE's Newton matrix A = I − γJ of a second-order system in first-order
// form, x = [q; v; w] with q̇ = v (q, v: m DOFs with mass; w: k massless node positions,
// VehicleOde's state). The first m rows of A are then exactly [I, −γI, 0], so
//   q = b_q + γ v,
//   [A_vv + γ A_vq, A_vw; A_wv + γ A_wq, A_ww] [v; w] = [b_v − A_vq b_q; b_w − A_wq b_q]:
// an LU of size m + k instead of 2m + k (the Manchester vehicle: 58 instead of 100, 1/5 of
// the factorisation flops), with Eigen's blocked LU instead of SUNDIALS' dense loops. If the
// first m rows do not have that form exactly (e.g. CVODE's difference-quotient Jacobian),
// the full A is factored instead.
#include <Eigen/Core>
#include <Eigen/LU>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>

namespace railfreq::timesim::internal {

class ReducedNewtonSolver {
 public:
  /// @param num_positions  m ≥ 0.
  explicit ReducedNewtonSolver(int num_positions) : m_(num_positions) {}

  /// Factors A (n × n, n ≥ 2m). Returns false if a pivot is zero or not finite.
  bool Factor(const Eigen::Ref<const Eigen::MatrixXd>& a);
  /// x = A⁻¹ b of the last Factor (x may not alias b).
  void Solve(const Eigen::Ref<const Eigen::VectorXd>& b, Eigen::Ref<Eigen::VectorXd> x) const;
  /// Whether the last Factor used the reduced system.
  bool reduced() const { return reduced_; }

 private:
  int m_;
  bool reduced_ = false;
  double gamma_ = 0.0;
  Eigen::MatrixXd lower_left_;             // [A_vq; A_wq]
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
};

/// A direct SUNLinearSolver for a dense SUNMatrix around ReducedNewtonSolver; owns it,
/// released by SUNLinSolFree. Returns nullptr if SUNDIALS cannot allocate.
SUNLinearSolver MakeReducedNewtonLinearSolver(int num_positions, SUNContext ctx);

}  // namespace railfreq::timesim::internal
