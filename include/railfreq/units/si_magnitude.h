#pragma once
/// The magnitudes a deck value may have after its conversion to SI (units/quantity.h).
/// A value is accepted when it is 0 or finite with kMinSiMagnitude <= |value| <=
/// kMaxSiMagnitude: then products and quotients of up to three deck values stay finite,
/// normal doubles (1e300 < 1.8e308), so no overflow to inf and no denormal reaches a
/// model ("W2 1e308" lb is inf kg; "R0=1e-320" is a denormal that passes "> 0").
/// The bounds are 60 orders of magnitude beyond any physical value of a rail vehicle in
/// SI (the largest, a Young's modulus, is about 2e11 Pa; the smallest, a profile or PSD
/// coefficient, about 1e-10).
#include <string>

#include "railfreq/units/quantity.h"

namespace railfreq::units {

inline constexpr double kMaxSiMagnitude = 1e100;
inline constexpr double kMinSiMagnitude = 1e-100;

/// True if `value_si` is 0 or finite with kMinSiMagnitude <= |value_si| <= kMaxSiMagnitude.
bool AcceptedSiMagnitude(double value_si);

/// Why the conversion of `value` (in `system`'s unit of `quantity`) to `value_si` is
/// refused, "" if it is accepted, e.g.
///   "1e+308 lb is inf kg in SI, beyond the limit of 1e+100 on the magnitude of a value in SI"
///   "1e-320 Hz is below the limit of 1e-100 on the magnitude of a value in SI (other than 0)"
/// (the " is <SI value>" part is left out when the SI value and unit are the deck's own).
std::string SiMagnitudeProblem(Quantity quantity, UnitSystem system, double value,
                               double value_si);

}  // namespace railfreq::units
