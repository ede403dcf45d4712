#pragma once
/// A deck whose cards all passed Schema::Validate (schema.h): each present card has
/// values of the declared type, count and range. Values are kept in deck units; Si()
/// converts with the card's quantity, the deck's UNITS and a gravity constant (weights),
/// and checks the result's magnitude (units/si_magnitude.h).
/// The *Error functions build located DeckErrors for the program's cross-card checks,
/// worded as Schema's own.
#include <string>
#include <string_view>
#include <vector>

#include "railfreq/deck/card_spec.h"
#include "railfreq/deck/deck.h"
#include "railfreq/deck/deck_error.h"
#include "railfreq/deck/input_echo.h"

namespace railfreq::deck {

/// One validated card.
struct CheckedCard {
  CardSpec spec;
  SourceLocation where;                   ///< card name
  std::vector<double> numbers;            ///< deck units; integers exact; logicals 1/0
  std::vector<std::string> texts;         ///< value texts (after &param substitution)
  std::vector<SourceLocation> value_where;
  std::vector<std::string> labels;        ///< "value", "value 3", or the field name
};

class ValidatedDeck {
 public:
  ValidatedDeck(const Deck& deck, std::vector<CardSpec> specs, std::vector<CheckedCard> cards);

  const std::string& file() const { return file_; }
  const std::string& title() const { return title_; }
  units::UnitSystem units() const { return units_; }
  /// Deck::end: where errors about the deck as a whole are reported.
  const SourceLocation& end() const { return end_; }
  const std::vector<CheckedCard>& cards() const { return cards_; }

  bool Has(std::string_view name) const;
  /// @throws std::out_of_range if the card is absent (check Has first).
  const CheckedCard& Get(std::string_view name) const;
  /// The first value, deck units.
  double Real(std::string_view name) const;
  long Integer(std::string_view name) const;
  bool Logical(std::string_view name) const;
  const std::vector<double>& Reals(std::string_view name) const;
  std::vector<long> Integers(std::string_view name) const;
  /// Value `index` of the card in SI. @param gravity_mps2  g for weights, m/s².
  /// @throws DeckError at the value if its SI value is refused by units::SiMagnitudeProblem
  ///   (an overflow to inf, a denormal; units/si_magnitude.h).
  double Si(std::string_view name, double gravity_mps2, size_t index = 0) const;
  std::vector<double> SiValues(std::string_view name, double gravity_mps2) const;
  /// Replaces a card's quantity when it depends on another card (FLEX VORLAM).
  void SetQuantity(std::string_view name, units::Quantity quantity);

  /// At value `index` of present card `name`: "file:l:c: error: NAME value 2: message".
  DeckError ValueError(std::string_view name, size_t index, const std::string& message) const;
  /// At the name of present card `name`: "file:l:c: error: NAME: message".
  DeckError CardError(std::string_view name, const std::string& message) const;
  /// At the deck end (Deck::end): "NAME: missing required card (description, unit)"
  /// followed by ": reason" when `reason` is not empty.
  DeckError MissingCard(std::string_view name, const std::string& reason = "") const;
  /// At card `name`: "NAME: card not used <reason>", e.g. reason "with INCODE=1".
  DeckError UnusedCard(std::string_view name, const std::string& reason) const;
  /// Two present cards that exclude each other, reported at the one later in the deck:
  ///   "LAMBDA: cannot be combined with V (given at file:l:c)".
  DeckError ConflictError(std::string_view a, std::string_view b) const;
  /// True if present card `a` comes before present card `b` in deck order.
  bool Before(std::string_view a, std::string_view b) const;

  /// Requires present card `name` to hold `expected` values, as set by another card:
  ///   "DF value 3: expected NDF = 2 values, got 3" (at the first extra value) or
  ///   "M: expected INTDIM = 5 values, got 4" (at the card). @throws DeckError.
  void ExpectCount(std::string_view name, size_t expected, const std::string& what) const;

  /// Echo of every present numeric card, deck order.
  InputEcho Echo(double gravity_mps2) const;
  /// Echo entry of a default applied for absent card `name` (empty `where.file`).
  InputValue DefaultValue(std::string_view name, std::vector<double> values_deck,
                          double gravity_mps2) const;

 private:
  const CardSpec& Spec(std::string_view name) const;

  std::string file_;
  std::string title_;
  units::UnitSystem units_;
  SourceLocation end_;
  std::vector<CardSpec> specs_;
  std::vector<CheckedCard> cards_;
};

}  // namespace railfreq::deck
