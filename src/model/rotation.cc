#include "railfreq/model/rotation.h"

#include <cmath>

namespace railfreq::model {
namespace {

// Elementary rotation about axis `axis` by `angle` and the cross-product matrix of that axis:
// d/dθ Rk(θ) = [e_k]× Rk(θ).
Eigen::Matrix3d Elementary(int axis, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
  const int i = (axis + 1) % 3, j = (axis + 2) % 3;
  r(i, i) = c;
  r(i, j) = -s;
  r(j, i) = s;
  r(j, j) = c;
  return r;
}

Eigen::Matrix3d Cross(int axis) {
  Eigen::Matrix3d s = Eigen::Matrix3d::Zero();
  const int i = (axis + 1) % 3, j = (axis + 2) % 3;
  s(i, j) = -1.0;
  s(j, i) = 1.0;
  return s;
}

}  // namespace

RotationDerivatives BryantRotation(const Eigen::Vector3d& angles, bool second_order) {
  // factor[k][order]: the k-th elementary rotation differentiated `order` times.
  std::array<std::array<Eigen::Matrix3d, 3>, 3> factor;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Matrix3d e = Elementary(k, angles[k]), s = Cross(k);
    factor[k][0] = e;
    factor[k][1] = s * e;
    if (second_order) factor[k][2] = s * s * e;   // d2 only
  }
  auto product = [&](int order0, int order1, int order2) {
    return Eigen::Matrix3d(factor[0][order0] * factor[1][order1] * factor[2][order2]);
  };
  RotationDerivatives out;
  out.r = product(0, 0, 0);
  for (int k = 0; k < 3; ++k) {
    int o[3] = {0, 0, 0};
    o[k] = 1;
    out.d[k] = product(o[0], o[1], o[2]);
    if (!second_order) continue;
    for (int l = 0; l < 3; ++l) {
      int p[3] = {0, 0, 0};
      p[k] += 1;
      p[l] += 1;
      out.d2[k][l] = product(p[0], p[1], p[2]);
    }
  }
  return out;
}

}  // namespace railfreq::model
