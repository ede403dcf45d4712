#include "timesim/internal/reduced_newton_solver.h"

#include <cmath>

#include <nvector/nvector_serial.h>
#include <sunmatrix/sunmatrix_dense.h>

namespace railfreq::timesim::internal {
namespace {

// The first m rows of a are [I, cI, 0] exactly; returns c through *c.
bool HasPositionRows(const Eigen::Ref<const Eigen::MatrixXd>& a, int m, double* c) {
  if (m == 0 || a.cols() < 2 * m) return false;
  *c = a(0, m);
  for (Eigen::Index j = 0; j < a.cols(); ++j) {
    for (int i = 0; i < m; ++i) {
      const double expected = j == i ? 1.0 : j == m + i ? *c : 0.0;
      if (a(i, j) != expected) return false;
    }
  }
  return true;
}

bool PivotsOk(const Eigen::PartialPivLU<Eigen::MatrixXd>& lu) {
  const Eigen::VectorXd d = lu.matrixLU().diagonal();
  for (Eigen::Index i = 0; i < d.size(); ++i) {
    if (!(std::abs(d[i]) > 0.0) || !std::isfinite(d[i])) return false;
  }
  return true;
}

}  // namespace

bool ReducedNewtonSolver::Factor(const Eigen::Ref<const Eigen::MatrixXd>& a) {
  double c = 0.0;
  reduced_ = HasPositionRows(a, m_, &c);
  if (!reduced_) {
    lu_.compute(a);
    return PivotsOk(lu_);
  }
  gamma_ = -c;
  const Eigen::Index n = a.rows(), r = n - m_;
  lower_left_ = a.bottomLeftCorner(r, m_);
  Eigen::MatrixXd s = a.bottomRightCorner(r, r);
  s.leftCols(m_) += gamma_ * lower_left_;
  lu_.compute(s);
  return PivotsOk(lu_);
}

void ReducedNewtonSolver::Solve(const Eigen::Ref<const Eigen::VectorXd>& b,
                                Eigen::Ref<Eigen::VectorXd> x) const {
  if (!reduced_) {
    x = lu_.solve(b);
    return;
  }
  const Eigen::Index r = b.size() - m_;
  const Eigen::VectorXd vw = lu_.solve(b.tail(r) - lower_left_ * b.head(m_));
  x.tail(r) = vw;
  x.head(m_) = b.head(m_) + gamma_ * vw.head(m_);
}

namespace {

struct Content {
  ReducedNewtonSolver solver;
  sunindextype last_flag = 0;
};

Content* Get(SUNLinearSolver s) { return static_cast<Content*>(s->content); }

SUNLinearSolver_Type GetType(SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; }
SUNLinearSolver_ID GetId(SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; }

int Setup(SUNLinearSolver s, SUNMatrix a) {
  const sunindextype n = SM_ROWS_D(a);
  const Eigen::Map<const Eigen::MatrixXd> m(SM_DATA_D(a), n, n);   // column-major, ld n
  const bool ok = Get(s)->solver.Factor(m);
  Get(s)->last_flag = ok ? SUNLS_SUCCESS : SUNLS_LUFACT_FAIL;
  return ok ? SUNLS_SUCCESS : SUNLS_LUFACT_FAIL;   // > 0: recoverable
}

int Solve(SUNLinearSolver s, SUNMatrix, N_Vector x, N_Vector b, sunrealtype) {
  const sunindextype n = NV_LENGTH_S(b);
  Get(s)->solver.Solve(Eigen::Map<const Eigen::VectorXd>(NV_DATA_S(b), n),
                       Eigen::Map<Eigen::VectorXd>(NV_DATA_S(x), n));
  Get(s)->last_flag = SUNLS_SUCCESS;
  return SUNLS_SUCCESS;
}

sunindextype LastFlag(SUNLinearSolver s) { return Get(s)->last_flag; }

int Free(SUNLinearSolver s) {
  if (s == nullptr) return SUNLS_SUCCESS;
  delete Get(s);
  s->content = nullptr;
  SUNLinSolFreeEmpty(s);
  return SUNLS_SUCCESS;
}

}  // namespace

SUNLinearSolver MakeReducedNewtonLinearSolver(int num_positions, SUNContext ctx) {
  SUNLinearSolver s = SUNLinSolNewEmpty(ctx);
  if (s == nullptr) return nullptr;
  s->content = new Content{ReducedNewtonSolver(num_positions)};
  s->ops->gettype = GetType;
  s->ops->getid = GetId;
  s->ops->setup = Setup;
  s->ops->solve = Solve;
  s->ops->lastflag = LastFlag;
  s->ops->free = Free;
  return s;
}

}  // namespace railfreq::timesim::internal
