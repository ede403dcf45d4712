#include "general_vehicle/internal/contact_card.h"

#include <cmath>

#include <fmt/format.h>

#include "railfreq/core/text.h"
#include "railfreq/general_vehicle/profile_contact_reader.h"
#include "railfreq/units/units.h"

namespace railfreq::general_vehicle::internal {
namespace {

constexpr double kMaxConicity = 1.0;  // tan of a 45° cone

namespace fs = std::filesystem;
using core::Upper;
using deck::Field;
using units::Quantity;

// A CONTACT TYPE=PROFILE card's fields as the source of the profile contact.
class ContactCardSource : public ProfileContactSource {
 public:
  using Item = ProfileContactItem;

  ContactCardSource(const KeyedCard& k, fs::path card_dir) : k_(k), card_dir_(std::move(card_dir)) {}

  bool Has(Item item) const override { return k_.Find(Key(item)) != nullptr; }
  std::string Text(Item item) const override { return k_.Find(Key(item))->text; }
  double SiOr(Item item, Quantity q, double fallback_si) const override {
    const double v = k_.RealOr(Key(item), q, fallback_si);
    if (item == Item::kCant) k_.CheckNonNegative(Key(item), v);
    if (item == Item::kAmplitude) k_.CheckPositive(Key(item), v);
    return v;
  }
  std::string Written(Item item) const override { return Text(item); }
  fs::path Directory(Item) const override { return card_dir_; }
  deck::DeckError Error(Item item, const std::string& message) const override {
    return k_.Error(*k_.Find(Key(item)), Key(item), message);
  }
  deck::DeckError SetupError(const std::string& message) const override {
    return k_.CardError("profile contact: " + message);
  }
  deck::DeckError AmplitudeWithTangent() const override {
    return Error(Item::kAmplitude, "not used with METHOD=TANGENT (the tangent at y = 0)");
  }
  units::UnitSystem units() const override { return k_.units(); }

 private:
  static const char* Key(Item item) {
    switch (item) {
      case Item::kWheel: return "WPROF";
      case Item::kRail: return "RPROF";
      case Item::kWheelLeft: return "WPROFL";
      case Item::kRailLeft: return "RPROFL";
      case Item::kRadius: return "R0";
      case Item::kGauge: return "GAUGE";
      case Item::kCant: return "CANT";
      case Item::kBackToBack: return "B2B";
      case Item::kMethod: return "METHOD";
      case Item::kAmplitude: return "YHAT";
      case Item::kKalker: return "KALKER";   // not a CONTACT field: never given
    }
    return "";
  }

