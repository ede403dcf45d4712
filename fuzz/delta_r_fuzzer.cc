// libFuzzer target: Δr files (contact/delta_r_io.h), one- and two-column, then a bounded use
// of the function: values and integrals at the ends, the equilibrium, and both equivalent-
// conicity methods at four amplitudes. The first byte chooses the grid given with the file:
// none (two-column files) or one of eight (y_start, y_step) pairs. Documented:
// contact::ProfileError; anything else, or a NaN in a result, is a finding.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "fuzz_support.h"
#include "railfreq/contact/delta_r_io.h"
#include "railfreq/contact/equivalent_conicity.h"

namespace {

void CheckNotNan(double v, const char* what) {
  if (std::isnan(v)) {
    std::fprintf(stderr, "delta_r_fuzzer: %s is NaN\n", what);
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace railfreq::contact;
  if (size < 1) return -1;
  const uint8_t mode = data[0];
  const std::string text(railfreq::fuzz::AsText(data + 1, size - 1));
  // (y_start, y_step) in m; the last ones are the edges a user reaches by mistake.
  static const double kGrids[8][2] = {{-0.01, 1e-4}, {-0.0068, 1e-4}, {0.0, 1e-3},
                                      {-1.0, 0.5},   {-1e-3, 1e-9},  {-1e300, 1e300},
                                      {1e-320, 1e-320}, {-0.005, 0.0001}};
  DeltaRGrid grid;
  if ((mode & 8) != 0) {
    grid.y_start_m = kGrids[mode & 7][0];
    grid.y_step_m = kGrids[mode & 7][1];
  }
  try {
    const DeltaRFunction dr = ParseDeltaRTable(text, "fuzz.dat", grid);
    const double a = dr.y_min(), b = dr.y_max();
    CheckNotNan(dr.Value(a), "Value(y_min)");
    CheckNotNan(dr.Value(b), "Value(y_max)");
    CheckNotNan(dr.Integral(b), "Integral(y_max)");
    CheckNotNan(dr.FirstMoment(a, b), "FirstMoment");
    double y_eq = 0.0;
    if (dr.Equilibrium(&y_eq)) CheckNotNan(y_eq, "Equilibrium");
    const double half = 0.5 * (b - a);
    std::vector<double> amplitudes = {1e-3, 3e-3, 6e-3};
    if (std::isfinite(half) && half > 0.0) amplitudes.push_back(half);
    KinematicConicityOptions options;
    options.quadrature_panels = 64;
    for (const auto& points : {KinematicEquivalentConicity(dr, amplitudes, options),
                               RegressionEquivalentConicity(dr, amplitudes)}) {
      for (const ConicityPoint& p : points) {
        if (p.status != ConicityStatus::kOk) continue;
        CheckNotNan(p.tan_gamma_e, "tan_gamma_e");
        CheckNotNan(p.wavelength_m, "wavelength_m");
      }
    }
  } catch (const ProfileError&) {
  }
  return 0;
}
