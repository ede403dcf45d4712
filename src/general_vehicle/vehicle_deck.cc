#include "railfreq/general_vehicle/vehicle_deck.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <set>

#include <fmt/format.h>

#include "railfreq/contact/profile_error.h"
#include "railfreq/contact/profile_io.h"
#include "railfreq/core/text.h"
#include "railfreq/deck/deck_error.h"
#include "railfreq/deck/field_value.h"
#include "railfreq/deck/reader.h"
#include "railfreq/model/tabulated_damper.h"
#include "railfreq/units/units.h"

namespace railfreq::general_vehicle {
namespace {

namespace fs = std::filesystem;
using deck::Card;
using deck::DeckError;
using deck::Field;
using model::Axis;
using units::Quantity;

constexpr const char* kGround = "GROUND";
constexpr int kMaxAssemblyDepth = 16;

using core::Upper;
using core::Lower;

std::optional<Axis> ParseAxis(const std::string& text) {
  const std::string t = Lower(text);
  if (t == "x") return Axis::kX;
  if (t == "y") return Axis::kY;
  if (t == "z") return Axis::kZ;
  if (t == "roll") return Axis::kRoll;
  if (t == "pitch") return Axis::kPitch;
  if (t == "yaw") return Axis::kYaw;
  return std::nullopt;
}

// One card with NAME=value fields: typed access with located errors, and a final check
// that every keyed field was known.
class KeyedCard {
 public:
  KeyedCard(const Card& card, units::UnitSystem system, double gravity,
            std::vector<std::string> keys)
      : card_(card), system_(system), g_(gravity), keys_(std::move(keys)) {
    std::set<std::string> seen;
    for (size_t i = 0; i < card_.fields.size(); ++i) {
      const Field& f = card_.fields[i];
      if (f.key.empty()) {
        positional_.push_back(&f);
        continue;
      }
      if (std::find(keys_.begin(), keys_.end(), f.key) == keys_.end()) {
        std::string list;
        for (const auto& k : keys_) list += (list.empty() ? "" : ", ") + k;
        throw DeckError(f.where, card_.name, f.key,
                        fmt::format("unknown field name '{}' (expected one of {})", f.key, list));
      }
      if (!seen.insert(f.key).second) {
        throw DeckError(f.where, card_.name, f.key, "field given twice");
      }
      keyed_[f.key] = &f;
    }
  }

  const Card& card() const { return card_; }
  const std::vector<const Field*>& positional() const { return positional_; }

  DeckError Error(const Field& f, const std::string& label, const std::string& message) const {
    return DeckError(f.where, card_.name, label, message);
  }
  DeckError CardError(const std::string& message) const {
    return DeckError(card_.where, card_.name, "", message);
  }

  // The first positional field, the element's name.
  std::string Name() const {
    if (positional_.empty()) throw CardError("expected a name as the first field");
    return positional_[0]->text;
  }
  const Field* Find(const std::string& key) const {
    auto it = keyed_.find(key);
    return it == keyed_.end() ? nullptr : it->second;
  }
  std::optional<std::string> Text(const std::string& key) const {
    const Field* f = Find(key);
    if (!f) return std::nullopt;
    return f->text;
  }
  std::string RequiredText(const std::string& key, const std::string& what) const {
    const Field* f = Find(key);
    if (!f) throw CardError(fmt::format("missing field {}= ({})", key, what));
    return f->text;
  }

  double Convert(const Field& f, const std::string& label, Quantity q) const {
    const auto v = deck::ParseReal(f.text);
    if (!v) throw Error(f, label, deck::TypeMismatchMessage(deck::FieldType::kReal, f.text));
    return units::ToSi(q, system_, *v, g_);
  }
  std::optional<double> Real(const std::string& key, Quantity q) const {
    const Field* f = Find(key);
    if (!f) return std::nullopt;
    return Convert(*f, key, q);
  }
  double RealOr(const std::string& key, Quantity q, double fallback_si) const {
    return Real(key, q).value_or(fallback_si);
  }
  double Required(const std::string& key, Quantity q, const std::string& what) const {
    const Field* f = Find(key);
    if (!f) {
      throw CardError(fmt::format("missing field {}= ({}, {})", key, what,
                                  units::DeckUnitName(q, system_)));
    }
    return Convert(*f, key, q);
  }
  // Range checks on a present keyed value.
  void CheckNonNegative(const std::string& key, double value) const {
    if (const Field* f = Find(key); f && !(value >= 0.0)) {
      throw Error(*f, key, fmt::format("must be >= 0, got {}", f->text));
    }
  }
  void CheckPositive(const std::string& key, double value) const {
    if (const Field* f = Find(key); f && !(value > 0.0)) {
      throw Error(*f, key, fmt::format("must be > 0, got {}", f->text));
    }
  }
  void NoPositionalAfterName() const {
    if (positional_.size() > 1) {
      throw Error(*positional_[1], "value 2",
                  fmt::format("unexpected value '{}' (fields after the name are NAME=value)",
                              positional_[1]->text));
    }
  }

 private:
  const Card& card_;
  units::UnitSystem system_;
  double g_;
  std::vector<std::string> keys_;
  std::map<std::string, const Field*> keyed_;
  std::vector<const Field*> positional_;
};

// The context of a placed assembly: its name prefix, offset and the names it defines.
struct Scope {
  std::string prefix;                 // "bogie1." ("" at top level)
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  std::set<std::string> bodies;       // local body names (upper case), incl. "inner.frame"
  std::set<std::string> contacts;     // local contact names (upper case)
  const Scope* parent = nullptr;
};

struct Assembly {
  std::string name;
  deck::SourceLocation where;
  std::vector<Card> cards;
};

class VehicleDeckParser {
 public:
  VehicleDeckParser(const deck::Deck& deck, fs::path base_dir)
      : deck_(deck), base_dir_(std::move(base_dir)) {}

