#pragma once
/// Nonlinear viscous damper with a piecewise-linear force–velocity table, acting along a
/// fixed unit vector n (a vehicle axis, or the reference line of a yaw or inclined damper)
/// between point A and point B:
///   v = nᵀ(ḋ_B − ḋ_A)   (m/s, > 0 extending),   F_B = −n F(v),   F_A = −F_B,
/// Q = gᵀ(−F(v)) with g = nᵀ(Jq_B − Jq_A) (and g_u for track inputs). F (N) interpolates the
/// table (v_i, F_i) linearly and beyond its ends extrapolates with the end segments'
/// slopes. The table must give F(0) = 0 (a node at v = 0 or a segment through it) and be
/// non-decreasing, so the damper only dissipates: F(v)·v ≥ 0. No stiffness.
/// Tangent damping c_t(v) = dF/dv, the slope of the segment holding v; at a node v_i exactly
/// the segment above it, [v_i, v_{i+1}] (one-sided from above; the last segment at and
/// beyond the last node). The linear analyses linearise at v = 0: with a node at 0 they see
/// the slope of the first segment above 0 (the extension side).
/// A table of two points through 0 is exactly the linear damper c = F_2/v_2.
/// Ends: the ground, body points or track inputs, not an internal node (the massless nodes
/// of timesim::VehicleOde must be affine in their rates).
#include <string>
#include <vector>

#include <Eigen/Core>

#include "railfreq/model/attachment.h"
#include "railfreq/model/force_element.h"

namespace railfreq::model {

/// F(v) of a force–velocity table (v strictly increasing, ≥ 2 points): linear between the
/// points, the end segments extended beyond them; at a node, the segment above it. Used by
/// TabulatedDamper and by the deck reader's F(0) check.
double InterpolateForceTable(const std::vector<double>& velocity_mps, const std::vector<double>& force_n,
                             double v);

class TabulatedDamper final : public ForceElement {
 public:
  /// @param direction  n (any length, normalised here); the sign fixes which relative
  ///   velocity is "extension" (v > 0), the one an asymmetric table applies F(v) > 0 to.
  /// @param velocity_mps  ≥ 2 values, finite, strictly increasing (m/s).
  /// @param force_n  as many values, finite, non-decreasing (N), with F(0) = 0 to within
  ///   1e-9 · max|F_i| (F(0) evaluated by the interpolation/extrapolation rule above).
  /// @throws std::invalid_argument naming the element on a bad table, a zero or non-finite
  ///   direction, or an internal-node end.
  TabulatedDamper(std::string name, Attachment a, Attachment b, const Eigen::Vector3d& direction,
                  std::vector<double> velocity_mps, std::vector<double> force_n);

  /// F(v) of the table (N).
  double Force(double velocity_mps) const;
  /// c_t = dF/dv (N·s/m) as described above.
  double TangentDamping(double velocity_mps) const;
  const Eigen::Vector3d& direction() const { return n_; }

  const std::string& name() const override { return name_; }
  void AddForces(const Vehicle& vehicle, const ElementState& state,
                 Eigen::VectorXd* f) const override;
  /// The tangent at the state's v: ∂Q/∂q̇ = −c_t gᵀg, ∂Q/∂u̇ = −c_t gᵀg_u; no ∂/∂q, ∂/∂u (the
  /// direction is fixed).
  bool AddJacobians(const Vehicle& vehicle, const ElementState& state,
                    ForceJacobians* jac) const override;

 private:
  // Index i of the segment [v_i, v_{i+1}] used at v (clamped to the first and last).
  int Segment(double velocity_mps) const;
  std::string name_;
  Attachment a_, b_;
  Eigen::Vector3d n_;
  std::vector<double> v_, f_;
};

}  // namespace railfreq::model
