#pragma once
/// HALF deck reader (TSC report §7.5, Tables 7-1 and 7-2). Free-field cards, US units
/// unless UNITS SI (SI column):
///   K      foundation stiffness per unit track length   lb/in²   (N/m²)   > 0 (TRACKMODEL 1)
///   K1     secondary suspension spring constant         lb/in    (N/m)    > 0
///   K2     primary suspension spring constant           lb/in    (N/m)    > 0
///   W1     half car body weight                         lb       (kg)     > 0
///   W2     truck weight                                 lb       (kg)     > 0
///   W      wheelset weight                              lb       (kg)     > 0
///   RHOT   single rail weight per unit length           lb/yd    (kg/m)   > 0
///   I      single rail area moment of inertia           in⁴      (m⁴)     > 0
///   E      Young's modulus of the rail steel            lb/in²   (Pa)     > 0
///   V      velocity of car (IFV 2)                      mph      (m/s)    > 0  } exactly
///   LAMBDA wavelength of track irregularity (IFV 1)     ft       (m)      > 0  } one
///   IFV    1: constant wavelength LAMBDA, 2: constant speed V (optional; must agree)
///   L      truck wheelbase ℓ                            in       (m)      > 0
///   BETA   vehicle (secondary) damping ratio            1                 >= 0
///   ZETA   track damping ratio                          1                 >= 0 (TRACKMODEL 1)
///   WT     weight of a tie                              lb       (kg)     >= 0
///   LT     tie spacing                                  in       (m)      > 0
///   G      acceleration of gravity (optional)           in/s²    (m/s²)   default 386.4 in/s²
///   PRINT  print M, C, K and the solution vectors (optional logical, default F)
///   TRACKMODEL 1 (default): the continuous foundation K, ZETA (required then);
///          2 (railfreq extension): discrete supports at LT as a finite-element rail
///          (track::DiscreteRailModel), per support and rail KPAD, KBALLAST (lb/in, required)
///          and CPAD, CBALLAST (lb·s/in, optional, default 0), the sleeper share WT/2;
///          K and ZETA are then not used (an error if given)
///   A2, RHO  railfreq extension (optional, together): a full car on the flexible track —
///          truck centre distance and car-body pitch radius of gyration, in (m); the car
///          body is two half cars (2·W1), on two trucks and four wheelsets
///   frequencies: NDF IFREQ DF FL (Table 7-2) or FREQ f_low f_high n [...].
///   PSD    railfreq extension (optional): track spectrum spec, text (e.g. FRA:4, ERRI:high);
///          its vertical component (half-sum, the same on both rails) under the wheelsets
///          with their delays; needs V. PSDBAND f_lo f_hi: the band of the band rms, Hz
///          (optional, default 0.4 10; only with PSD). tsc/random_track_card.h.
/// Every user error is a deck::DeckError "file:line:column: error: CARD field: message".
#include <filesystem>
#include <string>
#include <string_view>

#include "railfreq/tsc/half/half_inputs.h"

namespace railfreq::tsc {

HalfInputs ReadHalfDeck(const std::filesystem::path& path);
HalfInputs ParseHalfDeck(std::string_view text, const std::string& file_name,
                         const std::filesystem::path& base_dir = ".");

}  // namespace railfreq::tsc