  VehicleInputs Parse() {
    in_.title = deck_.title;
    in_.deck_file = deck_.file;
    in_.units = deck_.units;
    // Pass 1: split templates from the top-level cards; GRAVITY first (US weights need it).
    std::vector<Card> top;
    for (size_t i = 0; i < deck_.cards.size(); ++i) {
      const Card& c = deck_.cards[i];
      if (c.name == "ASSEMBLY") {
        Assembly a;
        a.where = c.where;
        if (c.fields.empty() || !c.fields[0].key.empty()) {
          throw DeckError(c.where, c.name, "", "expected the assembly's name");
        }
        if (c.fields.size() > 1) {
          throw DeckError(c.fields[1].where, c.name, "value 2",
                          fmt::format("unexpected value '{}'", c.fields[1].text));
        }
        a.name = Upper(c.fields[0].text);
        if (assemblies_.count(a.name)) {
          throw DeckError(c.fields[0].where, c.name, "name",
                          fmt::format("assembly '{}' defined twice (first at {})",
                                      c.fields[0].text, assemblies_[a.name].where.ToString()));
        }
        bool closed = false;
        for (++i; i < deck_.cards.size(); ++i) {
          const Card& inner = deck_.cards[i];
          if (inner.name == "END") {
            closed = true;
            break;
          }
          if (inner.name == "ASSEMBLY") {
            throw DeckError(inner.where, inner.name, "",
                            "an ASSEMBLY cannot be defined inside another (close it with END "
                            "first; PLACE may be used inside)");
          }
          if (IsTopLevelOnly(inner.name)) {
            throw DeckError(inner.where, inner.name, "", "analysis card not allowed inside an "
                                                         "ASSEMBLY (give it at top level)");
          }
          a.cards.push_back(inner);
        }
        if (!closed) throw DeckError(c.where, c.name, "", "ASSEMBLY without END");
        assemblies_[a.name] = std::move(a);
      } else if (c.name == "END") {
        throw DeckError(c.where, c.name, "", "END without ASSEMBLY");
      } else {
        top.push_back(c);
      }
    }
    for (const Card& c : top) {
      if (c.name == "GRAVITY") {
        const double g = Single(c, Quantity::kAcceleration, true);
        in_.gravity_mps2 = g;
      }
    }
    std::set<std::string> seen_analysis;
    for (const Card& c : top) {
      if (!IsAnalysisCard(c.name)) continue;
      if (!seen_analysis.insert(c.name).second) {
        throw DeckError(c.where, c.name, "", "duplicate card");
      }
      if (c.name == "SPEED") {
        in_.design_speed_mps = Single(c, Quantity::kSpeed, true);
      } else if (c.name == "THRESHOLD") {
        in_.damping_threshold = Single(c, Quantity::kDimensionless, false);
        if (!(std::abs(in_.damping_threshold) < 1.0)) {
          throw DeckError(c.fields[0].where, c.name, "value", "must be in (-1, 1)");
        }
      } else if (c.name == "TOLERANCE") {
        in_.tolerance_mps = Single(c, Quantity::kSpeed, true);
      } else if (c.name == "FMAX") {
        in_.max_mode_frequency_hz = Single(c, Quantity::kFrequency, true);
      } else if (c.name == "CRITICAL") {
        ParseCritical(c);
      } else if (c.name == "PSD") {
        ParsePsd(c);
      } else if (c.name == "PSDFREQ") {
        ParsePsdFrequencies(c);
      } else if (c.name == "PSDBAND") {
        ParsePsdBand(c);
      } else if (c.name == "DURATION") {
        in_.timesim.duration_s = Single(c, Quantity::kDimensionless, true);   // s in both unit systems
      } else if (c.name == "OUTPUTSTEP") {
        in_.timesim.output_step_s = Single(c, Quantity::kDimensionless, true);   // s in both unit systems
      } else if (c.name == "SEED") {
        const double v = Single(c, Quantity::kDimensionless, false);
        if (!(v >= 0 && v == std::floor(v) && v < 9e15)) {
          throw DeckError(c.fields[0].where, c.name, "value", "the seed must be an integer >= 0");
        }
        in_.timesim.seed = static_cast<long>(v);
      } else if (c.name == "SHIFT") {
        ParseShift(c);
      } else if (c.name == "RAMP") {
        ParseRamp(c);
      } else if (c.name == "OCTAVE") {
        ParseOctave(c);
      }
    }
    for (const Card& c : top) {
      if (c.name == "RIDEPOINT") ParseRidePoint(c);
      if (c.name == "INITIAL") ParseInitial(c);
    }
    Scope root;
    root.bodies = LocalBodies(top, 0);
    root.contacts = LocalContacts(top);
    Expand(top, root, 0);
    CheckReferences();
    return in_;
  }

 private:
  static bool IsAnalysisCard(const std::string& n) {
    return n == "GRAVITY" || n == "SPEED" || n == "CRITICAL" || n == "THRESHOLD" ||
           n == "TOLERANCE" || n == "FMAX" || n == "PSD" || n == "PSDFREQ" || n == "OCTAVE" ||
           n == "PSDBAND" || n == "DURATION" || n == "OUTPUTSTEP" || n == "SEED" || n == "SHIFT" || n == "RAMP";
  }
  // Top-level cards that may be repeated.
  static bool IsTopLevelOnly(const std::string& n) {
    return IsAnalysisCard(n) || n == "RIDEPOINT" || n == "INITIAL";
  }

  // SHIFT AMPLITUDE= START= LENGTH=
  void ParseShift(const Card& c) {
    const KeyedCard k(c, deck_.units, in_.gravity_mps2, {"AMPLITUDE", "START", "LENGTH"});
    if (!k.positional().empty()) {
      throw k.Error(*k.positional()[0], "value 1", "SHIFT takes AMPLITUDE= START= LENGTH= only");
    }
    VehicleTimesimInput& t = in_.timesim;
    t.shift_amplitude_m = k.Required("AMPLITUDE", Quantity::kLengthInches, "lateral shift");
    t.shift_start_m = k.RealOr("START", Quantity::kLengthInches, 0.0);
    t.shift_length_m = k.Required("LENGTH", Quantity::kLengthInches, "length of the shift");
    k.CheckNonNegative("START", t.shift_start_m);
    k.CheckPositive("LENGTH", t.shift_length_m);
    t.has_shift = true;
    t.shift_where = c.where;
  }

  // RAMP [VMAX=] [VMIN=] [VUP=] [RATE=] [HOLD=] [DOWN=] [UP=] [SIGNAL=]: critical-speed ramps.
  void ParseRamp(const Card& c) {
    const KeyedCard k(c, deck_.units, in_.gravity_mps2,
                      {"VMAX", "VMIN", "VUP", "RATE", "HOLD", "DOWN", "UP", "SIGNAL"});
    if (!k.positional().empty()) {
      throw k.Error(*k.positional()[0], "value 1",
                    "RAMP takes VMAX= VMIN= VUP= RATE= HOLD= DOWN= UP= SIGNAL= only");
    }
    VehicleTimesimInput::Ramp& r = in_.timesim.ramp;
    r.given = true;
    r.where = c.where;
    auto real = [&](const char* key, Quantity q, std::optional<double>* out) {
      *out = k.Real(key, q);
      if (*out) k.CheckPositive(key, **out);
    };
    real("VMAX", Quantity::kSpeed, &r.v_max_mps);
    real("VMIN", Quantity::kSpeed, &r.v_min_mps);
    real("VUP", Quantity::kSpeed, &r.v_up_start_mps);
    real("RATE", Quantity::kSpeed, &r.rate_mps2);          // speed per second
    real("DOWN", Quantity::kLengthInches, &r.down_amplitude_m);
    real("UP", Quantity::kLengthInches, &r.up_amplitude_m);
    r.hold_s = k.Real("HOLD", Quantity::kDimensionless);   // s in both unit systems
    if (r.hold_s) k.CheckNonNegative("HOLD", *r.hold_s);
    r.signal = k.Text("SIGNAL").value_or("");
  }

  // INITIAL dof value [dof value …]: initial displacements (m or rad) of named DOFs.
  void ParseInitial(const Card& c) {
    if (c.fields.empty() || c.fields.size() % 2 != 0) {
      throw DeckError(c.where, c.name, "",
                      "expected pairs of a DOF name and a value (e.g. INITIAL BOGIE1.WS1.y 0.003)");
    }
    for (size_t i = 0; i < c.fields.size(); i += 2) {
      const Field& name = c.fields[i];
      const Field& value = c.fields[i + 1];
      if (!name.key.empty() || !value.key.empty()) {
        throw DeckError(name.where, c.name, fmt::format("value {}", i + 1),
                        "expected a DOF name and a value, not NAME=value");
      }
      const auto v = deck::ParseReal(value.text);
      if (!v) {
        throw DeckError(value.where, c.name, fmt::format("value {}", i + 2),
                        deck::TypeMismatchMessage(deck::FieldType::kReal, value.text));
      }
      // Rotations in rad in both unit systems; translations converted.
      const std::string axis = Lower(name.text.substr(name.text.rfind('.') + 1));
      const bool rotation = axis == "roll" || axis == "pitch" || axis == "yaw";
      const double si =
          rotation ? *v : units::ToSi(Quantity::kLengthInches, deck_.units, *v, in_.gravity_mps2);
      in_.timesim.initial.push_back({name.text, si, name.where});
    }
  }

