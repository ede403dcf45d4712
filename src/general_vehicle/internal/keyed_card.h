#pragma once
/// One card of the general deck with NAME=value fields (general_vehicle/vehicle_deck.h):
/// typed access in SI with located errors. The constructor checks that every NAME= is one
/// of `keys` ("unknown field name 'MAS' (did you mean MASS? expected one of …)") and given
/// once; positional fields are kept in order (the first is an element's name).
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "railfreq/deck/card.h"
#include "railfreq/deck/deck_error.h"
#include "railfreq/units/quantity.h"

namespace railfreq::general_vehicle::internal {

class KeyedCard {
 public:
  /// @throws deck::DeckError for an unknown or repeated NAME= field.
  KeyedCard(const deck::Card& card, units::UnitSystem system, double gravity_mps2,
            std::vector<std::string> keys);

  const deck::Card& card() const { return card_; }
  const std::vector<const deck::Field*>& positional() const { return positional_; }
  units::UnitSystem units() const { return system_; }
  double gravity_mps2() const { return g_; }

  deck::DeckError Error(const deck::Field& f, const std::string& label,
                        const std::string& message) const;
  deck::DeckError CardError(const std::string& message) const;

  /// The first positional field, the element's name.
  std::string Name() const;
  const deck::Field* Find(const std::string& key) const;
  std::optional<std::string> Text(const std::string& key) const;
  std::string RequiredText(const std::string& key, const std::string& what) const;

  /// The value of `f` converted from deck units to SI.
  double Convert(const deck::Field& f, const std::string& label, units::Quantity q) const;
  std::optional<double> Real(const std::string& key, units::Quantity q) const;
  double RealOr(const std::string& key, units::Quantity q, double fallback_si) const;
  /// @throws deck::DeckError "missing field KEY= (what, unit)" when absent.
  double Required(const std::string& key, units::Quantity q, const std::string& what) const;
  /// Range checks on a present keyed value.
  void CheckNonNegative(const std::string& key, double value) const;
  void CheckPositive(const std::string& key, double value) const;
  /// @throws deck::DeckError if a positional field follows the name.
  void NoPositionalAfterName() const;

 private:
  const deck::Card& card_;
  units::UnitSystem system_;
  double g_;
  std::vector<std::string> keys_;
  std::map<std::string, const deck::Field*> keyed_;
  std::vector<const deck::Field*> positional_;
};

}  // namespace railfreq::general_vehicle::internal
