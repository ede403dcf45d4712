#include "general_vehicle/internal/analysis_cards.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <utility>

#include <fmt/format.h>

#include "general_vehicle/internal/keyed_card.h"
#include "railfreq/analysis/critical_speed.h"
#include "railfreq/analysis/plausible_speed.h"
#include "railfreq/core/text.h"
#include "railfreq/deck/deck_error.h"
#include "railfreq/deck/field_value.h"
#include "railfreq/timesim/run_limits.h"
#include "railfreq/units/units.h"

namespace railfreq::general_vehicle::internal {
namespace {

using core::Lower;
using core::Upper;
using deck::Card;
using deck::DeckError;
using deck::Field;
using units::Quantity;

class TopLevelReader {
 public:
  explicit TopLevelReader(VehicleInputs* in) : in_(*in) {}

  void Read(const std::vector<Card>& top) {
    for (const Card& c : top) {
      if (c.name == "GRAVITY") in_.gravity_mps2 = Single(c, Quantity::kAcceleration, true);
    }
    std::set<std::string> seen_analysis;
    for (const Card& c : top) {
      if (!IsAnalysisCard(c.name)) continue;
      if (!seen_analysis.insert(c.name).second) {
        throw DeckError(c.where, c.name, "", "duplicate card");
      }
      ReadAnalysisCard(c);
    }
    CheckOutputTimes();
    for (const Card& c : top) {
      if (c.name == "RIDEPOINT") ParseRidePoint(c);
      if (c.name == "INITIAL") ParseInitial(c, &in_.timesim.initial);
      if (c.name == "STATIC") ParseInitial(c, &in_.static_state);
      if (c.name == "SECTION") ParseSection(c);
      if (c.name == "RAIL") ParseRail(c);
      if (c.name == "SPEEDPOINT") ParseSpeedPoint(c);
    }
  }

 private:
  void ReadAnalysisCard(const Card& c) {
    if (c.name == "SPEED") {
      in_.design_speed_mps = Single(c, Quantity::kSpeed, true);
      CheckPlausibleSpeed(c, c.fields[0], "value", in_.design_speed_mps);
    } else if (c.name == "THRESHOLD") {
      in_.damping_threshold = Single(c, Quantity::kDimensionless, false);
      if (!(std::abs(in_.damping_threshold) < 1.0)) {
        throw DeckError(c.fields[0].where, c.name, "value", "must be in (-1, 1)");
      }
    } else if (c.name == "TOLERANCE") {
      in_.tolerance_mps = Single(c, Quantity::kSpeed, true);
      in_.tolerance_where = c.fields[0].where;
    } else if (c.name == "EQUILIBRIUM") {
      if (c.fields.size() != 1 || !c.fields[0].key.empty()) {
        throw DeckError(c.where, c.name, "", "expects one value: ON or OFF");
      }
      const std::string v = Upper(c.fields[0].text);
      if (v != "ON" && v != "OFF" && v != "CHECK") {
        throw DeckError(c.fields[0].where, c.name, "value",
                        "must be ON (solve the static equilibrium under gravity), CHECK (take "
                        "the STATIC cards' state and report its residual) or OFF (no gravity, "
                        "no preload), got '" + c.fields[0].text + "'");
      }
      in_.static_equilibrium = v != "OFF";
      in_.equilibrium_check = v == "CHECK";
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
      ParseDuration(c);
    } else if (c.name == "OUTPUTSTEP") {
      ParseOutputStep(c);
    } else if (c.name == "SEED") {
      const double v = Single(c, Quantity::kDimensionless, false);
      if (!(v >= 0 && v == std::floor(v) && v < 9e15)) {
        throw DeckError(c.fields[0].where, c.name, "value", "the seed must be an integer >= 0");
      }
      in_.timesim.seed = static_cast<long>(v);
    } else if (c.name == "SHIFT") {
      ParseShift(c);
    } else if (c.name == "CURVE") {
      ParseCurve(c);
    } else if (c.name == "LAYOUT") {
      ParseLayout(c);
    } else if (c.name == "RAMP") {
      ParseRamp(c);
    } else if (c.name == "OCTAVE") {
      ParseOctave(c);
    }
  }

  KeyedCard Keyed(const Card& c, std::vector<std::string> keys) const {
    return KeyedCard(c, in_.units, in_.gravity_mps2, std::move(keys));
  }