  // PSD spec [SCALE=s] [LAMBDA=min:max] [COMPONENT=c]: the reader splits the spec's commas
  // into fields, so the spec text is put back together and parsed by railfreq-psd.
  void ParsePsd(const Card& c) {
    if (c.fields.empty() || !c.fields[0].key.empty()) {
      throw DeckError(c.where, c.name, "", "expected a track spectrum spec, e.g. PSD ERRI:high");
    }
    std::string text = c.fields[0].text;
    for (size_t i = 1; i < c.fields.size(); ++i) {
      const Field& f = c.fields[i];
      text += "," + (f.key.empty() ? f.text : Lower(f.key) + "=" + f.text);
    }
    in_.psd.spec = text;
    in_.psd.spec_where = c.fields[0].where;
  }

  void ParsePsdFrequencies(const Card& c) {
    if (c.fields.size() < 2 || c.fields.size() > 3) {
      throw DeckError(c.where, c.name, "",
                      fmt::format("expected 2 or 3 values (f1 f2 [n]), got {}", c.fields.size()));
    }
    double v[3] = {0, 0, 1000};
    for (size_t i = 0; i < c.fields.size(); ++i) {
      const auto x = deck::ParseReal(c.fields[i].text);
      const std::string label = fmt::format("value {}", i + 1);
      if (!x || !c.fields[i].key.empty()) {
        throw DeckError(c.fields[i].where, c.name, label,
                        deck::TypeMismatchMessage(deck::FieldType::kReal, c.fields[i].text));
      }
      v[i] = *x;
    }
    if (!(v[0] > 0.0)) throw DeckError(c.fields[0].where, c.name, "value 1", "f1 must be > 0 Hz");
    if (!(v[1] > v[0]) || !std::isfinite(v[1])) {
      throw DeckError(c.fields[1].where, c.name, "value 2", "f2 must be > f1 and finite");
    }
    if (c.fields.size() == 3 && !(v[2] >= 10 && v[2] <= 100000 && v[2] == std::floor(v[2]))) {
      throw DeckError(c.fields[2].where, c.name, "value 3",
                      "the number of frequencies must be an integer in 10..100000");
    }
    in_.psd.min_frequency_hz = v[0];
    in_.psd.max_frequency_hz = v[1];
    in_.psd.num_frequencies = static_cast<int>(v[2]);
  }

  void ParsePsdBand(const Card& c) {
    if (c.fields.size() != 2) {
      throw DeckError(c.where, c.name, "", fmt::format("expected 2 values (f_lo f_hi), got {}",
                                                       c.fields.size()));
    }
    double v[2];
    for (int i = 0; i < 2; ++i) {
      const auto x = deck::ParseReal(c.fields[i].text);
      if (!x || !c.fields[i].key.empty()) {
        throw DeckError(c.fields[i].where, c.name, fmt::format("value {}", i + 1),
                        deck::TypeMismatchMessage(deck::FieldType::kReal, c.fields[i].text));
      }
      v[i] = *x;
    }
    if (!(v[0] >= 0.0)) throw DeckError(c.fields[0].where, c.name, "value 1", "f_lo must be >= 0 Hz");
    if (!(v[1] > v[0]) || !std::isfinite(v[1])) {
      throw DeckError(c.fields[1].where, c.name, "value 2", "f_hi must be > f_lo and finite");
    }
    in_.psd.band_lo_hz = v[0];
    in_.psd.band_hi_hz = v[1];
  }

  void ParseOctave(const Card& c) {
    if (c.fields.size() != 1 || !c.fields[0].key.empty()) {
      throw DeckError(c.where, c.name, "", "expected one band width: 1, 3/4, 2/3, 1/2, 1/3 or 1/4");
    }
    static const std::map<std::string, double> kB = {{"1", 1.0},       {"1/1", 1.0},
                                                     {"3/4", 4.0 / 3}, {"2/3", 1.5},
                                                     {"1/2", 2.0},     {"1/3", 3.0},
                                                     {"1/4", 4.0}};
    const auto it = kB.find(c.fields[0].text);
    if (it == kB.end()) {
      throw DeckError(c.fields[0].where, c.name, "value",
                      fmt::format("band width '{}' is not one of 1, 3/4, 2/3, 1/2, 1/3, 1/4 "
                                  "(octaves, as RAILPL)", c.fields[0].text));
    }
    in_.psd.octave_b = it->second;
  }

  // RIDEPOINT name [BODY=] [X= Y= Z=]: a car-body point of the random response.
  void ParseRidePoint(const Card& c) {
    const KeyedCard k(c, deck_.units, in_.gravity_mps2, {"BODY", "X", "Y", "Z"});
    VehicleRidePointInput r;
    r.name = k.Name();
    if (k.positional().size() > 1) {
      throw k.Error(*k.positional()[1], "value 2", "unexpected positional field (use X= Y= Z=)");
    }
    r.where = c.where;
    if (const auto b = k.Text("BODY")) r.body = Upper(*b);
    r.position_m = Eigen::Vector3d(k.RealOr("X", Quantity::kLengthInches, 0.0),
                                   k.RealOr("Y", Quantity::kLengthInches, 0.0),
                                   k.RealOr("Z", Quantity::kLengthInches, 0.0));
    for (const auto& other : in_.psd.ride_points) {
      if (other.name == r.name) throw k.Error(*k.positional()[0], "name", "ride point defined twice");
    }
    in_.psd.ride_points.push_back(r);
  }

  double Single(const Card& c, Quantity q, bool positive) const {
    if (c.fields.size() != 1 || !c.fields[0].key.empty()) {
      throw DeckError(c.where, c.name, "", fmt::format("expected 1 value, got {}", c.fields.size()));
    }
    const auto v = deck::ParseReal(c.fields[0].text);
    if (!v) {
      throw DeckError(c.fields[0].where, c.name, "value",
                      deck::TypeMismatchMessage(deck::FieldType::kReal, c.fields[0].text));
    }
    if (positive && !(*v > 0.0)) {
      throw DeckError(c.fields[0].where, c.name, "value",
                      fmt::format("must be > 0, got {}", c.fields[0].text));
    }
    return units::ToSi(q, deck_.units, *v, in_.gravity_mps2);
  }

  void ParseCritical(const Card& c) {
    if (c.fields.size() < 2 || c.fields.size() > 3) {
      throw DeckError(c.where, c.name, "",
                      fmt::format("expected 2 or 3 values (V1 V2 [dV]), got {}", c.fields.size()));
    }
    double v[3] = {0, 0, 1.0};
    for (size_t i = 0; i < c.fields.size(); ++i) {
      const auto x = deck::ParseReal(c.fields[i].text);
      const std::string label = fmt::format("value {}", i + 1);
      if (!x) {
        throw DeckError(c.fields[i].where, c.name, label,
                        deck::TypeMismatchMessage(deck::FieldType::kReal, c.fields[i].text));
      }
      v[i] = units::ToSi(Quantity::kSpeed, deck_.units, *x, in_.gravity_mps2);
      if (i == 0 && !(v[i] > 0.0)) {
        throw DeckError(c.fields[i].where, c.name, label, "the lowest speed must be > 0");
      }
      if (i == 1 && !(v[1] > v[0])) {
        throw DeckError(c.fields[i].where, c.name, label,
                        "the highest speed must be greater than the lowest");
      }
      if (i == 2 && !(v[2] > 0.0)) {
        throw DeckError(c.fields[i].where, c.name, label, "the step must be > 0");
      }
    }
    in_.critical_min_mps = v[0];
    in_.critical_max_mps = v[1];
    in_.critical_step_mps = v[2];
    in_.has_critical_range = true;
  }