  const KeyedCard& k_;
  fs::path card_dir_;
};

}  // namespace

const std::vector<std::string>& ContactKeys() {
  static const std::vector<std::string> keys = {
      "TYPE", "LAMBDA", "R0",  "L",      "F11",  "F22",  "F23",    "F33",
      "KG",   "RRAIL",  "WPROF", "RPROF", "WPROFL", "RPROFL", "GAUGE", "CANT",
      "B2B",  "METHOD", "YHAT", "CREEP",  "KA",   "KN",   "LOAD",   "CDAMP", "SPINCREEP", "TWOPOINT"};
  return keys;
}

VehicleContactInput ReadContactCard(const KeyedCard& k, std::string name,
                                    const fs::path& card_dir) {
  VehicleContactInput ci;
  ci.name = std::move(name);
  ci.where = k.card().where;
  const std::string type = Upper(k.RequiredText("TYPE", "CONICAL or PROFILE"));
  const std::vector<std::string> conical_only = {"LAMBDA", "L", "F11", "F22", "F23",
                                                 "F33",    "KG", "RRAIL"};
  const std::vector<std::string> profile_only = {"WPROF", "RPROF", "WPROFL", "RPROFL", "GAUGE",
                                                 "CANT",  "B2B",   "METHOD", "YHAT"};
  auto reject = [&](const std::vector<std::string>& keys, const char* why) {
    for (const auto& key : keys) {
      if (const Field* f = k.Find(key)) throw k.Error(*f, key, why);
    }
  };
  if (type == "CONICAL") {
    reject(profile_only, "used only with TYPE=PROFILE");
    ci.type = VehicleContactInput::Type::kConical;
    ci.conicity = k.Required("LAMBDA", Quantity::kDimensionless, "equivalent conicity");
    k.CheckNonNegative("LAMBDA", ci.conicity);
    // kMaxConicity: a tread cone steeper than 45° is a flange; worn treads reach about 0.5
    // (EN 15302), so a LAMBDA of 1e6 is a typo, not a vehicle (robustness issue 15 item 8).
    if (ci.conicity > kMaxConicity) {
      throw k.Error(*k.Find("LAMBDA"), "LAMBDA",
                    fmt::format("{} is above {:g} (a 45° cone is a flange, not a tread; worn "
                                "treads reach about 0.5, EN 15302)",
                                *k.Text("LAMBDA"), kMaxConicity));
    }
    ci.rolling_radius_m = k.Required("R0", Quantity::kLengthInches, "rolling radius");
    k.CheckPositive("R0", ci.rolling_radius_m);
    ci.contact_half_distance_m =
        k.Required("L", Quantity::kLengthInches, "half distance of the contact points");
    k.CheckPositive("L", ci.contact_half_distance_m);
    ci.f11_n = k.Real("F11", Quantity::kForce);
    ci.f22_n = k.Real("F22", Quantity::kForce);
    ci.f23_nm = k.Real("F23", Quantity::kForce);   // N·m: force × length; US lb·in
    if (ci.f23_nm && k.units() == units::UnitSystem::kUs) *ci.f23_nm *= units::kMetersPerInch;
    ci.f33_nm2 = k.Real("F33", Quantity::kForce);
    if (ci.f33_nm2 && k.units() == units::UnitSystem::kUs) {
      *ci.f33_nm2 *= units::kMetersPerInch * units::kMetersPerInch;
    }
    for (const char* key : {"F11", "F22", "F33"}) {
      if (auto v = k.Real(key, Quantity::kForce)) k.CheckNonNegative(key, *v);
    }
    if ((ci.f11_n.has_value() != ci.f22_n.has_value())) {
      throw k.CardError("give both F11= and F22= (or neither: Kalker's from the Hertz contact)");
    }
    ci.gravitational_stiffness_n_per_m = k.Real("KG", Quantity::kStiffness);
    ci.rail_head_radius_m = k.RealOr("RRAIL", Quantity::kLengthInches, 0.3);
    k.CheckPositive("RRAIL", ci.rail_head_radius_m);
  } else if (type == "PROFILE") {
    reject(conical_only, "used only with TYPE=CONICAL");
    ci.type = VehicleContactInput::Type::kProfile;
    for (const char* key : {"WPROF", "RPROF"}) {
      if (!k.Find(key)) throw k.CardError(fmt::format("missing field {}= (profile file)", key));
    }
    const double r0 = k.RealOr("R0", Quantity::kLengthInches, 0.46);
    k.CheckPositive("R0", r0);
    ci.profile = ReadProfileContact(ContactCardSource(k, card_dir), r0);
    ci.rolling_radius_m = r0;
  } else {
    throw k.Error(*k.Find("TYPE"), "TYPE",
                  fmt::format("unknown contact type '{}' (expected CONICAL or PROFILE)",
                              k.Find("TYPE")->text));
  }
  ci.creep_factor = k.RealOr("CREEP", Quantity::kDimensionless, 1.0);
  k.CheckPositive("CREEP", ci.creep_factor);
  ci.gravitational_yaw_stiffness_nm_per_rad = k.RealOr("KA", Quantity::kRotationalStiffness, 0.0);
  ci.normal_stiffness_n_per_m = k.Real("KN", Quantity::kStiffness);
  if (ci.normal_stiffness_n_per_m) k.CheckNonNegative("KN", *ci.normal_stiffness_n_per_m);
  ci.normal_damping_n_s_per_m = k.RealOr("CDAMP", Quantity::kDamping, 0.0);
  k.CheckNonNegative("CDAMP", ci.normal_damping_n_s_per_m);
  ci.wheel_load_n = k.Real("LOAD", Quantity::kForce);
  if (const Field* f = k.Find("SPINCREEP")) {
    const std::string v = Upper(f->text);
    if (v != "ON" && v != "OFF") throw k.Error(*f, "SPINCREEP", "expected ON or OFF");
    ci.contact_angle_spin = v == "ON";
  }
  if (const Field* f = k.Find("TWOPOINT")) {
    const std::string v = Upper(f->text);
    if (v != "ON" && v != "OFF") throw k.Error(*f, "TWOPOINT", "expected ON or OFF");
    ci.two_point = v == "ON";
  }
  if (ci.wheel_load_n) k.CheckPositive("LOAD", *ci.wheel_load_n);
  return ci;
}

}  // namespace railfreq::general_vehicle::internal
