/// LATERAL deck reader (TSC report §6.5, Tables 6-1, 6-3 and 6-4, the sample output of
/// Figure 6-2).
///
/// FREE-FIELD CARDS (the default; syntax in deck/reader.h), named as Figure 6-2 prints them
/// (card names may begin with digits: 2HL, 2L, 2B). US units unless UNITS SI (SI column);
/// weights become masses through G (m = W/g); in SI decks the weight cards take kg.
///  Run (Figure 6-2, first block):
///   IOPT   track perturbation: 1 alignment δ0, 2 cross-level θ0   integer   one of {1, 2}
///   V      vehicle velocity                            mph         (m/s)        > 0
///   G      acceleration of gravity (optional; default 386.4 in/s², SI 9.80665 m/s²)
///                                                      in/s^2      (m/s^2)      > 0
///  Axle (wheelset):
///   MWG    axle weight                                 lb          (kg)         > 0
///   C1     axle lateral damping                        lb-s/in     (N-s/m)      >= 0
///   C2     axle torsional yaw damping                  in-lb-s/rad (N-m-s/rad)  >= 0
///   K1     axle lateral stiffness                      lb/in       (N/m)        >= 0
///   K2     axle torsional yaw stiffness                in-lb/rad   (N-m/rad)    >= 0
///   2HL    axle spacing 2hℓ (truck wheelbase)          ft          (m)          > 0
///   IW     axle yaw inertia                            lb-in-s^2   (kg-m^2)     > 0
///  Truck:
///   MTG    truck frame weight                          lb          (kg)         > 0
///   C3     truck (secondary) lateral damping           lb-s/in     (N-s/m)      >= 0
///   C4     truck yaw damping                           in-lb-s/rad (N-m-s/rad)  >= 0
///   K3     truck (secondary) lateral stiffness         lb/in       (N/m)        >= 0
///   K4     truck yaw stiffness                         in-lb/rad   (N-m/rad)    >= 0
///   IT     truck yaw inertia                           lb-in-s^2   (kg-m^2)     > 0
///  Car body:
///   MBG    body weight                                 lb          (kg)         > 0
///   K6     secondary vertical stiffness                lb/in       (N/m)        >= 0
///   IBY    body yaw inertia                            lb-in-s^2   (kg-m^2)     > 0
///   IBR    body roll inertia                           lb-in-s^2   (kg-m^2)     > 0
///   LL     body length                                 ft          (m)          > 0
///   2L     gage 2ℓ                                     ft          (m)          > 0
///   D      truck distance from car end                 ft          (m)          >= 0
///   W      wheel base length w_b (truck centres)       ft          (m)          > 0
///   E      body c.m. height above secondary lateral suspension      ft (m)     any sign
///   E2     secondary lateral suspension height above truck c.m.    ft (m)     any sign
///   2B     secondary spring lateral spacing            ft          (m)          > 0
///   C6     secondary vertical damping                  lb-s/in     (N-s/m)      >= 0
///  Wheel (wheel–rail interface):
///   KA     gravitational stiffness, yaw                in-lb/rad   (N-m/rad)    >= 0
///   KG     gravitational stiffness, lateral            lb/in       (N/m)        >= 0
///   FSUBL  lateral creep coefficient f_L               lb          (N)          >= 0
///   FT     longitudinal creep coefficient f_T          lb          (N)          >= 0
///   ALPHA  wheel conicity α                            rad         (rad)        >= 0
///   RO     wheel radius r0                             ft          (m)          > 0
///   IZERO  axle spin-axis inertia I0 (optional, default 0: no gyroscopic torque)
///                                                      lb-in-s^2   (kg-m^2)     >= 0
///  Profile contact (railfreq extension, optional). With WPROF and RPROF the wheel–rail
///  coefficients and the gage are derived from wheel and rail profiles (the LATERAL preset
///  calls linearize::QuasiLineariseContact with the static wheel load): ALPHA, KG, FSUBL,
///  FT and 2L are then optional in the schema and an error if given; without profiles they
///  stay required. RO is still required: the nominal wheel radius at the wheel profile
///  origin (both wheels); KA and IZERO are read as without profiles.
///   WPROF  wheel profile file, right wheel (and left unless WPROFL)    path
///   RPROF  rail profile file, right rail (and left unless RPROFL)      path
///   WPROFL left wheel profile file (optional, default: WPROF's)        path
///   RPROFL left rail profile file (optional, default: RPROF's)         path
///          SIMPACK .prw / .prr, or two-column "y z" files in mm, profile frame
///          (contact/profile_io.h; read with contact::ReadProfile as kWheel / kRail). A path
///          is relative to the directory of the file that holds the card (as INCLUDE); quote
///          it if it has blanks.
///   GAUGE  track gauge G, 14 mm below the rail tops (optional, default 1.435 m exactly
///          = 56.496 in)                                  in          (m)          (1, 2) m
///   CANT   rail inclination N of "1:N" towards the track centre, atan(1/N); 0: the rail
///          profile is drawn inclined already (optional, default 40)
///                                                      -           (-)          0 or > 4.93
///   B2B    wheel back-to-back distance; the flange backs (the smallest y of each wheel
///          profile) lie B2B/2 from the wheelset centre (optional, default 1.360 m)
///                                                      in          (m)          (G/2, G)
///   LINEARISE  TANGENT | KINEMATIC | REGRESSION (optional, default KINEMATIC): the
///          tangent at y = 0, EN 15302's kinematic equivalent conicity at ŷ, or the Annex C
///          regressions over ±ŷ (linearize/quasi_linear_contact.h)
///   YHAT   amplitude ŷ of KINEMATIC and REGRESSION; an error with TANGENT (optional,
///          default 3 mm = 0.11811 in)                    in          (m)          (0, 50 mm)
///   KALKER Kalker factor on the creep coefficients (optional, default 1)          > 0
///  Errors, each located: a derived card given ("ALPHA: is derived from the profiles
///  (WPROF/RPROF); remove it"; in FORMAT FIXED its field must be blank or 0); WPROF without
///  RPROF or the reverse (missing required card); GAUGE CANT B2B LINEARISE YHAT KALKER
///  WPROFL RPROFL without WPROF/RPROF ("card used only with WPROF/RPROF"); a profile that
///  cannot be read or is malformed, at the card's path field with the profile reader's
///  file:line: message; a set-up that WheelsetTrackSetup::IsValid rejects, with its reason,
///  at RO, CANT, GAUGE or B2B (whichever value makes it invalid); a rail profile on which
///  the gauge point cannot be located (contact::ContactGeometry), at its rail card.
///  Echo: GAUGE, CANT, B2B, YHAT, KALKER as given or defaulted; LINEARISE as a code (1
///  TANGENT, 2 KINEMATIC, 3 REGRESSION, the name in the description); each profile card
///  with its path in the description and the y range of the profile read as its values.
///  Frequencies (Table 6-3): NDF (1..10) IFREQ DF FL, or FREQ f_low f_high n [...]
///          (deck/frequency_cards.h states the reading of IFREQ and DF).
///  Output control (Table 6-4), optional:
///   DTAG   15 values, displacement of coordinate N: 0 none, 1 print, 2 print and plot
///          (default all 2)
///   ATAG   15 values, acceleration of coordinate N, the same codes (default all 0)
///   PRINT  logical: print M, C, K and the solution vectors (default F)
///  Random track (railfreq extension: the random response of the report's RAILPL routine;
///  tsc/random_track_card.h), optional:
///   PSD    track spectrum spec, text: alignment and cross-level, uncorrelated, at every
///          wheelset (cross-level also at the truck centres) with their delays, whatever
///          IOPT says (ERRI:low|high, FRA-SEED003:1..6 provide both). A spec without
///          cross-level (FRA:4) is an error; a spec naming one component (ERRI:high:alignment,
///          FRA:4:alignment, ...:cross-level) applies that one only, with a printed note.
///   PSDBAND f_lo f_hi  band of the band rms, Hz (default 0.4 10; only with PSD)
/// LL − 2D = W is not checked here (the LATERAL preset's job).
///
/// FORMAT FIXED CARD GROUPING (railfreq's choice; Volume II of the report, which gave the
/// card-by-card layout, is lost). After `FORMAT FIXED` (TITLE, UNITS, PARAM may precede it)
/// these records are read in order, following Figure 6-2's blocks and the order of §6.5.1
/// (IOPT, V, g; Table 6-1; Table 6-3; Table 6-4). Reals are E10.4, the width in which
/// Figure 6-2 prints them (so a printed value such as 0.2878E+08 can be copied into its
/// field), eight to an 80-column record; the frequency records are those of FULL and FLEX:
///   record 1    IOPT V G                               I10,2E10.4
///   record 2    MWG C1 C2 K1 K2 2HL IW        (axle)    7E10.4
///   record 3    MTG C3 C4 K3 K4 IT            (truck)   6E10.4
///   record 4    MBG K6 IBY IBR LL 2L D W      (body)    8E10.4
///   record 5    E E2 2B C6                    (body)    4E10.4
///   record 6    KA KG FSUBL FT ALPHA RO IZERO (wheel)   7E10.4
///   record 7    NDF IFREQ                               2I2
///   record 8    DF(1..NDF)                              10I4
///   record 9    FL(1..NDF+1)                            8F10.4 (8 per record, continued)
///   record 10   DTAG(1..15)                             15I2
///   record 11   ATAG(1..15)                             15I2
/// Fortran rules apply (fixed_format.h): a blank field is 0 (so G must be written; a blank
/// IZERO is the default 0), implied decimals when no point is written. PRINT, and any card
/// not in a record, may follow the last record in free field — the profile cards too; with
/// them the fields of 2L, KG, FSUBL, FT and ALPHA must be left blank (or 0).
#include "railfreq/tsc/lateral/lateral_deck.h"

