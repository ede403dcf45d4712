#include "general_vehicle/internal/keyed_card.h"

#include <algorithm>
#include <set>
#include <string_view>

#include <fmt/format.h>

#include "railfreq/deck/field_value.h"
#include "railfreq/deck/suggest.h"
#include "railfreq/units/si_magnitude.h"
#include "railfreq/units/units.h"

namespace railfreq::general_vehicle::internal {

using deck::DeckError;
using deck::Field;
using units::Quantity;

KeyedCard::KeyedCard(const deck::Card& card, units::UnitSystem system, double gravity_mps2,
                     std::vector<std::string> keys)
    : card_(card), system_(system), g_(gravity_mps2), keys_(std::move(keys)) {
  std::set<std::string> seen;
  for (const Field& f : card_.fields) {
    if (f.key.empty()) {
      positional_.push_back(&f);
      continue;
    }
    if (std::find(keys_.begin(), keys_.end(), f.key) == keys_.end()) {
      std::string list;
      for (const auto& k : keys_) list += (list.empty() ? "" : ", ") + k;
      const std::string suggestion =
          deck::SuggestName(f.key, std::vector<std::string_view>(keys_.begin(), keys_.end()));
      const std::string hint = suggestion.empty() ? "" : "did you mean " + suggestion + "? ";
      throw DeckError(f.where, card_.name, f.key,
                      fmt::format("unknown field name '{}' ({}expected one of {})", f.key, hint,
                                  list));
    }
    if (!seen.insert(f.key).second) {
      throw DeckError(f.where, card_.name, f.key, "field given twice");
    }
    keyed_[f.key] = &f;
  }
}

DeckError KeyedCard::Error(const Field& f, const std::string& label,
                           const std::string& message) const {
  return DeckError(f.where, card_.name, label, message);
}

DeckError KeyedCard::CardError(const std::string& message) const {
  return DeckError(card_.where, card_.name, "", message);
}

std::string KeyedCard::Name() const {
  if (positional_.empty()) throw CardError("expected a name as the first field");
  return positional_[0]->text;
}

const Field* KeyedCard::Find(const std::string& key) const {
  auto it = keyed_.find(key);
  return it == keyed_.end() ? nullptr : it->second;
}

std::optional<std::string> KeyedCard::Text(const std::string& key) const {
  const Field* f = Find(key);
  if (!f) return std::nullopt;
  return f->text;
}

std::string KeyedCard::RequiredText(const std::string& key, const std::string& what) const {
  const Field* f = Find(key);
  if (!f) throw CardError(fmt::format("missing field {}= ({})", key, what));
  return f->text;
}

double KeyedCard::Convert(const Field& f, const std::string& label, Quantity q) const {
  const auto v = deck::ParseReal(f.text);
  if (!v) throw Error(f, label, deck::TypeMismatchMessage(deck::FieldType::kReal, f.text));
  const double si = units::ToSi(q, system_, *v, g_);
  const std::string problem = units::SiMagnitudeProblem(q, system_, *v, si);
  if (!problem.empty()) throw Error(f, label, problem);
  return si;
}

std::optional<double> KeyedCard::Real(const std::string& key, Quantity q) const {
  const Field* f = Find(key);
  if (!f) return std::nullopt;
  return Convert(*f, key, q);
}

double KeyedCard::RealOr(const std::string& key, Quantity q, double fallback_si) const {
  return Real(key, q).value_or(fallback_si);
}

double KeyedCard::Required(const std::string& key, Quantity q, const std::string& what) const {
  const Field* f = Find(key);
  if (!f) {
    throw CardError(fmt::format("missing field {}= ({}, {})", key, what,
                                units::DeckUnitName(q, system_)));
  }
  return Convert(*f, key, q);
}

void KeyedCard::CheckNonNegative(const std::string& key, double value) const {
  if (const Field* f = Find(key); f && !(value >= 0.0)) {
    throw Error(*f, key, fmt::format("must be >= 0, got {}", f->text));
  }
}

void KeyedCard::CheckPositive(const std::string& key, double value) const {
  if (const Field* f = Find(key); f && !(value > 0.0)) {
    throw Error(*f, key, fmt::format("must be > 0, got {}", f->text));
  }
}

void KeyedCard::NoPositionalAfterName() const {
  if (positional_.size() > 1) {
    throw Error(*positional_[1], "value 2",
                fmt::format("unexpected value '{}' (fields after the name are NAME=value)",
                            positional_[1]->text));
  }
}

}  // namespace railfreq::general_vehicle::internal