  // Body names defined by a card list (PLACE instances contribute "inst.name").
  std::set<std::string> LocalBodies(const std::vector<Card>& cards, int depth) const {
    std::set<std::string> names;
    if (depth > kMaxAssemblyDepth) return names;
    for (const Card& c : cards) {
      if ((c.name == "BODY" || c.name == "WHEELSET") && !c.fields.empty() &&
          c.fields[0].key.empty()) {
        names.insert(Upper(c.fields[0].text));
      } else if (c.name == "PLACE" && c.fields.size() >= 3) {
        auto it = assemblies_.find(Upper(c.fields[0].text));
        if (it == assemblies_.end()) continue;
        for (const std::string& n : LocalBodies(it->second.cards, depth + 1)) {
          names.insert(Upper(c.fields[2].text) + "." + n);
        }
      }
    }
    return names;
  }
  static std::set<std::string> LocalContacts(const std::vector<Card>& cards) {
    std::set<std::string> names;
    for (const Card& c : cards) {
      if (c.name == "CONTACT" && !c.fields.empty() && c.fields[0].key.empty()) {
        names.insert(Upper(c.fields[0].text));
      }
    }
    return names;
  }

  // Full name of a body reference, resolved in the scope and its parents.
  static std::string ResolveBody(const std::string& text, const Scope& scope) {
    const std::string u = Upper(text);
    if (u == kGround) return kGround;
    for (const Scope* s = &scope; s != nullptr; s = s->parent) {
      if (s->bodies.count(u)) return s->prefix + u;
    }
    return u;  // unknown: reported by CheckReferences at the field
  }
  static std::string ResolveContact(const std::string& text, const Scope& scope) {
    const std::string u = Upper(text);
    for (const Scope* s = &scope; s != nullptr; s = s->parent) {
      if (s->contacts.count(u)) return s->prefix + u;
    }
    return u;
  }

  KeyedCard Keyed(const Card& c, std::vector<std::string> keys) const {
    return KeyedCard(c, deck_.units, in_.gravity_mps2, std::move(keys));
  }

  Eigen::Vector3d Point(const KeyedCard& k, const Scope& s, const char* kx, const char* ky,
                        const char* kz, const Eigen::Vector3d& fallback) const {
    Eigen::Vector3d p;
    p.x() = k.RealOr(kx, Quantity::kLengthInches, fallback.x() - s.offset.x());
    p.y() = k.RealOr(ky, Quantity::kLengthInches, fallback.y() - s.offset.y());
    p.z() = k.RealOr(kz, Quantity::kLengthInches, fallback.z() - s.offset.z());
    return p + s.offset;
  }

  void CheckNameUnique(const std::string& full, const KeyedCard& k,
                       std::map<std::string, deck::SourceLocation>* seen,
                       const std::string& what) const {
    auto [it, inserted] = seen->emplace(full, k.card().where);
    if (!inserted) {
      throw DeckError(k.positional()[0]->where, k.card().name, "name",
                      fmt::format("{} '{}' defined twice (first at {})", what, full,
                                  it->second.ToString()));
    }
  }

  std::vector<Axis> ParseDofs(const KeyedCard& k) const {
    const Field* f = k.Find("DOF");
    std::vector<Axis> all = {Axis::kX, Axis::kY, Axis::kZ, Axis::kRoll, Axis::kPitch, Axis::kYaw};
    if (!f || Upper(f->text) == "ALL") return all;
    if (Upper(f->text) == "NONE") return {};
    std::vector<Axis> axes;
    std::string token;
    std::string text = f->text + "+";
    for (char ch : text) {
      if (ch == '+' || ch == ' ') {
        if (token.empty()) continue;
        const auto a = ParseAxis(token);
        if (!a) {
          throw k.Error(*f, "DOF",
                        fmt::format("unknown axis '{}' (expected ALL, NONE or axes x y z roll "
                                    "pitch yaw joined by '+')",
                                    token));
        }
        if (std::find(axes.begin(), axes.end(), *a) != axes.end()) {
          throw k.Error(*f, "DOF", fmt::format("axis '{}' given twice", token));
        }
        axes.push_back(*a);
        token.clear();
      } else {
        token += ch;
      }
    }
    std::sort(axes.begin(), axes.end());
    return axes;
  }

  void ParseBody(const Card& c, const Scope& s, bool wheelset) {
    std::vector<std::string> keys = {"MASS", "IXX", "IYY", "IZZ", "IXY", "IXZ", "IYZ", "X",
                                     "Y",    "Z",   "DOF", "LENGTH", "WIDTH"};
    if (wheelset) {
      keys.push_back("CONTACT");
      keys.push_back("SPIN");
    } else {
      keys.push_back("ROLE");
    }
    KeyedCard k = Keyed(c, keys);
    k.NoPositionalAfterName();
    VehicleBodyInput b;
    b.name = s.prefix + Upper(k.Name());
    CheckNameUnique(b.name, k, &body_names_, "body");
    b.where = c.where;
    b.instance = s.prefix.empty() ? "" : s.prefix.substr(0, s.prefix.size() - 1);
    b.mass_kg = k.Required("MASS", Quantity::kWeight, "mass");
    k.CheckPositive("MASS", b.mass_kg);
    const char* inertia[3] = {"IXX", "IYY", "IZZ"};
    const char* products[3] = {"IXY", "IXZ", "IYZ"};
    for (int i = 0; i < 3; ++i) {
      b.inertia_kg_m2[i] = k.Required(inertia[i], Quantity::kMomentOfInertia, "moment of inertia");
      k.CheckPositive(inertia[i], b.inertia_kg_m2[i]);
      b.products_kg_m2[i] = k.RealOr(products[i], Quantity::kMomentOfInertia, 0.0);
    }
    b.dofs = ParseDofs(k);
    if (wheelset) {
      b.role = VehicleBodyRole::kWheelset;
      const Field* cf = k.Find("CONTACT");
      if (!cf) throw k.CardError("missing field CONTACT= (the wheelset's CONTACT card name)");
      b.contact = ResolveContact(cf->text, s);
      b.contact_where = cf->where;
      b.spin_inertia_kg_m2 = k.RealOr("SPIN", Quantity::kMomentOfInertia, -1.0);
      if (k.Find("SPIN")) k.CheckNonNegative("SPIN", b.spin_inertia_kg_m2);
      // Z defaults to the rolling radius: resolved by the builder (NaN marks "not given").
      b.position_m = Point(k, s, "X", "Y", "Z", s.offset);
      if (!k.Find("Z")) b.position_m.z() = std::nan("");
      b.length_m = k.RealOr("LENGTH", Quantity::kLengthInches, 0.3);
      b.width_m = k.RealOr("WIDTH", Quantity::kLengthInches, 2.0);
    } else {
      const std::string role = Upper(k.Text("ROLE").value_or("OTHER"));
      if (role == "CARBODY") {
        b.role = VehicleBodyRole::kCarBody;
      } else if (role == "BOGIE") {
        b.role = VehicleBodyRole::kBogie;
      } else if (role == "OTHER") {
        b.role = VehicleBodyRole::kOther;
      } else {
        throw k.Error(*k.Find("ROLE"), "ROLE",
                      fmt::format("unknown role '{}' (expected CARBODY, BOGIE or OTHER)",
                                  k.Find("ROLE")->text));
      }
      b.position_m = Point(k, s, "X", "Y", "Z", s.offset);
      const bool car = b.role == VehicleBodyRole::kCarBody;
      b.length_m = k.RealOr("LENGTH", Quantity::kLengthInches, car ? 24.0 : 3.0);
      b.width_m = k.RealOr("WIDTH", Quantity::kLengthInches, car ? 2.8 : 2.0);
    }
    k.CheckPositive("LENGTH", b.length_m);
    k.CheckPositive("WIDTH", b.width_m);
    in_.bodies.push_back(std::move(b));
  }

