// Frequency-response back-ends: dense (Eigen LU per frequency) vs sparse (UMFPACK, symbolic
// analysis reused) on banded systems of growing size, and vs the real-Schur sweep (the
// default, issue 16 goal 3) on a dense 100-DOF system at 2000 frequencies. Run with
// bench/run.sh, which prints the ratios measured in the same run. Not part of the test suite.
#include <cstdlib>
#include <vector>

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

// Dense 100-DOF system (random SPD M, K, a PSD C), 2000 frequencies 0.1–10 Hz.
railfreq::linearize::LinearSystem Dense100() {
  const int n = 100;
  railfreq::linearize::LinearSystem s;
  std::srand(1);
  const Eigen::MatrixXd a = Eigen::MatrixXd::Random(n, n), b = Eigen::MatrixXd::Random(n, n),
                        c = Eigen::MatrixXd::Random(n, n);
  s.M = a * a.transpose() + n * Eigen::MatrixXd::Identity(n, n);
  s.K = 1e4 * (b * b.transpose() + n * Eigen::MatrixXd::Identity(n, n));
  s.C = 10.0 * (c * c.transpose());
  s.Ku = Eigen::MatrixXd::Random(n, 2);
  s.Cu = Eigen::MatrixXd::Zero(n, 2);
  s.input_x_m = {0.0, 2.5};
  return s;
}

void BM_Dense100At2000(benchmark::State& state, railfreq::analysis::SolverBackend backend) {
  const auto s = Dense100();
  std::vector<double> f;
  for (int i = 0; i < 2000; ++i) f.push_back(0.1 + 9.9 * i / 1999.0);
  for (auto _ : state) {
    auto r = railfreq::analysis::SolveFrequencyResponse(
        s, f, [](double) { return Eigen::VectorXcd::Ones(2); }, {backend});
    benchmark::DoNotOptimize(r.q.data());
    state.counters["lu_fallbacks"] = r.lu_fallbacks;
  }
}

BENCHMARK_CAPTURE(BM_Dense100At2000, schur, railfreq::analysis::SolverBackend::kSchur)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Dense100At2000, lu, railfreq::analysis::SolverBackend::kDense)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FrequencyResponse, schur, railfreq::analysis::SolverBackend::kSchur)
    ->Arg(6)->Arg(60)->Arg(300)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FrequencyResponse, dense, railfreq::analysis::SolverBackend::kDense)
    ->Arg(6)->Arg(60)->Arg(300)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FrequencyResponse, sparse, railfreq::analysis::SolverBackend::kSparse)
    ->Arg(6)->Arg(60)->Arg(300)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
