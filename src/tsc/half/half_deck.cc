// HALF deck reader (cards in tsc/half/half_deck.h).
#include "railfreq/tsc/half/half_deck.h"

#include <utility>

#include "tsc/internal/deck_gravity.h"
#include "tsc/internal/plausibility.h"
#include "tsc/internal/random_track_cards.h"
#include "railfreq/deck/frequency_cards.h"
#include "railfreq/deck/reader.h"
#include "railfreq/deck/schema.h"

namespace railfreq::tsc {
namespace {

using deck::Constraint;
using deck::FieldType;
using units::Quantity;

const deck::Schema& HalfSchema() {
  static const deck::Schema schema = [] {
    deck::Schema s;
    auto positive = [&](const char* name, const char* description, Quantity q) {
      s.Add(name, description, FieldType::kReal, q).Constrain(Constraint::Positive());
    };
    s.Add("K", "Foundation stiffness per unit track length", FieldType::kReal, Quantity::kPressure)
        .Constrain(Constraint::Positive())
        .Optional();
    positive("K1", "Secondary suspension spring constant", Quantity::kStiffness);
    positive("K2", "Primary suspension spring constant", Quantity::kStiffness);
    positive("W1", "Half-car body weight", Quantity::kWeight);
    positive("W2", "Truck weight", Quantity::kWeight);
    positive("W", "Wheelset weight", Quantity::kWeight);
    positive("RHOT", "Single rail weight per unit length", Quantity::kWeightPerYard);
    positive("I", "Single rail area moment of inertia", Quantity::kAreaMomentOfInertia);
    positive("E", "Young's modulus for steel rail", Quantity::kPressure);
    s.Add("V", "Velocity of car", FieldType::kReal, Quantity::kSpeed)
        .Constrain(Constraint::Positive())
        .Optional();
    s.Add("LAMBDA", "Wavelength of track irregularity", FieldType::kReal, Quantity::kLengthFeet)
        .Constrain(Constraint::Positive())
        .Optional();
    s.Add("IFV", "Selects wavelength (1) or velocity (2)", FieldType::kInteger)
        .Constrain(Constraint::InRange(1, 2))
        .Optional();
    positive("L", "Truck wheel base", Quantity::kLengthInches);
    s.Add("BETA", "Vehicle damping ratio", FieldType::kReal).Constrain(Constraint::NonNegative());
    s.Add("ZETA", "Track damping ratio", FieldType::kReal).Constrain(Constraint::NonNegative()).Optional();
    s.Add("TRACKMODEL", "Track model: 1 continuous foundation (the report's), 2 discrete supports (FE)",
          FieldType::kInteger)
        .Constrain(Constraint::InRange(1, 2))
        .Optional();
    s.Add("KPAD", "Rail pad stiffness per support (TRACKMODEL 2)", FieldType::kReal, Quantity::kStiffness)
        .Constrain(Constraint::Positive())
        .Optional();
    s.Add("CPAD", "Rail pad damping per support (TRACKMODEL 2)", FieldType::kReal, Quantity::kDamping)
        .Constrain(Constraint::NonNegative())
        .Optional();
    s.Add("KBALLAST", "Ballast stiffness per support and rail (TRACKMODEL 2)", FieldType::kReal,
          Quantity::kStiffness)
        .Constrain(Constraint::Positive())
        .Optional();
    s.Add("CBALLAST", "Ballast damping per support and rail (TRACKMODEL 2)", FieldType::kReal,
          Quantity::kDamping)
        .Constrain(Constraint::NonNegative())
        .Optional();
    s.Add("WT", "Weight of a tie", FieldType::kReal, Quantity::kWeight)
        .Constrain(Constraint::NonNegative());
    positive("LT", "Tie spacing", Quantity::kLengthInches);
    s.Add("G", "Acceleration of gravity", FieldType::kReal, Quantity::kAccelerationInches)
        .Constrain(Constraint::Positive())
        .Optional();
    s.Add("A2", "Truck centre distance (full-car extension)", FieldType::kReal,
          Quantity::kLengthInches)
        .Constrain(Constraint::Positive())
        .Optional();
    s.Add("RHO", "Car body radius of gyration in pitch (full-car extension)", FieldType::kReal,
          Quantity::kLengthInches)
        .Constrain(Constraint::Positive())
        .Optional();
    deck::AddFrequencyCards(&s);
    internal::AddRandomTrackCards(&s);
    s.Add("PRINT", "Print M, C, K and the solution vectors", FieldType::kLogical).Optional();
    return s;
  }();
  return schema;
}

HalfInputs FromDeck(const deck::Deck& read) {
  const deck::ValidatedDeck v = HalfSchema().Validate(read);
  HalfInputs in;
  in.title = v.title();
  in.deck_file = v.file();
  deck::InputEcho defaults;
  in.gravity_mps2 = internal::DeckGravity(v, Quantity::kAccelerationInches, &defaults);
  const double g = in.gravity_mps2;

  if (v.Has("V") && v.Has("LAMBDA")) throw v.ConflictError("V", "LAMBDA");
  if (!v.Has("V") && !v.Has("LAMBDA")) {
    throw v.MissingCard("V", "give V (IFV 2, constant speed) or LAMBDA (IFV 1, constant wavelength)");
  }
  in.constant_speed = v.Has("V");
  if (v.Has("IFV")) {
    const long ifv = v.Integer("IFV");
    if ((ifv == 2) != in.constant_speed) {
      throw v.ValueError("IFV", 0,
                         in.constant_speed ? "is 1 (wavelength) but the deck gives V, not LAMBDA"
                                           : "is 2 (velocity) but the deck gives LAMBDA, not V");
    }
  } else {
    defaults.values.push_back(v.DefaultValue("IFV", {in.constant_speed ? 2.0 : 1.0}, g));
  }
  if (in.constant_speed) {
    in.speed_mps = v.Si("V", g);
  } else {
    in.wavelength_m = v.Si("LAMBDA", g);
  }
  in.track_model = v.Has("TRACKMODEL") ? static_cast<int>(v.Integer("TRACKMODEL")) : 1;
  if (!v.Has("TRACKMODEL")) defaults.values.push_back(v.DefaultValue("TRACKMODEL", {1.0}, g));
  if (in.track_model == 1) {
    for (const char* name : {"K", "ZETA"}) {
      if (!v.Has(name)) throw v.MissingCard(name);
    }
    for (const char* name : {"KPAD", "CPAD", "KBALLAST", "CBALLAST"}) {
      if (v.Has(name)) throw v.UnusedCard(name, "with TRACKMODEL 1 (continuous foundation K, ZETA)");
    }
    in.foundation_stiffness_n_per_m2 = v.Si("K", g);
    in.track_damping_ratio = v.Si("ZETA", g);
  } else {
    for (const char* name : {"K", "ZETA"}) {
      if (v.Has(name)) throw v.UnusedCard(name, "with TRACKMODEL 2 (discrete supports: KPAD, KBALLAST)");
    }
    for (const char* name : {"KPAD", "KBALLAST"}) {
      if (!v.Has(name)) throw v.MissingCard(name, "TRACKMODEL 2 needs it");
    }
    in.pad_stiffness_n_per_m = v.Si("KPAD", g);
    in.ballast_stiffness_n_per_m = v.Si("KBALLAST", g);
    in.pad_damping_ns_per_m = v.Has("CPAD") ? v.Si("CPAD", g) : 0.0;
    in.ballast_damping_ns_per_m = v.Has("CBALLAST") ? v.Si("CBALLAST", g) : 0.0;
  }
  in.secondary_stiffness_n_per_m = v.Si("K1", g);
  in.primary_stiffness_n_per_m = v.Si("K2", g);
  in.half_body_mass_kg = v.Si("W1", g);
  in.truck_mass_kg = v.Si("W2", g);
  internal::CheckCarBodyMass(v, "W1", 2 * in.half_body_mass_kg, &in.warnings);  // half car
  in.wheelset_mass_kg = v.Si("W", g);
  in.rail_mass_per_length_kg_per_m = v.Si("RHOT", g);
  in.rail_area_moment_m4 = v.Si("I", g);
  in.youngs_modulus_pa = v.Si("E", g);
  in.wheelbase_m = v.Si("L", g);
  in.vehicle_damping_ratio = v.Si("BETA", g);
  in.tie_mass_kg = v.Si("WT", g);
  in.tie_spacing_m = v.Si("LT", g);
  if (v.Has("A2") != v.Has("RHO")) {
    const char* given = v.Has("A2") ? "A2" : "RHO";
    const char* missing = v.Has("A2") ? "RHO" : "A2";
    throw v.MissingCard(missing, std::string("the full-car extension needs A2 and RHO together (") +
                                     given + " is given)");
  }
  if (v.Has("A2")) {
    in.full_car = true;
    in.truck_centres_m = v.Si("A2", g);
    in.body_radius_of_gyration_m = v.Si("RHO", g);
    if (!(in.truck_centres_m > in.wheelbase_m)) {
      throw v.ValueError("A2", 0, "the truck centres must be further apart than the wheelbase L");
    }
  }
  in.frequencies_hz = deck::ReadFrequencies(v);
  in.random_track = internal::ReadRandomTrackCard(
      v, {psd::Irregularity::kVertical},
      in.constant_speed ? "" : "give V (IFV 2), not LAMBDA");
  if (v.Has("PRINT")) {
    in.print = v.Logical("PRINT");
  } else {
    defaults.values.push_back(v.DefaultValue("PRINT", {0.0}, g));
  }
  in.echo = v.Echo(g);
  for (deck::InputValue& value : defaults.values) in.echo.values.push_back(std::move(value));
  return in;
}

}  // namespace

HalfInputs ReadHalfDeck(const std::filesystem::path& path) { return FromDeck(deck::ReadDeck(path)); }

HalfInputs ParseHalfDeck(std::string_view text, const std::string& file_name,
                         const std::filesystem::path& base_dir) {
  return FromDeck(deck::ParseDeck(text, file_name, base_dir));
}

}  // namespace railfreq::tsc
