#pragma once
/// Inputs of program LATERAL (TSC report §6, Table 6-1, the sample output of
/// Figure 6-2, Tables 6-3 and 6-4), converted to SI.
/// Filled by ReadLateralDeck (tsc/lateral/lateral_deck.h); consumed by the LATERAL preset.
#include <array>
#include <string>
#include <vector>

#include <optional>

#include "railfreq/deck/input_echo.h"
#include "railfreq/linearize/profile_contact_settings.h"
#include "railfreq/tsc/random_track_card.h"

namespace railfreq::tsc {

struct LateralInputs {
  std::string title;
  std::string deck_file;

  int iopt = 2;                 ///< IOPT: 1 alignment δ0, 2 cross-level θ0
  double speed_mps = 0.0;       ///< V (deck US: mph), > 0
  double gravity_mps2 = 0.0;    ///< G (deck US: in/s² as Figure 6-2 prints it; default 386.4)

  // Axle (wheelset)
  double wheelset_mass_kg = 0.0;              ///< MWG / g (lb), > 0
  double axle_lateral_damping = 0.0;          ///< C1 (lb·s/in → N·s/m), >= 0
  double axle_yaw_damping = 0.0;              ///< C2 (in·lb·s/rad → N·m·s/rad), >= 0
  double axle_lateral_stiffness = 0.0;        ///< K1 (lb/in → N/m), >= 0
  double axle_yaw_stiffness = 0.0;            ///< K2 (in·lb/rad → N·m/rad), >= 0
  double axle_spacing_m = 0.0;                ///< 2HL: truck wheelbase 2hℓ (ft → m), > 0
  double wheelset_yaw_inertia = 0.0;          ///< IW (in·lb·s² → kg·m²), > 0
  // Truck
  double truck_mass_kg = 0.0;                 ///< MTG / g (lb), > 0
  double truck_lateral_damping = 0.0;         ///< C3 secondary lateral (lb·s/in), >= 0
  double truck_yaw_damping = 0.0;             ///< C4 truck–body yaw (in·lb·s/rad), >= 0
  double truck_lateral_stiffness = 0.0;       ///< K3 secondary lateral (lb/in), >= 0
  double truck_yaw_stiffness = 0.0;           ///< K4 truck–body yaw (in·lb/rad), >= 0
  double truck_yaw_inertia = 0.0;             ///< IT (in·lb·s²), > 0
  // Car body
  double body_mass_kg = 0.0;                  ///< MBG / g (lb), > 0
  double secondary_vertical_stiffness = 0.0;  ///< K6 per side (lb/in), >= 0
  double body_yaw_inertia = 0.0;              ///< IBY (in·lb·s²), > 0
  double body_roll_inertia = 0.0;             ///< IBR (in·lb·s²), > 0
  double body_length_m = 0.0;                 ///< LL (ft), > 0
  double gauge_m = 0.0;                       ///< 2L: 2ℓ, lateral distance of the contact points (ft), > 0
  double truck_inset_m = 0.0;                 ///< D: truck centre from the car end (ft), >= 0
  double truck_centres_m = 0.0;               ///< W: wheel base length w_b (truck centres, ft), > 0
  double body_cg_above_secondary_m = 0.0;     ///< E (ft)
  double secondary_above_truck_cg_m = 0.0;    ///< E2 (ft)
  double secondary_spacing_m = 0.0;           ///< 2B: lateral spacing of the secondary vertical springs (ft), > 0
  double secondary_vertical_damping = 0.0;    ///< C6 per side (lb·s/in), >= 0
  // Wheel–rail interface
  double gravitational_yaw_stiffness = 0.0;   ///< KA (in·lb/rad → N·m/rad)
  double gravitational_stiffness = 0.0;       ///< KG (lb/in → N/m)
  double lateral_creep_coefficient_n = 0.0;   ///< FSUBL f_L (lb → N), >= 0 (per wheel, f22)
  double longitudinal_creep_coefficient_n = 0.0;  ///< FT f_T (lb → N), >= 0 (per wheel, f11)
  double conicity = 0.0;                      ///< ALPHA (rad), >= 0
  double rolling_radius_m = 0.0;              ///< RO (ft), > 0
  double spin_inertia = 0.0;                  ///< IZERO (in·lb·s²), >= 0; > 0 enables the gyroscopic torque

  /// Set when the deck gives profiles (railfreq extension): then the wheel–rail coefficients
  /// ALPHA, KG, FSUBL, FT, 2L are derived by linearize::QuasiLineariseContact, not read. Cards WPROF RPROF [WPROFL RPROFL] GAUGE CANT B2B [LINEARISE YHAT KALKER],
  /// read by general_vehicle::ReadProfileContact.
  std::optional<linearize::ProfileContactSettings> profile_contact;

  std::vector<double> frequencies_hz;         ///< strictly increasing, > 0
  std::array<int, 15> dtag{};                 ///< DTAG(1..15): 0 none, 1 print, 2 print and plot (default 2 for all)
  std::array<int, 15> atag{};                 ///< ATAG(1..15): the same for accelerations (default 0)
  bool print = false;                         ///< PRINT: print M, C, K and the solution vectors
  /// PSD, PSDBAND (railfreq extension): alignment and cross-level random track at V.
  RandomTrackCard random_track;

  deck::InputEcho echo;

  /// Plausibility warnings, located (tsc/internal/plausibility.h): physically absurd

  /// values that still compute; copied to report::Results::warnings.

  std::vector<std::string> warnings;
};

}  // namespace railfreq::tsc