  fs::path CardDirectory(const Card& c) const {
    if (c.where.file == deck_.file) return base_dir_;
    const fs::path parent = fs::path(c.where.file).parent_path();
    return parent.empty() ? fs::path(".") : parent;
  }

  contact::Profile ReadProfileField(const KeyedCard& k, const std::string& key,
                                    contact::ProfileKind kind) const {
    const Field* f = k.Find(key);
    const fs::path path = (CardDirectory(k.card()) / fs::path(f->text)).lexically_normal();
    auto error = [&](const std::string& message) {
      return k.Error(*f, key,
                     std::string("cannot read the ") + contact::ToString(kind) + " profile: " +
                         message);
    };
    try {
      return contact::ReadProfile(path, kind);
    } catch (const contact::ProfileError& e) {
      throw error(e.file() + (e.line() > 0 ? ":" + std::to_string(e.line()) : "") + ": " +
                  e.message());
    } catch (const std::invalid_argument& e) {
      throw error(path.string() + ": " + e.what());
    }
  }

  void ParseContact(const Card& c, const Scope& s) {
    KeyedCard k = Keyed(c, {"TYPE", "LAMBDA", "R0", "L", "F11", "F22", "F23", "F33", "KG",
                            "RRAIL", "WPROF", "RPROF", "WPROFL", "RPROFL", "GAUGE", "CANT",
                            "B2B", "METHOD", "YHAT", "CREEP", "KA", "KN", "LOAD", "CDAMP"});
    k.NoPositionalAfterName();
    VehicleContactInput ci;
    ci.name = s.prefix + Upper(k.Name());
    CheckNameUnique(ci.name, k, &contact_names_, "contact");
    ci.where = c.where;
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
      ci.rolling_radius_m = k.Required("R0", Quantity::kLengthInches, "rolling radius");
      k.CheckPositive("R0", ci.rolling_radius_m);
      ci.contact_half_distance_m =
          k.Required("L", Quantity::kLengthInches, "half distance of the contact points");
      k.CheckPositive("L", ci.contact_half_distance_m);
      ci.f11_n = k.Real("F11", Quantity::kForce);
      ci.f22_n = k.Real("F22", Quantity::kForce);
      ci.f23_nm = k.Real("F23", Quantity::kForce);   // N·m: force × length; US lb·in
      if (ci.f23_nm && deck_.units == units::UnitSystem::kUs) *ci.f23_nm *= units::kMetersPerInch;
      ci.f33_nm2 = k.Real("F33", Quantity::kForce);
      if (ci.f33_nm2 && deck_.units == units::UnitSystem::kUs) {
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
      tsc::LateralProfileContact pc;
      contact::WheelsetTrackSetup& setup = pc.setup;
      setup.wheel_right = ReadProfileField(k, "WPROF", contact::ProfileKind::kWheel);
      setup.rail_right = ReadProfileField(k, "RPROF", contact::ProfileKind::kRail);
      setup.wheel_left = k.Find("WPROFL")
                             ? ReadProfileField(k, "WPROFL", contact::ProfileKind::kWheel)
                             : setup.wheel_right;
      setup.rail_left = k.Find("RPROFL")
                            ? ReadProfileField(k, "RPROFL", contact::ProfileKind::kRail)
                            : setup.rail_right;
      const double r0 = k.RealOr("R0", Quantity::kLengthInches, 0.46);
      k.CheckPositive("R0", r0);
      setup.nominal_radius_left_m = setup.nominal_radius_right_m = r0;
      const double cant = k.RealOr("CANT", Quantity::kDimensionless, 40.0);
      k.CheckNonNegative("CANT", cant);
      setup.rail_inclination_rad = cant > 0.0 ? std::atan(1.0 / cant) : 0.0;
      setup.track_gauge_m = k.RealOr("GAUGE", Quantity::kLengthInches, 1.435);
      setup.back_to_back_m = k.RealOr("B2B", Quantity::kLengthInches, 1.360);
      std::string why;
      if (!setup.IsValid(&why)) throw k.CardError("profile contact: " + why);
      const std::string method = Upper(k.Text("METHOD").value_or("KINEMATIC"));
      if (method == "TANGENT") {
        pc.method = linearize::ContactLinearisation::kTangent;
        if (const Field* f = k.Find("YHAT")) {
          throw k.Error(*f, "YHAT", "not used with METHOD=TANGENT (the tangent at y = 0)");
        }
      } else if (method == "KINEMATIC") {
        pc.method = linearize::ContactLinearisation::kKinematicConicity;
      } else if (method == "REGRESSION") {
        pc.method = linearize::ContactLinearisation::kRegressionConicity;
      } else {
        throw k.Error(*k.Find("METHOD"), "METHOD",
                      fmt::format("unknown method '{}' (expected TANGENT, KINEMATIC or "
                                  "REGRESSION)",
                                  k.Find("METHOD")->text));
      }
      pc.amplitude_m = k.RealOr("YHAT", Quantity::kLengthInches, 3e-3);
      k.CheckPositive("YHAT", pc.amplitude_m);
      ci.profile = std::move(pc);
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
    if (ci.wheel_load_n) k.CheckPositive("LOAD", *ci.wheel_load_n);
    in_.contacts.push_back(std::move(ci));
  }

  // A= and B= of an element card.
  void Ends(const KeyedCard& k, const Scope& s, VehicleElementInput* e) const {
    for (const char* key : {"A", "B"}) {
      const Field* f = k.Find(key);
      if (!f) throw k.CardError(fmt::format("missing field {}= (a body name or GROUND)", key));
      const std::string full = ResolveBody(f->text, s);
      if (key[0] == 'A') {
        e->body_a = full;
        e->body_a_where = f->where;
      } else {
        e->body_b = full;
        e->body_b_where = f->where;
      }
    }
    if (e->body_a == e->body_b) {
      throw k.Error(*k.Find("B"), "B", "the element connects a body to itself");
    }
  }

  Axis TranslationAxis(const KeyedCard& k) const {
    const Field* f = k.Find("AXIS");
    if (!f) throw k.CardError("missing field AXIS= (x, y or z)");
    const auto a = ParseAxis(f->text);
    if (!a || static_cast<int>(*a) > 2) {
      throw k.Error(*f, "AXIS", fmt::format("expected x, y or z, got '{}'", f->text));
    }
    return *a;
  }

  // Adds `e`, and its mirror image in y when MIRROR=Y.
  void AddElement(const KeyedCard& k, VehicleElementInput e) {
    const Field* m = k.Find("MIRROR");
    if (m && Upper(m->text) != "Y" && Upper(m->text) != "NO") {
      throw k.Error(*m, "MIRROR", fmt::format("expected Y (or NO), got '{}'", m->text));
    }
    if (!m || Upper(m->text) == "NO") {
      CheckElementName(k, e.name);
      in_.elements.push_back(std::move(e));
      return;
    }
    if (!(std::abs(e.point_m.y()) > 0.0)) {
      throw k.Error(*m, "MIRROR", "MIRROR=Y needs a point off the centre line (Y ≠ 0)");
    }
    VehicleElementInput mirror = e;
    mirror.point_m.y() = -e.point_m.y();
    mirror.point_b_m.y() = -e.point_b_m.y();
    mirror.direction.y() = -e.direction.y();
    // Reflection y → −y: entries coupling an odd number of {y, roll, yaw} change sign.
    const int odd[6] = {0, 1, 0, 1, 0, 1};
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j) {
        if ((odd[i] + odd[j]) % 2 == 1) {
          mirror.stiffness(i, j) = -mirror.stiffness(i, j);
          mirror.damping(i, j) = -mirror.damping(i, j);
        }
      }
    }
    const bool left = e.point_m.y() > 0.0;
    mirror.name = e.name + (left ? ".right" : ".left");
    e.name += left ? ".left" : ".right";
    CheckElementName(k, e.name);
    CheckElementName(k, mirror.name);
    in_.elements.push_back(std::move(e));
    in_.elements.push_back(std::move(mirror));
  }

