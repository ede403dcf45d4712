/// FLEX deck reader (TSC report §5.6, Tables 5-1, 5-2, 5-4 and 5-5).
///
/// FREE-FIELD CARDS (the default; syntax in deck/reader.h), the report's Designations.
/// US units unless UNITS SI (SI column); positions are measured from the car's leading end.
///  Table 5-1, all required:
///   B      position of hanging mass          ft      (m)     in [0, LL]
///   XBAR   position of car centre of gravity ft      (m)     in (0, LL)
///   LL     length of car                     ft      (m)     > 0
///   D      inset of truck centre from ends   ft      (m)     in [0, LL/2)
///   L      truck wheelbase                   ft      (m)     > 0
///   A      one-half of vehicle wheelbase     ft      (m)     > 0
///   W1 W2  weight of truck, of car           lb      (kg)    > 0
///   WT     weight of hanging mass            lb      (kg)    >= 0 (0: none)
///   K1 K2  primary, secondary spring constant lb/in  (N/m)   > 0
///   BETA2  secondary damping ratio           1               >= 0
///   KT     hanging-mass spring constant      lb/in   (N/m)   >= 0, > 0 when WT > 0
///   BETAT  hanging-mass damping ratio        1               >= 0
///   VORLAM velocity (VLTEST=1: mph, m/s) or wavelength (VLTEST=2: in, m)   > 0
///   G      acceleration of gravity           ft/s^2  (m/s^2) > 0
///  Table 5-2, by INCODE (a card the chosen INCODE does not use is an error):
///   INCODE 1: FB
///   INCODE 2: FB INTDIM INTDEL M W
///   INCODE 3: E ICONST INTDIM INTDEL M W
///   INCODE 4: E INTDIM INTDEL M W I
///   FB     fundamental bending frequency     Hz              > 0
///   INTDIM number of points in the tables    integer         in [3, 100000]
///   INTDEL x-axis increment of the tables    ft      (m)     > 0
///   M      car weight per foot, INTDIM values lb/ft  (kg/m)  >= 0
///   W      bending mode shape, INTDIM values 1
///   E      modulus of elasticity             lb/in^2 (Pa)    > 0
///   ICONST area moment of inertia            in^4    (m^4)   > 0
///   I      area moment of inertia table, INTDIM values in^4 (m^4) > 0
///  Table 5-4, required if and only if ECCEN = 1:
///   R      wheel radius                      ft      (m)     > 0
///   EPS1..EPS4      eccentricity ratios      1               >= 0
///   THETA1..THETA4  eccentricity phase angles deg (both unit systems)
///  Table 5-5:
///   PRINT DISP ACC SPEC ECCEN  0 or 1 (optional; defaults 0, 1, 1, 1, 0)
///   VLTEST 1 or 2 (required), INCODE 1..4 (required)
///   frequencies: either NDF IFREQ DF FL or FREQ f_low f_high n [...]
///          (deck/frequency_cards.h states the reading of IFREQ).
///  Random track (railfreq extension after TSC RAILPL; tsc/random_track_card.h):
///   PSD    track spectrum spec, text (e.g. ERRI:high, FRA:4, SNCF:poor); its vertical
///          component drives the four wheels with their delays. Needs VLTEST = 1.
///   PSDBAND f_lo f_hi  band of the band rms, Hz (optional, default 0.4 10; only with PSD)
/// In SI decks the weight cards W1 W2 WT take mass in kg and M takes kg/m.
///
/// FORMAT FIXED CARD GROUPING (railfreq's choice; Volume II of the report, which gave the
/// card-by-card layout, is lost). After `FORMAT FIXED` these records are read in order with
/// the formats of Tables 5-1, 5-2, 5-4 and 5-5:
///   record 1   PRINT DISP ACC SPEC ECCEN VLTEST INCODE     4I2,3I1
///   record 2   NDF IFREQ                                   2I2
///   record 3   DF(1..NDF)                                  7I4
///   record 4   FL(1..NDF+1)                                8F10.4
///   record 5   B XBAR LL D L A W1 W2                       8F10.5
///   record 6   WT K1 K2 BETA2 KT BETAT VORLAM G            6F10.5,F9.2,F10.5
///   record 7   INCODE 1: FB                                F10.5
///              INCODE 2: FB INTDIM INTDEL                  F10.5,I10,F10.2
///              INCODE 3: E ICONST INTDIM INTDEL            2F10.5,I10,F10.2
///              INCODE 4: E INTDIM INTDEL                   F10.5,I10,F10.5
///   then, INCODE 2..4:  M(1..INTDIM)                        8F10.5 (8 per record, continued)
///                       W(1..INTDIM)                        8F10.5 (starts a new record)
///   then, INCODE 4:     I(1..INTDIM)                        8F10.5 (starts a new record)
///   then, ECCEN = 1:    R EPS1 EPS2 EPS3 EPS4               5F10.5
///                       THETA1 THETA2 THETA3 THETA4         4F10.5
#include "railfreq/tsc/flex/flex_deck.h"

