#pragma once
/// One eigenpair of the quadratic eigenproblem T(λ) φ = (λ² M + λ C + K) φ = 0 by Newton's
/// method from a nearby pair (λ0, φ0), e.g. the same mode at a neighbouring speed:
/// unknowns (φ, λ) with the normalisation cᴴ φ = 1, c = φ0 / (φ0ᴴ φ0), and the step from
///   [ T(λ)   T'(λ) φ ] [Δφ]     [ T(λ) φ   ]
///   [ cᴴ       0     ] [Δλ] = − [ cᴴ φ − 1 ],     T'(λ) = 2λ M + C,
/// one complex LU of order n + 1 per step; quadratic convergence near a simple eigenvalue.
/// Massless DOFs (zero rows of M) need no special treatment in this form. Converged when
/// the relative residual ‖T(λ)φ‖ / ((|λ|²‖M‖ + |λ|‖C‖ + ‖K‖)‖φ‖) (max norms) is at most
/// `residual_tol`. Which eigenvalue it converges to is not guaranteed: callers check the
/// result (its shape against φ0 by MAC, its eigenvalue against a full decomposition).
#include <complex>
#include <string>

#include <Eigen/Core>

#include "railfreq/analysis/complex_modes.h"
#include "railfreq/core/solve_status.h"
#include "railfreq/linearize/linear_system.h"

namespace railfreq::analysis {

struct EigenpairNewtonOptions {
  int max_iterations = 20;
  double residual_tol = 1e-12;
};

struct EigenpairNewtonResult {
  core::SolveStatus status = core::SolveStatus::kSuccess;  ///< kNoConvergence, kSingular
  std::string message;
  Mode mode;            ///< ModeFromEigenpair of the converged pair
  int iterations = 0;
  double residual = 0.0;   ///< the relative residual at the end
  bool ok() const { return status == core::SolveStatus::kSuccess; }
};

EigenpairNewtonResult RefineEigenpair(const linearize::LinearSystem& system,
                                      std::complex<double> eigenvalue,
                                      const Eigen::VectorXcd& shape,
                                      const EigenpairNewtonOptions& options = {});

}  // namespace railfreq::analysis