  // DURATION t (s in both unit systems): finite, > 0.
  void ParseDuration(const Card& c) {
    in_.timesim.duration_s = Single(c, Quantity::kDimensionless, true);
    if (!std::isfinite(in_.timesim.duration_s)) {
      throw DeckError(c.fields[0].where, c.name, "value", "the duration must be finite");
    }
    duration_where_ = c.fields[0].where;
  }

  // OUTPUTSTEP dt (s in both unit systems): finite, > 0.
  void ParseOutputStep(const Card& c) {
    in_.timesim.output_step_s = Single(c, Quantity::kDimensionless, true);
    if (!std::isfinite(in_.timesim.output_step_s)) {
      throw DeckError(c.fields[0].where, c.name, "value", "the output step must be finite");
    }
    output_step_where_ = c.fields[0].where;
  }

  // DURATION / OUTPUTSTEP (default 0.002 s) output times against timesim::kMaxOutputTimes,
  // located at OUTPUTSTEP when it is given, else at DURATION.
  void CheckOutputTimes() const {
    const VehicleTimesimInput& t = in_.timesim;
    if (!(t.duration_s > 0.0)) return;
    const bool step_given = t.output_step_s > 0.0;
    const double step = step_given ? t.output_step_s : 0.002;
    const double count = t.duration_s / step;
    if (count <= timesim::kMaxOutputTimes) return;
    const std::string m = fmt::format(
        "DURATION {:.6g} s at an output step of {:.6g} s needs {:.3g} output times; the limit is "
        "{:.0e} (lengthen OUTPUTSTEP or shorten DURATION)", t.duration_s, step, count,
        timesim::kMaxOutputTimes);
    if (step_given) throw DeckError(output_step_where_, "OUTPUTSTEP", "value", m);
    throw DeckError(duration_where_, "DURATION", "value", m);
  }

  // SHIFT AMPLITUDE= START= LENGTH=
  void ParseShift(const Card& c) {
    const KeyedCard k = Keyed(c, {"AMPLITUDE", "START", "LENGTH"});
    if (!k.positional().empty()) {
      throw k.Error(*k.positional()[0], "value 1", "SHIFT takes AMPLITUDE= START= LENGTH= only");
    }
    VehicleTimesimInput& t = in_.timesim;
    t.shift_amplitude_m = k.Required("AMPLITUDE", Quantity::kLengthInches, "lateral shift");
    t.shift_start_m = k.RealOr("START", Quantity::kLengthInches, 0.0);
    t.shift_length_m = k.Required("LENGTH", Quantity::kLengthInches, "length of the shift");
    k.CheckNonNegative("START", t.shift_start_m);
    k.CheckPositive("LENGTH", t.shift_length_m);
    if (!(std::abs(t.shift_amplitude_m) <= timesim::kMaxShiftAmplitudeM)) {
      throw k.Error(*k.Find("AMPLITUDE"), "AMPLITUDE",
                    fmt::format("|AMPLITUDE| must be <= {:g} m (about ten flange clearances), got {}",
                                timesim::kMaxShiftAmplitudeM, k.Find("AMPLITUDE")->text));
    }
    if (!std::isfinite(t.shift_start_m) || !std::isfinite(t.shift_length_m)) {
      const char* key = std::isfinite(t.shift_start_m) ? "LENGTH" : "START";
      throw k.Error(*k.Find(key), key, fmt::format("must be finite, got {}", k.Find(key)->text));
    }
    t.has_shift = true;
    t.shift_where = c.where;
  }

  // SPEEDPOINT S= V= (repeatable): a point of the speed profile (track/speed_profile.h), S
  // (m or ft) increasing from card to card, V > 0 and plausible.
  void ParseSpeedPoint(const Card& c) {
    const KeyedCard k = Keyed(c, {"S", "V"});
    if (!k.positional().empty()) throw k.Error(*k.positional()[0], "value 1", "SPEEDPOINT takes S= V= only");
    const double s = k.Required("S", Quantity::kLengthFeet, "track position of the leading wheelset");
    const double v = k.Required("V", Quantity::kSpeed, "speed");
    if (!std::isfinite(s) || std::abs(s) > 1e7) {
      throw k.Error(*k.Find("S"), "S", "must be finite and within 10000 km, got " + k.Find("S")->text);
    }
    VehicleTimesimInput& t = in_.timesim;
    if (!t.speed_profile_s_m.empty() && !(s > t.speed_profile_s_m.back())) {
      throw k.Error(*k.Find("S"), "S",
                    fmt::format("must exceed the previous SPEEDPOINT's S = {:.6g} m (the points go along the track)",
                                t.speed_profile_s_m.back()));
    }
    k.CheckPositive("V", v);
    CheckPlausibleSpeed(c, *k.Find("V"), "V", v);
    t.speed_profile_s_m.push_back(s);
    t.speed_profile_v_mps.push_back(v);
    t.speed_profile_where = c.where;
  }

