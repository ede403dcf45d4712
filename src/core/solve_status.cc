#include "railfreq/core/solve_status.h"

namespace railfreq::core {

const char* ToString(SolveStatus status) {
  switch (status) {
    case SolveStatus::kSuccess: return "success";
    case SolveStatus::kSingular: return "singular matrix";
    case SolveStatus::kNoConvergence: return "no convergence";
    case SolveStatus::kInvalidInput: return "invalid input";
  }
  return "?";
}

}  // namespace railfreq::core
