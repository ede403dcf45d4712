#pragma once
/// A range of forward speeds: min_mps < max_mps, step_mps > 0 (m/s), for sweeps and the
/// critical-speed search.

namespace railfreq::studies {

struct SpeedRange {
  double min_mps = 0.0, max_mps = 0.0, step_mps = 1.0;
};

}  // namespace railfreq::studies
