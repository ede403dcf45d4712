#pragma once
/// The registry of the general deck's element kinds (SPRING, ANTIROLL, SERIES, ROD,
/// BUMPSTOP, DAMPER, FRICTION): each kind's card (a deck::CardSpec: name, description and
/// its NAME= keys) and reader; its builder into model:: and its report description are the
/// virtual functions of its ElementParameters (general_vehicle/element_input.h). One file
/// per kind in src/general_vehicle/elements/, listed in elements/element_registry.cc; the
/// deck reader, the builder and the report builder iterate over them.
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <fmt/format.h>

#include "general_vehicle/internal/keyed_card.h"
#include "railfreq/deck/card_spec.h"
#include "railfreq/general_vehicle/element_input.h"

namespace railfreq::general_vehicle::internal {

/// The plausible magnitudes of an element's stiffness and damping coefficients (SI: N/m,
/// N s/m, N m/rad, N m s/rad, N/rad): 1e-6 is 1e-12 of a typical suspension stiffness (no
/// effect on any mode: a unit slip or typo); 1e12 is ~700 times the wheel-rail normal
/// contact stiffness (1.4e9 N/m), the stiffest coupling of a rail vehicle model.
constexpr double kMinElementCoefficient = 1e-6;
constexpr double kMaxElementCoefficient = 1e12;

/// An element card as its kind's reader sees it: the NAME= fields (KeyedCard) and the
/// offset of the placed assembly, so that points come out in the vehicle frame.
class ElementCard : public KeyedCard {
 public:
  ElementCard(const deck::Card& card, units::UnitSystem system, double gravity_mps2,
              std::vector<std::string> keys, const Eigen::Vector3d& offset_m)
      : KeyedCard(card, system, gravity_mps2, std::move(keys)), offset_m_(offset_m) {}

  /// The point kx= ky= kz= in the vehicle frame (m); an absent coordinate takes `fallback_m`'s.
  Eigen::Vector3d Point(const char* kx, const char* ky, const char* kz,
                        const Eigen::Vector3d& fallback_m) const;
  /// X= Y= Z=, each defaulting to the assembly's origin.
  Eigen::Vector3d Point() const { return Point("X", "Y", "Z", offset_m_); }
  /// AXIS=x|y|z. @throws deck::DeckError if absent or not a translation.
  model::Axis TranslationAxis() const;
  /// AXIS=, or the line from `point_m` to XB= YB= ZB= (each defaulting to the point's).
  ElementLine AxisOrLine(const Eigen::Vector3d& point_m) const;
  /// K= (required, `what`) and C= (default 0), both >= 0, in SI: {k, c}.
  std::pair<double, double> StiffnessAndDamping(units::Quantity qk, units::Quantity qc,
                                                const char* what) const;
  /// A stiffness or damping coefficient (SI) of field `key` is 0 or of a magnitude in
  /// [kMinElementCoefficient, kMaxElementCoefficient]: a denormal 1e-320 passes "> 0" but
  /// is no spring, 1e308 overflows the solver. @throws deck::DeckError at the field.
  void CheckCoefficient(const std::string& key, double value) const;
  /// Positional value `i` (1: the first after the name) converted to SI.
  double TableValue(size_t i, units::Quantity q) const;
  /// An error at positional value `i`, labelled "value i+1".
  deck::DeckError TableError(size_t i, const std::string& message) const;

 private:
  Eigen::Vector3d offset_m_;
};

struct ElementKind {
  deck::CardSpec card;         ///< name, description; field_names: the accepted NAME= keys
  bool table_values = false;   ///< positional values follow the name (BUMPSTOP, DAMPER)
  /// Reads the kind's fields into `element` (point_m, has_point, parameters); the deck
  /// reader has set the card, the name and the two bodies.
  std::function<void(const ElementCard& card, VehicleElementInput* element)> read;
};

inline ElementKind MakeElementKind(std::string name, std::string description,
                                   std::vector<std::string> keys, bool table_values,
                                   std::function<void(const ElementCard&, VehicleElementInput*)> read) {
  ElementKind kind;
  kind.card.name = std::move(name);
  kind.card.description = std::move(description);
  kind.card.field_names = std::move(keys);
  kind.table_values = table_values;
  kind.read = std::move(read);
  return kind;
}

/// A value of a report description: 5 significant digits.
inline std::string DescribeValue(double v) { return fmt::format("{:.5g}", v); }

/// Every kind, in the order the deck documentation lists them.
const std::vector<const ElementKind*>& ElementKinds();
/// The kind of card `name` (upper case), or null.
const ElementKind* FindElementKind(const std::string& name);

}  // namespace railfreq::general_vehicle::internal