  // CURVE RADIUS= CANT= [RAILDISTANCE=]: a steady circular curve (vehicle_inputs.h).
  void ParseCurve(const Card& c) {
    const KeyedCard k = Keyed(c, {"RADIUS", "CANT", "RAILDISTANCE"});
    if (!k.positional().empty()) {
      throw k.Error(*k.positional()[0], "value 1", "CURVE takes RADIUS= CANT= RAILDISTANCE= only");
    }
    VehicleCurveInput& v = in_.curve;
    v.radius_m = k.Required("RADIUS", Quantity::kLengthFeet, "curve radius");
    v.cant_m = k.RealOr("CANT", Quantity::kLengthInches, 0.0);
    v.rail_distance_m = k.RealOr("RAILDISTANCE", Quantity::kLengthInches, 1.5);
    if (std::isnan(v.radius_m) || (!std::isinf(v.radius_m) && std::abs(v.radius_m) < 1.0)) {
      throw k.Error(*k.Find("RADIUS"), "RADIUS",
                    "must be at least 1 m in magnitude (+ left, - right), got " + k.Find("RADIUS")->text);
    }
    if (!(v.rail_distance_m >= 0.5 && v.rail_distance_m <= 3.0)) {
      throw k.Error(*k.Find("RAILDISTANCE"), "RAILDISTANCE", "must be between 0.5 and 3 m");
    }
    if (!(v.cant_m >= 0.0 && v.cant_m < 0.5 * v.rail_distance_m)) {
      throw k.Error(*k.Find("CANT"), "CANT", "must be >= 0 and below half the rail distance (a 30 degree cant)");
    }
    v.given = true;
    v.where = c.where;
  }

  // A file named on a card, relative to the card's own file.
  static std::string Resolve(const Card& c, const std::string& text) {
    const std::filesystem::path p(text);
    if (p.is_absolute()) return text;
    return (std::filesystem::path(c.where.file).parent_path() / p).string();
  }

  // LAYOUT [ROUNDING=] [RAILDISTANCE=] [START=] [FILE=] (vehicle_inputs.h).
  void ParseLayout(const Card& c) {
    const KeyedCard k = Keyed(c, {"ROUNDING", "RAILDISTANCE", "START", "FILE"});
    if (!k.positional().empty()) {
      throw k.Error(*k.positional()[0], "value 1", "LAYOUT takes ROUNDING= RAILDISTANCE= START= FILE= only");
    }
    VehicleLayoutInput& l = in_.layout;
    l.rounding_m = k.RealOr("ROUNDING", Quantity::kLengthInches, 2.0);
    l.rail_distance_m = k.RealOr("RAILDISTANCE", Quantity::kLengthInches, 1.5);
    l.start_m = k.RealOr("START", Quantity::kLengthFeet, 0.0);
    if (!(l.rounding_m >= 0.0 && l.rounding_m <= 100.0)) {
      throw k.Error(*k.Find("ROUNDING"), "ROUNDING", "must be between 0 and 100 m");
    }
    if (!(l.rail_distance_m > 0.5 && l.rail_distance_m <= 3.0)) {
      throw k.Error(*k.Find("RAILDISTANCE"), "RAILDISTANCE", "must be between 0.5 and 3 m");
    }
    if (!(std::abs(l.start_m) <= 1e6)) throw k.Error(*k.Find("START"), "START", "must be finite, |START| <= 1e6 m");
    if (const auto f = k.Text("FILE")) {
      l.file = Resolve(c, *f);
      l.file_where = k.Find("FILE")->where;
    }
    l.given = true;
    l.where = c.where;
  }

