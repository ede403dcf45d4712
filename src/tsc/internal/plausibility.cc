#include "tsc/internal/plausibility.h"

#include <fmt/format.h>

#include "railfreq/deck/field_value.h"
#include "railfreq/units/quantity.h"

namespace railfreq::tsc::internal {
namespace {

// "file:l:c: NAME = 1e+06 lb" for value 0 of present card `card`.
std::string Given(const deck::ValidatedDeck& v, std::string_view card) {
  const deck::CheckedCard& c = v.Get(card);
  const std::string unit = units::DeckUnitName(c.spec.quantity, v.units());
  return fmt::format("{}: {} = {}{}", c.value_where.at(0).ToString(), c.spec.name,
                     deck::FormatNumber(c.numbers.at(0)), unit == "1" ? "" : " " + unit);
}

}  // namespace

void CheckCarBodyMass(const deck::ValidatedDeck& v, std::string_view card, double mass_kg,
                      std::vector<std::string>* warnings) {
  if (mass_kg >= kMinCarBodyMassKg && mass_kg <= kMaxCarBodyMassKg) return;
  warnings->push_back(fmt::format(
      "{}: a car body of {:.4g} t, outside the usual {:g} t to {:g} t (from below any car body "
      "to above the heaviest vehicles in service); check the value and its unit",
      Given(v, card), mass_kg / 1e3, kMinCarBodyMassKg / 1e3, kMaxCarBodyMassKg / 1e3));
}

void CheckTruckWheelbase(const deck::ValidatedDeck& v, std::string_view wheelbase_card,
                         double wheelbase_m, const std::string& spacing_text, double spacing_m,
                         std::vector<std::string>* warnings) {
  if (wheelbase_m < spacing_m) return;
  warnings->push_back(fmt::format(
      "{}: the truck wheelbase, {:.4g} m, is not shorter than the truck spacing {} = {:.4g} m: "
      "the wheels of the two trucks overlap",
      Given(v, wheelbase_card), wheelbase_m, spacing_text, spacing_m));
}

void CheckConicity(const deck::ValidatedDeck& v, std::string_view card, double conicity,
                   std::vector<std::string>* warnings) {
  if (conicity <= kMaxConicity) return;
  warnings->push_back(fmt::format(
      "{}: a wheel conicity above {:g} (a 45 degree cone is a flange, not a tread; treads are "
      "0.025 to 0.5); check the value and its unit",
      Given(v, card), kMaxConicity));
}

}  // namespace railfreq::tsc::internal
