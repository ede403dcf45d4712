#include "railfreq/linearize/linear_system.h"

namespace railfreq::linearize {

FirstOrderSystem FirstOrderForm(const LinearSystem& s) {
  const int n = s.num_dofs();
  const int m = s.num_inputs();
  FirstOrderSystem f;
  f.E = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  f.E.topLeftCorner(n, n).setIdentity();
  f.E.bottomRightCorner(n, n) = s.M;
  f.A = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  f.A.topRightCorner(n, n).setIdentity();
  f.A.bottomLeftCorner(n, n) = -s.K;
  f.A.bottomRightCorner(n, n) = -s.C;
  f.B = Eigen::MatrixXd::Zero(2 * n, m);
  f.B1 = Eigen::MatrixXd::Zero(2 * n, m);
  if (m > 0) {   // a block of a matrix without columns is UB in Eigen 3.4 (null + offset)
    f.B.bottomRows(n) = s.Ku;
    f.B1.bottomRows(n) = s.Cu;
  }
  return f;
}

}  // namespace railfreq::linearize
