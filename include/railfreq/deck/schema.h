#pragma once
/// A program's card declarations (card_spec.h) and the generic validation of a read
/// Deck against them. Validate reports, in deck order, the first of:
///   unknown card       "FOO: unknown card (did you mean FL?)"        at the card name
///   duplicate card     "K1: duplicate card (first given at d:3:1)"   at the second card
///   unknown NAME=      "OPT X: unknown field name 'X' (expected one of OPT1, OPT2, OPT3)"
///   too few values     "BETA: expected 1 to 7 values, got 0"         at the card name
///   too many values    "K1 value 2: expected 1 value, got 2"          at the first extra value
///   value groups       "FREQ: expected values in groups of 3, got 4"  at the card name
///   wrong type         "K1 value: expected a real number, got 'abc'"  at the value
///   out of range       "K1 value: must be > 0, got -5"                at the value
///   magnitude          "K1 value: magnitude above the limit of 1e+100 for any deck value,
///                      got 1e+200" (also below 1e-100: a denormal; units/si_magnitude.h)
///   not increasing     "FL value 3: must be greater than the previous value 5, got 4"
/// and then, for the first required card absent (in declaration order),
///   missing card       "K1: missing required card (Equalizer spring constant, lb/in)"
/// at Deck::end — the last line of the top-level deck file, column 1.
#include <deque>
#include <string>
#include <string_view>

#include "railfreq/deck/card.h"
#include "railfreq/deck/card_spec.h"
#include "railfreq/deck/deck.h"
#include "railfreq/deck/validated_deck.h"

namespace railfreq::deck {

class Schema {
 public:
  /// Declares a card (required, one value, unconstrained until the returned spec is refined).
  /// The reference stays valid for the life of the Schema.
  CardSpec& Add(std::string name, std::string description, FieldType type,
                units::Quantity quantity = units::Quantity::kDimensionless);
  const CardSpec* Find(std::string_view name) const;
  const std::deque<CardSpec>& specs() const { return specs_; }

  /// Checks one card against its declaration (type, count, range), e.g. a FORMAT FIXED
  /// count such as NDF before it is used. @throws DeckError, also if the card is unknown.
  CheckedCard Check(const Card& card) const;
  /// @throws DeckError on the first error listed above.
  ValidatedDeck Validate(const Deck& deck) const;
  /// The declared card or directive name nearest to `name` (deck::SuggestName, suggest.h:
  /// within 1 edit for names of up to 3 characters, within 2 otherwise, and less than the
  /// name's length; the first declared wins a tie); "" if none.
  std::string Suggest(std::string_view name) const;

 private:
  std::deque<CardSpec> specs_;
};

}  // namespace railfreq::deck
