#include "railfreq/analysis/eigenpair_newton.h"

#include <algorithm>
#include <cmath>

#include <Eigen/LU>
#include <fmt/format.h>

namespace railfreq::analysis {

EigenpairNewtonResult RefineEigenpair(const linearize::LinearSystem& s,
                                      std::complex<double> lambda,
                                      const Eigen::VectorXcd& shape,
                                      const EigenpairNewtonOptions& options) {
  using Complex = std::complex<double>;
  EigenpairNewtonResult out;
  const Eigen::Index n = s.num_dofs();
  if (shape.size() != n || n == 0 || !(shape.squaredNorm() > 0.0) || !std::isfinite(lambda.real()) ||
      !std::isfinite(lambda.imag())) {
    out.status = core::SolveStatus::kInvalidInput;
    out.message = fmt::format("RefineEigenpair: a start shape of {} components for {} DOFs, "
                              "non-zero, and a finite eigenvalue are needed",
                              shape.size(), n);
    return out;
  }
  const Eigen::MatrixXcd M = s.M.cast<Complex>(), C = s.C.cast<Complex>(), K = s.K.cast<Complex>();
  const double m_norm = s.M.cwiseAbs().maxCoeff(), c_norm = s.C.cwiseAbs().maxCoeff(),
               k_norm = s.K.cwiseAbs().maxCoeff();
  const Eigen::VectorXcd c = shape / shape.squaredNorm();   // cᴴ φ0 = 1
  Eigen::VectorXcd phi = shape;
  Eigen::MatrixXcd J(n + 1, n + 1);
  Eigen::VectorXcd rhs(n + 1);
  auto residual = [&](const Eigen::VectorXcd& r) {
    const double a = std::abs(lambda);
    const double scale = (a * a * m_norm + a * c_norm + k_norm) * phi.cwiseAbs().maxCoeff();
    return scale > 0.0 ? r.cwiseAbs().maxCoeff() / scale : r.cwiseAbs().maxCoeff();
  };
  for (int it = 0; it <= options.max_iterations; ++it) {
    const Eigen::MatrixXcd T = lambda * lambda * M + lambda * C + K;
    const Eigen::VectorXcd r = T * phi;
    out.residual = residual(r);
    out.iterations = it;
    if (!std::isfinite(out.residual)) break;
    if (out.residual <= options.residual_tol) {
      out.mode = ModeFromEigenpair(lambda, phi, s);
      return out;
    }
    if (it == options.max_iterations) break;
    J.topLeftCorner(n, n) = T;
    J.topRightCorner(n, 1) = (2.0 * lambda * M + C) * phi;
    J.bottomLeftCorner(1, n) = c.adjoint();
    J(n, n) = 0.0;
    rhs.head(n) = -r;
    rhs(n) = -(c.dot(phi) - 1.0);   // dot: cᴴ φ
    const Eigen::PartialPivLU<Eigen::MatrixXcd> lu(J);
    const Eigen::VectorXcd step = lu.solve(rhs);
    if (!step.allFinite()) {
      out.status = core::SolveStatus::kSingular;
      out.message = fmt::format("RefineEigenpair: singular Newton matrix at λ = {}{:+}i 1/s",
                                lambda.real(), lambda.imag());
      return out;
    }
    phi += step.head(n);
    lambda += step(n);
  }
  out.status = core::SolveStatus::kNoConvergence;
  out.message = fmt::format("RefineEigenpair: residual {:.3g} after {} Newton steps (tolerance {:.3g})",
                            out.residual, out.iterations, options.residual_tol);
  return out;
}

}  // namespace railfreq::analysis