#include "tsc/internal/deck_gravity.h"
#include "tsc/internal/plausibility.h"
#include "tsc/internal/random_track_cards.h"

#include <array>
#include <cctype>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "railfreq/deck/field_value.h"
#include "railfreq/deck/frequency_cards.h"
#include "railfreq/deck/reader.h"
#include "railfreq/deck/schema.h"
#include "railfreq/general_vehicle/profile_contact_reader.h"
#include "railfreq/units/units.h"

namespace railfreq::tsc {
namespace {

namespace fs = std::filesystem;
using deck::Constraint;
using deck::FieldType;
using units::Quantity;

// Table 6-3: NDF "1 to 10".
constexpr int kLateralMaxFrequencyRanges = 10;
// Table 6-2: fifteen coordinates, one DTAG and one ATAG value each.
constexpr int kCoordinates = 15;

// Profile contact (header comment): the cards the profiles replace, and the cards used only
// with profiles.
const std::array<const char*, 5> kDerivedCards = {"2L", "KG", "FSUBL", "FT", "ALPHA"};
const std::array<const char*, 8> kProfileOnlyCards = {"WPROFL", "RPROFL", "GAUGE", "CANT",
                                                      "B2B",    "LINEARISE", "YHAT", "KALKER"};
// `profiles`: the deck gives WPROF or RPROF, so the derived cards are optional.
deck::Schema MakeLateralSchema(bool profiles) {
  deck::Schema s;
  auto real = [&s](const char* name, const char* description, Quantity quantity,
                   Constraint constraint) -> deck::CardSpec& {
    return s.Add(name, description, FieldType::kReal, quantity)
        .Constrain(std::move(constraint))
        .Format("E10.4");
  };
  // With profiles a derived card is optional and unconstrained: any value given is
  // reported as "derived from the profiles" (a blank FORMAT FIXED field, 0, is accepted).
  auto derived = [profiles](deck::CardSpec& spec) {
    if (profiles) spec.Optional().Constrain(Constraint());
  };
  s.Add("IOPT", "Track perturbation option (1 alignment, 2 crosslevel)", FieldType::kInteger)
      .Constrain(Constraint::OneOf({1, 2}))
      .Format("I10");
  real("V", "Vehicle velocity", Quantity::kSpeed, Constraint::Positive());
  real("G", "Acceleration of gravity", Quantity::kAccelerationInches, Constraint::Positive())
      .Optional();
  // Axle.
  real("MWG", "Axle weight", Quantity::kWeight, Constraint::Positive());
  real("C1", "Axle lateral damping", Quantity::kDamping, Constraint::NonNegative());
  real("C2", "Axle torsional yaw damping", Quantity::kRotationalDamping,
       Constraint::NonNegative());
  real("K1", "Axle lateral stiffness", Quantity::kStiffness, Constraint::NonNegative());
  real("K2", "Axle torsional yaw stiffness", Quantity::kRotationalStiffness,
       Constraint::NonNegative());
  real("2HL", "Axle spacing", Quantity::kLengthFeet, Constraint::Positive());
  real("IW", "Axle yaw inertia", Quantity::kMomentOfInertia, Constraint::Positive());
  // Truck.
  real("MTG", "Truck frame weight", Quantity::kWeight, Constraint::Positive());
  real("C3", "Truck lateral damping", Quantity::kDamping, Constraint::NonNegative());
  real("C4", "Truck yaw damping", Quantity::kRotationalDamping, Constraint::NonNegative());
  real("K3", "Truck lateral stiffness", Quantity::kStiffness, Constraint::NonNegative());
  real("K4", "Truck yaw stiffness", Quantity::kRotationalStiffness, Constraint::NonNegative());
  real("IT", "Truck yaw inertia", Quantity::kMomentOfInertia, Constraint::Positive());
  // Car body.
  real("MBG", "Body weight", Quantity::kWeight, Constraint::Positive());
  real("K6", "Secondary vertical stiffness", Quantity::kStiffness, Constraint::NonNegative());
  real("IBY", "Body yaw inertia", Quantity::kMomentOfInertia, Constraint::Positive());
  real("IBR", "Body roll inertia", Quantity::kMomentOfInertia, Constraint::Positive());
  real("LL", "Body length", Quantity::kLengthFeet, Constraint::Positive());
  derived(real("2L", "Gage", Quantity::kLengthFeet, Constraint::Positive()));
  real("D", "Truck distance from car-end", Quantity::kLengthFeet, Constraint::NonNegative());
  real("W", "Wheel base length (truck centers)", Quantity::kLengthFeet, Constraint::Positive());
  real("E", "Body center of mass height above secondary lateral suspension",
       Quantity::kLengthFeet, Constraint());
  real("E2", "Secondary lateral suspension height above truck center of mass",
       Quantity::kLengthFeet, Constraint());
  real("2B", "Secondary spring lateral spacing", Quantity::kLengthFeet, Constraint::Positive());
  real("C6", "Secondary vertical damping", Quantity::kDamping, Constraint::NonNegative());
  // Wheel-rail interface.
  real("KA", "Wheel-rail gravitational stiffness, yaw", Quantity::kRotationalStiffness,
       Constraint::NonNegative());
  derived(real("KG", "Wheel-rail gravitational stiffness, lateral", Quantity::kStiffness,
               Constraint::NonNegative()));
  derived(real("FSUBL", "Lateral creep coefficient", Quantity::kForce, Constraint::NonNegative()));
  derived(real("FT", "Longitudinal creep coefficient", Quantity::kForce,
               Constraint::NonNegative()));
  derived(real("ALPHA", "Wheel conicity", Quantity::kAngleRadians, Constraint::NonNegative()));
  real("RO", "Wheel radius", Quantity::kLengthFeet, Constraint::Positive());
  real("IZERO", "Axle spin axis inertia", Quantity::kMomentOfInertia, Constraint::NonNegative())
      .Optional();
  // Profile contact (railfreq extension).
  s.Add("WPROF", "Wheel profile file (right; left unless WPROFL)", FieldType::kText).Optional();
  s.Add("RPROF", "Rail profile file (right; left unless RPROFL)", FieldType::kText).Optional();
  s.Add("WPROFL", "Left wheel profile file", FieldType::kText).Optional();
  s.Add("RPROFL", "Left rail profile file", FieldType::kText).Optional();
  real("GAUGE", "Track gauge", Quantity::kLengthInches, Constraint::Positive()).Optional();
  real("CANT", "Rail inclination 1:N (0: profile inclined)", Quantity::kDimensionless,
       Constraint::NonNegative())
      .Optional();
  real("B2B", "Wheel back-to-back distance", Quantity::kLengthInches, Constraint::Positive())
      .Optional();
  s.Add("LINEARISE", "Contact linearisation (TANGENT, KINEMATIC, REGRESSION)", FieldType::kText)
      .Optional();
  real("YHAT", "Linearisation amplitude", Quantity::kLengthInches, Constraint::Positive())
      .Optional();
  real("KALKER", "Kalker factor", Quantity::kDimensionless, Constraint::Positive()).Optional();
  // Table 6-3.
  deck::AddFrequencyCards(&s, kLateralMaxFrequencyRanges);
  internal::AddRandomTrackCards(&s);
  // Table 6-4.
  s.Add("DTAG", "Displacement output of coordinates 1-15 (0 none, 1 print, 2 print and plot)",
        FieldType::kInteger)
      .Count(kCoordinates, kCoordinates)
      .Constrain(Constraint::OneOf({0, 1, 2}))
      .Optional()
      .Format("15I2");
  s.Add("ATAG", "Acceleration output of coordinates 1-15 (0 none, 1 print, 2 print and plot)",
        FieldType::kInteger)
      .Count(kCoordinates, kCoordinates)
      .Constrain(Constraint::OneOf({0, 1, 2}))
      .Optional()
      .Format("15I2");
  s.Add("PRINT", "Print M, C, K and the solution vectors", FieldType::kLogical).Optional();
  return s;
}

const deck::Schema& LateralSchema(bool profiles) {
  static const deck::Schema without_profiles = MakeLateralSchema(false);
  static const deck::Schema with_profiles = MakeLateralSchema(true);
  return profiles ? with_profiles : without_profiles;
}

// The FORMAT FIXED records of the header comment. NDF is validated before it sizes the
// DF and FL reads, so its errors read as in free field.
void ReadLateralFixedRecords(deck::FixedRecordReader& records) {
  const deck::Schema& schema = LateralSchema(false);
  records.ReadCards("I10,2E10.4", {"IOPT", "V", "G"});
  records.ReadCards("7E10.4", {"MWG", "C1", "C2", "K1", "K2", "2HL", "IW"});
  records.ReadCards("6E10.4", {"MTG", "C3", "C4", "K3", "K4", "IT"});
  records.ReadCards("8E10.4", {"MBG", "K6", "IBY", "IBR", "LL", "2L", "D", "W"});
  records.ReadCards("4E10.4", {"E", "E2", "2B", "C6"});
  records.ReadCards("7E10.4", {"KA", "KG", "FSUBL", "FT", "ALPHA", "RO", "IZERO"});
  const std::vector<deck::Card> counts = records.ReadCards("2I2", {"NDF", "IFREQ"});
  const int ndf = static_cast<int>(schema.Check(counts[0]).numbers[0]);
  records.ReadArray("10I4", "DF", ndf);
  records.ReadArray("8F10.4", "FL", ndf + 1);
  records.ReadArray("15I2", "DTAG", kCoordinates);
  records.ReadArray("15I2", "ATAG", kCoordinates);
}

// `*fixed` is set when the deck uses FORMAT FIXED.
deck::ReaderOptions LateralReaderOptions(bool* fixed) {
  deck::ReaderOptions options;
  options.fixed_layout = [fixed](deck::FixedRecordReader& records) {
    *fixed = true;
    ReadLateralFixedRecords(records);
  };
  return options;
}

// DTAG / ATAG: the given values, or `fallback` for all 15 (echoed as a default).
std::array<int, kCoordinates> TagsOr(const deck::ValidatedDeck& v, const char* name,
                                     int fallback, deck::InputEcho* defaults) {
  std::array<int, kCoordinates> tags{};
  if (v.Has(name)) {
    const std::vector<long> given = v.Integers(name);
    for (int n = 0; n < kCoordinates; ++n) tags[n] = static_cast<int>(given[n]);
    return tags;
  }
  tags.fill(fallback);
  defaults->values.push_back(
      v.DefaultValue(name, std::vector<double>(kCoordinates, static_cast<double>(fallback)), 1.0));
  return tags;
}

bool DeckHasCard(const deck::Deck& read, const std::string& name) {
  for (const deck::Card& card : read.cards) {
    if (card.name == name) return true;
  }
  return false;
}

bool IsOneOf(const std::string& name, const char* const* begin, const char* const* end) {
  for (const char* const* p = begin; p != end; ++p) {
    if (name == *p) return true;
  }
  return false;
}
bool IsDerivedCard(const std::string& name) {
  return IsOneOf(name, kDerivedCards.data(), kDerivedCards.data() + kDerivedCards.size());
}
bool IsProfileOnlyCard(const std::string& name) {
  return IsOneOf(name, kProfileOnlyCards.data(),
                 kProfileOnlyCards.data() + kProfileOnlyCards.size());
}

// A FORMAT FIXED record always holds the derived cards; a blank (or zero) field there
// counts as not given.
bool GivenInFixedRecordAsBlank(const deck::CheckedCard& card, bool fixed) {
  if (!fixed) return false;
  for (double value : card.numbers) {
    if (value != 0.0) return false;
  }
  return true;
}

// The profile cards as a general_vehicle::ProfileContactSource: values, error locations
// and the echo of the text cards (`text_echo`) and of the defaults (`defaults`).
class LateralProfileSource : public general_vehicle::ProfileContactSource {
 public:
  using Item = general_vehicle::ProfileContactItem;