  // SECTION STRAIGHT|TRANSITION|CURVE LENGTH= [RADIUS=] [CANT=] (vehicle_inputs.h).
  void ParseSection(const Card& c) {
    const KeyedCard k = Keyed(c, {"LENGTH", "RADIUS", "CANT"});
    using Kind = VehicleLayoutInput::Section::Kind;
    if (k.positional().size() != 1) {
      throw k.CardError("expected the kind STRAIGHT, TRANSITION or CURVE, then LENGTH= [RADIUS=] [CANT=]");
    }
    const std::string kind = Upper(k.positional()[0]->text);
    VehicleLayoutInput::Section sec;
    sec.where = c.where;
    if (kind == "STRAIGHT") {
      sec.kind = Kind::kStraight;
    } else if (kind == "TRANSITION") {
      sec.kind = Kind::kTransition;
    } else if (kind == "CURVE") {
      sec.kind = Kind::kCurve;
    } else {
      throw k.Error(*k.positional()[0], "kind", "must be STRAIGHT, TRANSITION or CURVE, got '" + k.positional()[0]->text + "'");
    }
    sec.length_m = k.Required("LENGTH", Quantity::kLengthFeet, "section length");
    if (!(sec.length_m > 0.0 && sec.length_m <= 1e5)) {
      throw k.Error(*k.Find("LENGTH"), "LENGTH", "must be > 0 and at most 100 km");
    }
    if (sec.kind != Kind::kCurve) {
      for (const char* key : {"RADIUS", "CANT"}) {
        if (k.Find(key)) {
          throw k.Error(*k.Find(key), key, std::string("only a CURVE section has ") + key +
                                               " (a TRANSITION takes its ends from its neighbours)");
        }
      }
    } else {
      const double radius = k.Required("RADIUS", Quantity::kLengthFeet, "curve radius");
      if (std::isnan(radius) || std::isinf(radius) || std::abs(radius) < 1.0) {
        throw k.Error(*k.Find("RADIUS"), "RADIUS", "must be finite and at least 1 m in magnitude (+ left, - right), got " +
                                                       k.Find("RADIUS")->text);
      }
      sec.curvature_1_per_m = 1.0 / radius;
      sec.cant_m = k.RealOr("CANT", Quantity::kLengthInches, 0.0);
      if (!(sec.cant_m >= 0.0 && sec.cant_m < 0.5 * in_.layout.rail_distance_m)) {
        throw k.Error(*k.Find("CANT"), "CANT", "must be >= 0 and below half the rail distance (a 30 degree cant)");
      }
    }
    if (in_.layout.sections.size() >= 10000) throw k.CardError("more than 10000 sections");
    in_.layout.sections.push_back(sec);
    in_.layout.given = true;
  }

  // RAIL SIDE= DIRECTION= SHAPE= AMPLITUDE= START= LENGTH= [WAVELENGTH=], or RAIL FILE=.
  void ParseRail(const Card& c) {
    const KeyedCard k = Keyed(c, {"SIDE", "DIRECTION", "SHAPE", "AMPLITUDE", "START", "LENGTH", "WAVELENGTH", "FILE"});
    if (!k.positional().empty()) {
      throw k.Error(*k.positional()[0], "value 1", "RAIL takes SIDE= DIRECTION= SHAPE= AMPLITUDE= START= LENGTH= "
                                                   "WAVELENGTH=, or FILE= alone");
    }
    VehicleLayoutInput& l = in_.layout;
    l.given = true;
    if (const auto f = k.Text("FILE")) {
      if (!l.rail_file.empty()) throw k.Error(*k.Find("FILE"), "FILE", "a second RAIL FILE= (one rail table per deck)");
      l.rail_file = Resolve(c, *f);
      l.rail_file_where = k.Find("FILE")->where;
      return;
    }
    track::RailIrregularity r;
    auto choose = [&](const char* key, std::initializer_list<const char*> names, int* out) {
      const std::string text = Upper(k.RequiredText(key, "choice"));
      int i = 0;
      for (const char* n : names) {
        if (text == n) {
          *out = i;
          return;
        }
        ++i;
      }
      std::string list;
      for (const char* n : names) list += std::string(list.empty() ? "" : ", ") + n;
      throw k.Error(*k.Find(key), key, "must be one of " + list + ", got '" + k.Find(key)->text + "'");
    };
    int side = 0, dir = 0, shape = 0;
    choose("SIDE", {"LEFT", "RIGHT", "BOTH", "GAUGE"}, &side);
    choose("DIRECTION", {"LATERAL", "VERTICAL"}, &dir);
    choose("SHAPE", {"SINE", "DIP", "RAMP", "COSINE"}, &shape);
    r.rail = static_cast<track::RailSide>(side);
    r.direction = static_cast<track::RailDirection>(dir);
    r.shape = static_cast<track::IrregularityShape>(shape);
    r.amplitude_m = k.Required("AMPLITUDE", Quantity::kLengthInches, "amplitude");
    r.start_m = k.RealOr("START", Quantity::kLengthFeet, 0.0);
    r.length_m = k.Required("LENGTH", Quantity::kLengthFeet, "length");
    if (!(std::abs(r.amplitude_m) <= 0.1)) throw k.Error(*k.Find("AMPLITUDE"), "AMPLITUDE", "|AMPLITUDE| must be <= 0.1 m");
    if (!(std::abs(r.start_m) <= 1e6)) throw k.Error(*k.Find("START"), "START", "must be finite, |START| <= 1e6 m");
    if (!(r.length_m > 0.0 && r.length_m <= 1e6)) throw k.Error(*k.Find("LENGTH"), "LENGTH", "must be > 0 and <= 1e6 m");
    if (r.shape == track::IrregularityShape::kSine) {
      r.wavelength_m = k.Required("WAVELENGTH", Quantity::kLengthFeet, "wavelength of the sine");
      if (!(r.wavelength_m >= 0.1 && r.wavelength_m <= 1e4)) {
        throw k.Error(*k.Find("WAVELENGTH"), "WAVELENGTH", "must be between 0.1 m and 10 km");
      }
    } else if (k.Find("WAVELENGTH")) {
      throw k.Error(*k.Find("WAVELENGTH"), "WAVELENGTH", "only SHAPE=SINE has a wavelength");
    }
    if (l.rails.size() >= 10000) throw k.CardError("more than 10000 RAIL cards");
    l.rails.push_back(r);
    l.rails_where.push_back(c.where);
  }

