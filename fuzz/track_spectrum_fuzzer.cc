// libFuzzer target: track spectrum specs (psd/track_spectrum_spec.h: --track SPEC, deck PSD
// cards) and TABLE files (psd::ReadTabulated), then a bounded use of each component the spec
// provides: the density at five wavenumbers, the mean square over its range, and a small
// realisation (64 harmonics) tabulated for time integration (psd::TabulatedRealisation) and
// evaluated. Input: the first line is the spec; the rest is the file "table.psd" in the
// scratch directory (TABLE:table.psd). Specs naming another directory are skipped.
// Documented: std::invalid_argument, and ReadTabulated's std::runtime_error
// "file:line: error: …"; anything else, or a NaN result, is a finding.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <string>

#include "fuzz_support.h"
#include "railfreq/psd/tabulated_realisation.h"
#include "railfreq/psd/track_realisation.h"
#include "railfreq/psd/track_spectrum.h"
#include "railfreq/psd/track_spectrum_spec.h"

namespace {

void CheckNotNan(double v, const char* what) {
  if (std::isnan(v)) {
    std::fprintf(stderr, "track_spectrum_fuzzer: %s is NaN\n", what);
    std::abort();
  }
}

void UseSpectrum(const railfreq::psd::TrackSpectrum& s) {
  using namespace railfreq::psd;
  for (double omega : {1e-3, 0.063, 1.0, 6.28, 100.0}) {
    CheckNotNan(s.PerRadPerMetre(omega), "PerRadPerMetre");
  }
  TrackRealisationOptions options;
  options.num_harmonics = 64;
  options.min_wavelength_m = std::isfinite(s.limit_min_wavelength_m()) &&
                                     s.limit_min_wavelength_m() > 0.0
                                 ? s.limit_min_wavelength_m()
                                 : 1.0;
  options.max_wavelength_m = std::isfinite(s.limit_max_wavelength_m())
                                 ? s.limit_max_wavelength_m()
                                 : 100.0;
  if (!(options.max_wavelength_m > options.min_wavelength_m)) return;
  CheckNotNan(s.MeanSquare(options.min_wavelength_m, options.max_wavelength_m), "MeanSquare");
  auto realisation = std::make_shared<const TrackRealisation>(s, options);
  CheckNotNan(realisation->variance(), "variance");
  // 200 grid points whatever the wavelengths: bounded work per input.
  const double step = std::max(options.min_wavelength_m / 40.0, 0.5);
  const TabulatedRealisation table(realisation, 0.0, 200.0 * step, step);
  for (double x : {0.0, 3.3 * step, 150.0 * step, 500.0 * step}) {
    double value = 0.0, slope = 0.0;
    table.Evaluate(x, &value, &slope);
    CheckNotNan(value, "TabulatedRealisation value");
    CheckNotNan(slope, "TabulatedRealisation slope");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace railfreq;
  const std::string buffer(fuzz::AsText(data, size));
  const size_t nl = buffer.find('\n');
  const std::string spec_text = buffer.substr(0, nl);
  if (spec_text.find('/') != std::string::npos || spec_text.size() > 256) return -1;
  fuzz::WriteScratchFile("table.psd", nl == std::string::npos ? "" : buffer.substr(nl + 1));
  try {
    const psd::TrackSpec spec = psd::ParseTrackSpec(spec_text);
    for (psd::Irregularity c : {psd::Irregularity::kVertical, psd::Irregularity::kAlignment,
                                psd::Irregularity::kCrossLevel, psd::Irregularity::kGauge}) {
      if (!psd::Provides(spec, c)) continue;
      UseSpectrum(psd::Spectrum(spec, c, fuzz::ScratchDir()));
    }
  } catch (const std::invalid_argument&) {
  } catch (const std::runtime_error& e) {
    // ReadTabulated's located errors only.
    if (std::string(e.what()).find(": error: ") == std::string::npos) throw;
  }
  return 0;
}
