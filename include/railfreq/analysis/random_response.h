#pragma once
/// Response of a LinearSystem to random track irregularities (RAILPL, TSC §3): each
/// irregularity component c (vertical profile, cross-level, …) is one stationary random
/// process ξ_c(x) along the track with a one-sided temporal PSD S_c(f) at the running speed,
/// met by input j with a gain g_cj and the delay τ_j = (x_lead − x_j)/V of its position:
///   u_j(t) = Σ_c g_cj ξ_c(t − τ_j).
/// The inputs are thus fully correlated within a component (the cross-spectral matrix
/// S_u = a_c S_c a_cᴴ, a_cj = g_cj e^{−iωτ_j}: wheelbase filtering) and the components are
/// mutually uncorrelated, so for an output y (a displacement Cq q + Du u, or its
/// derivative of order r, multiplied by (iω)^r):
///   S_y(f) = Σ_c |H_y(f) a_c(f)|² S_c(f),   H_y a_c = (iω)^r (Cq q̂_c + Du a_c),
/// with q̂_c the harmonic response to û = a_c (SolveFrequencyResponses: one factorisation
/// per frequency serves every component).
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "railfreq/analysis/frequency_response.h"
#include "railfreq/linearize/linear_system.h"

namespace railfreq::analysis {

struct RandomComponent {
  std::string name;                         ///< e.g. "vertical profile"
  Eigen::VectorXd gains;                    ///< g_cj, size num_inputs
  std::function<double(double frequency_hz)> temporal_psd;   ///< S_c(f), one-sided, (unit)²/Hz
};

struct RandomOutput {
  linearize::OutputMap map;
  int derivative = 0;                       ///< 0 displacement, 1 velocity, 2 acceleration
};

struct RandomResponse {
  core::SolveStatus status = core::SolveStatus::kSuccess;
  std::string message;
  std::vector<double> frequencies_hz;
  Eigen::MatrixXd psd;                      ///< S_y: num_outputs × num_frequencies, one-sided
  bool ok() const { return status == core::SolveStatus::kSuccess; }
};

/// @param speed_mps V > 0 (the delays). Numerical failure is a status, never NaN.
RandomResponse SolveRandomResponse(const linearize::LinearSystem& system,
                                   const std::vector<RandomOutput>& outputs,
                                   const std::vector<double>& frequencies_hz,
                                   const std::vector<RandomComponent>& components,
                                   double speed_mps, const FrequencyResponseOptions& options = {});

}  // namespace railfreq::analysis
