#pragma once
/// Outcome of a numerical solve. The error rule of railfreq (ARCHITECTURE.md):
///  - library numerics (contact, track, psd, model, linearize, analysis, timesim) report
///    numerical trouble as a returned SolveStatus with a message in their result, never as
///    silent NaN output and never as an exception (Ceres' LinearSolverTerminationType);
///  - only the application layers (general_vehicle, tsc, studies, app: the drivers that build a vehicle from a deck and run it) turn a non-success
///    status into core::NumericalError, and app:: into exit code 3;
///  - a user's input error is a deck::DeckError (located) or std::invalid_argument.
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
