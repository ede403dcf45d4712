#pragma once
/// A response-like one-sided spectrum for the octave-band tests: 400 log-spaced frequencies
/// from 0.05 to 200 Hz, a single resonance at 1.3 Hz (loss factor 0.2) of height 1e-3/0.04,
/// and a zero last sample (the band integrals must cope with it).
#include <cmath>
#include <vector>

namespace railfreq::testing {

inline void ResonanceSpectrum(std::vector<double>* f_hz, std::vector<double>* g) {
  const int n = 400;
  for (int i = 0; i < n; ++i) {
    const double x = 0.05 * std::pow(200.0 / 0.05, static_cast<double>(i) / (n - 1));
    const double r = x / 1.3;
    f_hz->push_back(x);
    g->push_back(i == n - 1 ? 0.0 : 1e-3 / ((1 - r * r) * (1 - r * r) + 0.04 * r * r));
  }
}

}  // namespace railfreq::testing
