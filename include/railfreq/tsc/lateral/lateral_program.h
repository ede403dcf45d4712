#pragma once
/// Program LATERAL (TSC report §6): rigid car body (lateral, yaw, roll) on two trucks
/// (lateral, yaw; their roll follows the track cross-level), four wheelsets (lateral,
/// yaw) with linear creep, gravitational stiffness and the optional gyroscopic moment;
/// 15 coordinates of Table 6-2. Built from general elements (spring–dampers, torsional
/// springs, vertical secondary springs, WheelsetContact) and linearised at speed V.
///
/// Coordinates and signs: our frame is x forward, y left, z up; the report's equations
/// (6-2, 6-3) are consistent with the same y and yaw and with a roll angle of opposite
/// sign (a point at height h moves laterally by +hθ in the report, −hθ here). So the
/// report's q9 (car roll) and θ0 (cross-level) are −(roll about +x); responses are
/// reported in the report's convention. Wheelset lateral coordinates are absolute for
/// IOPT 1 and relative to the rails for IOPT 2 (Table 6-2), as the report defines them.
/// Input phases use physical delays exp(−iωτ) for trailing positions (the report prints
/// the opposite sign; see README).
#include <array>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "railfreq/analysis/complex_modes.h"
#include "railfreq/linearize/linear_system.h"
#include "railfreq/model/vehicle.h"
#include "railfreq/tsc/lateral/lateral_inputs.h"
#include "railfreq/report/results.h"

namespace railfreq::tsc {

/// Symbols and descriptions of the 15 coordinates (Table 6-2).
struct LateralCoordinate {
  const char* symbol;        ///< "X1", "PSI1", …, "THETA"
  const char* description;   ///< "Leading Truck Front Axle Lateral Displacement", …
  bool angular;
};
extern const std::array<LateralCoordinate, 15> kLateralCoordinates;

struct LateralModel {
  model::Vehicle vehicle;
  /// Report coordinate j (0-based) = sign[j] · q[dof[j]] (+ the rail-relative correction
  /// of the wheelsets under IOPT 2, see OutputMaps).
  std::array<int, 15> dof{};
  std::array<double, 15> sign{};
  std::array<int, 4> wheelset{};          ///< body indices, leading first
  std::array<int, 4> wheelset_input{};    ///< alignment (IOPT 1) or cross-level (IOPT 2) input
  std::array<int, 2> truck_input{-1, -1}; ///< cross-level input at the truck centres (IOPT 2)
  /// Signed permutation T with q_report = T q (15 × num_dofs) for the matrices.
  Eigen::MatrixXd report_transform;
  /// The wheel–rail parameters used (given by the deck, or derived from profiles).
  model::WheelsetContactParameters contact;
  /// Set when the contact was derived from profiles (which linearisation, Hertz patches).
  std::optional<linearize::QuasiLinearContact> quasi_linear;
  double static_wheel_load_n = 0.0;   ///< Q = g (m_b/8 + m_t/4 + m_w/2), per wheel
  /// Every alignment input (y of the track at a wheelset, m) and every cross-level input
  /// (roll of the track about +x, rad, = (z_L − z_R)/(2b)) the model has, leading first.
  std::vector<int> alignment_inputs, cross_level_inputs;
  int car = -1;                       ///< car body index
};

/// The track inputs of the model: the deck's IOPT (alignment δ0 at the wheelsets, or
/// cross-level at the wheelsets and truck centres), or both at once for the random response
/// (PSD card); the matrices M, C, K are the same, only the input matrices differ.
enum class LateralTrackInputs { kIopt, kAlignmentAndCrossLevel };

/// With profile contact (inputs.profile_contact), ALPHA, KG, FSUBL, FT and 2L are derived
/// by linearize::QuasiLineariseContact at the static wheel load Q.
/// @throws deck::DeckError if LL − 2D ≠ W; core::NumericalError if the profile
///         contact cannot be linearised.
LateralModel BuildLateralModel(const LateralInputs& inputs,
                                LateralTrackInputs track_inputs = LateralTrackInputs::kIopt);

struct LateralRun {
  LateralModel model;
  linearize::LinearSystem system;
  analysis::ModesResult modes;
  Eigen::MatrixXcd q_report;     ///< report coordinates, normalised (15 × num_frequencies)
  report::Results results;
};

/// @throws core::NumericalError on solver failure.
LateralRun RunLateral(const LateralInputs& inputs);

void PrintLateralReport(std::ostream& out, const LateralInputs& inputs, const LateralRun& run);

}  // namespace railfreq::tsc
