/// FULL deck reader (TSC report §4.5, Tables 4-1 and 4-2).
///
/// FREE-FIELD CARDS (the default; one card per line, fields by blanks or commas, '$'
/// comments, see deck/reader.h). US units unless UNITS SI (SI column):
///   V      vehicle velocity                     mph        (m/s)    > 0   } exactly
///   LAMBDA wavelength of the track irregularity in         (m)      > 0   } one of these
///          (railfreq extension: constant-wavelength run, f = V/λ with λ fixed)
///   L      truck wheelbase                      ft         (m)      > 0
///   A2     vehicle wheelbase 2a                 ft         (m)      > 0
///   W1     truck weight (less wheelsets)        lb         (kg)     > 0
///   W2     car body weight                      lb         (kg)     > 0
///   K1     equalizer spring constant            lb/in      (N/m)    > 0
///   K2     bolster spring constant              lb/in      (N/m)    > 0
///   BETA   damping ratios, 1 to 7 values        1                   >= 0
///   RHO    centroidal radius of gyration, body  ft         (m)      > 0
///   I1     truck pitch inertia (optional; extension)  lb-in-s^2 (kg-m^2) > 0;
///          default m1·L²/12
///   G      acceleration of gravity (optional)  ft/s^2     (m/s^2)  > 0;
///          default 32.2 ft/s² = 386.4 in/s² (US), 9.80665 m/s² (SI)
///   N1     number of damping ratios (optional) 1..7; if given, must equal BETA's count
///   OPT1 OPT2 OPT3  plot displacement / acceleration / acceleration spectra
///          (optional logicals, default T); PRINT  print M, C, K and solutions (default F)
///   PSD    track spectrum spec (optional, railfreq extension): the response to random
///          vertical track, e.g. ERRI:high, FRA:4 (psd/track_spectrum_spec.h); needs V
///   frequencies: either NDF IFREQ DF FL (Table 4-2) or FREQ f_low f_high n [...]
///          (deck/frequency_cards.h states the reading of IFREQ).
/// Logical values: T F TRUE FALSE .TRUE. .FALSE. 1 0.
///
/// FORMAT FIXED CARD GROUPING (railfreq's choice; Volume II of the report, which gave the
/// card-by-card layout, is lost). After `FORMAT FIXED` (TITLE, UNITS, PARAM may precede
/// it), these records are read in order with the formats of Tables 4-1 and 4-2:
///   record 1   NDF IFREQ N1              3I2
///   record 2   DF(1..NDF)                7I4
///   record 3   FL(1..NDF+1)              8F10.4
///   record 4   V L A2                    3F7.3
///   record 5   W1 W2 K1 K2 RHO           5F12.4
///   record 6   BETA(1..N1)               7F10.4
///   record 7   OPT1 OPT2 OPT3 PRINT      4L6
/// Free-field cards may follow the last record (e.g. the optional I1 or G); LAMBDA cannot
/// be used with FORMAT FIXED because record 4 always gives V.
#include "railfreq/tsc/full/full_deck.h"

#include <utility>

#include "tsc/internal/deck_gravity.h"
#include "tsc/internal/plausibility.h"
#include "railfreq/deck/frequency_cards.h"
#include "railfreq/deck/reader.h"
#include "railfreq/deck/schema.h"
#include "railfreq/units/units.h"

