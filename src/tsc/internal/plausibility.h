#pragma once
// Plausibility warnings of the TSC decks: values that compute but are physically absurd
// (issue 15 item 8). Each warning is located ("file:line:col: ...") and names the value,
// the usual range and the reason; it goes to Inputs::warnings and from there to
// report::Results::warnings (stderr and results.json). Kept few: only checks whose range
// has a reason stated below.
#include <string>
#include <string_view>
#include <vector>

#include "railfreq/deck/validated_deck.h"

namespace railfreq::tsc::internal {

/// Car-body mass range, kg: 1 t (below any car body, the lightest light-rail car bodies
/// are about 10 t) to 200 t (above the heaviest vehicles in service: a loaded 286,000 lb
/// = 130 t freight car, a six-axle locomotive of about 200 t).
inline constexpr double kMinCarBodyMassKg = 1e3;
inline constexpr double kMaxCarBodyMassKg = 2e5;
/// Largest plausible wheel conicity, rad: 1 (a 45° cone is a flange, not a tread; new treads
/// are 1:20 = 0.05 or 1:40, worn equivalent conicities reach about 0.5, EN 15302 and the
/// S1002/UIC60 tables of /work/shared/data).
inline constexpr double kMaxConicity = 1.0;

/// Warns when the car-body mass `mass_kg` (from card `card`; HALF: twice its half car)
/// lies outside [kMinCarBodyMassKg, kMaxCarBodyMassKg].
void CheckCarBodyMass(const deck::ValidatedDeck& v, std::string_view card, double mass_kg,
                      std::vector<std::string>* warnings);

/// Warns when the truck wheelbase (card `wheelbase_card`, m) is not shorter than the
/// distance of the truck centres (`spacing_text`, m): the two trucks' wheels would overlap.
void CheckTruckWheelbase(const deck::ValidatedDeck& v, std::string_view wheelbase_card,
                         double wheelbase_m, const std::string& spacing_text, double spacing_m,
                         std::vector<std::string>* warnings);

/// Warns when conicity card `card` (rad) exceeds kMaxConicity.
void CheckConicity(const deck::ValidatedDeck& v, std::string_view card, double conicity,
                   std::vector<std::string>* warnings);

}  // namespace railfreq::tsc::internal