  // RAMP [VMAX=] [VMIN=] [VUP=] [RATE=] [HOLD=] [DOWN=] [UP=] [SIGNAL=]: critical-speed ramps.
  void ParseRamp(const Card& c) {
    const KeyedCard k = Keyed(c, {"VMAX", "VMIN", "VUP", "RATE", "HOLD", "DOWN", "UP", "SIGNAL"});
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
    CheckRamp(k, r);
  }

  // The RAMP card's plausibility: speeds up to timesim::kMaxSpeedMps, finite values,
  // VMIN < VMAX and VUP < VMAX where both are given. The record sizes the rate and the hold
  // imply are checked by the critical ramp (studies/critical_ramp.h), which knows the step.
  void CheckRamp(const KeyedCard& k, const VehicleTimesimInput::Ramp& r) const {
    for (const auto& [key, v] : {std::pair{"VMAX", r.v_max_mps}, std::pair{"VMIN", r.v_min_mps},
                                 std::pair{"VUP", r.v_up_start_mps}}) {
      if (v && !(*v <= timesim::kMaxSpeedMps)) {
        throw k.Error(*k.Find(key), key,
                      fmt::format("{} ({:.4g} m/s) is beyond the plausibility limit of {:g} m/s",
                                  k.Find(key)->text, *v, timesim::kMaxSpeedMps));
      }
    }
    for (const auto& [key, v] : {std::pair{"RATE", r.rate_mps2}, std::pair{"HOLD", r.hold_s},
                                 std::pair{"DOWN", r.down_amplitude_m}, std::pair{"UP", r.up_amplitude_m}}) {
      if (v && !std::isfinite(*v)) {
        throw k.Error(*k.Find(key), key, fmt::format("must be finite, got {}", k.Find(key)->text));
      }
    }
    if (r.v_max_mps && r.v_min_mps && !(*r.v_min_mps < *r.v_max_mps)) {
      throw k.Error(*k.Find("VMIN"), "VMIN",
                    fmt::format("VMIN ({}) must be below VMAX ({})", k.Find("VMIN")->text, k.Find("VMAX")->text));
    }
    if (r.v_max_mps && r.v_up_start_mps && !(*r.v_up_start_mps < *r.v_max_mps)) {
      throw k.Error(*k.Find("VUP"), "VUP",
                    fmt::format("VUP ({}) must be below VMAX ({})", k.Find("VUP")->text, k.Find("VMAX")->text));
    }
  }

