// Dense (Eigen LU) vs sparse (UMFPACK, symbolic analysis reused) frequency-response
// back-ends on banded systems of growing size. Run with bench/run.sh, which prints
// the sparse/dense time ratio measured in the same run. Not part of the test suite.
#include <benchmark/benchmark.h>

#include "railfreq/analysis/frequency_response.h"

namespace {

railfreq::linearize::LinearSystem Chain(int n) {
  railfreq::linearize::LinearSystem s;
  s.M = Eigen::MatrixXd::Zero(n, n);
  s.K = Eigen::MatrixXd::Zero(n, n);
  s.C = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    s.M(i, i) = 100.0;
    s.K(i, i) = 2e6;
    s.C(i, i) = 2e3;
    if (i + 1 < n) s.K(i, i + 1) = s.K(i + 1, i) = -1e6, s.C(i, i + 1) = s.C(i + 1, i) = -1e3;
  }
  s.Ku = Eigen::MatrixXd::Zero(n, 1);
  s.Ku(0, 0) = 1e6;
  s.Cu = Eigen::MatrixXd::Zero(n, 1);
  s.input_x_m = {0.0};
  return s;
}

void BM_FrequencyResponse(benchmark::State& state, railfreq::analysis::SolverBackend backend) {
  const auto s = Chain(static_cast<int>(state.range(0)));
  std::vector<double> f;
  for (int i = 0; i < 50; ++i) f.push_back(0.1 * (i + 1));
  for (auto _ : state) {
    auto r = railfreq::analysis::SolveFrequencyResponse(
        s, f, [](double) { return Eigen::VectorXcd::Ones(1); }, {backend});
    benchmark::DoNotOptimize(r.q.data());
  }
}

BENCHMARK_CAPTURE(BM_FrequencyResponse, dense, railfreq::analysis::SolverBackend::kDense)
    ->Arg(6)->Arg(60)->Arg(300)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FrequencyResponse, sparse, railfreq::analysis::SolverBackend::kSparse)
    ->Arg(6)->Arg(60)->Arg(300)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