  void CheckElementName(const KeyedCard& k, const std::string& name) {
    auto [it, inserted] = element_names_.emplace(name, k.card().where);
    if (!inserted) {
      throw DeckError(k.positional()[0]->where, k.card().name, "name",
                      fmt::format("element '{}' defined twice (first at {})", name,
                                  it->second.ToString()));
    }
  }

  void ParseSpring(const Card& c, const Scope& s) {
    const char* diag_k[6] = {"KX", "KY", "KZ", "KROLL", "KPITCH", "KYAW"};
    const char* diag_c[6] = {"CX", "CY", "CZ", "CROLL", "CPITCH", "CYAW"};
    std::vector<std::string> keys = {"A", "B", "X", "Y", "Z", "MIRROR"};
    for (int i = 0; i < 6; ++i) {
      keys.push_back(diag_k[i]);
      keys.push_back(diag_c[i]);
    }
    for (int i = 1; i <= 6; ++i) {
      for (int j = i + 1; j <= 6; ++j) {
        keys.push_back(fmt::format("K{}{}", i, j));
        keys.push_back(fmt::format("C{}{}", i, j));
      }
    }
    KeyedCard k = Keyed(c, keys);
    k.NoPositionalAfterName();
    VehicleElementInput e;
    e.kind = VehicleElementInput::Kind::kSpring;
    e.card = c.name;
    e.name = s.prefix + Upper(k.Name());
    e.where = c.where;
    Ends(k, s, &e);
    e.point_m = Point(k, s, "X", "Y", "Z", s.offset);
    for (int i = 0; i < 6; ++i) {
      const Quantity qk = i < 3 ? Quantity::kStiffness : Quantity::kRotationalStiffness;
      const Quantity qc = i < 3 ? Quantity::kDamping : Quantity::kRotationalDamping;
      e.stiffness(i, i) = k.RealOr(diag_k[i], qk, 0.0);
      e.damping(i, i) = k.RealOr(diag_c[i], qc, 0.0);
      k.CheckNonNegative(diag_k[i], e.stiffness(i, i));
      k.CheckNonNegative(diag_c[i], e.damping(i, i));
    }
    for (int i = 0; i < 6; ++i) {
      for (int j = i + 1; j < 6; ++j) {
        const bool mixed = (i < 3) != (j < 3);
        const Quantity qk = mixed ? Quantity::kForce
                                  : (i < 3 ? Quantity::kStiffness : Quantity::kRotationalStiffness);
        const Quantity qc = i < 3 && j < 3 ? Quantity::kDamping : Quantity::kRotationalDamping;
        const std::string kk = fmt::format("K{}{}", i + 1, j + 1);
        const std::string ck = fmt::format("C{}{}", i + 1, j + 1);
        if (const Field* f = k.Find(ck); f && mixed && deck_.units == units::UnitSystem::kUs) {
          throw k.Error(*f, ck, "translation–rotation damping coupling needs UNITS SI");
        }
        const double kv = k.RealOr(kk, qk, 0.0), cv = k.RealOr(ck, qc, 0.0);
        e.stiffness(i, j) = e.stiffness(j, i) = kv;
        e.damping(i, j) = e.damping(j, i) = cv;
      }
    }
    if (e.stiffness.isZero(0.0) && e.damping.isZero(0.0)) {
      throw k.CardError("the spring has no stiffness and no damping (give KX…, CX…)");
    }
    AddElement(k, std::move(e));
  }

  void ParseAntiRoll(const Card& c, const Scope& s) {
    KeyedCard k = Keyed(c, {"A", "B", "K", "C"});
    k.NoPositionalAfterName();
    VehicleElementInput e;
    e.kind = VehicleElementInput::Kind::kAntiRoll;
    e.card = c.name;
    e.name = s.prefix + Upper(k.Name());
    e.where = c.where;
    Ends(k, s, &e);
    e.stiffness(3, 3) = k.Required("K", Quantity::kRotationalStiffness, "roll stiffness");
    e.damping(3, 3) = k.RealOr("C", Quantity::kRotationalDamping, 0.0);
    k.CheckNonNegative("K", e.stiffness(3, 3));
    k.CheckNonNegative("C", e.damping(3, 3));
    AddElement(k, std::move(e));
  }

  void ParseSeries(const Card& c, const Scope& s) {
    KeyedCard k = Keyed(c, {"A", "B", "X", "Y", "Z", "AXIS", "C", "K", "MIRROR"});
    k.NoPositionalAfterName();
    VehicleElementInput e;
    e.kind = VehicleElementInput::Kind::kSeries;
    e.card = c.name;
    e.name = s.prefix + Upper(k.Name());
    e.where = c.where;
    Ends(k, s, &e);
    e.point_m = Point(k, s, "X", "Y", "Z", s.offset);
    e.axis = TranslationAxis(k);
    e.c = k.Required("C", Quantity::kDamping, "damping");
    e.k = k.Required("K", Quantity::kStiffness, "series stiffness");
    k.CheckPositive("C", e.c);
    k.CheckPositive("K", e.k);
    AddElement(k, std::move(e));
  }

  void ParseRod(const Card& c, const Scope& s) {
    KeyedCard k = Keyed(c, {"A", "B", "X", "Y", "Z", "XB", "YB", "ZB", "K", "C", "MIRROR"});
    k.NoPositionalAfterName();
    VehicleElementInput e;
    e.kind = VehicleElementInput::Kind::kRod;
    e.card = c.name;
    e.name = s.prefix + Upper(k.Name());
    e.where = c.where;
    Ends(k, s, &e);
    e.point_m = Point(k, s, "X", "Y", "Z", s.offset);
    e.point_b_m = Point(k, s, "XB", "YB", "ZB", e.point_m + Eigen::Vector3d(1.0, 0.0, 0.0));
    if ((e.point_b_m - e.point_m).norm() < 1e-9) {
      throw k.CardError("the rod's two points coincide (give XB= YB= ZB= apart from X= Y= Z=)");
    }
    e.k = k.Required("K", Quantity::kStiffness, "axial stiffness");
    e.c = k.RealOr("C", Quantity::kDamping, 0.0);
    k.CheckNonNegative("K", e.k);
    k.CheckNonNegative("C", e.c);
    AddElement(k, std::move(e));
  }

