#pragma once
// Kinematics shared by the elements acting along one unit direction n, fixed in the track
// frame, between two attachments (AxialSpringDamper with a fixed direction, DryFriction,
// TabulatedDamper, Bumpstop): with the relative motion d = d_B − d_A at the state (exact
// rotations, model/point_motion.h), the elongation and its rate are
//   s = nᵀ d (m),   ṡ = nᵀ v (m/s),
// and a tension T(s, ṡ) (N, > 0 pulling B towards A) acts as f_B = −T n, Q = −Jᵀ n T.
// Its Jacobians with the tangents k = ∂T/∂s, c = ∂T/∂ṡ: −k Jᵀ n nᵀ J, −c Jᵀ n nᵀ J, the same
// with J_u, plus the geometric stiffness of f_B (internal/point_combination.h).
#include <string>

#include <Eigen/Core>

#include "model/internal/point_combination.h"
#include "railfreq/model/attachment.h"
#include "railfreq/model/force_element.h"
#include "railfreq/model/sparse_point_motion.h"
#include "railfreq/model/vehicle.h"

namespace railfreq::model::internal {

struct LineMotion {
  PointCombination ends;   ///< d_B − d_A
  Eigen::Vector3d n;
  double Elongation() const { return n.dot(ends.Displacement()); }   ///< m
  double Rate() const { return n.dot(ends.Velocity()); }             ///< m/s
};

/// with_curvature: as Vehicle::Motion (false for the forces alone).
LineMotion AlongLine(const Vehicle& vehicle, const Attachment& a, const Attachment& b,
                     const Eigen::Vector3d& n, const ElementState& state,
                     bool with_curvature = true);

/// Q += −Jᵀ n T.
void AddLineForce(const LineMotion& line, double tension_n, Eigen::VectorXd* f);

/// The force path of the same line without num_dofs-wide Jacobians
/// (model/sparse_point_motion.h): s, ṡ as LineMotion's (the same d_B − d_A), Q += −Jᵀ n T.
struct SparseLine {
  SparsePointMotion a, b;
  Eigen::Vector3d n;
  double Elongation() const { return n.dot(b.d - a.d); }   ///< m
  double Rate() const { return n.dot(b.v - a.v); }         ///< m/s
  void AddForce(double tension_n, Eigen::VectorXd* f) const {
    const Eigen::Vector3d f_b = -tension_n * n;
    b.AddForce(f_b, 1.0, f);
    a.AddForce(f_b, -1.0, f);
  }
};

/// False when an end's body has too many modes for SparsePointMotion (then AlongLine).
bool SparseAlongLine(const Vehicle& vehicle, const Attachment& a, const Attachment& b,
                     const Eigen::Vector3d& n, const ElementState& state, SparseLine* out);

/// The Jacobians of the file comment at tension T with tangents k (N/m), c (N·s/m).
void AddLineJacobians(const LineMotion& line, double tension_n, double k, double c,
                      ForceJacobians* jac);

/// direction/|direction|. @throws std::invalid_argument "<what> '<name>': …" unless the
/// direction is finite and non-zero and (for the velocity-dependent elements, whose ends must
/// stay affine) neither end is an internal node.
Eigen::Vector3d UnitLineDirection(const std::string& what, const std::string& name,
                                  const Eigen::Vector3d& direction, const Attachment& a,
                                  const Attachment& b);

}  // namespace railfreq::model::internal
