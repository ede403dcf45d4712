#pragma once
/// Inputs of program HALF (TSC report §7, Tables 7-1 and 7-2), converted to SI.
/// Filled by ReadHalfDeck (tsc/half/half_deck.h); consumed by the HALF preset.
#include <string>
#include <vector>

#include "railfreq/deck/input_echo.h"
#include "railfreq/tsc/random_track_card.h"

namespace railfreq::tsc {

struct HalfInputs {
  std::string title;
  std::string deck_file;
  double gravity_mps2 = 0.0;                 ///< G (optional; default 386.4 in/s²)

  bool constant_speed = true;                ///< IFV 2 (V given) or 1 (LAMBDA given)
  double speed_mps = 0.0;                    ///< V (mph)
  double wavelength_m = 0.0;                 ///< LAMBDA (ft/cycle)

  double foundation_stiffness_n_per_m2 = 0.0;  ///< K, per unit track length (lb/in²)
  double secondary_stiffness_n_per_m = 0.0;    ///< K1 (lb/in), half car body – truck
  double primary_stiffness_n_per_m = 0.0;      ///< K2 (lb/in), truck – equalizer
  double half_body_mass_kg = 0.0;              ///< W1 / g (lb)
  double truck_mass_kg = 0.0;                  ///< W2 / g (lb)
  double wheelset_mass_kg = 0.0;               ///< W / g (lb), each wheelset
  double rail_mass_per_length_kg_per_m = 0.0;  ///< RHOT / g (lb/yd), one rail
  double rail_area_moment_m4 = 0.0;            ///< I (in⁴), one rail
  double youngs_modulus_pa = 0.0;              ///< E (lb/in²)
  double wheelbase_m = 0.0;                    ///< L, truck wheelbase ℓ (in)
  double vehicle_damping_ratio = 0.0;          ///< BETA, β = C1 / (2 sqrt(K1 M1))
  double track_damping_ratio = 0.0;            ///< ZETA, ζ = C / (2 sqrt(K ρt))
  double tie_mass_kg = 0.0;                    ///< WT / g (lb)
  double tie_spacing_m = 0.0;                  ///< LT (in)

  /// railfreq extension, a full car on flexible track: A2 (truck centres, in) and RHO (car
  /// body radius of gyration in pitch, in) given together. The car body (mass 2·M1, pitch
  /// inertia 2·M1·RHO²) rests on two such trucks; four wheelsets on the rail.
  bool full_car = false;
  /// TRACKMODEL: 1 the report's continuous foundation (K, ZETA); 2 (railfreq extension)
  /// discrete supports at LT, each a pad (KPAD, CPAD) on a sleeper (half a tie, WT/2, per
  /// rail) on ballast (KBALLAST, CBALLAST), as the sparse FE rail track::DiscreteRailModel.
  int track_model = 1;
  double pad_stiffness_n_per_m = 0.0, pad_damping_ns_per_m = 0.0;
  double ballast_stiffness_n_per_m = 0.0, ballast_damping_ns_per_m = 0.0;
  double truck_centres_m = 0.0;                ///< A2
  double body_radius_of_gyration_m = 0.0;      ///< RHO

  std::vector<double> frequencies_hz;          ///< strictly increasing, > 0
  bool print = false;                          ///< PRINT: M, C, K and the solution vectors
  /// PSD, PSDBAND (railfreq extension): vertical random track at V.
  RandomTrackCard random_track;
  deck::InputEcho echo;
  /// Plausibility warnings, located (tsc/internal/plausibility.h): physically absurd
  /// values that still compute; copied to report::Results::warnings.
  std::vector<std::string> warnings;
};

}  // namespace railfreq::tsc
