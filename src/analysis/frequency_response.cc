#include "railfreq/analysis/frequency_response.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <optional>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SparseCore>
#include <Eigen/UmfPackSupport>
#include <fmt/format.h>

#include "analysis/internal/state_matrix.h"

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

// The backward error's denominator of a row is at least this fraction of the largest row's:
// a row whose load and response vanish (a DOF the input does not reach, q_i = 0 to
// round-off) is judged against the rest of the solution, not against its own zero.
constexpr double kBackwardErrorFloor = 1e-4;

// |K|, |M|, |C| for the backward error.
struct AbsMatrices {
  Eigen::MatrixXd k, m, c;
};

/// Frequencies per block of kSchur's matrix products (bounds the block's memory:
/// 3 · 2 · n · block doubles of right-hand sides, solutions and residuals).
constexpr int kFrequencyBlock = 256;

// kSchur (frequency_response.h): S = U T Uᵀ once (real Schur form), then O(N n) per frequency.
class SchurSweep {
 public:
  /// False when the state form cannot be made (M11 or C00 not invertible to min_rcond) or
  /// the Schur iteration fails.
  bool Init(const linearize::LinearSystem& s, double min_rcond) {
    internal::StateMatrix state = internal::MakeStateMatrix(s, true, min_rcond);
    if (!state.ok() || !state.S.allFinite() || !state.G.allFinite()) return false;
    const Eigen::RealSchur<Eigen::MatrixXd> schur(state.S, true);
    if (schur.info() != Eigen::Success) return false;
    t_ = schur.matrixT();
    const Eigen::MatrixXd& u = schur.matrixU();
    ut_g_ = u.transpose() * state.G;
    const int n = s.num_dofs();
    const Eigen::Index n1 = static_cast<Eigen::Index>(state.massive.size());
    u_q_.resize(n, u.cols());
    for (Eigen::Index i = 0; i < n1; ++i) u_q_.row(state.massive[i]) = u.row(i);
    for (size_t j = 0; j < state.massless.size(); ++j) {
      u_q_.row(state.massless[j]) = u.row(2 * n1 + static_cast<Eigen::Index>(j));
    }
    return t_.allFinite() && ut_g_.allFinite() && u_q_.allFinite();
  }

  /// q̂ = qr + i qi (n × cases) for the forces fr + i fi (n × cases) at ω; false at a zero
  /// pivot. Real and imaginary parts are kept apart: real products, contiguous storage.
  bool Solve(double w, const Eigen::MatrixXd& fr, const Eigen::MatrixXd& fi, Eigen::MatrixXd* qr,
             Eigen::MatrixXd* qi) const {
    const Eigen::Index N = t_.rows();
    const Eigen::Index cases = fr.cols();
    Eigen::MatrixXd cr = ut_g_ * fr, ci = ut_g_ * fi, yr(N, cases), yi(N, cases);
    for (Eigen::Index k = 0; k < cases; ++k) {
      if (!TriangularSolve(w, cr.col(k).data(), ci.col(k).data(), yr.col(k).data(), yi.col(k).data())) {
        return false;
      }
    }
    *qr = u_q_ * yr;
    *qi = u_q_ * yi;
    return true;
  }

  /// The block of frequencies w[j] (rad/s), `cases` right-hand sides each (columns
  /// j·cases + c of b): q̂ in *q and, per frequency, whether every case passed the check
  /// of frequency_response.h (after at most one step of refinement).
  void SolveBlock(const linearize::LinearSystem& s, const AbsMatrices& abs,
                  const std::vector<double>& w, int cases, const Eigen::MatrixXcd& b,
                  Eigen::MatrixXcd* q, std::vector<char>* solved) const;

 private:
  // The shifted quasi-triangular solve of one column, in place: (iω I − T) y = c.
  bool TriangularSolve(double w, double* cr, double* ci, double* yr, double* yi) const;

  Eigen::MatrixXd t_, ut_g_, u_q_;
};

