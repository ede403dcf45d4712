#pragma once
// The value and rate of one axis a (0–2 translations x, y, z in m; 3–5 Bryant angles in rad)
// of a body at a state: its static pose, plus its DOF if it has one, plus its prescribed
// input times the gain if it has one,
//   x_a = pose_a + q_i + g_a u_j,   ẋ_a = q̇_i + g_a u̇_j.
// Shared by the dense (model/vehicle_motion.cc) and sparse (model/sparse_point_motion.cc)
// point motions.
#include "railfreq/model/body.h"
#include "railfreq/model/force_element.h"

namespace railfreq::model::internal {

inline double AxisValue(const Body& b, int a, const ElementState& s) {
  double x = b.static_pose[a];
  if (b.dof_index[a] >= 0) x += s.q[b.dof_index[a]];
  if (b.prescribed_input[a] >= 0) x += b.prescribed_gain[a] * s.u[b.prescribed_input[a]];
  return x;
}

inline double AxisRate(const Body& b, int a, const ElementState& s) {
  double x = 0.0;
  if (b.dof_index[a] >= 0) x += s.qd[b.dof_index[a]];
  if (b.prescribed_input[a] >= 0) x += b.prescribed_gain[a] * s.ud[b.prescribed_input[a]];
  return x;
}

}  // namespace railfreq::model::internal