  // INITIAL dof value [dof value …]: initial displacements (m or rad) of named DOFs.
  // INITIAL and STATIC: pairs of BODY.axis (or a DOF name) and a value.
  void ParseInitial(const Card& c, std::vector<VehicleTimesimInput::Initial>* out) {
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
          rotation ? *v : units::ToSi(Quantity::kLengthInches, in_.units, *v, in_.gravity_mps2);
      if (!(std::abs(si) <= timesim::kMaxInitialDisplacement)) {
        throw DeckError(value.where, c.name, fmt::format("value {}", i + 2),
                        fmt::format("{:g} {} is beyond the plausibility limit of {:g} {} for an initial "
                                    "displacement", *v, rotation ? "rad" : units::DeckUnitName(Quantity::kLengthInches, in_.units),
                                    rotation ? timesim::kMaxInitialDisplacement
                                             : units::FromSi(Quantity::kLengthInches, in_.units,
                                                             timesim::kMaxInitialDisplacement,
                                                             in_.gravity_mps2),
                                    rotation ? "rad" : units::DeckUnitName(Quantity::kLengthInches, in_.units)));
      }
      out->push_back({name.text, si, name.where});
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
    const KeyedCard k = Keyed(c, {"BODY", "X", "Y", "Z"});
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
    return units::ToSi(q, in_.units, *v, in_.gravity_mps2);
  }

  // A speed above analysis::kMaxPlausibleSpeedMps (the field's own value, SI).
  void CheckPlausibleSpeed(const Card& c, const Field& f, const std::string& label,
                           double speed_mps) const {
    if (speed_mps <= analysis::kMaxPlausibleSpeedMps) return;
    throw DeckError(f.where, c.name, label,
                    fmt::format("{} is {:g} m/s, above the plausibility limit of {:g} m/s "
                                "({:g} km/h; the wheel-rail speed record is 159.7 m/s)",
                                f.text, speed_mps, analysis::kMaxPlausibleSpeedMps,
                                analysis::kMaxPlausibleSpeedMps * 3.6));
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
      v[i] = units::ToSi(Quantity::kSpeed, in_.units, *x, in_.gravity_mps2);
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
    CheckPlausibleSpeed(c, c.fields[1], "value 2", v[1]);
    in_.critical_min_mps = v[0];
    in_.critical_max_mps = v[1];
    in_.critical_step_mps = v[2];
    in_.has_critical_range = true;
    // The number of scan speeds, before anything is allocated for them.
    analysis::CriticalSpeedOptions o;
    o.v_min_mps = v[0];
    o.v_max_mps = v[1];
    o.v_step_mps = v[2];
    const double points = analysis::CriticalScanPointCount(o);
    const Field& step = c.fields.size() == 3 ? c.fields[2] : c.fields[1];
    in_.critical_step_where = step.where;
    if (points > analysis::kMaxCriticalScanPoints) {
      throw DeckError(step.where, c.name, "dV",
                      fmt::format("the step dV = {:g} m/s gives {:g} speeds from V1 to V2, above "
                                  "the limit of {:g} speeds: use a coarser step",
                                  v[2], points, analysis::kMaxCriticalScanPoints));
    }
  }

  VehicleInputs& in_;
  deck::SourceLocation duration_where_, output_step_where_;   // DURATION, OUTPUTSTEP values
};

}  // namespace

const std::vector<std::string>& TopLevelCardNames() {
  static const std::vector<std::string> names = {
      "GRAVITY", "EQUILIBRIUM", "SPEED", "CRITICAL", "THRESHOLD", "TOLERANCE", "FMAX",
      "PSD",     "PSDFREQ",   "PSDBAND",  "OCTAVE",    "RIDEPOINT",  "DURATION",
      "OUTPUTSTEP", "INITIAL", "SHIFT",   "SEED",      "RAMP", "STATIC", "CURVE", "LAYOUT", "SECTION", "RAIL",
      "SPEEDPOINT"};
  return names;
}

bool IsTopLevelOnly(const std::string& name) {
  const auto& names = TopLevelCardNames();
  return std::find(names.begin(), names.end(), name) != names.end();
}

bool IsAnalysisCard(const std::string& name) {
  return IsTopLevelOnly(name) && name != "RIDEPOINT" && name != "INITIAL" && name != "STATIC" &&
         name != "SECTION" && name != "RAIL" && name != "SPEEDPOINT";
}

void ReadTopLevelCards(const std::vector<Card>& top, VehicleInputs* in) {
  TopLevelReader(in).Read(top);
}

}  // namespace railfreq::general_vehicle::internal
