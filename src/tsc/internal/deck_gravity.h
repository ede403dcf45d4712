#pragma once
// The acceleration of gravity of a TSC deck, read first because weights need it.
#include "railfreq/deck/input_echo.h"
#include "railfreq/deck/validated_deck.h"
#include "railfreq/units/quantity.h"

namespace railfreq::tsc::internal {

/// Card G in SI, or the default when absent — 386.4 in/s² (the TSC programs') in US decks,
/// 9.80665 m/s² in SI decks — echoed into `defaults` as a located-less value in the
/// deck's unit of `quantity` (kAcceleration: ft/s², kAccelerationInches: in/s²).
double DeckGravity(const deck::ValidatedDeck& v, units::Quantity quantity,
                   deck::InputEcho* defaults);

}  // namespace railfreq::tsc::internal
