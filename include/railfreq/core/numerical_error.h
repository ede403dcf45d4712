#pragma once
/// Thrown by program-level drivers (presets) when an analysis returns a
/// non-success SolveStatus, so that front-ends report numerical trouble and
/// exit non-zero instead of writing NaN.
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
