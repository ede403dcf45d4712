#pragma once
/// The random-track cards of FLEX, LATERAL and HALF (railfreq extension after TSC RAILPL):
///   PSD     track spectrum spec (psd/track_spectrum_spec.h), text, e.g. ERRI:high, FRA:4,
///           FRA-SEED003:5, ERRI:high:alignment; needs a constant speed
///   PSDBAND f_lo f_hi  the "chosen band" of the rms, Hz, 0 < f_lo < f_hi (optional, default
///           EN 14363's 0.4–10 Hz); only with PSD
/// Filled by the program's deck reader (tsc/internal/random_track_cards.h), which
/// has already checked that the spec parses and provides the components the program needs.
#include <string>
#include <vector>

#include "railfreq/deck/source_location.h"
#include "railfreq/psd/track_spectrum.h"

namespace railfreq::tsc {

struct RandomTrackCard {
  std::string spec;                            ///< the PSD card's text; empty: no card
  deck::SourceLocation where;                  ///< of the PSD value
  std::vector<psd::Irregularity> components;   ///< the components to apply, in program order
  /// Components the program takes but the spec leaves out because it names one component
  /// explicitly (e.g. "ERRI:high:alignment" in LATERAL): printed as a note.
  std::vector<psd::Irregularity> omitted;
  double band_lo_hz = 0.4;                     ///< PSDBAND (Hz)
  double band_hi_hz = 10.0;
  bool enabled() const { return !spec.empty(); }
};

}  // namespace railfreq::tsc
