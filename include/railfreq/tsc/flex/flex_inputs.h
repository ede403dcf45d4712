#pragma once
/// Inputs of program FLEX (TSC report Tables 5-1, 5-2, 5-4, 5-5), converted to SI.
/// Filled by ReadFlexDeck (tsc/flex/flex_deck.h); consumed by the FLEX preset.
/// Longitudinal positions are measured from the leading end of the car body.
#include <array>
#include <string>
#include <vector>

#include "railfreq/deck/input_echo.h"
#include "railfreq/tsc/random_track_card.h"

namespace railfreq::tsc {

struct FlexInputs {
  std::string title;
  std::string deck_file;

  double hanging_mass_position_m = 0.0;   ///< B    (deck: ft), in [0, LL]
  double body_cg_position_m = 0.0;        ///< XBAR (deck: ft), in (0, LL)
  double body_length_m = 0.0;             ///< LL   (deck: ft), > 0
  double truck_inset_m = 0.0;             ///< D    (deck: ft), in [0, LL/2)
  double truck_wheelbase_m = 0.0;         ///< L    (deck: ft), > 0
  double half_wheelbase_m = 0.0;          ///< A    (deck: ft), > 0
  double truck_mass_kg = 0.0;             ///< W1 / g (deck: lb), > 0
  double body_mass_kg = 0.0;              ///< W2 / g (deck: lb), > 0
  double hanging_mass_kg = 0.0;           ///< WT / g (deck: lb), >= 0 (0: no hanging mass)
  double primary_stiffness_n_per_m = 0.0;    ///< K1 per truck (deck: lb/in), > 0
  double secondary_stiffness_n_per_m = 0.0;  ///< K2 per truck (deck: lb/in), > 0
  double secondary_damping_ratio = 0.0;      ///< BETA2, >= 0
  double hanging_stiffness_n_per_m = 0.0;    ///< KT (deck: lb/in), >= 0 (> 0 if WT > 0)
  double hanging_damping_ratio = 0.0;        ///< BETAT, >= 0

  int vltest = 1;               ///< VLTEST: 1 VORLAM is a speed, 2 a wavelength
  double speed_mps = 0.0;       ///< VORLAM when VLTEST = 1 (deck: mph)
  double wavelength_m = 0.0;    ///< VORLAM when VLTEST = 2 (deck: in)
  double gravity_mps2 = 0.0;    ///< G (deck US: ft/s²; SI: m/s²)

  int incode = 1;               ///< INCODE 1..4 (Table 5-2)
  double bending_frequency_hz = 0.0;          ///< FB (INCODE 1, 2)
  int intdim = 0;                             ///< INTDIM (INCODE 2..4)
  double intdel_m = 0.0;                      ///< INTDEL (deck: ft) (INCODE 2..4)
  std::vector<double> mass_per_length_kg_per_m;  ///< M(I): deck lb/ft weight per foot, / g
  std::vector<double> mode_shape;                ///< W(I), dimensionless
  double youngs_modulus_pa = 0.0;             ///< E (deck: lb/in²) (INCODE 3, 4)
  double area_inertia_m4 = 0.0;               ///< ICONST (deck: in⁴) (INCODE 3)
  std::vector<double> area_inertia_table_m4;  ///< I(J) (deck: in⁴) (INCODE 4)

  bool eccentricity = false;                  ///< ECCEN
  double wheel_radius_m = 0.0;                ///< R (deck: ft)
  std::array<double, 4> eccentricity_ratio{};      ///< EPS1..EPS4 (normalised by v0)
  std::array<double, 4> eccentricity_phase_rad{};  ///< THETA1..THETA4 (deck: degrees)

  bool print = false;           ///< PRINT
  bool displacement = true;     ///< DISP
  bool acceleration = true;     ///< ACC
  bool spectra = true;          ///< SPEC

  std::vector<double> frequencies_hz;   ///< strictly increasing, > 0
  /// PSD, PSDBAND (railfreq extension): vertical random track at the speed VORLAM.
  RandomTrackCard random_track;

  deck::InputEcho echo;

  /// Plausibility warnings, located (tsc/internal/plausibility.h): physically absurd

  /// values that still compute; copied to report::Results::warnings.

  std::vector<std::string> warnings;
};

}  // namespace railfreq::tsc