  LateralProfileSource(const deck::ValidatedDeck& v, fs::path top_dir, double gravity_mps2,
                       std::map<std::string, deck::InputValue>* text_echo,
                       deck::InputEcho* defaults)
      : v_(v), top_dir_(std::move(top_dir)), g_(gravity_mps2), text_echo_(text_echo),
        defaults_(defaults) {}

  bool Has(Item item) const override { return v_.Has(Name(item)); }
  std::string Text(Item item) const override { return v_.Get(Name(item)).texts.at(0); }
  double SiOr(Item item, Quantity q, double fallback_si) const override {
    const char* name = Name(item);
    if (v_.Has(name)) return v_.Si(name, g_);
    defaults_->values.push_back(
        v_.DefaultValue(name, {units::FromSi(q, v_.units(), fallback_si, g_)}, g_));
    defaults_->values.back().values_si = {fallback_si};  // exactly, not via the round trip
    return fallback_si;
  }
  std::string Written(Item item) const override { return deck::FormatNumber(v_.Real(Name(item))); }
  // The directory relative paths of a card are taken from: that of the file holding it.
  fs::path Directory(Item item) const override {
    const deck::CheckedCard& card = v_.Get(Name(item));
    if (card.where.file == v_.file()) return top_dir_;
    const fs::path parent = fs::path(card.where.file).parent_path();
    return parent.empty() ? fs::path(".") : parent;
  }
  deck::DeckError Error(Item item, const std::string& message) const override {
    const char* name = Name(item);
    if (IsPath(item)) return deck::DeckError(v_.Get(name).value_where.at(0), name, "path", message);
    return v_.ValueError(name, 0, message);
  }
  deck::DeckError SetupError(const std::string& message) const override {
    return v_.CardError("WPROF", message);
  }
  deck::DeckError AmplitudeWithTangent() const override {
    return v_.UnusedCard("YHAT", "with LINEARISE TANGENT (the tangent at y = 0 has no amplitude)");
  }
  units::UnitSystem units() const override { return v_.units(); }

