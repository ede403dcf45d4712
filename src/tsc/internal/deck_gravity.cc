#include "tsc/internal/deck_gravity.h"

#include "railfreq/units/units.h"

namespace railfreq::tsc::internal {

double DeckGravity(const deck::ValidatedDeck& v, units::Quantity quantity,
                   deck::InputEcho* defaults) {
  if (v.Has("G")) return v.Si("G", 0.0);
  const double g = v.units() == units::UnitSystem::kSi ? units::kStandardGravityMps2
                                                       : units::kTscGravityMps2;
  defaults->values.push_back(
      v.DefaultValue("G", {units::FromSi(quantity, v.units(), g, 1.0)}, 1.0));
  return g;
}

}  // namespace railfreq::tsc::internal
