#include "railfreq/units/si_magnitude.h"

#include <cmath>

#include <fmt/format.h>

namespace railfreq::units {

bool AcceptedSiMagnitude(double value_si) {
  const double magnitude = std::fabs(value_si);
  return value_si == 0.0 || (magnitude >= kMinSiMagnitude && magnitude <= kMaxSiMagnitude);
}

std::string SiMagnitudeProblem(Quantity quantity, UnitSystem system, double value,
                               double value_si) {
  if (AcceptedSiMagnitude(value_si)) return "";
  auto with_unit = [](double x, const std::string& unit) {
    return unit == "1" ? fmt::format("{}", x) : fmt::format("{} {}", x, unit);
  };
  const std::string deck_text = with_unit(value, DeckUnitName(quantity, system));
  const std::string si_text = with_unit(value_si, SiUnitName(quantity));
  const std::string what =
      deck_text == si_text ? deck_text + " is" : deck_text + " is " + si_text + " in SI,";
  if (std::fabs(value_si) < kMinSiMagnitude) {
    return fmt::format("{} below the limit of {} on the magnitude of a value in SI (other than 0)",
                       what, kMinSiMagnitude);
  }
  return fmt::format("{} beyond the limit of {} on the magnitude of a value in SI", what,
                     kMaxSiMagnitude);
}

}  // namespace railfreq::units
