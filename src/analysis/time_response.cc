#include "railfreq/analysis/time_response.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/LU>
#include <fmt/format.h>
#include <unsupported/Eigen/MatrixFunctions>

namespace railfreq::analysis {
namespace {

Eigen::MatrixXd Block(const Eigen::MatrixXd& x, const std::vector<int>& r,
                      const std::vector<int>& c) {
  Eigen::MatrixXd b(r.size(), c.size());
  for (size_t i = 0; i < r.size(); ++i)
    for (size_t j = 0; j < c.size(); ++j) b(i, j) = x(r[i], c[j]);
  return b;
}

Eigen::MatrixXd Rows(const Eigen::MatrixXd& x, const std::vector<int>& r) {
  Eigen::MatrixXd b(r.size(), x.cols());
  for (size_t i = 0; i < r.size(); ++i) b.row(i) = x.row(r[i]);
  return b;
}

// ẋ = A x + B u + B1 u̇ over x = [q1; q̇1; q0] (see the header).
struct StateForm {
  std::vector<int> massive, massless;
  Eigen::MatrixXd A, B, B1;
};

core::SolveStatus BuildStateForm(const linearize::LinearSystem& s, StateForm* f, std::string* why) {
  const int n = s.num_dofs(), m = s.num_inputs();
  for (int i = 0; i < n; ++i) {
    (s.M.row(i).cwiseAbs().maxCoeff() > 0.0 ? f->massive : f->massless).push_back(i);
  }
  const std::vector<int>& p1 = f->massive;
  const std::vector<int>& p0 = f->massless;
  const int n1 = static_cast<int>(p1.size()), n0 = static_cast<int>(p0.size());
  const Eigen::MatrixXd cu = s.Cu.size() == 0 ? Eigen::MatrixXd::Zero(n, m) : s.Cu;
  Eigen::FullPivLU<Eigen::MatrixXd> m_lu(Block(s.M, p1, p1));
  if (n1 > 0 && !m_lu.isInvertible()) {
    *why = "mass matrix of the DOFs with mass is singular";
    return core::SolveStatus::kSingular;
  }
  const Eigen::MatrixXd c11 = Block(s.C, p1, p1), c10 = Block(s.C, p1, p0),
                        c01 = Block(s.C, p0, p1), c00 = Block(s.C, p0, p0);
  const Eigen::MatrixXd k11 = Block(s.K, p1, p1), k10 = Block(s.K, p1, p0),
                        k01 = Block(s.K, p0, p1), k00 = Block(s.K, p0, p0);
  const Eigen::MatrixXd ku1 = Rows(s.Ku, p1), ku0 = Rows(s.Ku, p0);
  const Eigen::MatrixXd cu1 = Rows(cu, p1), cu0 = Rows(cu, p0);
  // q̇0 = P1 q1 + P2 q̇1 + P0 q0 + R u + R1 u̇.
  Eigen::MatrixXd pq1 = Eigen::MatrixXd::Zero(n0, n1), pv1 = Eigen::MatrixXd::Zero(n0, n1),
                  pq0 = Eigen::MatrixXd::Zero(n0, n0), r = Eigen::MatrixXd::Zero(n0, m),
                  r1 = Eigen::MatrixXd::Zero(n0, m);
  if (n0 > 0) {
    Eigen::FullPivLU<Eigen::MatrixXd> c_lu(c00);
    if (!c_lu.isInvertible()) {
      *why = "a massless DOF has no damping coupling (C00 singular): it is not a first-order "
             "state";
      return core::SolveStatus::kSingular;
    }
    pq1 = -c_lu.solve(k01);
    pv1 = -c_lu.solve(c01);
    pq0 = -c_lu.solve(k00);
    r = c_lu.solve(ku0);
    r1 = c_lu.solve(cu0);
  }
  const int ns = 2 * n1 + n0;
  f->A = Eigen::MatrixXd::Zero(ns, ns);
  f->B = Eigen::MatrixXd::Zero(ns, m);
  f->B1 = Eigen::MatrixXd::Zero(ns, m);
  f->A.block(0, n1, n1, n1).setIdentity();
  if (n1 > 0) {
    // M11 q̈1 = −K11 q1 − C11 q̇1 − K10 q0 − C10 q̇0 + Ku1 u + Cu1 u̇.
    f->A.block(n1, 0, n1, n1) = m_lu.solve(-k11 - c10 * pq1);
    f->A.block(n1, n1, n1, n1) = m_lu.solve(-c11 - c10 * pv1);
    if (n0 > 0) f->A.block(n1, 2 * n1, n1, n0) = m_lu.solve(-k10 - c10 * pq0);
    f->B.block(n1, 0, n1, m) = m_lu.solve(ku1 - c10 * r);
    f->B1.block(n1, 0, n1, m) = m_lu.solve(cu1 - c10 * r1);
  }
  if (n0 > 0) {
    f->A.block(2 * n1, 0, n0, n1) = pq1;
    f->A.block(2 * n1, n1, n0, n1) = pv1;
    f->A.block(2 * n1, 2 * n1, n0, n0) = pq0;
    f->B.block(2 * n1, 0, n0, m) = r;
    f->B1.block(2 * n1, 0, n0, m) = r1;
  }
  return core::SolveStatus::kSuccess;
}

bool Finite(const Eigen::MatrixXd& x) { return x.allFinite(); }

}  // namespace

SampledInputs SampleTrackInputs(const linearize::LinearSystem& s, const std::vector<TrackProfile>& profiles,
                                double speed_mps, double start_time_s, double time_step_s,
                                int num_samples, int max_derivative) {
  if (!(speed_mps > 0.0) || !std::isfinite(speed_mps) || !(time_step_s > 0.0) ||
      !std::isfinite(time_step_s) || !std::isfinite(start_time_s) || num_samples < 1 ||
      max_derivative < 0) {
    throw std::invalid_argument(fmt::format(
        "SampleTrackInputs: needs V > 0, h > 0, finite t0, n >= 1 and max derivative >= 0; got "
        "V = {} m/s, h = {} s, t0 = {} s, n = {}, max derivative = {}",
        speed_mps, time_step_s, start_time_s, num_samples, max_derivative));
  }
  const int m = s.num_inputs();
  if (static_cast<int>(s.input_x_m.size()) != m) {
    throw std::invalid_argument(fmt::format(
        "SampleTrackInputs: the system has {} inputs but {} input positions", m,
        s.input_x_m.size()));
  }
  double x_lead = -INFINITY;
  for (double x : s.input_x_m) x_lead = std::max(x_lead, x);
  SampledInputs in;
  in.start_time_s = start_time_s;
  in.time_step_s = time_step_s;
  in.derivatives.assign(max_derivative + 1, Eigen::MatrixXd::Zero(m, num_samples));
  for (const TrackProfile& p : profiles) {
    if (p.gains.size() != m || !p.sample) {
      throw std::invalid_argument(fmt::format(
          "SampleTrackInputs: profile '{}' needs {} gains and a sampler", p.name, m));
    }
    for (int j = 0; j < m; ++j) {
      if (p.gains[j] == 0.0) continue;
      const double delay_m = x_lead - s.input_x_m[j];
      const Eigen::MatrixXd xi = p.sample(speed_mps * start_time_s - delay_m,
                                          speed_mps * time_step_s, num_samples, max_derivative);
      if (xi.rows() != max_derivative + 1 || xi.cols() != num_samples) {
        throw std::invalid_argument(fmt::format(
            "SampleTrackInputs: profile '{}' returned {}x{} samples, expected {}x{}", p.name,
            xi.rows(), xi.cols(), max_derivative + 1, num_samples));
      }
      double v_pow = 1.0;
      for (int d = 0; d <= max_derivative; ++d, v_pow *= speed_mps) {
        in.derivatives[d].row(j) += p.gains[j] * v_pow * xi.row(d);
      }
    }
  }
  return in;
}

TimeResponse SolveTimeResponse(const linearize::LinearSystem& s, const std::vector<RandomOutput>& outputs,
                               const SampledInputs& in) {
  TimeResponse r;
  auto fail = [&](core::SolveStatus st, const std::string& msg) {
    r.status = st;
    r.message = msg;
    r.times_s.clear();
    r.outputs.resize(0, 0);
    return r;
  };
  const int n = s.num_dofs(), m = s.num_inputs();
  if (s.M.cols() != n || s.C.rows() != n || s.C.cols() != n || s.K.rows() != n ||
      s.K.cols() != n || s.Ku.rows() != n ||
      (s.Cu.size() != 0 && (s.Cu.rows() != n || s.Cu.cols() != m))) {
    return fail(core::SolveStatus::kInvalidInput, "system matrices have inconsistent sizes");
  }
  if (!Finite(s.M) || !Finite(s.C) || !Finite(s.K) || !Finite(s.Ku) || !Finite(s.Cu)) {
    return fail(core::SolveStatus::kInvalidInput, "system matrices hold non-finite coefficients");
  }
  if (!(in.time_step_s > 0.0) || !std::isfinite(in.time_step_s) ||
      !std::isfinite(in.start_time_s)) {
    return fail(core::SolveStatus::kInvalidInput,
                fmt::format("time step must be > 0 and finite, got {} s", in.time_step_s));
  }
  const int ns_samples = in.num_samples();
  if (ns_samples < 1) return fail(core::SolveStatus::kInvalidInput, "no input samples");
  int max_r = 0;
  for (const RandomOutput& o : outputs) {
    if (o.map.Cq.size() != n || (o.map.Du.size() != 0 && o.map.Du.size() != m) ||
        o.derivative < 0) {
      return fail(core::SolveStatus::kInvalidInput, "output '" + o.map.name + "': inconsistent sizes");
    }
    max_r = std::max(max_r, o.derivative);
  }
  if (static_cast<int>(in.derivatives.size()) < max_r + 1) {
    return fail(core::SolveStatus::kInvalidInput,
                fmt::format("outputs need input derivatives up to order {}, {} given", max_r,
                            static_cast<int>(in.derivatives.size()) - 1));
  }
  for (size_t d = 0; d < in.derivatives.size(); ++d) {
    if (in.derivatives[d].rows() != m || in.derivatives[d].cols() != ns_samples) {
      return fail(core::SolveStatus::kInvalidInput,
                  fmt::format("input derivative {} is {}x{}, expected {}x{}", d,
                              in.derivatives[d].rows(), in.derivatives[d].cols(), m, ns_samples));
    }
    if (!Finite(in.derivatives[d])) {
      return fail(core::SolveStatus::kInvalidInput,
                  fmt::format("input derivative {} holds non-finite samples", d));
    }
  }
  StateForm f;
  std::string why;
  const core::SolveStatus st = BuildStateForm(s, &f, &why);
  if (st != core::SolveStatus::kSuccess) return fail(st, why);
  const int ns = static_cast<int>(f.A.rows());
  const int n1 = static_cast<int>(f.massive.size());
  const double h = in.time_step_s;
  // Van Loan: exp([A G 0; 0 0 I/h; 0 0 0]·h).
  const Eigen::MatrixXd g = f.A * f.B1 + f.B;
  Eigen::MatrixXd big = Eigen::MatrixXd::Zero(ns + 2 * m, ns + 2 * m);
  big.topLeftCorner(ns, ns) = f.A * h;
  big.block(0, ns, ns, m) = g * h;
  big.block(ns, ns + m, m, m).setIdentity();
  const Eigen::MatrixXd e = big.exp();
  if (!Finite(e)) {
    return fail(core::SolveStatus::kNoConvergence,
                fmt::format("the matrix exponential of the {}-state system over h = {} s is not "
                            "finite",
                            ns, h));
  }
  const Eigen::MatrixXd phi = e.topLeftCorner(ns, ns);
  const Eigen::MatrixXd gamma0 = e.block(0, ns, ns, m);
  const Eigen::MatrixXd gamma1 = e.block(0, ns + m, ns, m);
  // Output rows: y^(r) = Cx A^r x + Σ_s D_s u^(s).
  const int no = static_cast<int>(outputs.size());
  Eigen::MatrixXd ox(no, ns);
  std::vector<std::vector<Eigen::RowVectorXd>> od(no);
  for (int o = 0; o < no; ++o) {
    const linearize::OutputMap& map = outputs[o].map;
    const int rr = outputs[o].derivative;
    Eigen::RowVectorXd cx = Eigen::RowVectorXd::Zero(ns);
    for (int i = 0; i < n1; ++i) cx[i] = map.Cq[f.massive[i]];
    for (size_t i = 0; i < f.massless.size(); ++i) cx[2 * n1 + i] = map.Cq[f.massless[i]];
    std::vector<Eigen::RowVectorXd> powers(rr + 1);   // Cx A^p
    powers[0] = cx;
    for (int p = 1; p <= rr; ++p) powers[p] = powers[p - 1] * f.A;
    ox.row(o) = powers[rr];
    od[o].assign(rr + 1, Eigen::RowVectorXd::Zero(m));
    for (int sd = 0; sd < rr; ++sd) {
      od[o][sd] += powers[rr - 1 - sd] * f.B;
      od[o][sd + 1] += powers[rr - 1 - sd] * f.B1;
    }
    if (map.Du.size() == m) od[o][rr] += map.Du;
  }
  r.times_s.resize(ns_samples);
  r.outputs.resize(no, ns_samples);
  const Eigen::MatrixXd& u = in.derivatives[0];
  Eigen::VectorXd xt = -f.B1 * u.col(0);   // x = 0 at rest
  Eigen::VectorXd x(ns), next(ns);
  for (int i = 0; i < ns_samples; ++i) {
    r.times_s[i] = in.start_time_s + i * h;
    x.noalias() = xt + f.B1 * u.col(i);
    for (int o = 0; o < no; ++o) {
      double y = ox.row(o).dot(x);
      for (size_t sd = 0; sd < od[o].size(); ++sd) y += od[o][sd].dot(in.derivatives[sd].col(i));
      r.outputs(o, i) = y;
    }
    if (i + 1 < ns_samples) {
      next.noalias() = phi * xt;
      next.noalias() += gamma0 * u.col(i);
      next.noalias() += gamma1 * (u.col(i + 1) - u.col(i));
      xt.swap(next);
    }
  }
  if (!Finite(r.outputs)) {
    return fail(core::SolveStatus::kNoConvergence,
                "the response is not finite (an unstable system grew beyond the range of "
                "double)");
  }
  return r;
}

}  // namespace railfreq::analysis