  void ParseBumpstop(const Card& c, const Scope& s) {
    KeyedCard k = Keyed(c, {"A", "B", "X", "Y", "Z", "AXIS", "MIRROR"});
    VehicleElementInput e;
    e.kind = VehicleElementInput::Kind::kBumpstop;
    e.card = c.name;
    e.name = s.prefix + Upper(k.Name());
    e.where = c.where;
    Ends(k, s, &e);
    e.point_m = Point(k, s, "X", "Y", "Z", s.offset);
    e.axis = TranslationAxis(k);
    const auto& pos = k.positional();
    const size_t n = pos.size() - 1;
    if (n < 4 || n % 2 != 0) {
      throw k.CardError(fmt::format(
          "expected the force table as pairs d1 F1 d2 F2 … (at least 2 pairs), got {} values", n));
    }
    for (size_t i = 1; i < pos.size(); ++i) {
      const std::string label = fmt::format("value {}", i + 1);
      const auto v = deck::ParseReal(pos[i]->text);
      if (!v) throw k.Error(*pos[i], label, deck::TypeMismatchMessage(deck::FieldType::kReal, pos[i]->text));
      const bool deflection = (i % 2) == 1;
      const double si = units::ToSi(deflection ? Quantity::kLengthInches : Quantity::kForce,
                                    deck_.units, *v, in_.gravity_mps2);
      if (!(si >= 0.0)) throw k.Error(*pos[i], label, fmt::format("must be >= 0, got {}", pos[i]->text));
      if (deflection) {
        if (!e.table_deflection_m.empty() && !(si > e.table_deflection_m.back())) {
          throw k.Error(*pos[i], label, "deflections must increase");
        }
        e.table_deflection_m.push_back(si);
      } else {
        if (e.table_force_n.empty() && si != 0.0) {
          throw k.Error(*pos[i], label,
                        "the first force must be 0 (the first deflection is the clearance)");
        }
        if (!e.table_force_n.empty() && si < e.table_force_n.back()) {
          throw k.Error(*pos[i], label, "forces must not decrease");
        }
        e.table_force_n.push_back(si);
      }
    }
    AddElement(k, std::move(e));
  }

  // The geometry of DAMPER and FRICTION: AXIS=x|y|z with both ends at X= Y= Z=, or the line
  // from the A point X= Y= Z= to the B point XB= YB= ZB= (each defaulting to the A point's).
  void AxisOrLine(const KeyedCard& k, const Scope& s, VehicleElementInput* e) const {
    e->point_m = Point(k, s, "X", "Y", "Z", s.offset);
    const Field* axis = k.Find("AXIS");
    const Field* line = nullptr;
    for (const char* key : {"XB", "YB", "ZB"}) {
      if (!line) line = k.Find(key);
    }
    if (axis && line) {
      throw k.Error(*line, line->key, "give AXIS= or the B point XB= YB= ZB=, not both");
    }
    if (!axis && !line) {
      throw k.CardError("missing field AXIS= (x, y or z) or XB= YB= ZB= (the B point of a line)");
    }
    if (axis) {
      e->axis = TranslationAxis(k);
      e->point_b_m = e->point_m;
      e->direction = Eigen::Vector3d::Unit(static_cast<int>(e->axis));
      return;
    }
    e->point_b_m = Point(k, s, "XB", "YB", "ZB", e->point_m);
    if ((e->point_b_m - e->point_m).norm() < 1e-9) {
      throw k.Error(*line, line->key, "the B point coincides with the A point X= Y= Z=");
    }
    e->direction = (e->point_b_m - e->point_m).normalized();
  }

  void ParseDamper(const Card& c, const Scope& s) {
    KeyedCard k = Keyed(c, {"A", "B", "X", "Y", "Z", "XB", "YB", "ZB", "AXIS", "MIRROR"});
    VehicleElementInput e;
    e.kind = VehicleElementInput::Kind::kDamper;
    e.card = c.name;
    e.name = s.prefix + Upper(k.Name());
    e.where = c.where;
    Ends(k, s, &e);
    AxisOrLine(k, s, &e);
    const auto& pos = k.positional();
    const size_t n = pos.size() - 1;
    if (n < 4 || n % 2 != 0) {
      throw k.CardError(fmt::format(
          "expected the force-velocity table as pairs v1 F1 v2 F2 … (at least 2 pairs), got {} "
          "values",
          n));
    }
    for (size_t i = 1; i < pos.size(); ++i) {
      const std::string label = fmt::format("value {}", i + 1);
      const auto v = deck::ParseReal(pos[i]->text);
      if (!v) {
        throw k.Error(*pos[i], label,
                      deck::TypeMismatchMessage(deck::FieldType::kReal, pos[i]->text));
      }
      const bool velocity = (i % 2) == 1;
      // US decks: velocities in in/s (the length unit per second), forces in lb.
      const double si = units::ToSi(velocity ? Quantity::kLengthInches : Quantity::kForce,
                                    deck_.units, *v, in_.gravity_mps2);
      if (velocity) {
        if (!e.table_velocity_mps.empty() && !(si > e.table_velocity_mps.back())) {
          throw k.Error(*pos[i], label, "velocities must be strictly increasing");
        }
        e.table_velocity_mps.push_back(si);
      } else {
        if (!e.table_force_n.empty() && si < e.table_force_n.back()) {
          throw k.Error(*pos[i], label, "forces must not decrease (a passive damper)");
        }
        e.table_force_n.push_back(si);
      }
    }
    double scale = 0.0;
    for (double f : e.table_force_n) scale = std::max(scale, std::abs(f));
    const double f0 = model::InterpolateForceTable(e.table_velocity_mps, e.table_force_n, 0.0);
    if (!(std::abs(f0) <= 1e-9 * scale)) {
      throw k.CardError(fmt::format(
          "the table must pass through F(0) = 0 (a point 0 0, or a segment through 0); it gives "
          "F(0) = {:.6g} {}",
          units::FromSi(Quantity::kForce, deck_.units, f0, in_.gravity_mps2),
          units::DeckUnitName(Quantity::kForce, deck_.units)));
    }
    AddElement(k, std::move(e));
  }

  void ParseFriction(const Card& c, const Scope& s) {
    KeyedCard k = Keyed(c, {"A", "B", "X", "Y", "Z", "XB", "YB", "ZB", "AXIS", "F0", "V0", "K",
                            "MIRROR"});
    k.NoPositionalAfterName();
    VehicleElementInput e;
    e.kind = VehicleElementInput::Kind::kFriction;
    e.card = c.name;
    e.name = s.prefix + Upper(k.Name());
    e.where = c.where;
    Ends(k, s, &e);
    AxisOrLine(k, s, &e);
    e.friction_force_n = k.Required("F0", Quantity::kForce, "sliding friction force");
    k.CheckNonNegative("F0", e.friction_force_n);
    // V0: a velocity, US in/s (the length unit per second); default 1 mm/s.
    e.regularisation_velocity_mps = k.RealOr("V0", Quantity::kLengthInches, 1e-3);
    k.CheckPositive("V0", e.regularisation_velocity_mps);
    e.k = k.RealOr("K", Quantity::kStiffness, 0.0);
    k.CheckNonNegative("K", e.k);
    AddElement(k, std::move(e));
  }

