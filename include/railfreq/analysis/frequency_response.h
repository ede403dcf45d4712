#pragma once
/// Steady-state harmonic response of a LinearSystem (TSC eq. 5-45):
///   (K − ω² M + iω C) q̂ = (Ku + iω Cu) û(ω),   ω = 2π f,
/// over a list of frequencies, with û given per frequency (e.g. the delayed
/// multi-point track input of TrackInputPhasors). Two back-ends giving the same
/// numbers: dense (Eigen partial-pivot LU) and sparse (UMFPACK, the symbolic
/// factorisation computed once and reused at every frequency).
#include <complex>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "railfreq/linearize/linear_system.h"
#include "railfreq/core/solve_status.h"

namespace railfreq::analysis {

enum class SolverBackend { kDense, kSparse };

struct FrequencyResponseOptions {
  SolverBackend backend = SolverBackend::kDense;
  /// Dense back-end: a reciprocal condition estimate below this is reported singular.
  double min_rcond = 1e-13;
  bool IsValid(std::string* why) const;
};

/// Complex input amplitudes û (size num_inputs) at a frequency in Hz.
using InputAmplitudes = std::function<Eigen::VectorXcd(double frequency_hz)>;

struct FrequencyResponse {
  core::SolveStatus status = core::SolveStatus::kSuccess;
  std::string message;              ///< why, when status != kSuccess
  std::vector<double> frequencies_hz;
  Eigen::MatrixXcd q;               ///< q̂: num_dofs × num_frequencies
  Eigen::MatrixXcd u;               ///< û: num_inputs × num_frequencies
  bool ok() const { return status == core::SolveStatus::kSuccess; }
  /// ŷ = Cq q̂ + Du û at every frequency (a displacement output).
  Eigen::VectorXcd Output(const linearize::OutputMap& output) const;
};

FrequencyResponse SolveFrequencyResponse(const linearize::LinearSystem& system,
                                         const std::vector<double>& frequencies_hz,
                                         const InputAmplitudes& inputs,
                                         const FrequencyResponseOptions& options = {});

/// Several input cases at once: at each frequency K − ω²M + iωC is factorised once and
/// solved for every case (e.g. FULL's symmetric, antisymmetric and track inputs).
/// On failure every result carries the status and message.
std::vector<FrequencyResponse> SolveFrequencyResponses(const linearize::LinearSystem& system,
                                                      const std::vector<double>& frequencies_hz,
                                                      const std::vector<InputAmplitudes>& inputs,
                                                      const FrequencyResponseOptions& options = {});

/// Phasors of a sinusoidal track irregularity of unit amplitude met by every
/// input point: û_j = exp(−iω τ_j), τ_j = (x_lead − x_j)/V, x_lead = max_j x_j
/// (trailing wheels lag the leading one; TSC eqs. 4-10, 5-27 with the physical
/// sign of the phase). @param speed_mps V > 0.
Eigen::VectorXcd TrackInputPhasors(const linearize::LinearSystem& system, double frequency_hz,
                                   double speed_mps);

}  // namespace railfreq::analysis