namespace railfreq::tsc {
namespace {

using deck::Constraint;
using deck::FieldType;
using units::Quantity;

const deck::Schema& FullSchema() {
  static const deck::Schema schema = [] {
    deck::Schema s;
    s.Add("V", "Vehicle velocity", FieldType::kReal, Quantity::kSpeed)
        .Constrain(Constraint::Positive())
        .Optional()
        .Format("F7.3");
    s.Add("LAMBDA", "Wavelength of track irregularity (constant-wavelength run)",
          FieldType::kReal, Quantity::kLengthInches)
        .Constrain(Constraint::Positive())
        .Optional();
    s.Add("L", "Truck wheelbase", FieldType::kReal, Quantity::kLengthFeet)
        .Constrain(Constraint::Positive())
        .Format("F7.3");
    s.Add("A2", "Vehicle wheelbase (2a)", FieldType::kReal, Quantity::kLengthFeet)
        .Constrain(Constraint::Positive())
        .Format("F7.3");
    s.Add("W1", "Truck weight (less wheelsets)", FieldType::kReal, Quantity::kWeight)
        .Constrain(Constraint::Positive())
        .Format("F12.4");
    s.Add("W2", "Car body weight", FieldType::kReal, Quantity::kWeight)
        .Constrain(Constraint::Positive())
        .Format("F12.4");
    s.Add("K1", "Equalizer spring constant", FieldType::kReal, Quantity::kStiffness)
        .Constrain(Constraint::Positive())
        .Format("F12.4");
    s.Add("K2", "Bolster spring constant", FieldType::kReal, Quantity::kStiffness)
        .Constrain(Constraint::Positive())
        .Format("F12.4");
    s.Add("BETA", "Damping ratio (secondary suspension)", FieldType::kReal)
        .Count(1, 7)
        .Constrain(Constraint::NonNegative())
        .Format("7F10.4");
    s.Add("RHO", "Centroidal radius of gyration of car body", FieldType::kReal,
          Quantity::kLengthFeet)
        .Constrain(Constraint::Positive())
        .Format("F12.4");
    s.Add("I1", "Truck pitch moment of inertia", FieldType::kReal, Quantity::kMomentOfInertia)
        .Constrain(Constraint::Positive())
        .Optional();
    s.Add("G", "Acceleration of gravity", FieldType::kReal, Quantity::kAcceleration)
        .Constrain(Constraint::Positive())
        .Optional();
    deck::AddFrequencyCards(&s);
    s.Add("N1", "Number of damping ratios considered", FieldType::kInteger)
        .Constrain(Constraint::InRange(1, 7))
        .Optional()
        .Format("I2");
    s.Add("OPT1", "Plot displacement responses", FieldType::kLogical).Optional().Format("L6");
    s.Add("OPT2", "Plot acceleration responses", FieldType::kLogical).Optional().Format("L6");
    s.Add("OPT3", "Plot acceleration spectra", FieldType::kLogical).Optional().Format("L6");
    s.Add("PRINT", "Print M, C, K and the solution vectors", FieldType::kLogical)
        .Optional()
        .Format("L6");
    s.Add("PSD", "Track spectrum for the random response (e.g. ERRI:high, FRA:4)", FieldType::kText)
        .Optional();
    return s;
  }();
  return schema;
}

// The FORMAT FIXED records of the header comment. Counts read from a record (NDF, N1) are
// validated before they size the next READ, so their errors read as in free field.
void ReadFullFixedRecords(deck::FixedRecordReader& records) {
  const deck::Schema& schema = FullSchema();
  const std::vector<deck::Card> counts = records.ReadCards("3I2", {"NDF", "IFREQ", "N1"});
  const int ndf = static_cast<int>(schema.Check(counts[0]).numbers[0]);
  const int n1 = static_cast<int>(schema.Check(counts[2]).numbers[0]);
  records.ReadArray("7I4", "DF", ndf);
  records.ReadArray("8F10.4", "FL", ndf + 1);
  records.ReadCards("3F7.3", {"V", "L", "A2"});
  records.ReadCards("5F12.4", {"W1", "W2", "K1", "K2", "RHO"});
  records.ReadArray("7F10.4", "BETA", n1);
  records.ReadCards("4L6", {"OPT1", "OPT2", "OPT3", "PRINT"});
}

deck::ReaderOptions FullReaderOptions() {
  deck::ReaderOptions options;
  options.fixed_layout = ReadFullFixedRecords;
  return options;
}

bool LogicalOr(const deck::ValidatedDeck& v, const char* name, bool fallback,
               deck::InputEcho* defaults) {
  if (v.Has(name)) return v.Logical(name);
  defaults->values.push_back(v.DefaultValue(name, {fallback ? 1.0 : 0.0}, 1.0));
  return fallback;
}

FullInputs FromDeck(const deck::Deck& read) {
  const deck::ValidatedDeck v = FullSchema().Validate(read);
  FullInputs in;
  in.title = v.title();
  in.deck_file = v.file();
  deck::InputEcho defaults;

  // Gravity first: weights need it.
  in.gravity_mps2 = internal::DeckGravity(v, Quantity::kAcceleration, &defaults);
  const double g = in.gravity_mps2;

  if (v.Has("V") && v.Has("LAMBDA")) throw v.ConflictError("V", "LAMBDA");
  if (v.Has("V")) {
    in.constant_speed = true;
    in.speed_mps = v.Si("V", g);
  } else if (v.Has("LAMBDA")) {
    in.constant_speed = false;
    in.wavelength_m = v.Si("LAMBDA", g);
  } else {
    throw v.MissingCard("V", "give V (constant speed) or LAMBDA (constant wavelength)");
  }

  in.truck_wheelbase_m = v.Si("L", g);
  in.vehicle_wheelbase_m = v.Si("A2", g);
  in.truck_mass_kg = v.Si("W1", g);
  in.body_mass_kg = v.Si("W2", g);
  in.primary_stiffness_n_per_m = v.Si("K1", g);
  in.secondary_stiffness_n_per_m = v.Si("K2", g);
  in.damping_ratios = v.SiValues("BETA", g);
  in.body_radius_of_gyration_m = v.Si("RHO", g);
  internal::CheckCarBodyMass(v, "W2", in.body_mass_kg, &in.warnings);
  internal::CheckTruckWheelbase(v, "L", in.truck_wheelbase_m, "A2", in.vehicle_wheelbase_m,
                                &in.warnings);

  const double beta_count = static_cast<double>(in.damping_ratios.size());
  if (v.Has("N1")) {
    if (v.Real("N1") != beta_count) {
      throw v.ValueError("N1", 0,
                         "must equal the number of BETA values, " +
                             deck::FormatNumber(beta_count) + ", got " +
                             deck::FormatNumber(v.Real("N1")));
    }
  } else {
    defaults.values.push_back(v.DefaultValue("N1", {beta_count}, g));
  }

  if (v.Has("I1")) {
    in.truck_pitch_inertia_kg_m2 = v.Si("I1", g);
    in.truck_pitch_inertia_given = true;
  } else {
    // Slender-rod default m1·L²/12 (no car-body response depends on it).
    in.truck_pitch_inertia_kg_m2 =
        in.truck_mass_kg * in.truck_wheelbase_m * in.truck_wheelbase_m / 12.0;
    in.truck_pitch_inertia_given = false;
    defaults.values.push_back(v.DefaultValue(
        "I1",
        {units::FromSi(Quantity::kMomentOfInertia, v.units(), in.truck_pitch_inertia_kg_m2, g)},
        g));
  }

  in.frequencies_hz = deck::ReadFrequencies(v);

  in.plot_displacement = LogicalOr(v, "OPT1", true, &defaults);
  in.plot_acceleration = LogicalOr(v, "OPT2", true, &defaults);
  in.plot_spectra = LogicalOr(v, "OPT3", true, &defaults);
  in.print = LogicalOr(v, "PRINT", false, &defaults);
  if (v.Has("PSD")) {
    if (!in.constant_speed) {
      throw v.CardError("PSD", "a random response needs a constant speed V (not LAMBDA)");
    }
    in.psd_spec = v.Get("PSD").texts.at(0);
    in.psd_where = v.Get("PSD").value_where.at(0);
  }

  in.echo = v.Echo(g);
  for (deck::InputValue& value : defaults.values) in.echo.values.push_back(std::move(value));
  return in;
}

}  // namespace

FullInputs ReadFullDeck(const std::filesystem::path& path) {
  return FromDeck(deck::ReadDeck(path, FullReaderOptions()));
}

FullInputs ParseFullDeck(std::string_view text, const std::string& file_name,
                         const std::filesystem::path& base_dir) {
  return FromDeck(deck::ParseDeck(text, file_name, base_dir, FullReaderOptions()));
}

}  // namespace railfreq::tsc
