#include "railfreq/general_vehicle/vehicle_deck.h"

#include <algorithm>
#include <cmath>
#include <set>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "general_vehicle/internal/analysis_cards.h"
#include "general_vehicle/internal/contact_card.h"
#include "general_vehicle/internal/element_kind.h"
#include "general_vehicle/internal/keyed_card.h"
#include "general_vehicle/internal/vehicle_axes.h"
#include "railfreq/core/text.h"
#include "railfreq/deck/deck_error.h"
#include "railfreq/deck/reader.h"
#include "railfreq/deck/schema.h"

namespace railfreq::general_vehicle {
namespace {

namespace fs = std::filesystem;
using core::Upper;
using deck::Card;
using deck::DeckError;
using deck::Field;
using internal::ElementCard;
using internal::ElementKind;
using internal::KeyedCard;
using internal::ParseAxis;
using model::Axis;
using units::Quantity;

constexpr const char* kGround = kGroundBody;
constexpr int kMaxAssemblyDepth = 16;
// Assembly instances one deck may expand to: a bogie-and-car train of 100 vehicles has ~400.
// Without it, two PLACEs per level over 16 levels made 65 536 instances, and an assembly
// placed within itself was expanded exponentially before the depth check (fuzzing: 100 s).
constexpr size_t kMaxPlacements = 10000;

// The vehicle cards, before the element kinds and the top-level cards.
const std::vector<std::string> kVehicleCards = {"BODY", "WHEELSET", "CONTACT"};
const std::vector<std::string> kAssemblyCards = {"BLOCK", "ASSEMBLY", "PLACE"};

// Every card of the deck, for the unknown-card message: its list and, through
// deck::Schema::Suggest, its "did you mean".
const deck::Schema& GeneralDeckCards() {
  static const deck::Schema schema = [] {
    deck::Schema s;
    for (const std::string& name : kVehicleCards) s.Add(name, "", deck::FieldType::kText);
    for (const ElementKind* kind : internal::ElementKinds()) {
      s.Add(kind->card.name, kind->card.description, deck::FieldType::kText);
    }
    for (const std::string& name : kAssemblyCards) s.Add(name, "", deck::FieldType::kText);
    for (const std::string& name : internal::TopLevelCardNames()) {
      s.Add(name, "", deck::FieldType::kText);
    }
    return s;
  }();
  return schema;
}

DeckError UnknownCard(const Card& c) {
  const deck::Schema& cards = GeneralDeckCards();
  const std::string suggestion = cards.Suggest(c.name);
  if (!suggestion.empty()) {
    return DeckError(c.where, c.name, "", "unknown card (did you mean " + suggestion + "?)");
  }
  std::string list;
  for (const deck::CardSpec& spec : cards.specs()) list += (list.empty() ? "" : ", ") + spec.name;
  return DeckError(c.where, c.name, "", "unknown card (expected " + list + ")");
}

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
    in_.deck_end = deck_.end;
    in_.units = deck_.units;
    const std::vector<Card> top = SplitAssemblies();
    internal::ReadTopLevelCards(top, &in_);
    Scope root;
    std::vector<std::string> path;
    size_t placements = 0;
    root.bodies = LocalBodies(top, &path, &placements);   // checks the whole PLACE tree first
    root.contacts = LocalContacts(top);
    Expand(top, root, 0);
    CheckReferences();
    return in_;
  }

 private:
  // Pass 1: the ASSEMBLY … END templates apart; returns the top-level cards.
  std::vector<Card> SplitAssemblies() {
    std::vector<Card> top;
    for (size_t i = 0; i < deck_.cards.size(); ++i) {
      const Card& c = deck_.cards[i];
      if (c.name == "ASSEMBLY") {
        i = ReadAssembly(i);
      } else if (c.name == "END") {
        throw DeckError(c.where, c.name, "", "END without ASSEMBLY");
      } else {
        top.push_back(c);
      }
    }
    return top;
  }

  // The ASSEMBLY card at `start` and the cards up to its END; returns END's index.
  size_t ReadAssembly(size_t start) {
    const Card& c = deck_.cards[start];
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
    for (size_t i = start + 1; i < deck_.cards.size(); ++i) {
      const Card& inner = deck_.cards[i];
      if (inner.name == "END") {
        assemblies_[a.name] = std::move(a);
        return i;
      }
      if (inner.name == "ASSEMBLY") {
        throw DeckError(inner.where, inner.name, "",
                        "an ASSEMBLY cannot be defined inside another (close it with END "
                        "first; PLACE may be used inside)");
      }
      if (internal::IsTopLevelOnly(inner.name)) {
        throw DeckError(inner.where, inner.name, "", "analysis card not allowed inside an "
                                                     "ASSEMBLY (give it at top level)");
      }
      a.cards.push_back(inner);
    }
    throw DeckError(c.where, c.name, "", "ASSEMBLY without END");
  }

