#include "analysis/internal/state_matrix.h"

#include <Eigen/LU>
#include <fmt/format.h>

namespace railfreq::analysis::internal {
namespace {

Eigen::MatrixXd Block(const Eigen::MatrixXd& x, const std::vector<int>& r, const std::vector<int>& c) {
  Eigen::MatrixXd b(r.size(), c.size());
  for (size_t i = 0; i < r.size(); ++i)
    for (size_t j = 0; j < c.size(); ++j) b(i, j) = x(r[i], c[j]);
  return b;
}

}  // namespace

StateMatrix MakeStateMatrix(const linearize::LinearSystem& s, bool want_forcing, double min_rcond) {
  StateMatrix out;
  const int n = s.num_dofs();
  std::vector<int>& massive = out.massive;
  std::vector<int>& massless = out.massless;
  for (int i = 0; i < n; ++i) {
    (s.M.row(i).cwiseAbs().maxCoeff() > 0.0 ? massive : massless).push_back(i);
  }
  const int n1 = static_cast<int>(massive.size());
  const int n0 = static_cast<int>(massless.size());
  auto fail = [&](const std::string& message) {
    out.status = core::SolveStatus::kSingular;
    out.message = message;
    return out;
  };
  const Eigen::MatrixXd m11 = Block(s.M, massive, massive);
  Eigen::FullPivLU<Eigen::MatrixXd> m_lu(m11);
  if (n1 > 0 && (!m_lu.isInvertible() || (min_rcond > 0.0 && !(m_lu.rcond() >= min_rcond)))) {
    return fail("mass matrix of the DOFs with mass is singular");
  }
  const Eigen::MatrixXd c11 = Block(s.C, massive, massive), c10 = Block(s.C, massive, massless),
                        c01 = Block(s.C, massless, massive), c00 = Block(s.C, massless, massless);
  const Eigen::MatrixXd k11 = Block(s.K, massive, massive), k10 = Block(s.K, massive, massless),
                        k01 = Block(s.K, massless, massive), k00 = Block(s.K, massless, massless);
  // q̇0 = P1 q1 + P2 q̇1 + P0 q0 (+ C00⁻¹ f0).
  Eigen::MatrixXd p1 = Eigen::MatrixXd::Zero(n0, n1), p2 = Eigen::MatrixXd::Zero(n0, n1),
                  p0 = Eigen::MatrixXd::Zero(n0, n0);
  Eigen::FullPivLU<Eigen::MatrixXd> c_lu;
  if (n0 > 0) {
    c_lu.compute(c00);
    if (!c_lu.isInvertible() || (min_rcond > 0.0 && !(c_lu.rcond() >= min_rcond))) {
      return fail("a massless DOF has no damping coupling (C00 singular): it is not a "
                  "first-order state");
    }
    p1 = -c_lu.solve(k01);
    p2 = -c_lu.solve(c01);
    p0 = -c_lu.solve(k00);
  }
  const int ns = 2 * n1 + n0;
  Eigen::MatrixXd& S = out.S;
  S = Eigen::MatrixXd::Zero(ns, ns);
  S.block(0, n1, n1, n1).setIdentity();
  // M11 q̈1 = −K11 q1 − C11 q̇1 − K10 q0 − C10 q̇0 (+ f1).
  const Eigen::MatrixXd f1 = -k11 - c10 * p1, f2 = -c11 - c10 * p2, f0 = -k10 - c10 * p0;
  if (n1 > 0) {
    S.block(n1, 0, n1, n1) = m_lu.solve(f1);
    S.block(n1, n1, n1, n1) = m_lu.solve(f2);
    if (n0 > 0) S.block(n1, 2 * n1, n1, n0) = m_lu.solve(f0);
  }
  if (n0 > 0) {
    S.block(2 * n1, 0, n0, n1) = p1;
    S.block(2 * n1, n1, n0, n1) = p2;
    S.block(2 * n1, 2 * n1, n0, n0) = p0;
  }
  if (want_forcing) {
    // ẋ = S x + G f: q̇1 rows M11⁻¹ [f1 − C10 C00⁻¹ f0], q0 rows C00⁻¹ f0.
    Eigen::MatrixXd& G = out.G;
    G = Eigen::MatrixXd::Zero(ns, n);
    Eigen::MatrixXd c00_inv = Eigen::MatrixXd::Zero(n0, n0);
    if (n0 > 0) c00_inv = c_lu.inverse();
    Eigen::MatrixXd rhs1 = Eigen::MatrixXd::Zero(n1, n);   // f1 − C10 C00⁻¹ f0, per DOF column
    for (int i = 0; i < n1; ++i) rhs1(i, massive[i]) = 1.0;
    if (n0 > 0) {
      const Eigen::MatrixXd t = -c10 * c00_inv;
      for (int j = 0; j < n0; ++j) rhs1.col(massless[j]) = t.col(j);
      for (int j = 0; j < n0; ++j) G.block(2 * n1, massless[j], n0, 1) = c00_inv.col(j);
    }
    if (n1 > 0) G.block(n1, 0, n1, n) = m_lu.solve(rhs1);
  }
  return out;
}

}  // namespace railfreq::analysis::internal