  // Echo: each profile card with its path in the description and the y range read.
  void ProfileRead(Item item, const contact::Profile& profile) const override {
    const deck::CheckedCard& card = v_.Get(Name(item));
    const bool wheel = item == Item::kWheel || item == Item::kWheelLeft;
    deck::InputValue value;
    value.card = card.spec.name;
    value.description = std::string(wheel ? "Wheel" : "Rail") + " profile " + card.texts.at(0);
    value.values_si = {profile.y_min(), profile.y_max()};
    for (double y : value.values_si) {
      value.values_deck.push_back(units::FromSi(Quantity::kLengthInches, v_.units(), y, g_));
    }
    value.unit_si = units::SiUnitName(Quantity::kLengthInches);
    value.unit_deck = units::DeckUnitName(Quantity::kLengthInches, v_.units());
    value.where = card.where;
    (*text_echo_)[card.spec.name] = std::move(value);
  }
  // LINEARISE as a code, the name in the description.
  void MethodChosen(int code, const char* name, bool given) const override {
    deck::InputValue value = v_.DefaultValue("LINEARISE", {static_cast<double>(code)}, g_);
    value.description = std::string("Contact linearisation ") + std::to_string(code) + " = " + name;
    if (given) {
      value.where = v_.Get("LINEARISE").where;
      (*text_echo_)["LINEARISE"] = std::move(value);
    } else {
      defaults_->values.push_back(std::move(value));
    }
  }

