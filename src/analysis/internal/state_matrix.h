#pragma once
/// The first-order state form of M q̈ + C q̇ + K q = f with massless DOFs (zero rows of M,
/// e.g. series-damper nodes) as first-order states, shared by ComputeModes (kReduced) and
/// the real-Schur frequency sweep (frequency_response.h, kSchur):
///   q = [q1 (with mass); q0 (massless)],  x = [q1; q̇1; q0],  ẋ = S x + G f,
///   q̇0 = −C00⁻¹(C01 q̇1 + K01 q1 + K00 q0 − f0),
///   M11 q̈1 = f1 − K11 q1 − C11 q̇1 − K10 q0 − C10 q̇0.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "railfreq/core/solve_status.h"
#include "railfreq/linearize/linear_system.h"

namespace railfreq::analysis::internal {

struct StateMatrix {
  core::SolveStatus status = core::SolveStatus::kSuccess;
  std::string message;
  std::vector<int> massive, massless;   ///< DOF indices of q1 and q0
  Eigen::MatrixXd S;                    ///< N × N, N = 2 n1 + n0
  Eigen::MatrixXd G;                    ///< N × n (only with want_forcing)
  bool ok() const { return status == core::SolveStatus::kSuccess; }
};

/// kSingular when M11 or C00 is not invertible (FullPivLU's rank test; with min_rcond > 0
/// also when its reciprocal condition estimate is below min_rcond).
StateMatrix MakeStateMatrix(const linearize::LinearSystem& s, bool want_forcing,
                            double min_rcond = 0.0);

}  // namespace railfreq::analysis::internal
