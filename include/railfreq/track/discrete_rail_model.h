#pragma once
/// Finite-element model of one rail: Euler–Bernoulli beam elements (Hermite cubic, nodes
/// with deflection w and rotation θ, consistent mass) over −L/2 ≤ x ≤ L/2, on
///   (a) discrete supports at x = support_offset + j·d, each a rail pad (k_p, c_p) to a
///       sleeper mass m_s (one DOF of the model) on ballast (k_b, c_b) to ground, or
///   (b) a continuous Winkler foundation s, c per length (consistent element matrices).
/// A real M, C, K system (the sleepers are DOFs, not a frequency-dependent SupportStiffness),
/// assembled sparse; per frequency the complex dynamic stiffness (e^{iωt}, as
/// analysis::FrequencyResponse)
///   D(ω) = K + iω C − ω² M
/// is factorised once and solved for unit loads at the points, by
///   - kBandLu (default): LAPACK's band LU with partial pivoting (zgbtrf). The DOFs are
///     taken node by node (w, θ, then the sleeper under the node), which makes D a band
///     matrix of half-bandwidth bandwidth() = 4: O(n) work and memory per frequency;
///   - kSparseLu: UMFPACK (umfpack_zl_*; one symbolic analysis per ReceptanceSweep, a
///     numeric one per frequency), the general sparse LU and the route before the band LU,
///     kept as a cross-check (about 9× slower on this band matrix).
/// Size: num_dofs() ≤ kMaxDiscreteRailDofs, checked by IsValid from an upper bound on the
/// DOFs (MaxDofs) before anything is allocated. Time and memory grow linearly with the DOFs
/// (bench/track_fe_scaling.sh): 50 000 DOFs (1.76 km at 8 elements per 0.6 m bay), 100
/// frequencies, 2 points: 1.2 s on one core, 34 MB peak, about 600 bytes per DOF.
/// The free ends are made non-reflecting by a damping ramp: an extra dashpot to ground per
/// length c_end(x) = c_max · r², r = (|x| − (L/2 − ℓ_end))/ℓ_end ∈ [0, 1], over the last ℓ_end
/// of each end (per element, at its mid-point).
#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "railfreq/core/solve_status.h"

#include "railfreq/track/beam_on_foundation.h"
#include "railfreq/track/layered_support.h"

namespace railfreq::track {

/// The largest model (DOFs) DiscreteRailOptions::IsValid accepts (about 1.2 GB at peak).
inline constexpr double kMaxDiscreteRailDofs = 2e6;

struct DiscreteRailOptions {
  enum class Support { kDiscrete, kContinuous };
  enum class Solver { kBandLu, kSparseLu };

  RailBeam rail;                        ///< EI > 0 (N·m²), m > 0 (kg/m)
  Support support = Support::kDiscrete;
  LayeredSupport discrete{};            ///< kDiscrete: k_p, k_b > 0; c_p, c_b, m_s ≥ 0; d > 0
  /// kDiscrete: supports at x = support_offset_m + j·d inside the track (0: a support under
  /// x = 0; d/2: x = 0 mid-span).
  double support_offset_m = 0.0;
  double continuous_stiffness_n_per_m2 = 0.0;   ///< kContinuous: s ≥ 0, N/m²
  double continuous_damping_ns_per_m2 = 0.0;    ///< kContinuous: c ≥ 0, N·s/m²
  double track_length_m = 120.0;                ///< L > 0, the rail spans [−L/2, L/2]
  /// Largest element length h (m); every interval between consecutive supports and node
  /// points is split into equal elements no longer than this (default d/8 for d = 0.6 m).
  double max_element_length_m = 0.075;
  /// Points made mesh nodes (m, inside the track), e.g. the wheel contact points;
  /// receptances at other points are Hermite-interpolated.
  std::vector<double> node_points_x_m;
  double end_damping_length_m = 20.0;           ///< ℓ_end, 0 ≤ ℓ_end ≤ L/2
  double end_damping_ns_per_m2 = 2.0e5;         ///< c_max ≥ 0, N·s/m² (0: no ramp)
  Solver solver = Solver::kBandLu;
  /// The LU's reciprocal condition estimate min_i |U_ii| / max_i |U_ii| (UMFPACK's RCOND;
  /// the same for the band LU) below this is singular.
  double min_rcond = 1e-12;