 private:
  static bool IsPath(Item item) {
    return item == Item::kWheel || item == Item::kRail || item == Item::kWheelLeft ||
           item == Item::kRailLeft;
  }
  static const char* Name(Item item) {
    switch (item) {
      case Item::kWheel: return "WPROF";
      case Item::kRail: return "RPROF";
      case Item::kWheelLeft: return "WPROFL";
      case Item::kRailLeft: return "RPROFL";
      case Item::kRadius: return "RO";
      case Item::kGauge: return "GAUGE";
      case Item::kCant: return "CANT";
      case Item::kBackToBack: return "B2B";
      case Item::kMethod: return "LINEARISE";
      case Item::kAmplitude: return "YHAT";
      case Item::kKalker: return "KALKER";
    }
    return "";
  }

  const deck::ValidatedDeck& v_;
  fs::path top_dir_;
  double g_;
  std::map<std::string, deck::InputValue>* text_echo_;
  deck::InputEcho* defaults_;
};

// Without profiles: the profile-only cards must be absent.
void RejectProfileCards(const deck::ValidatedDeck& v) {
  for (const deck::CheckedCard& card : v.cards()) {
    if (IsProfileOnlyCard(card.spec.name)) {
      throw v.CardError(card.spec.name, "card used only with WPROF/RPROF (profile contact)");
    }
  }
}

// With profiles: no derived card (a blank FORMAT FIXED field is none), WPROF and RPROF both,
// then general_vehicle::ReadProfileContact. `rolling_radius_m`: RO.
linearize::ProfileContactSettings ReadLateralProfileContact(const deck::ValidatedDeck& v,
                                                const fs::path& top_dir, bool fixed, double g,
                                                double rolling_radius_m,
                                                std::map<std::string, deck::InputValue>* text_echo,
                                                deck::InputEcho* defaults) {
  for (const deck::CheckedCard& card : v.cards()) {
    if (IsDerivedCard(card.spec.name) && !GivenInFixedRecordAsBlank(card, fixed)) {
      throw v.CardError(card.spec.name,
                        fixed ? "is derived from the profiles (WPROF/RPROF); leave its "
                                "FORMAT FIXED field blank"
                              : "is derived from the profiles (WPROF/RPROF); remove it");
    }
  }
  for (const auto& [name, other] : {std::pair{"WPROF", "RPROF"}, std::pair{"RPROF", "WPROF"}}) {
    if (!v.Has(name)) {
      throw v.MissingCard(name, std::string(other) + " (given at " +
                                    v.Get(other).where.ToString() +
                                    ") needs it: give both WPROF and RPROF");
    }
  }
  const LateralProfileSource source(v, top_dir, g, text_echo, defaults);
  return general_vehicle::ReadProfileContact(source, rolling_radius_m);
}

// `top_dir`: the directory of the top-level deck (relative profile paths); `fixed`: the
// deck uses FORMAT FIXED.
LateralInputs FromDeck(const deck::Deck& read, const fs::path& top_dir, bool fixed) {
  const bool profiles = DeckHasCard(read, "WPROF") || DeckHasCard(read, "RPROF");
  const deck::ValidatedDeck v = LateralSchema(profiles).Validate(read);
  LateralInputs in;
  in.title = v.title();
  in.deck_file = v.file();
  deck::InputEcho defaults;

  // Gravity first: the weights MWG, MTG, MBG need it.
  in.gravity_mps2 = internal::DeckGravity(v, Quantity::kAccelerationInches, &defaults);
  const double g = in.gravity_mps2;

  in.iopt = static_cast<int>(v.Integer("IOPT"));
  in.speed_mps = v.Si("V", g);

  in.wheelset_mass_kg = v.Si("MWG", g);
  in.axle_lateral_damping = v.Si("C1", g);
  in.axle_yaw_damping = v.Si("C2", g);
  in.axle_lateral_stiffness = v.Si("K1", g);
  in.axle_yaw_stiffness = v.Si("K2", g);
  in.axle_spacing_m = v.Si("2HL", g);
  in.wheelset_yaw_inertia = v.Si("IW", g);

  in.truck_mass_kg = v.Si("MTG", g);
  in.truck_lateral_damping = v.Si("C3", g);
  in.truck_yaw_damping = v.Si("C4", g);
  in.truck_lateral_stiffness = v.Si("K3", g);
  in.truck_yaw_stiffness = v.Si("K4", g);
  in.truck_yaw_inertia = v.Si("IT", g);

  in.body_mass_kg = v.Si("MBG", g);
  in.secondary_vertical_stiffness = v.Si("K6", g);
  in.body_yaw_inertia = v.Si("IBY", g);
  in.body_roll_inertia = v.Si("IBR", g);
  in.body_length_m = v.Si("LL", g);
  in.truck_inset_m = v.Si("D", g);
  in.truck_centres_m = v.Si("W", g);
  in.body_cg_above_secondary_m = v.Si("E", g);
  in.secondary_above_truck_cg_m = v.Si("E2", g);
  in.secondary_spacing_m = v.Si("2B", g);
  in.secondary_vertical_damping = v.Si("C6", g);
  internal::CheckCarBodyMass(v, "MBG", in.body_mass_kg, &in.warnings);
  internal::CheckTruckWheelbase(v, "2HL", in.axle_spacing_m, "W", in.truck_centres_m,
                                &in.warnings);

  in.gravitational_yaw_stiffness = v.Si("KA", g);
  in.rolling_radius_m = v.Si("RO", g);
  if (v.Has("IZERO")) {
    in.spin_inertia = v.Si("IZERO", g);
  } else {
    in.spin_inertia = 0.0;
    defaults.values.push_back(v.DefaultValue("IZERO", {0.0}, g));
  }

  // The wheel-rail coefficients and the gage: given, or derived from the profiles (then
  // left 0 here; the LATERAL preset linearises the profile contact).
  std::map<std::string, deck::InputValue> text_echo;
  if (profiles) {
    in.profile_contact = ReadLateralProfileContact(v, top_dir, fixed, g, in.rolling_radius_m,
                                                   &text_echo, &defaults);
  } else {
    RejectProfileCards(v);
    in.gauge_m = v.Si("2L", g);
    in.gravitational_stiffness = v.Si("KG", g);
    in.lateral_creep_coefficient_n = v.Si("FSUBL", g);
    in.longitudinal_creep_coefficient_n = v.Si("FT", g);
    in.conicity = v.Si("ALPHA", g);
    internal::CheckConicity(v, "ALPHA", in.conicity, &in.warnings);
  }

  in.frequencies_hz = deck::ReadFrequencies(v);
  in.random_track = internal::ReadRandomTrackCard(
      v, {psd::Irregularity::kAlignment, psd::Irregularity::kCrossLevel}, "");

  in.dtag = TagsOr(v, "DTAG", 2, &defaults);
  in.atag = TagsOr(v, "ATAG", 0, &defaults);
  if (v.Has("PRINT")) {
    in.print = v.Logical("PRINT");
  } else {
    in.print = false;
    defaults.values.push_back(v.DefaultValue("PRINT", {0.0}, 1.0));
  }

  // Echo in deck order: the numeric cards (less the blank derived fields of a FORMAT FIXED
  // deck with profiles) and the text cards that have an entry, then the defaults.
  const deck::InputEcho numeric = v.Echo(g);
  size_t next_numeric = 0;
  for (const deck::CheckedCard& card : v.cards()) {
    if (card.spec.type == FieldType::kText) {
      auto found = text_echo.find(card.spec.name);
      if (found != text_echo.end()) in.echo.values.push_back(std::move(found->second));
      continue;
    }
    const deck::InputValue& value = numeric.values.at(next_numeric++);
    if (profiles && IsDerivedCard(card.spec.name)) continue;
    in.echo.values.push_back(value);
  }
  for (deck::InputValue& value : defaults.values) in.echo.values.push_back(std::move(value));
  return in;
}

}  // namespace

LateralInputs ReadLateralDeck(const std::filesystem::path& path) {
  bool fixed = false;
  const deck::Deck read = deck::ReadDeck(path, LateralReaderOptions(&fixed));
  return FromDeck(read, path.has_parent_path() ? path.parent_path() : fs::path("."), fixed);
}

LateralInputs ParseLateralDeck(std::string_view text, const std::string& file_name,
                               const std::filesystem::path& base_dir) {
  bool fixed = false;
  const deck::Deck read = deck::ParseDeck(text, file_name, base_dir, LateralReaderOptions(&fixed));
  return FromDeck(read, base_dir, fixed);
}

}  // namespace railfreq::tsc
