#pragma once
/// Steady-state harmonic response of a LinearSystem (TSC eq. 5-45):
///   (K − ω² M + iω C) q̂ = (Ku + iω Cu) û(ω),   ω = 2π f,
/// over a list of frequencies, with û given per frequency (e.g. the delayed
/// multi-point track input of TrackInputPhasors). Three back-ends giving the same
/// numbers:
///  - kSchur (default): the first-order state matrix S of the system (x = [q1; q̇1; q0],
///    massless DOFs q0 as first-order states, as ComputeModes' kReduced: ẋ = S x + G f) is
///    reduced once to real Schur form S = U T Uᵀ (U orthogonal, T quasi-triangular); at each
///    frequency (iω I − T) y = (UᵀG) b is solved by back substitution and q̂ = (U's q rows) y:
///    O(N n) work instead of the O(n³) of an LU (N = 2 n1 + n0). Each frequency's q̂ is
///    checked on the original equation A q̂ = b (A = K − ω²M + iωC): where its componentwise
///    backward error max_i |b − A q̂|_i / max((|A||q̂| + |b|)_i, 1e-4·max_k (|A||q̂| + |b|)_k)
///    (the floor: a row whose load and response vanish is judged against the rest) exceeds
///    kSchurBackwardErrorTol,
///    one step of iterative refinement, and if that does not reach it, the dense LU. M11 or
///    C00 that cannot be inverted (reciprocal condition below min_rcond) or a Schur failure
///    send the whole sweep to LU, as do fewer than kSchurMinFrequencies frequencies (the
///    reduction's O(N³) is then not earned back: a 300-DOF chain at 50 frequencies is 1.5×
///    faster by LU) and more than kSchurMaxStates states. FrequencyResponse::lu_fallbacks
///    counts the frequencies solved by LU.
///  - kDense: Eigen partial-pivot LU of K − ω²M + iωC at each frequency;
///  - kSparse: UMFPACK, the symbolic factorisation computed once and reused at every
///    frequency.
#include <complex>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "railfreq/linearize/linear_system.h"
#include "railfreq/core/solve_status.h"

namespace railfreq::analysis {

enum class SolverBackend { kSchur, kDense, kSparse };

/// kSchur: the largest accepted componentwise backward error of a frequency's solution
/// (~5000 ε: the transforms by U spread round-off over all components; still 100 times
/// below the 1e-10 agreement asked of it).
constexpr double kSchurBackwardErrorTol = 1e-12;

/// kSchur is used from this many frequencies and up to this many states (2 n1 + n0 ≤ 2 n).
constexpr int kSchurMinFrequencies = 100;
constexpr int kSchurMaxStates = 2000;

struct FrequencyResponseOptions {
  SolverBackend backend = SolverBackend::kSchur;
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
  int lu_fallbacks = 0;             ///< kSchur: frequencies solved by LU instead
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
