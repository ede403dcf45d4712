#pragma once
/// Decks compiled into the programs, run when no deck is given.
namespace railfreq::app {

/// FULL: inputs/full/intercity_1970s.deck with amfleet_car.inc inlined.
extern const char* const kFullDefaultDeck;
extern const char* const kFullDefaultDeckName;

}  // namespace railfreq::app
