#pragma once
/// A text spec choosing a track spectrum, for command lines (--track SPEC) and deck cards.
///
/// Grammar (keywords case-insensitive, no blanks):
///   spec      := form { "," option }
///   form      := "ERRI:" ("low" | "high") [":" component]       ORE B176 / ERRI
///              | "FRA:" class [":" component]                    Hamid–Yang, k = 0.25
///              | "FRA-SEED003:" class [":" component]            Alkan 2013 Table 2.2.1
///              | "FRYBA:" class                                  Fryba, vertical
///              | "SNCF:" ("good" | "poor")                       vertical
///              | "TABLE:" path                                   ReadTabulated (path without ',')
///              | "POWER:" C ":" n [":" ("n" | "omega")]          C·λⁿ, S per cycle/m (n) or
///                                                                per rad/m (omega); λ in m
///   class     := "1" … "6"                                       (1 worst, 6 best)
///   component := "vertical" | "alignment" | "cross-level" | "crosslevel" | "gauge"
///   option    := "scale=" number                                 S × number (≥ 0)
///              | "lambda=" min ":" max                           S = 0 outside [min, max] m
///                                                                (min 0 or ≥ 1 mm, max ≤ 10 km)
///              | "component=" component                          same as ":component"
/// e.g. "ERRI:high", "ERRI:low:vertical", "FRA:4", "FRA:6:alignment", "FRA-SEED003:5",
/// "FRYBA:3", "SNCF:poor", "TABLE:measured.psd,component=alignment", "POWER:1e-7:2",
/// "ERRI:high,scale=2,lambda=1:120".
/// A spec without a component provides every component its form has (ERRI and FRA-SEED003:
/// all four; FRA: vertical and alignment; FRYBA, SNCF: vertical); TABLE and POWER without a
/// component provide the vertical only.
#include <optional>
#include <string>

#include "railfreq/psd/track_spectrum.h"

namespace railfreq::psd {

/// scale= at most 1e4 (100x the amplitude of the form: beyond the worst class of every form).
constexpr double kMaxSpectrumScale = 1e4;
/// lambda= within 1 mm (the shortest rail roughness of rolling noise) .. 10 km (longer than any
/// track geometry record resolves); lambda=0:max keeps meaning "no lower limit".
constexpr double kMinSpecWavelengthM = 1e-3;
constexpr double kMaxSpecWavelengthM = 1e4;

struct TrackSpec {
  enum class Form { kErri, kFra, kFraSeed003, kFryba, kSncf, kTable, kPower };
  std::string text;           ///< the spec as given (for messages)
  Form form = Form::kErri;
  bool high_or_poor = false;  ///< ERRI: high disturbance; SNCF: poor track
  int track_class = 0;        ///< FRA, FRA-SEED003, FRYBA: 1..6
  std::string path;           ///< TABLE
  double c = 0.0;             ///< POWER: C
  double exponent = 0.0;      ///< POWER: n
  SpatialUnit power_unit = SpatialUnit::kPerCyclePerMetre;  ///< POWER
  std::optional<Irregularity> component;  ///< only this component, if given
  double scale = 1.0;
  std::optional<double> min_wavelength_m, max_wavelength_m;  ///< lambda=min:max
};

/// Parses `text` by the grammar above.
/// @throws std::invalid_argument "track spec 'TEXT': expected …, got '…'".
TrackSpec ParseTrackSpec(const std::string& text);

/// True if the spec provides component c (see the grammar's last paragraph).
bool Provides(const TrackSpec& spec, Irregularity c);

/// The spectrum of component c, scaled and limited as the spec says; TABLE paths are read
/// relative to `base_dir` when relative and base_dir is not empty (deck directory).
/// @throws std::invalid_argument "track spec 'TEXT' has no COMPONENT spectrum (…)" when the
///   spec does not provide c; the errors of ReadTabulated for TABLE.
TrackSpectrum Spectrum(const TrackSpec& spec, Irregularity c,
                       const std::filesystem::path& base_dir = {});

}  // namespace railfreq::psd
