#pragma once
/// Variants of a LinearSystem for stability studies.
///  - RemoveDofs: the DOFs are held at zero (blocked by elimination: the rows and columns
///    of M, C, K and the rows of Ku, Cu are deleted). This is the limit of the very stiff
///    springs to the ground that Universal Mechanism uses for "blocked" wheelsets
///    (≈ 1e10 N/m), without their spurious high-frequency modes.
///  - WithoutDamping: C = 0 and Cu = 0 (every damper and every velocity-proportional
///    force removed, creep damping included), then the massless DOFs q0 (series-damper
///    nodes), which have no dynamics left, are condensed statically:
///      K ← K11 − K10 K00⁻¹ K01,   Ku ← Ku1 − K10 K00⁻¹ Ku0.
///    A damper in series with a stiffness then carries no force, as when it is removed.
#include <string>
#include <vector>

#include "railfreq/core/solve_status.h"
#include "railfreq/linearize/linear_system.h"

namespace railfreq::analysis {

/// @throws std::out_of_range if an index is not a DOF of the system (duplicates allowed).
linearize::LinearSystem RemoveDofs(const linearize::LinearSystem& system, const std::vector<int>& dofs);

/// DOFs whose row and column of M are exactly zero.
std::vector<int> MasslessDofs(const linearize::LinearSystem& system);

/// The undamped system, or why it does not exist.
struct UndampedSystem {
  linearize::LinearSystem system;
  /// kSingular if K00 of the massless DOFs is singular (a node connected to nothing but
  /// dampers); then `system` is empty and `message` names a node.
  core::SolveStatus status = core::SolveStatus::kSuccess;
  std::string message;
};
UndampedSystem WithoutDamping(const linearize::LinearSystem& system);

}  // namespace railfreq::analysis
