#pragma once
// Kinematics shared by the elements acting along one fixed unit direction n between two
// attachments (AxialSpringDamper, DryFriction, TabulatedDamper): the relative displacement
// along n is s = g q + g_u u, with
//   g = nᵀ (Jq_B − Jq_A),   g_u = nᵀ (Ju_B − Ju_A)   (1/m·m: dimensionless rows),
// and a force law F(s, ṡ) along n gives the generalised force Q = −gᵀ F.
#include <string>

#include <Eigen/Core>

#include "railfreq/model/attachment.h"
#include "railfreq/model/force_element.h"
#include "railfreq/model/vehicle.h"

namespace railfreq::model::internal {

struct LineGradients {
  Eigen::RowVectorXd g;    ///< ∂s/∂q
  Eigen::RowVectorXd gu;   ///< ∂s/∂u
  double Elongation(const ElementState& s) const { return g.dot(s.q) + gu.dot(s.u); }   ///< m
  double Rate(const ElementState& s) const { return g.dot(s.qd) + gu.dot(s.ud); }       ///< m/s
};

LineGradients AlongLine(const Vehicle& vehicle, const Attachment& a, const Attachment& b,
                        const Eigen::Vector3d& n);

/// Jacobians of Q = −gᵀ (k s + c ṡ) (k N/m, c N·s/m, the tangents at the state):
///   dq −= k gᵀg, du −= k gᵀg_u, dqd −= c gᵀg, dud −= c gᵀg_u.
void AddLineJacobians(const LineGradients& line, double k, double c, ForceJacobians* jac);

/// direction/|direction|. @throws std::invalid_argument "<what> '<name>': …" unless the
/// direction is finite and non-zero and (for the velocity-dependent elements, whose ends must
/// stay affine) neither end is an internal node.
Eigen::Vector3d UnitLineDirection(const std::string& what, const std::string& name,
                                  const Eigen::Vector3d& direction, const Attachment& a,
                                  const Attachment& b);

}  // namespace railfreq::model::internal
