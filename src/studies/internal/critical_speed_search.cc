#include "studies/internal/critical_speed_search.h"

#include <stdexcept>

#include <fmt/format.h>

#include "railfreq/deck/deck_error.h"

namespace railfreq::studies::internal {

std::optional<SpeedRange> DeckCriticalRange(const general_vehicle::VehicleInputs& in) {
  if (!in.has_critical_range) return std::nullopt;
  return SpeedRange{in.critical_min_mps, in.critical_max_mps, in.critical_step_mps};
}

void ThrowRangeError(const general_vehicle::VehicleInputs& in, const std::string& option,
                     const std::string& message) {
  if (!option.empty()) throw std::invalid_argument(fmt::format("{}: {}", option, message));
  deck::SourceLocation where = in.critical_step_where;
  if (where.file.empty()) where = in.deck_end;
  throw deck::DeckError(where, "CRITICAL", "dV", message);
}

analysis::CriticalSpeedOptions CriticalSpeedSearch(const general_vehicle::VehicleInputs& in,
                                                   const std::optional<SpeedRange>& range,
                                                   double threshold, int num_dofs,
                                                   const std::string& option) {
  analysis::CriticalSpeedOptions o;
  if (range) {
    o.v_min_mps = range->min_mps;
    o.v_max_mps = range->max_mps;
    o.v_step_mps = range->step_mps;
  }
  o.damping_threshold = threshold;
  o.tolerance_mps = in.tolerance_mps;
  o.max_frequency_hz = in.max_mode_frequency_hz;
  const double min_tolerance = analysis::kMinRelativeCriticalTolerance * o.v_max_mps;
  if (o.tolerance_mps < min_tolerance) {
    const std::string why = fmt::format(
        "{:g} m/s is below what double precision resolves at the highest speed {:g} m/s: at "
        "least {:g} m/s ({:g} x the highest speed)",
        o.tolerance_mps, o.v_max_mps, min_tolerance, analysis::kMinRelativeCriticalTolerance);
    deck::SourceLocation where = in.tolerance_where;
    if (where.file.empty()) where = in.deck_end;
    throw deck::DeckError(where, "TOLERANCE", "value", why);
  }
  const double points = analysis::CriticalScanPointCount(o);
  if (points > analysis::kMaxCriticalScanPoints) {
    ThrowRangeError(in, option,
                    fmt::format("the step {:g} m/s gives {:g} speeds from {:g} to {:g} m/s, above "
                                "the limit of {:g} speeds: use a coarser step",
                                o.v_step_mps, points, o.v_min_mps, o.v_max_mps,
                                analysis::kMaxCriticalScanPoints));
  }
  const double bytes = analysis::CriticalScanBytes(o, num_dofs);
  if (bytes > analysis::kMaxCriticalScanBytes) {
    ThrowRangeError(in, option,
                    fmt::format("{:g} speeds of the {}-DOF system would keep about {:.3g} GB of "
                                "mode shapes, above the limit of {:g} GB: use a coarser step",
                                points, num_dofs, bytes / 1e9,
                                analysis::kMaxCriticalScanBytes / 1e9));
  }
  std::string why;
  if (!o.IsValid(&why)) ThrowRangeError(in, option, why);
  return o;
}

}  // namespace railfreq::studies::internal
