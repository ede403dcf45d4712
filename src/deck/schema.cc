#include "railfreq/deck/schema.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "railfreq/deck/deck_error.h"
#include "railfreq/deck/field_value.h"
#include "railfreq/deck/reader.h"
#include "railfreq/deck/suggest.h"
#include "railfreq/units/si_magnitude.h"

namespace railfreq::deck {
namespace {

std::string Plural(int n) { return std::to_string(n) + (n == 1 ? " value" : " values"); }

std::string CountDescription(const CardSpec& spec) {
  if (spec.max_count == CardSpec::kUnbounded) return "at least " + Plural(spec.min_count);
  if (spec.min_count == spec.max_count) return Plural(spec.min_count);
  return std::to_string(spec.min_count) + " to " + Plural(spec.max_count);
}

std::string Join(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& name : names) out += (out.empty() ? "" : ", ") + name;
  return out;
}

// The deck-unit counterpart of units::SiMagnitudeProblem, for values read without a
// conversion (ValidatedDeck::Real) and before one.
std::string MagnitudeMessage(double number) {
  if (std::fabs(number) < units::kMinSiMagnitude) {
    return "magnitude below the limit of " + FormatNumber(units::kMinSiMagnitude) +
           " for a deck value other than 0, got " + FormatNumber(number);
  }
  return "magnitude above the limit of " + FormatNumber(units::kMaxSiMagnitude) +
         " for any deck value, got " + FormatNumber(number);
}

}  // namespace

CardSpec& Schema::Add(std::string name, std::string description, FieldType type,
                      units::Quantity quantity) {
  CardSpec spec;
  spec.name = std::move(name);
  spec.description = std::move(description);
  spec.type = type;
  spec.quantity = quantity;
  specs_.push_back(std::move(spec));
  return specs_.back();
}

const CardSpec* Schema::Find(std::string_view name) const {
  for (const CardSpec& spec : specs_) {
    if (spec.name == name) return &spec;
  }
  return nullptr;
}

std::string Schema::Suggest(std::string_view name) const {
  std::vector<std::string_view> candidates;
  for (const CardSpec& spec : specs_) candidates.push_back(spec.name);
  for (const std::string& directive : DirectiveNames()) candidates.push_back(directive);
  return SuggestName(name, candidates);
}

