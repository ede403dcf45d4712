#pragma once
/// Outcome of a numerical solve: numerical trouble is a returned status with a
/// message, never silent NaN output (DESIGN.md; Ceres' LinearSolverTerminationType).
#include <string>

namespace railfreq::core {

enum class SolveStatus {
  kSuccess,
  kSingular,       ///< the dynamic-stiffness matrix (or pencil) is singular at some frequency
  kNoConvergence,  ///< an iterative solver did not converge
  kInvalidInput,   ///< inconsistent sizes, non-finite coefficients
};

const char* ToString(SolveStatus status);

}  // namespace railfreq::core
