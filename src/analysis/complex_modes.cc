#include "railfreq/analysis/complex_modes.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <fmt/format.h>

#include "analysis/internal/state_matrix.h"

namespace railfreq::analysis {
namespace {

using Complex = std::complex<double>;

Mode MakeMode(Complex lambda, Eigen::VectorXcd shape, const linearize::LinearSystem& s) {
  Mode mode;
  mode.eigenvalue = lambda;
  const double mag = std::abs(lambda);
  mode.natural_frequency_hz = mag / (2.0 * M_PI);
  mode.damped_frequency_hz = std::abs(lambda.imag()) / (2.0 * M_PI);
  mode.damping_ratio = mag > 0.0 ? -lambda.real() / mag : 0.0;
  // Normalise: largest component 1 (real, positive).
  Eigen::Index imax = 0;
  if (shape.size() > 0) shape.cwiseAbs().maxCoeff(&imax);
  if (shape.size() > 0 && std::abs(shape[imax]) > 0.0) shape /= shape[imax];
  // Dominant DOF: largest diagonal share of kinetic (|λ|² M_ii) plus strain (K_ii) energy.
  double best = -1.0;
  for (Eigen::Index i = 0; i < shape.size(); ++i) {
    const double e = std::norm(shape[i]) * (mag * mag * s.M(i, i) + std::abs(s.K(i, i)));
    if (e > best) {
      best = e;
      mode.dominant_dof = static_cast<int>(i);
    }
  }
  mode.shape = std::move(shape);
  return mode;
}

// Keeps one of each conjugate pair: Im λ > 0, or real λ. Pairs are matched
// within a tolerance so that round-off does not duplicate modes.
void KeepUpperHalf(std::vector<Mode>* modes) {
  std::vector<Mode> kept;
  for (Mode& m : *modes) {
    const double scale = std::max(1.0, std::abs(m.eigenvalue));
    if (m.eigenvalue.imag() < -1e-10 * scale) continue;
    if (std::abs(m.eigenvalue.imag()) <= 1e-10 * scale) m.eigenvalue.imag(0.0);
    kept.push_back(std::move(m));
  }
  std::sort(kept.begin(), kept.end(), [](const Mode& a, const Mode& b) {
    if (a.natural_frequency_hz != b.natural_frequency_hz)
      return a.natural_frequency_hz < b.natural_frequency_hz;
    return a.damping_ratio < b.damping_ratio;
  });
  *modes = std::move(kept);
}

ModesResult Reduced(const linearize::LinearSystem& s) {
  ModesResult result;
  const int n = s.num_dofs();
  const internal::StateMatrix state = internal::MakeStateMatrix(s, false);
  if (!state.ok()) {
    result.status = state.status;
    result.message = state.message;
    return result;
  }
  const std::vector<int>& massive = state.massive;
  const std::vector<int>& massless = state.massless;
  const int n1 = static_cast<int>(massive.size());
  const int n0 = static_cast<int>(massless.size());
  const int ns = 2 * n1 + n0;
  const Eigen::MatrixXd& S = state.S;
  Eigen::EigenSolver<Eigen::MatrixXd> es(S, true);
  if (es.info() != Eigen::Success) {
    result.status = core::SolveStatus::kNoConvergence;
    result.message = "eigenvalue iteration (real Schur) did not converge";
    return result;
  }
  // eigenvectors() assembles the whole complex matrix from the real Schur vectors: once.
  const Eigen::MatrixXcd vectors = es.eigenvectors();
  for (int k = 0; k < ns; ++k) {
    Eigen::VectorXcd shape = Eigen::VectorXcd::Zero(n);
    const auto v = vectors.col(k);
    for (int i = 0; i < n1; ++i) shape[massive[i]] = v[i];
    for (int i = 0; i < n0; ++i) shape[massless[i]] = v[2 * n1 + i];
    result.modes.push_back(MakeMode(es.eigenvalues()[k], shape, s));
  }
  KeepUpperHalf(&result.modes);
  return result;
}

ModesResult Generalized(const linearize::LinearSystem& s) {
  ModesResult result;
  const int n = s.num_dofs();
  const linearize::FirstOrderSystem f = linearize::FirstOrderForm(s);
  Eigen::GeneralizedEigenSolver<Eigen::MatrixXd> ges(f.A, f.E, true);
  if (ges.info() != Eigen::Success) {
    result.status = core::SolveStatus::kNoConvergence;
    result.message = "QZ iteration did not converge";
    return result;
  }
  const double scale = std::max(1.0, f.A.cwiseAbs().maxCoeff()) / std::max(1e-300, f.E.cwiseAbs().maxCoeff());
  for (int k = 0; k < 2 * n; ++k) {
    const Complex alpha = ges.alphas()[k];
    const double beta = ges.betas()[k];
    if (std::abs(beta) * 1e10 * scale <= std::abs(alpha)) continue;  // infinite eigenvalue
    const Complex lambda = alpha / beta;
    result.modes.push_back(MakeMode(lambda, ges.eigenvectors().col(k).head(n), s));
  }
  KeepUpperHalf(&result.modes);
  return result;
}

}  // namespace

Mode ModeFromEigenpair(std::complex<double> eigenvalue, Eigen::VectorXcd shape,
                       const linearize::LinearSystem& system) {
  return MakeMode(eigenvalue, std::move(shape), system);
}

ModesResult ComputeModes(const linearize::LinearSystem& system, EigenMethod method) {
  if (!system.M.allFinite() || !system.C.allFinite() || !system.K.allFinite()) {
    return {core::SolveStatus::kInvalidInput, "non-finite matrix coefficient", {}};
  }
  if (system.num_dofs() == 0) {
    // Eigen's solvers do not accept an empty matrix (they crash on it).
    return {core::SolveStatus::kInvalidInput, "the system has no DOF (every DOF removed)", {}};
  }
  return method == EigenMethod::kReduced ? Reduced(system) : Generalized(system);
}

}  // namespace railfreq::analysis
