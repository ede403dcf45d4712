#pragma once
/// The motion of an attachment point for the force path: d and v as in PointMotion
/// (model/point_motion.h, the same equations), with J_q = ∂d/∂q kept as its non-zero
/// columns only — at most the 6 rigid-body DOFs and the modes of a body point, one column
/// for an internal node, none for the ground or a track input. An element's generalised
/// force Q += J_qᵀ F then costs O(columns) instead of O(num_dofs), with no allocation.
/// Filled by SparseMotion / SparseAngularMotion (the counterparts of Vehicle::Motion with
/// with_curvature = false and Vehicle::AngularMotion); d is theirs bit for bit, v =
/// Σ_j J_q,j q̇_j + J_u u̇ the same sum in another order (round-off).
#include <array>

#include <Eigen/Core>

#include "railfreq/model/attachment.h"
#include "railfreq/model/force_element.h"

namespace railfreq::model {

class Vehicle;

struct SparsePointMotion {
  /// Room for 6 rigid-body DOFs and 10 modes (SparseMotion returns false beyond).
  static constexpr int kMaxColumns = 16;

  Eigen::Vector3d d = Eigen::Vector3d::Zero();   ///< displacement (m; rad for angles)
  Eigen::Vector3d v = Eigen::Vector3d::Zero();   ///< velocity (m/s; rad/s)
  int num_columns = 0;
  std::array<int, kMaxColumns> dof{};            ///< DOF of column j
  std::array<Eigen::Vector3d, kMaxColumns> column;   ///< ∂d/∂q_dof[j]

  /// Appends a column (the caller keeps num_columns < kMaxColumns).
  void AddColumn(int dof_index, const Eigen::Vector3d& c) {
    dof[num_columns] = dof_index;
    column[num_columns] = c;
    ++num_columns;
  }
  /// Q += sign · J_qᵀ F (F in N or N·m on the point or angles; sign ±1).
  void AddForce(const Eigen::Vector3d& force, double sign, Eigen::VectorXd* q) const {
    for (int j = 0; j < num_columns; ++j) (*q)[dof[j]] += sign * column[j].dot(force);
  }
};

/// False (*out unspecified) when the point's body has more modes than kMaxColumns − 6
/// allows: the caller then uses Vehicle::Motion. @throws as Vehicle::Motion.
bool SparseMotion(const Vehicle& vehicle, const Attachment& point, const ElementState& state,
                  SparsePointMotion* out);
/// The angles θ of a body (d = θ, v = θ̇, columns e_k at its angle DOFs); body −1 is the
/// ground (zero). Always true.
bool SparseAngularMotion(const Vehicle& vehicle, int body, const ElementState& state,
                         SparsePointMotion* out);

}  // namespace railfreq::model
