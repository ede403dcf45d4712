#include "railfreq/contact/gauge_widening_tables.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <thread>

#include <fmt/format.h>

#include "railfreq/core/numerical_error.h"
#include "railfreq/core/parallel_for.h"

namespace railfreq::contact {

std::vector<GaugeWideningTable> ComputeGaugeWideningTables(const WheelsetTrackSetup& setup,
                                                           double min_widening_m,
                                                           double max_widening_m,
                                                           const ContactTableOptions& options,
                                                           int threads) {
  if (!std::isfinite(min_widening_m) || !std::isfinite(max_widening_m)) {
    throw std::invalid_argument("gauge widening tables: the widening range must be finite");
  }
  if (min_widening_m > max_widening_m) {
    throw std::invalid_argument("gauge widening tables: the smallest widening exceeds the largest");
  }
  if (max_widening_m > kMaxGaugeWideningM || min_widening_m < -kMaxGaugeNarrowingM) {
    throw std::invalid_argument(fmt::format(
        "gauge widening tables: the track's gauge varies from {:.4g} to {:.4g} mm; tabulated "
        "are widenings up to {:.4g} mm and narrowings up to {:.4g} mm",
        1e3 * min_widening_m, 1e3 * max_widening_m, 1e3 * kMaxGaugeWideningM, 1e3 * kMaxGaugeNarrowingM));
  }
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("gauge widening tables: " + why);
  // The hull rounded outwards to the step; a tiny excess over a node (round-off) is not a node.
  const double eps = 1e-9;
  const int j_min = static_cast<int>(std::floor(min_widening_m / kGaugeTableStepM + eps));
  const int j_max = static_cast<int>(std::ceil(max_widening_m / kGaugeTableStepM - eps));
  std::vector<GaugeWideningTable> out;
  for (int j = j_min; j <= j_max; ++j) {
    if (j != 0) out.push_back({j * kGaugeTableStepM, nullptr});
  }
  if (threads <= 0) threads = static_cast<int>(std::clamp(std::thread::hardware_concurrency(), 1u, 8u));
  core::ParallelFor(out.size(), threads, [&](std::size_t k) {
    const double w = out[k].widening_m;
    WheelsetTrackSetup s = setup;
    s.track_gauge_m += w;
    ContactTableOptions o = options;
    const double steps = std::ceil((options.half_range_m + 0.5 * w) / options.step_m - eps);
    o.half_range_m = std::max(1.0, steps) * options.step_m;
    auto table = std::make_shared<const ContactLookupTable>(ContactLookupTable::Compute(ContactGeometry(s), o));
    if (table->status() != core::SolveStatus::kSuccess) {
      throw core::NumericalError(table->status(), fmt::format("the contact table of the gauge widened by "
                                                              "{:.4g} mm: {}", 1e3 * w, table->message()));
    }
    out[k].table = std::move(table);
  });
  return out;
}

}  // namespace railfreq::contact
