#pragma once
/// Time-domain response of a LinearSystem to sampled track inputs,
///   M q̈ + C q̇ + K q = Ku u(t) + Cu u̇(t),   q = q̇ = 0 at the first sample,
/// by the exact discretisation of the first-order form for a piecewise-linear input
/// (first-order "triangle" hold between samples, Franklin, Powell & Workman, Digital
/// Control of Dynamic Systems).
///
/// State: massless DOFs q0 (zero rows of M: series-damper nodes) are first-order states as
/// in ComputeModes(kReduced), q̇0 = C00⁻¹(Ku0 u + Cu0 u̇ − K01 q1 − C01 q̇1 − K00 q0), so with
/// x = [q1; q̇1; q0]:  ẋ = A x + B u + B1 u̇.  The u̇ term is removed by x̃ = x − B1 u,
/// x̃' = A x̃ + G u, G = A B1 + B, and over a step h with u linear from u_i to u_{i+1}
///   x̃_{i+1} = Φ x̃_i + Γ0 u_i + Γ1 (u_{i+1} − u_i),
/// Φ, Γ0, Γ1 the top blocks of exp([A G 0; 0 0 I/h; 0 0 0]·h) (Van Loan 1978; Eigen's
/// MatrixFunctions). This is exact for a piecewise-linear u, with no stability limit on h
/// (the propagator is the exact e^{Ah}); for a smooth input the only error is the interpolation: a harmonic of ω is met with the gain
/// sinc²(ωh/2) ≈ 1 − (ωh)²/12 (plus images above the Nyquist frequency of the samples).
/// Outputs: as RandomOutput defines them, y^(r) = d^r/dt^r (Cq q + Du u), evaluated at
/// every sample from the state and the input derivatives (inputs.derivatives[s] = u^(s)):
///   y^(r) = Cx A^r x + Σ_{s<r} Cx A^{r−1−s} (B u^(s) + B1 u^(s+1)) + Du u^(r).
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "railfreq/linearize/linear_system.h"
#include "railfreq/analysis/random_response.h"
#include "railfreq/core/solve_status.h"

namespace railfreq::analysis {

/// Inputs sampled at t_i = start_time_s + i·time_step_s, i = 0 … n−1:
/// derivatives[s](j, i) = d^s u_j/dt^s (t_i) (m, m/s, m/s²). derivatives[0] is required;
/// derivatives up to the highest output derivative r are needed (u^(r) appears in y^(r)).
struct SampledInputs {
  double start_time_s = 0.0;
  double time_step_s = 0.0;   ///< h > 0 (s)
  std::vector<Eigen::MatrixXd> derivatives;
  int num_samples() const {
    return derivatives.empty() ? 0 : static_cast<int>(derivatives[0].cols());
  }
};

/// One track irregularity ξ(x) with the gains g_j of the inputs that meet it, as in
/// RandomComponent: u_j(t) = Σ_c g_cj ξ_c(V t − (x_lead − x_j)) (the delays τ_j of
/// SolveRandomResponse; x_lead = max x_j). `sample(x0, dx, n, max_d)` returns rows
/// ξ, ξ', …, ξ^(max_d) on x0 + i·dx (e.g. psd::TrackRealisation::Sample).
struct TrackProfile {
  std::string name;
  Eigen::VectorXd gains;      ///< g_cj, size num_inputs
  std::function<Eigen::MatrixXd(double x0_m, double dx_m, int n, int max_derivative)> sample;
};

/// u, u̇ = V ξ', …, u^(max_d) = V^max_d ξ^(max_d) at t_i = t0 + i h for a vehicle at speed V.
/// @throws std::invalid_argument if a gains size differs from num_inputs, a sampler is
///         missing or returns the wrong shape, V ≤ 0, h ≤ 0 or n < 1.
SampledInputs SampleTrackInputs(const linearize::LinearSystem& system,
                                const std::vector<TrackProfile>& profiles, double speed_mps,
                                double start_time_s, double time_step_s, int num_samples,
                                int max_derivative);

struct TimeResponse {
  core::SolveStatus status = core::SolveStatus::kSuccess;
  std::string message;
  std::vector<double> times_s;   ///< t_i
  Eigen::MatrixXd outputs;       ///< y_o^(r_o)(t_i): num_outputs × num_samples
  bool ok() const { return status == core::SolveStatus::kSuccess; }
};

/// Integrates from rest (q = q̇ = 0 at t_0) over every sample of `inputs`.
/// Status kInvalidInput for inconsistent sizes, non-finite data or missing input
/// derivatives; kSingular if M of the DOFs with mass or C00 of the massless DOFs is
/// singular; kNoConvergence if the discretisation or the response is not finite (an
/// unstable system growing beyond the range of double). Never NaN.
TimeResponse SolveTimeResponse(const linearize::LinearSystem& system, const std::vector<RandomOutput>& outputs,
                               const SampledInputs& inputs);

}  // namespace railfreq::analysis
