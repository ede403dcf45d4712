// FASTSIM's exact Jacobian (contact::Fastsim(input, &jacobian): forward-mode dual numbers,
// six derivatives) against central differences over the six variables ξ, η, φ, N, a, b
// (12 perturbed calls + the base call = 13 plain Fastsim calls), at the same states in the
// same process. Prints the time per Jacobian of each route and their ratio, per grid size
// (default 20; e.g. `railfreq_fastsim_jacobian_bench 20 40`). A benchmark, not a test: no
// thresholds. Built with -DRAILFREQ_BUILD_BENCH=ON (target railfreq_fastsim_jacobian_bench,
// the release preset's -O3), or by hand from the two sources (one line):
//   g++ -std=c++17 -O3 -Iinclude -I/usr/include/eigen3 bench/fastsim_jacobian_bench.cc
//       src/contact/fastsim.cc src/contact/kalker.cc -lfmt -o /tmp/fastsim_jacobian_bench
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "railfreq/contact/fastsim.h"

namespace {

using railfreq::contact::Fastsim;
using railfreq::contact::FastsimInput;
using railfreq::contact::FastsimJacobian;
using railfreq::contact::FastsimResult;
using railfreq::contact::kNumFastsimVariables;
using Clock = std::chrono::steady_clock;

// States of the range met in the profile contact: adhesion, partial slip, spin, sliding.
std::vector<FastsimInput> States(int n) {
  const double s[][5] = {{5e-3, 6.5e-3, 2e-6, -1e-6, 1e-3},   {4e-3, 9e-3, 8e-4, 6e-4, 0.6},
                         {7e-3, 4.4e-3, 8e-3, 4e-3, 0.2},     {6.1e-3, 2.1e-3, 1e-4, -1e-4, 3.0},
                         {2.2e-3, 7.1e-3, -6e-4, 2e-4, -0.4}, {6e-3, 6.3e-3, 3e-4, -2e-4, 0.1}};
  std::vector<FastsimInput> out;
  for (const auto& v : s) {
    FastsimInput in;
    in.a_m = v[0];
    in.b_m = v[1];
    in.xi = v[2];
    in.eta = v[3];
    in.phi_per_m = v[4];
    in.normal_force_n = 80e3;
    in.shear_modulus_pa = 80e9;
    in.poisson_ratio = 0.28;
    in.nx = in.ny = n;
    out.push_back(in);
  }
  return out;
}

double* Variable(FastsimInput& in, int k) {
  double* v[] = {&in.xi, &in.eta, &in.phi_per_m, &in.normal_force_n, &in.a_m, &in.b_m};
  return v[k];
}

// 13 plain calls; returns a checksum so that the work is not optimised away.
double CentralDifferences(const FastsimInput& in) {
  double sum = Fastsim(in).fx_n;
  for (int k = 0; k < kNumFastsimVariables; ++k) {
    FastsimInput p = in, m = in;
    const double h = 1e-6 * std::max(std::abs(*Variable(p, k)), 1e-9);
    *Variable(p, k) += h;
    *Variable(m, k) -= h;
    const FastsimResult rp = Fastsim(p), rm = Fastsim(m);
    sum += (rp.fx_n - rm.fx_n + rp.fy_n - rm.fy_n + rp.mz_nm - rm.mz_nm) / (2.0 * h);
  }
  return sum;
}

double Exact(const FastsimInput& in) {
  FastsimJacobian j;
  const FastsimResult r = Fastsim(in, &j);
  double sum = r.fx_n;
  for (int k = 0; k < kNumFastsimVariables; ++k) sum += j.d[0][k] + j.d[1][k] + j.d[2][k];
  return sum;
}

// Seconds per Jacobian of one pass of `reps` repetitions over the states.
template <typename F>
double TimePerJacobian(const std::vector<FastsimInput>& states, F f, int reps,
                       double* checksum) {
  const Clock::time_point t0 = Clock::now();
  for (int i = 0; i < reps; ++i) {
    for (const FastsimInput& in : states) *checksum += f(in);
  }
  const double t = std::chrono::duration<double>(Clock::now() - t0).count();
  return t / (reps * static_cast<double>(states.size()));
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> grids;
  for (int i = 1; i < argc; ++i) grids.push_back(std::atoi(argv[i]));
  if (grids.empty()) grids.push_back(20);
  std::printf("FASTSIM Jacobian, 6 states, 1 thread; best of 7 interleaved rounds\n");
  const auto plain = [](const FastsimInput& in) { return Fastsim(in).fx_n; };
  for (int n : grids) {
    const std::vector<FastsimInput> states = States(n);
    const int reps = std::max(1, 400000 / (13 * n * n));
    double checksum = 0.0, t_fd = 1e300, t_exact = 1e300, t_plain = 1e300;
    for (int round = 0; round < 7; ++round) {  // interleaved, so that load affects all three
      t_fd = std::min(t_fd, TimePerJacobian(states, CentralDifferences, reps, &checksum));
      t_exact = std::min(t_exact, TimePerJacobian(states, Exact, reps, &checksum));
      t_plain = std::min(t_plain, TimePerJacobian(states, plain, reps, &checksum));
    }
    std::printf(
        "  grid %d x %d: one plain call %.2f us; central differences (13 calls) %.2f us; "
        "exact (dual numbers) %.2f us; exact / central differences = %.3f, exact / plain = "
        "%.2f  (checksum %.3g)\n",
        n, n, 1e6 * t_plain, 1e6 * t_fd, 1e6 * t_exact, t_exact / t_fd, t_exact / t_plain,
        checksum);
  }
  return 0;
}
