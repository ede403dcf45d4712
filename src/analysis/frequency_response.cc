#include "railfreq/analysis/frequency_response.h"

#include <cmath>
#include <stdexcept>

#include <Eigen/LU>
#include <Eigen/SparseCore>
#include <Eigen/UmfPackSupport>
#include <fmt/format.h>

namespace railfreq::analysis {

bool FrequencyResponseOptions::IsValid(std::string* why) const {
  if (!(min_rcond >= 0.0 && min_rcond < 1.0)) {
    if (why) *why = "min_rcond must be in [0, 1)";
    return false;
  }
  return true;
}

Eigen::VectorXcd FrequencyResponse::Output(const linearize::OutputMap& output) const {
  Eigen::VectorXcd y = (output.Cq.cast<std::complex<double>>() * q).transpose();
  if (output.Du.size() > 0) y += (output.Du.cast<std::complex<double>>() * u).transpose();
  return y;
}

Eigen::VectorXcd TrackInputPhasors(const linearize::LinearSystem& system, double frequency_hz,
                                   double speed_mps) {
  if (!(speed_mps > 0.0)) throw std::invalid_argument("TrackInputPhasors: speed must be > 0");
  const int m = system.num_inputs();
  double x_lead = -std::numeric_limits<double>::infinity();
  for (double x : system.input_x_m) x_lead = std::max(x_lead, x);
  const double omega = 2.0 * M_PI * frequency_hz;
  Eigen::VectorXcd u(m);
  for (int j = 0; j < m; ++j) {
    const double tau = (x_lead - system.input_x_m[j]) / speed_mps;
    u[j] = std::polar(1.0, -omega * tau);
  }
  return u;
}

namespace {

using Complex = std::complex<double>;

bool AllFinite(const Eigen::MatrixXcd& x) {
  return x.real().allFinite() && x.imag().allFinite();
}

FrequencyResponse Fail(FrequencyResponse r, core::SolveStatus status, std::string message) {
  r.status = status;
  r.message = std::move(message);
  return r;
}

}  // namespace

std::vector<FrequencyResponse> SolveFrequencyResponses(const linearize::LinearSystem& s,
                                                      const std::vector<double>& frequencies_hz,
                                                      const std::vector<InputAmplitudes>& inputs,
                                                      const FrequencyResponseOptions& options) {
  const int n = s.num_dofs();
  const int m = s.num_inputs();
  const int nf = static_cast<int>(frequencies_hz.size());
  const int cases = static_cast<int>(inputs.size());
  std::vector<FrequencyResponse> r(cases);
  for (FrequencyResponse& x : r) {
    x.frequencies_hz = frequencies_hz;
    x.q.resize(n, nf);
    x.u.resize(m, nf);
  }
  auto fail = [&](core::SolveStatus status, const std::string& message) {
    for (FrequencyResponse& x : r) x = Fail(std::move(x), status, message);
    return r;
  };
  std::string why;
  if (!options.IsValid(&why)) return fail(core::SolveStatus::kInvalidInput, why);
  if (s.K.rows() != n || s.C.rows() != n || s.K.cols() != n || s.C.cols() != n ||
      s.Ku.rows() != n || s.Cu.rows() != n || s.Cu.cols() != m) {
    return fail(core::SolveStatus::kInvalidInput, "inconsistent matrix sizes");
  }
  if (!s.M.allFinite() || !s.C.allFinite() || !s.K.allFinite() || !s.Ku.allFinite() ||
      !s.Cu.allFinite()) {
    return fail(core::SolveStatus::kInvalidInput, "non-finite matrix coefficient");
  }

  // Sparse pattern: union of the nonzeros of M, C, K, kept identical at every
  // frequency so that UMFPACK's symbolic analysis is done once.
  std::vector<std::pair<int, int>> pattern;
  Eigen::SparseMatrix<Complex> a_sparse;
  Eigen::UmfPackLU<Eigen::SparseMatrix<Complex>> umfpack;
  if (options.backend == SolverBackend::kSparse) {
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        if (s.M(i, j) != 0.0 || s.C(i, j) != 0.0 || s.K(i, j) != 0.0 || i == j) {
          pattern.emplace_back(i, j);
        }
      }
    }
  }

  for (int k = 0; k < nf; ++k) {
    const double f = frequencies_hz[k];
    const double w = 2.0 * M_PI * f;
    // One right-hand side per input case; the factorisation below serves them all.
    const Eigen::MatrixXcd b = s.Ku.cast<Complex>() + Complex(0.0, w) * s.Cu.cast<Complex>();
    Eigen::MatrixXcd rhs(n, cases);
    for (int c = 0; c < cases; ++c) {
      const Eigen::VectorXcd uk = inputs[c](f);
      if (uk.size() != m) {
        return fail(core::SolveStatus::kInvalidInput,
                    fmt::format("input amplitudes have size {}, system has {} inputs", uk.size(), m));
      }
      r[c].u.col(k) = uk;
      rhs.col(c) = b * uk;
    }
    Eigen::MatrixXcd qk;
    if (options.backend == SolverBackend::kDense) {
      const Eigen::MatrixXcd a = s.K.cast<Complex>() - (w * w) * s.M.cast<Complex>() +
                                 Complex(0.0, w) * s.C.cast<Complex>();
      Eigen::PartialPivLU<Eigen::MatrixXcd> lu(a);
      const double rcond = n > 0 ? lu.rcond() : 1.0;
      if (!(rcond >= options.min_rcond)) {
        return fail(core::SolveStatus::kSingular,
                    fmt::format("dynamic stiffness K − ω²M + iωC is singular at f = {:.6g} Hz "
                                "(reciprocal condition {:.3g})",
                                f, rcond));
      }
      qk = lu.solve(rhs);
    } else {
      std::vector<Eigen::Triplet<Complex>> triplets;
      triplets.reserve(pattern.size());
      for (const auto& [i, j] : pattern) {
        triplets.emplace_back(i, j, Complex(s.K(i, j) - w * w * s.M(i, j), w * s.C(i, j)));
      }
      a_sparse.resize(n, n);
      a_sparse.setFromTriplets(triplets.begin(), triplets.end());
      if (k == 0) umfpack.analyzePattern(a_sparse);
      umfpack.factorize(a_sparse);
      if (umfpack.info() != Eigen::Success) {
        return fail(core::SolveStatus::kSingular,
                    fmt::format("UMFPACK: dynamic stiffness K − ω²M + iωC is singular at "
                                "f = {:.6g} Hz (status {})",
                                f, umfpack.umfpackFactorizeReturncode()));
      }
      qk = umfpack.solve(rhs);
    }
    if (!AllFinite(qk)) {
      return fail(core::SolveStatus::kSingular, fmt::format("non-finite solution at f = {:.6g} Hz", f));
    }
    for (int c = 0; c < cases; ++c) r[c].q.col(k) = qk.col(c);
  }
  return r;
}

FrequencyResponse SolveFrequencyResponse(const linearize::LinearSystem& s,
                                         const std::vector<double>& frequencies_hz,
                                         const InputAmplitudes& inputs,
                                         const FrequencyResponseOptions& options) {
  return SolveFrequencyResponses(s, frequencies_hz, {inputs}, options)[0];
}

}  // namespace railfreq::analysis