// The residual r = b − (K − ω²M + iωC) q, real and imaginary parts, column j at
// ω = w[j], and per column its componentwise (Oettli–Prager) backward error
// max_i |r|_i / max((|A| |q| + |b|)_i, floor) with |A| bounded by |K| + ω²|M| + ω|C| (the
// bound makes the estimate at most 3× optimistic); +∞ for a column with a non-finite q or a
// residual in a row whose scale is 0. Products with K, M, C are over all columns at once.
Eigen::VectorXd Residual(const linearize::LinearSystem& s, const AbsMatrices& abs,
                         const std::vector<double>& w, const Eigen::MatrixXd& qr,
                         const Eigen::MatrixXd& qi, const Eigen::MatrixXd& br,
                         const Eigen::MatrixXd& bi, Eigen::MatrixXd* rr, Eigen::MatrixXd* ri) {
  const Eigen::MatrixXd kr = s.K * qr, ki = s.K * qi, mr = s.M * qr, mi = s.M * qi,
                        cr = s.C * qr, ci = s.C * qi;
  const Eigen::MatrixXd aq = (qr.array().square() + qi.array().square()).sqrt().matrix();
  const Eigen::MatrixXd ka = abs.k * aq, ma = abs.m * aq, ca = abs.c * aq;
  rr->resize(qr.rows(), qr.cols());
  ri->resize(qr.rows(), qr.cols());
  Eigen::VectorXd error(qr.cols());
  for (Eigen::Index j = 0; j < qr.cols(); ++j) {
    const double wj = w[j];
    rr->col(j) = br.col(j) - kr.col(j) + (wj * wj) * mr.col(j) + wj * ci.col(j);
    ri->col(j) = bi.col(j) - ki.col(j) + (wj * wj) * mi.col(j) - wj * cr.col(j);
    if (!(qr.col(j).allFinite() && qi.col(j).allFinite())) {
      error[j] = std::numeric_limits<double>::infinity();
      continue;
    }
    const Eigen::ArrayXd scale = (ka.col(j) + (wj * wj) * ma.col(j) + wj * ca.col(j)).array() +
                                 (br.col(j).array().square() + bi.col(j).array().square()).sqrt();
    // max e²/scale² (squares: no hypot per entry; |r|, scale ≪ 1e150 for any finite system
    // whose products above did not overflow).
    const Eigen::ArrayXd e2 = rr->col(j).array().square() + ri->col(j).array().square();
    const Eigen::ArrayXd s2 = scale.max(kBackwardErrorFloor * scale.maxCoeff()).square();
    error[j] = ((s2 == 0.0) && (e2 > 0.0)).any()
                   ? std::numeric_limits<double>::infinity()
                   : std::sqrt((e2 / s2.max(std::numeric_limits<double>::min())).maxCoeff());
  }
  return error;
}

bool SchurSweep::TriangularSolve(double w, double* cr_data, double* ci_data, double* yr,
                                 double* yi) const {
  // (iω I − T) y = c, T quasi-upper-triangular (2×2 blocks for complex pairs), bottom up,
  // column by column: once y_i is known, c_r += T(r, i) y_i for the rows r above.
  const Eigen::Index N = t_.rows();
  Eigen::Map<Eigen::VectorXd> cr(cr_data, N), ci(ci_data, N);
  Eigen::Index i = N - 1;
  while (i >= 0) {
    if (i > 0 && t_(i, i - 1) != 0.0) {   // a 2×2 block in rows i−1, i
      const Complex a = Complex(-t_(i - 1, i - 1), w), b = -t_(i - 1, i);
      const Complex cc = -t_(i, i - 1), d = Complex(-t_(i, i), w);
      const Complex det = a * d - b * cc;
      if (det == Complex(0.0)) return false;
      const Complex r1(cr[i - 1], ci[i - 1]), r2(cr[i], ci[i]);
      const Complex y1 = (d * r1 - b * r2) / det, y2 = (a * r2 - cc * r1) / det;
      yr[i - 1] = y1.real();
      yi[i - 1] = y1.imag();
      yr[i] = y2.real();
      yi[i] = y2.imag();
      const Eigen::Index above = i - 1;
      cr.head(above) += t_.col(i - 1).head(above) * y1.real() + t_.col(i).head(above) * y2.real();
      ci.head(above) += t_.col(i - 1).head(above) * y1.imag() + t_.col(i).head(above) * y2.imag();
      i -= 2;
    } else {
      const Complex d(-t_(i, i), w);
      if (d == Complex(0.0)) return false;
      const Complex y = Complex(cr[i], ci[i]) / d;
      yr[i] = y.real();
      yi[i] = y.imag();
      cr.head(i) += t_.col(i).head(i) * y.real();
      ci.head(i) += t_.col(i).head(i) * y.imag();
      i -= 1;
    }
  }
  return true;
}

