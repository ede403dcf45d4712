#include "railfreq/analysis/track_coupled_response.h"

#include <algorithm>
#include <cmath>
#include <complex>

#include <Eigen/LU>
#include <Eigen/SparseCore>
#include <Eigen/UmfPackSupport>
#include <fmt/format.h>

namespace railfreq::analysis {
namespace {

using Complex = std::complex<double>;

bool AllFinite(const Eigen::MatrixXcd& x) { return x.real().allFinite() && x.imag().allFinite(); }

}  // namespace

CoupledFrequencyResponse SolveCoupledFrequencyResponse(const linearize::LinearSystem& s,
                                                       const TrackCoupling& coupling,
                                                       const std::vector<double>& frequencies_hz,
                                                       const IrregularityAmplitudes& irregularity,
                                                       const InputAmplitudes& inputs,
                                                       const FrequencyResponseOptions& options) {
  const int n = s.num_dofs(), m = s.num_inputs();
  const int nc = static_cast<int>(coupling.wheel_displacement.rows());
  const int nf = static_cast<int>(frequencies_hz.size());
  CoupledFrequencyResponse r;
  r.vehicle.frequencies_hz = frequencies_hz;
  r.vehicle.q.resize(n, nf);
  r.vehicle.u = Eigen::MatrixXcd::Zero(m, nf);
  r.force.resize(nc, nf);
  r.deflection.resize(nc, nf);
  r.irregularity.resize(nc, nf);
  auto fail = [&](core::SolveStatus status, const std::string& message) {
    r.vehicle.status = status;
    r.vehicle.message = message;
    return r;
  };
  std::string why;
  if (!options.IsValid(&why)) return fail(core::SolveStatus::kInvalidInput, why);
  if (coupling.wheel_displacement.cols() != n || !coupling.compliance || !irregularity) {
    return fail(core::SolveStatus::kInvalidInput,
                "track coupling: W must have num_dofs columns and G(ω) and v̂ must be given");
  }
  if (m > 0 && !inputs) return fail(core::SolveStatus::kInvalidInput, "the system has inputs: give û");
  const int nt = n + nc;
  Eigen::UmfPackLU<Eigen::SparseMatrix<Complex>> umfpack;
  for (int k = 0; k < nf; ++k) {
    const double f = frequencies_hz[k], w = 2.0 * M_PI * f;
    const Eigen::MatrixXcd g = coupling.compliance(w);
    if (g.rows() != nc || g.cols() != nc || !AllFinite(g)) {
      return fail(core::SolveStatus::kInvalidInput,
                  fmt::format("track compliance G at f = {:.6g} Hz is not a finite {}×{} matrix",
                              f, nc, nc));
    }
    const Eigen::VectorXcd v = irregularity(f);
    if (v.size() != nc) return fail(core::SolveStatus::kInvalidInput, "irregularity size != contacts");
    // Balanced form: F = σ F', the contact rows multiplied by σ, with σ the scale of D,
    // so that D, σW and σ²G are all of the order of a stiffness (N/m) and the condition
    // estimate measures the problem, not its units.
    const Eigen::MatrixXcd d = s.K.cast<Complex>() - (w * w) * s.M.cast<Complex>() +
                               Complex(0.0, w) * s.C.cast<Complex>();
    double sigma = 1.0;
    for (int i = 0; i < n; ++i) sigma = std::max(sigma, std::abs(d(i, i)));
    Eigen::MatrixXcd a(nt, nt);
    a.topLeftCorner(n, n) = d;
    a.topRightCorner(n, nc) = -sigma * coupling.wheel_displacement.transpose().cast<Complex>();
    a.bottomLeftCorner(nc, n) = sigma * coupling.wheel_displacement.cast<Complex>();
    a.bottomRightCorner(nc, nc) = (sigma * sigma) * g;
    Eigen::VectorXcd rhs = Eigen::VectorXcd::Zero(nt);
    if (m > 0) {
      const Eigen::VectorXcd u = inputs(f);
      if (u.size() != m) return fail(core::SolveStatus::kInvalidInput, "input amplitudes size != inputs");
      r.vehicle.u.col(k) = u;
      rhs.head(n) = (s.Ku.cast<Complex>() + Complex(0.0, w) * s.Cu.cast<Complex>()) * u;
    }
    rhs.tail(nc) = sigma * v;
    Eigen::VectorXcd x;
    if (options.backend != SolverBackend::kSparse) {   // kSchur: LU here (the track's G(ω))
      Eigen::PartialPivLU<Eigen::MatrixXcd> lu(a);
      const double rcond = lu.rcond();
      if (!(rcond >= options.min_rcond)) {
        return fail(core::SolveStatus::kSingular,
                    fmt::format("vehicle–track system singular at f = {:.6g} Hz (reciprocal "
                                "condition {:.3g})",
                                f, rcond));
      }
      x = lu.solve(rhs);
    } else {
      Eigen::SparseMatrix<Complex> sp = a.sparseView();
      umfpack.compute(sp);   // the pattern of G may change with ω: analyse every time
      if (umfpack.info() != Eigen::Success) {
        return fail(core::SolveStatus::kSingular,
                    fmt::format("UMFPACK: vehicle–track system singular at f = {:.6g} Hz", f));
      }
      x = umfpack.solve(rhs);
    }
    if (!AllFinite(x)) {
      return fail(core::SolveStatus::kSingular, fmt::format("non-finite solution at f = {:.6g} Hz", f));
    }
    r.vehicle.q.col(k) = x.head(n);
    r.force.col(k) = sigma * x.tail(nc);
    r.deflection.col(k) = g * r.force.col(k);
    r.irregularity.col(k) = v;
  }
  return r;
}

}  // namespace railfreq::analysis