CheckedCard Schema::Check(const Card& card) const {
  const CardSpec* spec = Find(card.name);
  if (spec == nullptr) {
    const std::string suggestion = Suggest(card.name);
    throw DeckError(card.where, card.name, "",
                    suggestion.empty() ? "unknown card"
                                       : "unknown card (did you mean " + suggestion + "?)");
  }
  // Place the fields: positional ones in order, NAME=value ones at their name's position.
  const int field_count = static_cast<int>(card.fields.size());
  std::vector<const Field*> slots;
  size_t next_position = 0;
  for (int k = 0; k < field_count; ++k) {
    const Field& field = card.fields[static_cast<size_t>(k)];
    size_t position = next_position;
    if (!field.key.empty()) {
      const auto named = std::find(spec->field_names.begin(), spec->field_names.end(), field.key);
      if (named == spec->field_names.end()) {
        throw DeckError(field.where, card.name, field.key,
                        spec->field_names.empty()
                            ? "unknown field name '" + field.key +
                                  "' (this card takes positional values only)"
                            : "unknown field name '" + field.key + "' (expected one of " +
                                  Join(spec->field_names) + ")");
      }
      position = static_cast<size_t>(named - spec->field_names.begin());
    } else {
      next_position = position + 1;
    }
    if (slots.size() <= position) slots.resize(position + 1, nullptr);
    if (slots[position] != nullptr) {
      const std::string label = position < spec->field_names.size()
                                    ? spec->field_names[position]
                                    : FieldLabel(field, k, field_count);
      throw DeckError(field.where, card.name, label,
                      "value given twice (first at " + slots[position]->where.ToString() + ")");
    }
    slots[position] = &field;
  }
  for (size_t position = 0; position < slots.size(); ++position) {
    if (slots[position] == nullptr) {
      throw DeckError(card.where, card.name, "",
                      "no value for " + (position < spec->field_names.size()
                                             ? spec->field_names[position]
                                             : "value " + std::to_string(position + 1)));
    }
  }
  const int count = static_cast<int>(slots.size());
  const std::string expected = "expected " + CountDescription(*spec) + ", got " +
                               std::to_string(count);
  CheckedCard checked;
  checked.spec = *spec;
  checked.where = card.where;
  for (int k = 0; k < count; ++k) {
    const Field& field = *slots[static_cast<size_t>(k)];
    checked.labels.push_back(static_cast<size_t>(k) < spec->field_names.size()
                                 ? spec->field_names[static_cast<size_t>(k)]
                                 : FieldLabel(Field{}, k, count));
    checked.texts.push_back(field.text);
    checked.value_where.push_back(field.where);
  }
  if (count < spec->min_count) throw DeckError(card.where, card.name, "", expected);
  if (spec->max_count != CardSpec::kUnbounded && count > spec->max_count) {
    const size_t k = static_cast<size_t>(spec->max_count);
    throw DeckError(checked.value_where[k], card.name, checked.labels[k], expected);
  }
  if (spec->group_size > 1 && count % spec->group_size != 0) {
    throw DeckError(card.where, card.name, "",
                    "expected values in groups of " + std::to_string(spec->group_size) +
                        ", got " + std::to_string(count));
  }
  for (size_t k = 0; k < static_cast<size_t>(count); ++k) {
    auto error = [&](const std::string& message) {
      return DeckError(checked.value_where[k], card.name, checked.labels[k], message);
    };
    double number = 0.0;
    switch (spec->type) {
      case FieldType::kReal: {
        const std::optional<double> value = ParseReal(checked.texts[k]);
        if (!value) throw error(TypeMismatchMessage(spec->type, checked.texts[k]));
        number = *value;
        break;
      }
      case FieldType::kInteger: {
        const std::optional<long> value = ParseInteger(checked.texts[k]);
        if (!value) throw error(TypeMismatchMessage(spec->type, checked.texts[k]));
        number = static_cast<double>(*value);
        break;
      }
      case FieldType::kLogical: {
        const std::optional<bool> value = ParseLogical(checked.texts[k]);
        if (!value) throw error(TypeMismatchMessage(spec->type, checked.texts[k]));
        number = *value ? 1.0 : 0.0;
        break;
      }
      case FieldType::kText: break;
    }
    if (spec->type != FieldType::kText) {
      const std::string range = spec->constraint.Check(number);
      if (!range.empty()) throw error(range);
      if (!units::AcceptedSiMagnitude(number)) throw error(MagnitudeMessage(number));
      if (k > 0) {
        const std::string order = spec->constraint.CheckOrder(checked.numbers.back(), number);
        if (!order.empty()) throw error(order);
      }
    }
    checked.numbers.push_back(number);
  }
  return checked;
}

ValidatedDeck Schema::Validate(const Deck& deck) const {
  std::map<std::string, SourceLocation> seen;
  std::vector<CheckedCard> checked;
  for (const Card& card : deck.cards) {
    if (Find(card.name) != nullptr) {
      const auto first = seen.find(card.name);
      if (first != seen.end()) {
        throw DeckError(card.where, card.name, "",
                        "duplicate card (first given at " + first->second.ToString() + ")");
      }
      seen[card.name] = card.where;
    }
    checked.push_back(Check(card));
  }
  ValidatedDeck validated(deck, std::vector<CardSpec>(specs_.begin(), specs_.end()),
                          std::move(checked));
  for (const CardSpec& spec : specs_) {
    if (spec.required && !validated.Has(spec.name)) throw validated.MissingCard(spec.name);
  }
  return validated;
}

}  // namespace railfreq::deck