  // Body names defined by a card list (PLACE instances contribute "inst.name").
  // The bodies of `cards` and of the assemblies they place, as names relative to them;
  // `path` holds the assemblies being expanded (outermost first), `placements` counts the
  // PLACEs followed. A PLACE cycle, a tree deeper than kMaxAssemblyDepth or larger than
  // kMaxPlacements is an error at its PLACE card.
  std::set<std::string> LocalBodies(const std::vector<Card>& cards, std::vector<std::string>* path,
                                    size_t* placements) const {
    std::set<std::string> names;
    for (const Card& c : cards) {
      if ((c.name == "BODY" || c.name == "WHEELSET") && !c.fields.empty() &&
          c.fields[0].key.empty()) {
        names.insert(Upper(c.fields[0].text));
      } else if (c.name == "PLACE" && c.fields.size() >= 3) {
        const std::string assembly = Upper(c.fields[0].text);
        auto it = assemblies_.find(assembly);
        if (it == assemblies_.end()) continue;
        CheckPlacement(c, assembly, *path, ++*placements);
        path->push_back(assembly);
        for (const std::string& n : LocalBodies(it->second.cards, path, placements)) {
          names.insert(Upper(c.fields[2].text) + "." + n);
        }
        path->pop_back();
      }
    }
    return names;
  }
  void CheckPlacement(const Card& c, const std::string& assembly, const std::vector<std::string>& path,
                      size_t placements) const {
    if (std::find(path.begin(), path.end(), assembly) != path.end()) {
      throw DeckError(c.fields[0].where, c.name, "assembly",
                      fmt::format("assembly '{}' is placed within itself ({} -> {})", c.fields[0].text,
                                  fmt::join(path, " -> "), assembly));
    }
    if (static_cast<int>(path.size()) >= kMaxAssemblyDepth) {
      throw DeckError(c.where, c.name, "",
                      fmt::format("assemblies nested deeper than the limit of {} levels", kMaxAssemblyDepth));
    }
    if (placements > kMaxPlacements) {
      throw DeckError(c.where, c.name, "",
                      fmt::format("the deck expands to more than {} assembly instances (the limit)",
                                  kMaxPlacements));
    }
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

  void ParseContact(const Card& c, const Scope& s) {
    KeyedCard k = Keyed(c, internal::ContactKeys());
    k.NoPositionalAfterName();
    const std::string name = s.prefix + Upper(k.Name());
    CheckNameUnique(name, k, &contact_names_, "contact");
    in_.contacts.push_back(internal::ReadContactCard(k, name, CardDirectory(c)));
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
    mirror.parameters = e.parameters->Mirrored();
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

  // An element card of a registered kind: its keys, name and bodies here, the rest by the
  // kind's reader.
  void ParseElement(const ElementKind& kind, const Card& c, const Scope& s) {
    const ElementCard k(c, deck_.units, in_.gravity_mps2, kind.card.field_names, s.offset);
    if (!kind.table_values) k.NoPositionalAfterName();
    VehicleElementInput e;
    e.card = c.name;
    e.name = s.prefix + Upper(k.Name());
    e.where = c.where;
    Ends(k, s, &e);
    kind.read(k, &e);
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
    std::vector<std::string> path = {Upper(pos[0]->text)};   // (cycles: refused by Parse's pass)
    size_t placements = 0;
    inner.bodies = LocalBodies(it->second.cards, &path, &placements);
    inner.contacts = LocalContacts(it->second.cards);
    inner.parent = &s;
    Expand(it->second.cards, inner, depth + 1);
  }

  void Expand(const std::vector<Card>& cards, const Scope& s, int depth) {
    for (const Card& c : cards) {
      if (internal::IsTopLevelOnly(c.name)) continue;
      if (c.name == "BODY") {
        ParseBody(c, s, false);
      } else if (c.name == "WHEELSET") {
        ParseBody(c, s, true);
      } else if (c.name == "CONTACT") {
        ParseContact(c, s);
      } else if (const ElementKind* kind = internal::FindElementKind(c.name)) {
        ParseElement(*kind, c, s);
      } else if (c.name == "BLOCK") {
        ParseBlock(c, s);
      } else if (c.name == "PLACE") {
        Place(c, s, depth);
      } else {
        throw UnknownCard(c);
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