#pragma once
/// Thrown by the application layers (general_vehicle, tsc, studies, app: the drivers that build a vehicle from a deck and run it) when a library
/// analysis returns a non-success SolveStatus (the error rule in solve_status.h), so that
/// the programs report numerical trouble and exit with code 3 instead of writing NaN.
#include <stdexcept>
#include <string>

#include "railfreq/core/solve_status.h"

namespace railfreq::core {

class NumericalError : public std::runtime_error {
 public:
  NumericalError(SolveStatus status, const std::string& message)
      : std::runtime_error(message), status_(status) {}
  SolveStatus status() const { return status_; }

 private:
  SolveStatus status_;
};

}  // namespace railfreq::core
