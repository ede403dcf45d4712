#include "railfreq/deck/validated_deck.h"

#include <stdexcept>
#include <utility>

#include "railfreq/units/si_magnitude.h"

namespace railfreq::deck {

ValidatedDeck::ValidatedDeck(const Deck& deck, std::vector<CardSpec> specs,
                             std::vector<CheckedCard> cards)
    : file_(deck.file),
      title_(deck.title),
      units_(deck.units),
      end_(deck.end),
      specs_(std::move(specs)),
      cards_(std::move(cards)) {}

bool ValidatedDeck::Has(std::string_view name) const {
  for (const CheckedCard& card : cards_) {
    if (card.spec.name == name) return true;
  }
  return false;
}

const CheckedCard& ValidatedDeck::Get(std::string_view name) const {
  for (const CheckedCard& card : cards_) {
    if (card.spec.name == name) return card;
  }
  throw std::out_of_range("ValidatedDeck: no card " + std::string(name));
}

const CardSpec& ValidatedDeck::Spec(std::string_view name) const {
  for (const CardSpec& spec : specs_) {
    if (spec.name == name) return spec;
  }
  throw std::out_of_range("ValidatedDeck: card " + std::string(name) + " is not declared");
}

double ValidatedDeck::Real(std::string_view name) const { return Get(name).numbers.at(0); }

long ValidatedDeck::Integer(std::string_view name) const {
  return static_cast<long>(Get(name).numbers.at(0));
}

bool ValidatedDeck::Logical(std::string_view name) const { return Get(name).numbers.at(0) != 0.0; }

const std::vector<double>& ValidatedDeck::Reals(std::string_view name) const {
  return Get(name).numbers;
}

std::vector<long> ValidatedDeck::Integers(std::string_view name) const {
  std::vector<long> out;
  for (double value : Get(name).numbers) out.push_back(static_cast<long>(value));
  return out;
}

double ValidatedDeck::Si(std::string_view name, double gravity_mps2, size_t index) const {
  const CheckedCard& card = Get(name);
  const double value = card.numbers.at(index);
  const double si = units::ToSi(card.spec.quantity, units_, value, gravity_mps2);
  const std::string problem = units::SiMagnitudeProblem(card.spec.quantity, units_, value, si);
  if (!problem.empty()) throw ValueError(name, index, problem);
  return si;
}

std::vector<double> ValidatedDeck::SiValues(std::string_view name, double gravity_mps2) const {
  std::vector<double> out;
  for (size_t k = 0; k < Get(name).numbers.size(); ++k) out.push_back(Si(name, gravity_mps2, k));
  return out;
}

void ValidatedDeck::SetQuantity(std::string_view name, units::Quantity quantity) {
  for (CardSpec& spec : specs_) {
    if (spec.name == name) spec.quantity = quantity;
  }
  for (CheckedCard& card : cards_) {
    if (card.spec.name == name) card.spec.quantity = quantity;
  }
}

DeckError ValidatedDeck::ValueError(std::string_view name, size_t index,
                                    const std::string& message) const {
  const CheckedCard& card = Get(name);
  return DeckError(card.value_where.at(index), card.spec.name, card.labels.at(index), message);
}

DeckError ValidatedDeck::CardError(std::string_view name, const std::string& message) const {
  const CheckedCard& card = Get(name);
  return DeckError(card.where, card.spec.name, "", message);
}

DeckError ValidatedDeck::MissingCard(std::string_view name, const std::string& reason) const {
  const CardSpec& spec = Spec(name);
  const std::string unit = units::DeckUnitName(spec.quantity, units_);
  std::string message = "missing required card (" + spec.description;
  if (unit != "1") message += ", " + unit;
  message += ")";
  if (!reason.empty()) message += ": " + reason;
  return DeckError(end_, spec.name, "", message);
}

DeckError ValidatedDeck::UnusedCard(std::string_view name, const std::string& reason) const {
  return CardError(name, "card not used " + reason);
}

bool ValidatedDeck::Before(std::string_view a, std::string_view b) const {
  for (const CheckedCard& card : cards_) {
    if (card.spec.name == a) return true;
    if (card.spec.name == b) return false;
  }
  return false;
}

DeckError ValidatedDeck::ConflictError(std::string_view a, std::string_view b) const {
  const std::string_view first = Before(a, b) ? a : b;
  const std::string_view second = Before(a, b) ? b : a;
  return CardError(second, "cannot be combined with " + std::string(first) + " (given at " +
                               Get(first).where.ToString() + ")");
}

void ValidatedDeck::ExpectCount(std::string_view name, size_t expected,
                                const std::string& what) const {
  const size_t count = Get(name).numbers.size();
  if (count == expected) return;
  const std::string message = "expected " + what + " = " + std::to_string(expected) +
                              (expected == 1 ? " value" : " values") + ", got " +
                              std::to_string(count);
  if (count > expected) throw ValueError(name, expected, message);
  throw CardError(name, message);
}

InputEcho ValidatedDeck::Echo(double gravity_mps2) const {
  InputEcho echo;
  for (const CheckedCard& card : cards_) {
    if (card.spec.type == FieldType::kText) continue;
    InputValue value;
    value.card = card.spec.name;
    value.description = card.spec.description;
    value.values_deck = card.numbers;
    value.values_si = SiValues(card.spec.name, gravity_mps2);
    value.unit_deck = units::DeckUnitName(card.spec.quantity, units_);
    value.unit_si = units::SiUnitName(card.spec.quantity);
    value.where = card.where;
    echo.values.push_back(std::move(value));
  }
  return echo;
}

InputValue ValidatedDeck::DefaultValue(std::string_view name, std::vector<double> values_deck,
                                       double gravity_mps2) const {
  const CardSpec& spec = Spec(name);
  InputValue value;
  value.card = spec.name;
  value.description = spec.description;
  for (double v : values_deck) {
    value.values_si.push_back(units::ToSi(spec.quantity, units_, v, gravity_mps2));
  }
  value.values_deck = std::move(values_deck);
  value.unit_deck = units::DeckUnitName(spec.quantity, units_);
  value.unit_si = units::SiUnitName(spec.quantity);
  return value;
}

}  // namespace railfreq::deck