void SchurSweep::SolveBlock(const linearize::LinearSystem& s, const AbsMatrices& abs,
                            const std::vector<double>& w, int cases, const Eigen::MatrixXcd& b,
                            Eigen::MatrixXcd* q, std::vector<char>* solved) const {
  const Eigen::Index N = t_.rows(), cols = b.cols();
  const Eigen::MatrixXd br = b.real(), bi = b.imag();
  Eigen::MatrixXd cr = ut_g_ * br, ci = ut_g_ * bi;   // one product for the block
  Eigen::MatrixXd yr(N, cols), yi(N, cols);
  std::vector<char> ok(cols, 1);
  for (Eigen::Index j = 0; j < cols; ++j) {
    ok[j] = TriangularSolve(w[j / cases], cr.col(j).data(), ci.col(j).data(), yr.col(j).data(),
                            yi.col(j).data());
  }
  Eigen::MatrixXd qr = u_q_ * yr, qi = u_q_ * yi;
  std::vector<double> w_of_column(cols);
  for (Eigen::Index j = 0; j < cols; ++j) w_of_column[j] = w[j / cases];
  Eigen::MatrixXd rr, ri;
  const Eigen::VectorXd error = Residual(s, abs, w_of_column, qr, qi, br, bi, &rr, &ri);
  solved->assign(w.size(), 1);
  for (Eigen::Index j = 0; j < cols; ++j) {
    if (!ok[j] || !(error[j] <= kSchurBackwardErrorTol)) (*solved)[j / cases] = 0;
  }
  q->resize(qr.rows(), cols);
  q->real() = qr;
  q->imag() = qi;
  // One step of iterative refinement for the frequencies that failed, one by one.
  for (size_t k = 0; k < w.size(); ++k) {
    if ((*solved)[k]) continue;
    const Eigen::Index j0 = static_cast<Eigen::Index>(k) * cases;
    Eigen::MatrixXd xr = qr.middleCols(j0, cases), xi = qi.middleCols(j0, cases), dr, di;
    if (!(xr.allFinite() && xi.allFinite())) continue;
    if (!Solve(w[k], rr.middleCols(j0, cases), ri.middleCols(j0, cases), &dr, &di)) continue;
    xr += dr;
    xi += di;
    Eigen::MatrixXd r2r, r2i;
    const std::vector<double> wk(cases, w[k]);
    if (!(Residual(s, abs, wk, xr, xi, br.middleCols(j0, cases), bi.middleCols(j0, cases), &r2r,
                   &r2i)
              .maxCoeff() <= kSchurBackwardErrorTol)) {
      continue;
    }
    q->middleCols(j0, cases).real() = xr;
    q->middleCols(j0, cases).imag() = xi;
    (*solved)[k] = 1;
  }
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

  std::optional<SchurSweep> schur;
  int lu_fallbacks = 0;
  AbsMatrices abs;
  // The reduction pays off from a few dozen frequencies on (its O(N³) once against an
  // O(n³) LU per frequency) and only while S (N × N) is of a dense size.
  const bool use_schur = options.backend == SolverBackend::kSchur && n > 0 &&
                         nf >= kSchurMinFrequencies && 2 * n <= kSchurMaxStates;
  if (options.backend == SolverBackend::kSchur && !use_schur) lu_fallbacks = nf;
  if (use_schur) {
    schur.emplace();
    if (schur->Init(s, options.min_rcond)) {
      abs = {s.K.cwiseAbs(), s.M.cwiseAbs(), s.C.cwiseAbs()};
    } else {
      schur.reset();
      lu_fallbacks = nf;   // every frequency by LU
    }
  }

  // Frequencies in blocks: the right-hand sides of a block first, then (kSchur) the block's
  // transforms and residuals as matrix products, the shifted triangular solves per
  // frequency; what kSchur leaves unsolved goes to the LU (or sparse) path one by one.
  for (int k0 = 0; k0 < nf; k0 += kFrequencyBlock) {
  const int k1 = std::min(nf, k0 + kFrequencyBlock);
  Eigen::MatrixXcd block_rhs(n, (k1 - k0) * cases);
  for (int k = k0; k < k1; ++k) {
    const double w = 2.0 * M_PI * frequencies_hz[k];
    // One right-hand side per input case; one factorisation (or reduction) serves them all.
    const Eigen::MatrixXcd b = s.Ku.cast<Complex>() + Complex(0.0, w) * s.Cu.cast<Complex>();
    for (int c = 0; c < cases; ++c) {
      const Eigen::VectorXcd uk = inputs[c](frequencies_hz[k]);
      if (uk.size() != m) {
        return fail(core::SolveStatus::kInvalidInput,
                    fmt::format("input amplitudes have size {}, system has {} inputs", uk.size(), m));
      }
      r[c].u.col(k) = uk;
      block_rhs.col((k - k0) * cases + c) = b * uk;
    }
  }
  std::vector<char> block_solved(k1 - k0, 0);
  Eigen::MatrixXcd block_q;
  if (schur) {
    std::vector<double> w(k1 - k0);
    for (int k = k0; k < k1; ++k) w[k - k0] = 2.0 * M_PI * frequencies_hz[k];
    schur->SolveBlock(s, abs, w, cases, block_rhs, &block_q, &block_solved);
    for (char ok : block_solved) lu_fallbacks += ok ? 0 : 1;
  }
  for (int k = k0; k < k1; ++k) {
    const double f = frequencies_hz[k];
    const double w = 2.0 * M_PI * f;
    const Eigen::MatrixXcd rhs = block_rhs.middleCols((k - k0) * cases, cases);
    Eigen::MatrixXcd qk;
    const bool solved = block_solved[k - k0] != 0;
    if (solved) qk = block_q.middleCols((k - k0) * cases, cases);
    if (solved) {
    } else if (options.backend != SolverBackend::kSparse) {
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
  }
  for (FrequencyResponse& x : r) x.lu_fallbacks = lu_fallbacks;
  return r;
}

FrequencyResponse SolveFrequencyResponse(const linearize::LinearSystem& s,
                                         const std::vector<double>& frequencies_hz,
                                         const InputAmplitudes& inputs,
                                         const FrequencyResponseOptions& options) {
  return SolveFrequencyResponses(s, frequencies_hz, {inputs}, options)[0];
}

}  // namespace railfreq::analysis
