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
/// is factorised once by UMFPACK (umfpack_zl_*) and solved for unit loads at the points.
/// The free ends are made non-reflecting by a damping ramp: an extra dashpot to ground per
/// length c_end(x) = c_max · r², r = (|x| − (L/2 − ℓ_end))/ℓ_end ∈ [0, 1], over the last ℓ_end
/// of each end (per element, at its mid-point).
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "railfreq/core/solve_status.h"

#include "railfreq/track/beam_on_foundation.h"
#include "railfreq/track/layered_support.h"

namespace railfreq::track {

struct DiscreteRailOptions {
  enum class Support { kDiscrete, kContinuous };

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
  /// UMFPACK's reciprocal condition estimate (min/max |U_ii|) below this is singular.
  double min_rcond = 1e-12;

  bool IsValid(std::string* why) const;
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
  /// A singular D(ω) (rcond < min_rcond) or a failed UMFPACK step is returned as status
  /// kSingular with a message (core/solve_status.h: the error rule).
  ReceptanceResult Receptances(const std::vector<double>& points_x_m, double omega_rad_s) const;

  int num_dofs() const { return static_cast<int>(mass_.rows()); }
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
};

}  // namespace railfreq::track
