#pragma once
/// Steady-state harmonic response of a vehicle whose wheels run on a flexible track that
/// enters as a frequency-dependent compliance between the contact points (TSC §7, HALF):
///   contact j: wheel displacement z_j = W_j q (upward, m), rail under it displaced
///   downward by w_j, with w = G(ω) F, and the wheel staying on the rail:
///     z = v − G(ω) F,
///   F_j the dynamic wheel–rail force (compression increment, N: upward on the wheel,
///   downward on the rail), v_j the irregularity (unloaded rail height, m) at contact j.
/// With e^{iωt} and D(ω) = K − ω²M + iωC the unknowns q̂, F̂ (n + n_c) solve
///   [ D(ω)   −Wᵀ  ] [q̂]   [ (Ku + iωCu) û ]
///   [ W      G(ω) ] [F̂] = [ v̂            ],
/// which holds for a rigid track too (G = 0: z = v exactly). TSC eqs. 7-1…7-4 are this
/// with y3, y4 = z (HALF measures them downward, F as the force on the rail).
/// Dense (LU) and sparse (UMFPACK) back-ends, as SolveFrequencyResponse.
#include <functional>
#include <vector>

#include <Eigen/Core>

#include "railfreq/analysis/frequency_response.h"
#include "railfreq/linearize/linear_system.h"

namespace railfreq::analysis {

struct TrackCoupling {
  /// W: row j gives the displacement of the wheel at contact j (n_c × num_dofs).
  Eigen::MatrixXd wheel_displacement;
  /// G(ω) (m/N), n_c × n_c: the rail deflection at contact i per unit force at contact j.
  std::function<Eigen::MatrixXcd(double omega_rad_s)> compliance;
};

struct CoupledFrequencyResponse {
  FrequencyResponse vehicle;   ///< q̂ and û (status and message for the whole solve)
  Eigen::MatrixXcd force;      ///< F̂: n_c × num_frequencies (N)
  Eigen::MatrixXcd deflection; ///< rail deflection ŵ = G F̂ (downward, m)
  Eigen::MatrixXcd irregularity;  ///< v̂: n_c × num_frequencies
  bool ok() const { return vehicle.ok(); }
};

/// Irregularity amplitudes v̂ (size n_c) at a frequency in Hz.
using IrregularityAmplitudes = std::function<Eigen::VectorXcd(double frequency_hz)>;

/// @param inputs  the vehicle's own inputs û (size num_inputs; may be empty when it has none).
/// Numerical failure (singular matrix, non-finite G) is a status in vehicle.status.
CoupledFrequencyResponse SolveCoupledFrequencyResponse(const linearize::LinearSystem& system,
                                                       const TrackCoupling& coupling,
                                                       const std::vector<double>& frequencies_hz,
                                                       const IrregularityAmplitudes& irregularity,
                                                       const InputAmplitudes& inputs = {},
                                                       const FrequencyResponseOptions& options = {});

}  // namespace railfreq::analysis
