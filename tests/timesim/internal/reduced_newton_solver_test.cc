// The reduced Newton solve against Eigen's full LU of the same matrix, directly and through
// the SUNLinearSolver interface CVODE calls.
#include "timesim/internal/reduced_newton_solver.h"

#include <nvector/nvector_serial.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <gtest/gtest.h>

#include "support/compare_matrices.h"

namespace railfreq::timesim::internal {
namespace {

using testing::CompareMatrices;

// Newton matrix I − γJ of x = [q; v; w] with q̇ = v: J = [0 I 0; random rows].
Eigen::MatrixXd NewtonMatrix(int m, int k, double gamma) {
  const int n = 2 * m + k;
  Eigen::MatrixXd j = Eigen::MatrixXd::Random(n, n) * 50.0;
  j.topRows(m).setZero();
  for (int i = 0; i < m; ++i) j(i, m + i) = 1.0;
  return Eigen::MatrixXd::Identity(n, n) - gamma * j;
}

// 1e-9: both are LU solves of a well-conditioned 23 × 23 system (round-off ~1e-13).
constexpr double kTol = 1e-9;

TEST(ReducedNewtonSolverTest, SolvesTheNewtonSystemAsTheFullLu) {
  for (double gamma : {1e-5, 1e-3, 0.02}) {
    const int m = 8, k = 7;
    const Eigen::MatrixXd a = NewtonMatrix(m, k, gamma);
    const Eigen::VectorXd b = Eigen::VectorXd::Random(a.rows());
    ReducedNewtonSolver s(m);
    ASSERT_TRUE(s.Factor(a));
    EXPECT_TRUE(s.reduced());
    Eigen::VectorXd x(a.rows());
    s.Solve(b, x);
    const Eigen::VectorXd ref = a.partialPivLu().solve(b);
    EXPECT_TRUE(CompareMatrices(x, ref, kTol)) << "gamma " << gamma;
    EXPECT_TRUE(CompareMatrices((a * x).eval(), b, kTol));
  }
}

TEST(ReducedNewtonSolverTest, FactorsTheFullMatrixWithoutPositionRows) {
  const int m = 4, k = 3;
  Eigen::MatrixXd a = NewtonMatrix(m, k, 1e-3);
  a(1, 0) = 1e-12;   // not exactly [I, −γI, 0] (as a difference-quotient Jacobian)
  const Eigen::VectorXd b = Eigen::VectorXd::Random(a.rows());
  ReducedNewtonSolver s(m);
  ASSERT_TRUE(s.Factor(a));
  EXPECT_FALSE(s.reduced());
  Eigen::VectorXd x(a.rows());
  s.Solve(b, x);
  EXPECT_TRUE(CompareMatrices((a * x).eval(), b, kTol));
  // No DOFs with mass: the full matrix too.
  ReducedNewtonSolver none(0);
  ASSERT_TRUE(none.Factor(a));
  EXPECT_FALSE(none.reduced());
}

TEST(ReducedNewtonSolverTest, ReportsASingularMatrix) {
  const int m = 3, k = 2;
  Eigen::MatrixXd a = NewtonMatrix(m, k, 1e-2);
  a.row(m + 1).setZero();   // a zero velocity row
  ReducedNewtonSolver s(m);
  EXPECT_FALSE(s.Factor(a));
}

TEST(ReducedNewtonSolverTest, WorksThroughTheSundialsInterface) {
  SUNContext ctx = nullptr;
  ASSERT_EQ(SUNContext_Create(nullptr, &ctx), 0);
  const int m = 5, k = 4, n = 2 * m + k;
  const Eigen::MatrixXd a = NewtonMatrix(m, k, 4e-3);
  SUNMatrix sa = SUNDenseMatrix(n, n, ctx);
  Eigen::Map<Eigen::MatrixXd>(SM_DATA_D(sa), n, n) = a;
  N_Vector b = N_VNew_Serial(n, ctx), x = N_VNew_Serial(n, ctx);
  const Eigen::VectorXd rhs = Eigen::VectorXd::Random(n);
  Eigen::Map<Eigen::VectorXd>(NV_DATA_S(b), n) = rhs;
  SUNLinearSolver ls = MakeReducedNewtonLinearSolver(m, ctx);
  ASSERT_NE(ls, nullptr);
  EXPECT_EQ(SUNLinSolGetType(ls), SUNLINEARSOLVER_DIRECT);
  EXPECT_EQ(SUNLinSolSetup(ls, sa), SUNLS_SUCCESS);
  EXPECT_EQ(SUNLinSolSolve(ls, sa, x, b, 0.0), SUNLS_SUCCESS);
  const Eigen::VectorXd xs = Eigen::Map<const Eigen::VectorXd>(NV_DATA_S(x), n);
  EXPECT_TRUE(CompareMatrices(xs, a.partialPivLu().solve(rhs).eval(), kTol));
  Eigen::Map<Eigen::MatrixXd>(SM_DATA_D(sa), n, n).row(m).setZero();
  EXPECT_EQ(SUNLinSolSetup(ls, sa), SUNLS_LUFACT_FAIL);
  SUNLinSolFree(ls);
  N_VDestroy(x);
  N_VDestroy(b);
  SUNMatDestroy(sa);
  SUNContext_Free(&ctx);
}

}  // namespace
}  // namespace railfreq::timesim::internal