  /// False (with why) for invalid values or a model of more than kMaxDiscreteRailDofs DOFs.
  bool IsValid(std::string* why) const;
  /// Upper bound on the DOFs of the model (from L/h, L/d and the node points; no
  /// allocation): 2 (L/h + intervals + 1) + supports. Needs h, L > 0 (and d > 0 for
  /// kDiscrete); infinite for absurd options.
  double MaxDofs() const;
};

/// Receptances at one frequency, or why they could not be computed.
struct ReceptanceResult {
  Eigen::MatrixXcd h;   ///< m/N; empty unless status == kSuccess
  core::SolveStatus status = core::SolveStatus::kSuccess;
  std::string message;  ///< names ω and what failed
};

class DiscreteRailModel {
 public:
  /// @throws std::invalid_argument if !options.IsValid (the message says why).
  explicit DiscreteRailModel(const DiscreteRailOptions& options);

  /// Receptance matrix H(i, j) = rail deflection at points[i] per unit downward force at
  /// points[j] (m/N, static value positive), H = Hᵀ. A point off the nodes gets the
  /// consistent load vector of the Hermite shape functions and the same interpolation.
  /// @param points_x_m  inside [−L/2, L/2]. @param omega_rad_s  finite.
  /// @throws std::invalid_argument for a point outside the track or non-finite ω.
  /// A singular D(ω) (rcond < min_rcond) or a failed LU step is returned as status
  /// kSingular with a message (core/solve_status.h: the error rule).
  ReceptanceResult Receptances(const std::vector<double>& points_x_m, double omega_rad_s) const;
  /// Receptances at each of omegas_rad_s (element k at ω_k; a singular frequency does not
  /// stop the others), with one band storage (kBandLu) or one symbolic analysis (kSparseLu)
  /// for the whole sweep. @throws as Receptances.
  std::vector<ReceptanceResult> ReceptanceSweep(const std::vector<double>& points_x_m,
                                                const std::vector<double>& omegas_rad_s) const;

  int num_dofs() const { return static_cast<int>(mass_.rows()); }
  /// Half-bandwidth of D(ω) in the node-by-node order (kBandLu): 4 with supports, else 3.
  int bandwidth() const { return bandwidth_; }
  int num_elements() const { return static_cast<int>(node_x_m_.size()) - 1; }
  /// Rail node positions (m), increasing; rail DOFs are w = 2i, θ = 2i + 1; sleeper DOFs
  /// (kDiscrete) follow the rail DOFs, in the order of support_x_m().
  const std::vector<double>& node_x_m() const { return node_x_m_; }
  const std::vector<double>& support_x_m() const { return support_x_m_; }
  const Eigen::SparseMatrix<double>& mass_matrix() const { return mass_; }
  const Eigen::SparseMatrix<double>& damping_matrix() const { return damping_; }
  const Eigen::SparseMatrix<double>& stiffness_matrix() const { return stiffness_; }
  const DiscreteRailOptions& options() const { return options_; }

 private:
  DiscreteRailOptions options_;
  std::vector<double> node_x_m_;
  std::vector<double> support_x_m_;
  Eigen::SparseMatrix<double> mass_, damping_, stiffness_;
  /// kBandLu: position of each DOF in the node-by-node order, and the band slot of each
  /// stored entry of K, C and M (in the order of their value arrays).
  std::vector<int> band_index_;
  std::vector<std::size_t> slots_k_, slots_c_, slots_m_;
  int bandwidth_ = 0;

  std::vector<ReceptanceResult> BandSweep(const std::vector<double>& points_x_m,
                                          const std::vector<double>& omegas) const;
  std::vector<ReceptanceResult> SparseSweep(const std::vector<double>& points_x_m,
                                            const std::vector<double>& omegas) const;
};

}  // namespace railfreq::track
