// One timed run of the finite-element discrete-support track (track::DiscreteRailModel) for
// bench/track_fe_scaling.sh, which starts one process per size and method (so that each
// peak RSS is its own) and prints the table, the ratios and the growth exponent.
//   railfreq_track_fe_scaling DOFS FREQUENCIES METHOD
// METHOD: band (ReceptanceSweep, kBandLu: the default), sparse (ReceptanceSweep, kSparseLu:
// UMFPACK, one symbolic analysis), previous (Receptances per frequency with kSparseLu: the
// path before issue 16 goal 5, symbolic and numeric at every frequency), dense (Eigen
// partial-pivot LU of the assembled dense D(ω), n² complex values).
// The track: UIC60 rail on pads, 150 kg half-sleepers every 0.6 m on ballast (the test
// suite's ballasted track), elements of 0.075 m (8 per bay), length chosen for DOFS; the
// frequencies 20–2000 Hz evenly spaced; receptances at x = 0 (a support) and 2.5 m.
// Prints one JSON line: dofs, length, times (s), peak RSS (MB), and the receptances at the
// first, middle and last frequency (for the script's agreement check between methods).
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <fmt/format.h>

#include "railfreq/track/discrete_rail_model.h"

namespace {

using railfreq::track::DiscreteRailModel;
using railfreq::track::DiscreteRailOptions;
using Complex = std::complex<double>;

DiscreteRailOptions Track(double length_m) {
  DiscreteRailOptions o;
  o.rail = railfreq::track::RailBeam{210e9 * 3.055e-5, 60.64};
  o.support = DiscreteRailOptions::Support::kDiscrete;
  o.discrete.pad_stiffness_n_per_m = 200e6;
  o.discrete.pad_damping_ns_per_m = 28e3;
  o.discrete.sleeper_mass_kg = 150.0;
  o.discrete.ballast_stiffness_n_per_m = 40e6;
  o.discrete.ballast_damping_ns_per_m = 47e3;
  o.discrete.spacing_m = 0.6;
  o.track_length_m = length_m;
  o.end_damping_length_m = std::min(20.0, 0.25 * length_m);
  o.node_points_x_m = {0.0, 2.5};
  return o;
}

double Seconds(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

// H by dense LU of D(ω) = K + iωC − ω²M (the loads at the two nodes are unit vectors).
Eigen::MatrixXcd DenseReceptances(const DiscreteRailModel& model, const Eigen::MatrixXd& k,
                                  const Eigen::MatrixXd& c, const Eigen::MatrixXd& m,
                                  const std::vector<int>& dofs, double w) {
  const Eigen::MatrixXcd d = k.cast<Complex>() + Complex(0.0, w) * c.cast<Complex>() -
                             (w * w) * m.cast<Complex>();
  Eigen::MatrixXcd b = Eigen::MatrixXcd::Zero(model.num_dofs(), dofs.size());
  for (size_t p = 0; p < dofs.size(); ++p) b(dofs[p], p) = 1.0;
  const Eigen::MatrixXcd x = d.partialPivLu().solve(b);
  Eigen::MatrixXcd h(dofs.size(), dofs.size());
  for (size_t p = 0; p < dofs.size(); ++p) h.row(p) = x.row(dofs[p]);
  return h;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: %s DOFS FREQUENCIES band|sparse|previous|dense\n", argv[0]);
    return 2;
  }
  const double target = std::atof(argv[1]);
  const int nf = std::atoi(argv[2]);
  const std::string method = argv[3];
  // DOFs grow linearly with the length: scale from a 60 m model, then correct once for
  // the ends (outside the timing).
  double length = target * 60.0 / DiscreteRailModel(Track(60.0)).num_dofs();
  length *= target / DiscreteRailModel(Track(length)).num_dofs();
  DiscreteRailOptions o = Track(length);
  const auto t0 = std::chrono::steady_clock::now();
  if (method != "band") o.solver = DiscreteRailOptions::Solver::kSparseLu;
  const DiscreteRailModel model(o);
  const std::vector<double> points{0.0, 2.5};
  std::vector<double> omegas;
  for (int k = 0; k < nf; ++k) omegas.push_back(2 * M_PI * (20.0 + 1980.0 * k / std::max(1, nf - 1)));
  const auto t1 = std::chrono::steady_clock::now();

  std::vector<Eigen::MatrixXcd> h;
  if (method == "band" || method == "sparse") {
    for (auto& r : model.ReceptanceSweep(points, omegas)) {
      if (r.status != railfreq::core::SolveStatus::kSuccess) {
        std::fprintf(stderr, "%s\n", r.message.c_str());
        return 3;
      }
      h.push_back(r.h);
    }
  } else if (method == "previous") {
    for (double w : omegas) {
      auto r = model.Receptances(points, w);
      if (r.status != railfreq::core::SolveStatus::kSuccess) return 3;
      h.push_back(r.h);
    }
  } else if (method == "dense") {
    const Eigen::MatrixXd k(model.stiffness_matrix()), c(model.damping_matrix()),
        m(model.mass_matrix());
    std::vector<int> dofs;
    for (double x : points) {
      const auto& nx = model.node_x_m();
      dofs.push_back(2 * static_cast<int>(std::lower_bound(nx.begin(), nx.end(), x - 1e-9) - nx.begin()));
    }
    for (double w : omegas) h.push_back(DenseReceptances(model, k, c, m, dofs, w));
  } else {
    std::fprintf(stderr, "unknown method %s\n", method.c_str());
    return 2;
  }
  const auto t2 = std::chrono::steady_clock::now();
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  auto cplx = [](Complex z) { return fmt::format("[{:.17g}, {:.17g}]", z.real(), z.imag()); };
  std::string samples;
  for (int k : {0, nf / 2, nf - 1}) {
    for (int i = 0; i < 2; ++i) {
      for (int j = 0; j < 2; ++j) samples += (samples.empty() ? "" : ", ") + cplx(h[k](i, j));
    }
  }
  std::printf("%s\n",
              fmt::format("{{\"method\": \"{}\", \"dofs\": {}, \"bandwidth\": {}, \"length_m\": {:.2f}, "
                          "\"frequencies\": {}, \"build_s\": {:.4f}, \"solve_s\": {:.4f}, "
                          "\"total_s\": {:.4f}, \"peak_rss_mb\": {:.1f}, \"h\": [{}]}}",
                          method, model.num_dofs(), model.bandwidth(), o.track_length_m, nf,
                          Seconds(t0, t1), Seconds(t1, t2), Seconds(t0, t2),
                          usage.ru_maxrss / 1024.0, samples)
                  .c_str());
  return 0;
}