  void ParseBlock(const Card& c, const Scope& s) {
    if (c.fields.size() < 2) {
      throw DeckError(c.where, c.name, "", "expected a body name and at least one axis (or ALL)");
    }
    VehicleBlockInput b;
    b.where = c.where;
    for (size_t i = 0; i < c.fields.size(); ++i) {
      const Field& f = c.fields[i];
      const std::string label = fmt::format("value {}", i + 1);
      if (!f.key.empty()) throw DeckError(f.where, c.name, f.key, "BLOCK takes no NAME= fields");
      if (i == 0) {
        b.body = ResolveBody(f.text, s);
        block_where_.push_back(f.where);
        continue;
      }
      if (Upper(f.text) == "ALL") {
        b.axes = {Axis::kX, Axis::kY, Axis::kZ, Axis::kRoll, Axis::kPitch, Axis::kYaw};
        continue;
      }
      const auto a = ParseAxis(f.text);
      if (!a) {
        throw DeckError(f.where, c.name, label,
                        fmt::format("unknown axis '{}' (expected x y z roll pitch yaw or ALL)",
                                    f.text));
      }
      b.axes.push_back(*a);
    }
    in_.blocks.push_back(std::move(b));
  }

  void Place(const Card& c, const Scope& s, int depth) {
    KeyedCard k = Keyed(c, {"X", "Y", "Z"});
    const auto& pos = k.positional();
    if (pos.size() != 3 || Upper(pos[1]->text) != "AS") {
      throw k.CardError("expected PLACE assembly AS instance [X= Y= Z=]");
    }
    auto it = assemblies_.find(Upper(pos[0]->text));
    if (it == assemblies_.end()) {
      throw k.Error(*pos[0], "assembly",
                    fmt::format("no ASSEMBLY named '{}' (define it before use or anywhere in "
                                "the deck)",
                                pos[0]->text));
    }
    if (depth >= kMaxAssemblyDepth) {
      throw k.CardError("assemblies nested too deeply (a PLACE cycle?)");
    }
    const std::string instance = s.prefix + Upper(pos[2]->text);
    if (!instances_.insert(instance).second) {
      throw k.Error(*pos[2], "instance", fmt::format("instance '{}' placed twice", instance));
    }
    Scope inner;
    inner.prefix = instance + ".";
    inner.offset = s.offset + Eigen::Vector3d(k.RealOr("X", Quantity::kLengthInches, 0.0),
                                              k.RealOr("Y", Quantity::kLengthInches, 0.0),
                                              k.RealOr("Z", Quantity::kLengthInches, 0.0));
    inner.bodies = LocalBodies(it->second.cards, depth + 1);
    inner.contacts = LocalContacts(it->second.cards);
    inner.parent = &s;
    Expand(it->second.cards, inner, depth + 1);
  }

  void Expand(const std::vector<Card>& cards, const Scope& s, int depth) {
    for (const Card& c : cards) {
      if (IsTopLevelOnly(c.name)) continue;
      if (c.name == "BODY") {
        ParseBody(c, s, false);
      } else if (c.name == "WHEELSET") {
        ParseBody(c, s, true);
      } else if (c.name == "CONTACT") {
        ParseContact(c, s);
      } else if (c.name == "SPRING") {
        ParseSpring(c, s);
      } else if (c.name == "ANTIROLL") {
        ParseAntiRoll(c, s);
      } else if (c.name == "SERIES") {
        ParseSeries(c, s);
      } else if (c.name == "ROD") {
        ParseRod(c, s);
      } else if (c.name == "BUMPSTOP") {
        ParseBumpstop(c, s);
      } else if (c.name == "DAMPER") {
        ParseDamper(c, s);
      } else if (c.name == "FRICTION") {
        ParseFriction(c, s);
      } else if (c.name == "BLOCK") {
        ParseBlock(c, s);
      } else if (c.name == "PLACE") {
        Place(c, s, depth);
      } else {
        throw DeckError(c.where, c.name, "",
                        "unknown card (expected BODY, WHEELSET, CONTACT, SPRING, ANTIROLL, "
                        "SERIES, ROD, BUMPSTOP, DAMPER, FRICTION, BLOCK, ASSEMBLY, PLACE, "
                        "GRAVITY, SPEED, CRITICAL, THRESHOLD, TOLERANCE, FMAX, PSD, PSDFREQ, "
                        "PSDBAND, OCTAVE, RIDEPOINT, DURATION, OUTPUTSTEP, INITIAL, SHIFT, "
                        "SEED, RAMP)");
      }
    }
  }

  void CheckReferences() const {
    auto known = [&](const std::string& n) { return n == kGround || body_names_.count(n) > 0; };
    for (const VehicleElementInput& e : in_.elements) {
      if (!known(e.body_a)) {
        throw DeckError(e.body_a_where, e.card, "A", fmt::format("no body named '{}'", e.body_a));
      }
      if (!known(e.body_b)) {
        throw DeckError(e.body_b_where, e.card, "B", fmt::format("no body named '{}'", e.body_b));
      }
    }
    for (size_t i = 0; i < in_.blocks.size(); ++i) {
      const VehicleBlockInput& b = in_.blocks[i];
      if (!body_names_.count(b.body)) {
        throw DeckError(block_where_[i], "BLOCK", "value 1",
                        fmt::format("no body named '{}'", b.body));
      }
    }
    for (const VehicleBodyInput& b : in_.bodies) {
      if (b.role != VehicleBodyRole::kWheelset) continue;
      if (!contact_names_.count(b.contact)) {
        throw DeckError(b.contact_where, "WHEELSET", "CONTACT",
                        fmt::format("no CONTACT named '{}'", b.contact));
      }
    }
    for (const VehicleRidePointInput& r : in_.psd.ride_points) {
      if (!r.body.empty() && !body_names_.count(r.body)) {
        throw DeckError(r.where, "RIDEPOINT", "BODY", fmt::format("no body named '{}'", r.body));
      }
    }
    if (in_.bodies.empty()) {
      throw DeckError(deck_.end, "BODY", "", "missing required card (the deck defines no body)");
    }
  }

  const deck::Deck& deck_;
  fs::path base_dir_;
  VehicleInputs in_;
  std::map<std::string, Assembly> assemblies_;
  std::map<std::string, deck::SourceLocation> body_names_, contact_names_, element_names_;
  std::set<std::string> instances_;
  std::vector<deck::SourceLocation> block_where_;
};

}  // namespace

VehicleInputs ReadVehicleDeck(const fs::path& path,
                              const std::map<std::string, std::string>& param_overrides) {
  deck::ReaderOptions options;
  options.param_overrides = param_overrides;
  const deck::Deck d = deck::ReadDeck(path, options);
  const fs::path dir = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  return VehicleDeckParser(d, dir).Parse();
}

VehicleInputs ParseVehicleDeck(std::string_view text, const std::string& file_name,
                               const fs::path& base_dir,
                               const std::map<std::string, std::string>& param_overrides) {
  deck::ReaderOptions options;
  options.param_overrides = param_overrides;
  const deck::Deck d = deck::ParseDeck(text, file_name, base_dir, options);
  return VehicleDeckParser(d, base_dir).Parse();
}

}  // namespace railfreq::general_vehicle
