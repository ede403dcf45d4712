#pragma once
/// Inputs of program FULL (TSC report Tables 4-1, 4-2), converted to SI.
/// Filled by ReadFullDeck (tsc/full/full_deck.h); consumed by the FULL preset.
#include <string>
#include <vector>

#include "railfreq/deck/input_echo.h"
#include "railfreq/deck/source_location.h"

namespace railfreq::tsc {

struct FullInputs {
  std::string title;
  std::string deck_file;

  /// Exactly one of the two excitation modes is active (report §4.4: f = V/λ).
  bool constant_speed = true;   ///< true: card V given; false: card LAMBDA given
  double speed_mps = 0.0;       ///< V (deck: mph), > 0 when constant_speed
  double wavelength_m = 0.0;    ///< LAMBDA (deck: in), > 0 when !constant_speed

  double truck_wheelbase_m = 0.0;     ///< L    (deck: ft), > 0
  double vehicle_wheelbase_m = 0.0;   ///< A2 = 2a (deck: ft), > 0
  double truck_mass_kg = 0.0;         ///< W1 / g, truck less wheelsets (deck: lb weight), > 0
  double body_mass_kg = 0.0;          ///< W2 / g (deck: lb weight), > 0
  double primary_stiffness_n_per_m = 0.0;    ///< K1 per truck (equalizer spring; k1/2 at each wheel) (deck: lb/in), > 0
  double secondary_stiffness_n_per_m = 0.0;  ///< K2 per truck (bolster spring) (deck: lb/in), > 0
  std::vector<double> damping_ratios;        ///< BETA, 1..7 values, each >= 0
  double body_radius_of_gyration_m = 0.0;    ///< RHO (deck: ft), > 0
  /// Truck pitch inertia, optional card I1 (deck: lb·in·s²). Not in Table 4-1;
  /// default m1·L²/12. It does not affect any car-body response.
  double truck_pitch_inertia_kg_m2 = 0.0;
  bool truck_pitch_inertia_given = false;
  double gravity_mps2 = 0.0;   ///< G (deck US: ft/s², default 386.4 in/s²; SI: m/s², default 9.80665)

  std::vector<double> frequencies_hz;  ///< strictly increasing, > 0 (from NDF/IFREQ/DF/FL or FREQ)

  bool plot_displacement = true;    ///< OPT1
  bool plot_acceleration = true;    ///< OPT2
  bool plot_spectra = true;         ///< OPT3
  bool print = false;               ///< PRINT: print M, C, K and solution vectors
  /// PSD (railfreq extension after TSC RAILPL): a track spectrum spec (psd/track_spectrum_spec.h,
  /// e.g. "ERRI:high", "FRA:4"); its vertical component drives the random response.
  std::string psd_spec;
  deck::SourceLocation psd_where;

  deck::InputEcho echo;             ///< every card value, SI, for results.json

  /// Plausibility warnings, located (tsc/internal/plausibility.h): physically absurd

  /// values that still compute; copied to report::Results::warnings.

  std::vector<std::string> warnings;
};

}  // namespace railfreq::tsc