#include <algorithm>
#include <iterator>
#include <set>
#include <string>
#include <utility>

#include "tsc/internal/plausibility.h"
#include "tsc/internal/random_track_cards.h"
#include "railfreq/deck/frequency_cards.h"
#include "railfreq/deck/reader.h"
#include "railfreq/deck/schema.h"
#include "railfreq/units/units.h"

namespace railfreq::tsc {
namespace {

using deck::Constraint;
using deck::FieldType;
using units::Quantity;

// Upper limit of INTDIM, a guard against typos (FORMAT FIXED reads INTDIM values per table).
constexpr int kMaxTablePoints = 100000;

const char* const kEccentricityCards[] = {"R",      "EPS1",   "EPS2",   "EPS3",  "EPS4",
                                          "THETA1", "THETA2", "THETA3", "THETA4"};
const char* const kBodyCards[] = {"FB", "INTDIM", "INTDEL", "M", "W", "E", "ICONST", "I"};

// Table 5-2: the car-body cards of each INCODE.
std::set<std::string> BodyCardsOf(long incode) {
  switch (incode) {
    case 1: return {"FB"};
    case 2: return {"FB", "INTDIM", "INTDEL", "M", "W"};
    case 3: return {"E", "ICONST", "INTDIM", "INTDEL", "M", "W"};
    default: return {"E", "INTDIM", "INTDEL", "M", "W", "I"};
  }
}

const deck::Schema& FlexSchema() {
  static const deck::Schema schema = [] {
    deck::Schema s;
    auto real = [&s](const char* name, const char* description, Quantity quantity,
                     Constraint constraint) -> deck::CardSpec& {
      return s.Add(name, description, FieldType::kReal, quantity)
          .Constrain(std::move(constraint))
          .Format("F10.5");
    };
    // Table 5-1. Cross-card ranges (B, XBAR, D within LL; KT with WT) are checked later.
    real("B", "Position of hanging mass", Quantity::kLengthFeet, Constraint::NonNegative());
    real("XBAR", "Position of car center of gravity", Quantity::kLengthFeet,
         Constraint::Positive());
    real("LL", "Length of car", Quantity::kLengthFeet, Constraint::Positive());
    real("D", "Inset of truck center from each end", Quantity::kLengthFeet,
         Constraint::NonNegative());
    real("L", "Truck wheel base", Quantity::kLengthFeet, Constraint::Positive());
    real("A", "One-half of vehicle wheelbase", Quantity::kLengthFeet, Constraint::Positive());
    real("W1", "Weight of truck", Quantity::kWeight, Constraint::Positive());
    real("W2", "Weight of car", Quantity::kWeight, Constraint::Positive());
    real("WT", "Weight of hanging mass", Quantity::kWeight, Constraint::NonNegative());
    real("K1", "Primary suspension spring constant", Quantity::kStiffness,
         Constraint::Positive());
    real("K2", "Secondary suspension spring constant", Quantity::kStiffness,
         Constraint::Positive());
    real("BETA2", "Secondary suspension damping ratio", Quantity::kDimensionless,
         Constraint::NonNegative());
    real("KT", "Hanging mass spring constant", Quantity::kStiffness, Constraint::NonNegative());
    real("BETAT", "Hanging mass damping ratio", Quantity::kDimensionless,
         Constraint::NonNegative());
    // VORLAM's unit depends on VLTEST; its quantity is set once VLTEST is known.
    real("VORLAM", "Velocity of vehicle or wavelength of track irregularity",
         Quantity::kDimensionless, Constraint::Positive())
        .Format("F9.2");
    real("G", "Acceleration of gravity", Quantity::kAcceleration, Constraint::Positive());
    // Table 5-2: required by INCODE, checked later.
    real("FB", "Fundamental bending frequency of car", Quantity::kFrequency,
         Constraint::Positive())
        .Optional();
    s.Add("INTDIM", "Number of points in tabular functions", FieldType::kInteger)
        .Constrain(Constraint::InRange(3, kMaxTablePoints))
        .Optional()
        .Format("I10");
    real("INTDEL", "X-axis increments for tabular functions", Quantity::kLengthFeet,
         Constraint::Positive())
        .Optional()
        .Format("F10.2");
    real("M", "Tabular function of car weight per foot in each interval",
         Quantity::kWeightPerLength, Constraint::NonNegative())
        .Count(1, deck::CardSpec::kUnbounded)
        .Optional()
        .Format("8F10.5");
    real("W", "Tabular function of the car bending mode", Quantity::kDimensionless,
         Constraint())
        .Count(1, deck::CardSpec::kUnbounded)
        .Optional()
        .Format("8F10.5");
    real("E", "Modulus of elasticity of car body material", Quantity::kPressure,
         Constraint::Positive())
        .Optional();
    real("ICONST", "Area moment of inertia of car body", Quantity::kAreaMomentOfInertia,
         Constraint::Positive())
        .Optional();
    real("I", "Tabular function of the car body cross-sectional moment of inertia",
         Quantity::kAreaMomentOfInertia, Constraint::Positive())
        .Count(1, deck::CardSpec::kUnbounded)
        .Optional()
        .Format("8F10.5");
    // Table 5-4: required with ECCEN = 1, checked later.
    real("R", "Wheel radius", Quantity::kLengthFeet, Constraint::Positive()).Optional();
    const char* const ordinals[] = {"First", "Second", "Third", "Fourth"};
    for (int k = 0; k < 4; ++k) {
      real(kEccentricityCards[1 + k],
           (std::string(ordinals[k]) + " wheel eccentricity ratio").c_str(),
           Quantity::kDimensionless, Constraint::NonNegative())
          .Optional();
    }
    for (int k = 0; k < 4; ++k) {
      real(kEccentricityCards[5 + k],
           (std::string(ordinals[k]) + " wheel eccentricity phase angle").c_str(),
           Quantity::kAngle, Constraint())
          .Optional();
    }
    // Table 5-5.
    auto flag = [&s](const char* name, const char* description, const char* format) {
      s.Add(name, description, FieldType::kInteger)
          .Constrain(Constraint::OneOf({0, 1}))
          .Optional()
          .Format(format);
    };
    flag("PRINT", "Controls printed output (1: print M, C, K and solutions)", "I2");
    flag("DISP", "Controls plotting of displacement responses", "I2");
    flag("ACC", "Controls calculation of acceleration responses", "I2");
    flag("SPEC", "Controls calculation of acceleration spectra", "I2");
    flag("ECCEN", "Includes or deletes eccentricity calculations", "I1");
    s.Add("VLTEST", "Velocity (1) or wavelength (2) input in VORLAM", FieldType::kInteger)
        .Constrain(Constraint::OneOf({1, 2}))
        .Format("I1");
    deck::AddFrequencyCards(&s);
    internal::AddRandomTrackCards(&s);
    s.Add("INCODE", "Selects data set describing car body's bending mode", FieldType::kInteger)
        .Constrain(Constraint::InRange(1, 4))
        .Format("I1");
    return s;
  }();
  return schema;
}

// The FORMAT FIXED records of the header comment. Counts and switches read from a record
// (ECCEN, INCODE, NDF, INTDIM) are validated before they shape the following READs.
void ReadFlexFixedRecords(deck::FixedRecordReader& records) {
  const deck::Schema& schema = FlexSchema();
  auto value = [&schema](const deck::Card& card) {
    return static_cast<int>(schema.Check(card).numbers[0]);
  };
  const std::vector<deck::Card> control = records.ReadCards(
      "4I2,3I1", {"PRINT", "DISP", "ACC", "SPEC", "ECCEN", "VLTEST", "INCODE"});
  const int eccen = value(control[4]);
  const int incode = value(control[6]);
  const int ndf = value(records.ReadCards("2I2", {"NDF", "IFREQ"})[0]);
  records.ReadArray("7I4", "DF", ndf);
  records.ReadArray("8F10.4", "FL", ndf + 1);
  records.ReadCards("8F10.5", {"B", "XBAR", "LL", "D", "L", "A", "W1", "W2"});
  records.ReadCards("6F10.5,F9.2,F10.5", {"WT", "K1", "K2", "BETA2", "KT", "BETAT", "VORLAM", "G"});
  std::vector<deck::Card> body;
  switch (incode) {
    case 1: body = records.ReadCards("F10.5", {"FB"}); break;
    case 2: body = records.ReadCards("F10.5,I10,F10.2", {"FB", "INTDIM", "INTDEL"}); break;
    case 3:
      body = records.ReadCards("2F10.5,I10,F10.2", {"E", "ICONST", "INTDIM", "INTDEL"});
      break;
    default: body = records.ReadCards("F10.5,I10,F10.5", {"E", "INTDIM", "INTDEL"}); break;
  }
  if (incode >= 2) {
    const deck::Card& intdim_card = incode == 3 ? body[2] : body[1];
    const int intdim = value(intdim_card);
    records.ReadArray("8F10.5", "M", intdim);
    records.ReadArray("8F10.5", "W", intdim);
    if (incode == 4) records.ReadArray("8F10.5", "I", intdim);
  }
  if (eccen == 1) {
    records.ReadCards("5F10.5", {"R", "EPS1", "EPS2", "EPS3", "EPS4"});
    records.ReadCards("4F10.5", {"THETA1", "THETA2", "THETA3", "THETA4"});
  }
}

deck::ReaderOptions FlexReaderOptions() {
  deck::ReaderOptions options;
  options.fixed_layout = ReadFlexFixedRecords;
  return options;
}

// value must lie in `interval`, whose ends are written `symbolic` (e.g. "[0, LL]").
void CheckWithin(const deck::ValidatedDeck& v, const char* name, const Constraint& interval,
                 const std::string& symbolic) {
  const double value = v.Real(name);
  if (interval.Check(value).empty()) return;
  throw v.ValueError(name, 0,
                     "must be in " + symbolic + " = " + interval.Describe().substr(3) +
                         ", got " + deck::FormatNumber(value));
}

int FlagOr(const deck::ValidatedDeck& v, const char* name, int fallback,
           deck::InputEcho* defaults) {
  if (v.Has(name)) return static_cast<int>(v.Integer(name));
  defaults->values.push_back(v.DefaultValue(name, {static_cast<double>(fallback)}, 1.0));
  return fallback;
}

FlexInputs FromDeck(const deck::Deck& read) {
  deck::ValidatedDeck v = FlexSchema().Validate(read);
  FlexInputs in;
  in.title = v.title();
  in.deck_file = v.file();
  deck::InputEcho defaults;

  in.vltest = static_cast<int>(v.Integer("VLTEST"));
  v.SetQuantity("VORLAM", in.vltest == 1 ? Quantity::kSpeed : Quantity::kLengthInches);
  in.gravity_mps2 = v.Si("G", 0.0);
  const double g = in.gravity_mps2;

  // Table 5-1 and its cross-card ranges.
  const double ll = v.Real("LL");
  CheckWithin(v, "B", Constraint::InRange(0.0, ll), "[0, LL]");
  CheckWithin(v, "XBAR", Constraint::Interval(0.0, false, ll, false), "(0, LL)");
  CheckWithin(v, "D", Constraint::Interval(0.0, true, ll / 2.0, false), "[0, LL/2)");
  if (v.Real("WT") > 0.0 && !(v.Real("KT") > 0.0)) {
    throw v.ValueError("KT", 0,
                       "must be > 0 when WT > 0 (a hanging mass needs a spring), got " +
                           deck::FormatNumber(v.Real("KT")));
  }
  in.hanging_mass_position_m = v.Si("B", g);
  in.body_cg_position_m = v.Si("XBAR", g);
  in.body_length_m = v.Si("LL", g);
  in.truck_inset_m = v.Si("D", g);
  in.truck_wheelbase_m = v.Si("L", g);
  in.half_wheelbase_m = v.Si("A", g);
  in.truck_mass_kg = v.Si("W1", g);
  in.body_mass_kg = v.Si("W2", g);
  in.hanging_mass_kg = v.Si("WT", g);
  in.primary_stiffness_n_per_m = v.Si("K1", g);
  in.secondary_stiffness_n_per_m = v.Si("K2", g);
  in.secondary_damping_ratio = v.Si("BETA2", g);
  in.hanging_stiffness_n_per_m = v.Si("KT", g);
  in.hanging_damping_ratio = v.Si("BETAT", g);
  internal::CheckCarBodyMass(v, "W2", in.body_mass_kg, &in.warnings);
  internal::CheckTruckWheelbase(v, "L", in.truck_wheelbase_m, "2A", 2 * in.half_wheelbase_m,
                                &in.warnings);
  if (in.vltest == 1) {
    in.speed_mps = v.Si("VORLAM", g);
  } else {
    in.wavelength_m = v.Si("VORLAM", g);
  }

  // Table 5-2 by INCODE.
  in.incode = static_cast<int>(v.Integer("INCODE"));
  const std::set<std::string> used = BodyCardsOf(in.incode);
  const std::string with_incode = "with INCODE=" + std::to_string(in.incode);
  for (const deck::CheckedCard& card : v.cards()) {
    const bool is_body_card =
        std::find(std::begin(kBodyCards), std::end(kBodyCards), card.spec.name) !=
        std::end(kBodyCards);
    if (is_body_card && used.count(card.spec.name) == 0) {
      throw v.UnusedCard(card.spec.name, with_incode);
    }
  }
  for (const char* name : kBodyCards) {
    if (used.count(name) != 0 && !v.Has(name)) {
      throw v.MissingCard(name, "required " + with_incode);
    }
  }
  if (v.Has("FB")) in.bending_frequency_hz = v.Si("FB", g);
  if (v.Has("INTDIM")) {
    in.intdim = static_cast<int>(v.Integer("INTDIM"));
    in.intdel_m = v.Si("INTDEL", g);
    for (const char* name : {"M", "W", "I"}) {
      if (v.Has(name)) v.ExpectCount(name, static_cast<size_t>(in.intdim), "INTDIM");
    }
    in.mass_per_length_kg_per_m = v.SiValues("M", g);
    in.mode_shape = v.SiValues("W", g);
    if (v.Has("I")) in.area_inertia_table_m4 = v.SiValues("I", g);
  }
  if (v.Has("E")) in.youngs_modulus_pa = v.Si("E", g);
  if (v.Has("ICONST")) in.area_inertia_m4 = v.Si("ICONST", g);

  // Table 5-5 switches, then Table 5-4 by ECCEN.
  in.print = FlagOr(v, "PRINT", 0, &defaults) == 1;
  in.displacement = FlagOr(v, "DISP", 1, &defaults) == 1;
  in.acceleration = FlagOr(v, "ACC", 1, &defaults) == 1;
  in.spectra = FlagOr(v, "SPEC", 1, &defaults) == 1;
  in.eccentricity = FlagOr(v, "ECCEN", 0, &defaults) == 1;
  for (const deck::CheckedCard& card : v.cards()) {
    const bool is_eccentricity_card =
        std::find(std::begin(kEccentricityCards), std::end(kEccentricityCards),
                  card.spec.name) != std::end(kEccentricityCards);
    if (is_eccentricity_card && !in.eccentricity) {
      throw v.UnusedCard(card.spec.name, "with ECCEN=0");
    }
  }
  if (in.eccentricity) {
    for (const char* name : kEccentricityCards) {
      if (!v.Has(name)) throw v.MissingCard(name, "required with ECCEN=1");
    }
    in.wheel_radius_m = v.Si("R", g);
    for (size_t k = 0; k < 4; ++k) {
      in.eccentricity_ratio[k] = v.Si(kEccentricityCards[1 + k], g);
      in.eccentricity_phase_rad[k] = v.Si(kEccentricityCards[5 + k], g);
    }
  }

  in.frequencies_hz = deck::ReadFrequencies(v);
  in.random_track = internal::ReadRandomTrackCard(
      v, {psd::Irregularity::kVertical},
      in.vltest == 1 ? "" : "VLTEST = 1, not 2: VORLAM a speed, not a wavelength");

  in.echo = v.Echo(g);
  for (deck::InputValue& value : defaults.values) in.echo.values.push_back(std::move(value));
  return in;
}

}  // namespace

FlexInputs ReadFlexDeck(const std::filesystem::path& path) {
  return FromDeck(deck::ReadDeck(path, FlexReaderOptions()));
}

FlexInputs ParseFlexDeck(std::string_view text, const std::string& file_name,
                         const std::filesystem::path& base_dir) {
  return FromDeck(deck::ParseDeck(text, file_name, base_dir, FlexReaderOptions()));
}

}  // namespace railfreq::tsc
