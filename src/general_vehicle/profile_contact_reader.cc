#include "railfreq/general_vehicle/profile_contact_reader.h"

#include <array>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "railfreq/contact/contact_geometry.h"
#include "railfreq/contact/profile_error.h"
#include "railfreq/contact/profile_io.h"
#include "railfreq/core/text.h"
#include "railfreq/units/units.h"

namespace railfreq::general_vehicle {
namespace {

namespace fs = std::filesystem;
using Item = ProfileContactItem;
using units::Quantity;

constexpr double kDefaultGaugeM = 1.435;
constexpr double kDefaultCant = 40.0;
constexpr double kDefaultBackToBackM = 1.360;
constexpr double kDefaultAmplitudeM = 3e-3;
constexpr double kMaxAmplitudeM = 0.05;   // QuasiLinearContactOptions: ŷ in (0, 50 mm)

contact::Profile ReadProfile(const ProfileContactSource& source, Item item,
                             contact::ProfileKind kind) {
  const fs::path path = (source.Directory(item) / fs::path(source.Text(item))).lexically_normal();
  auto error = [&](const std::string& message) {
    return source.Error(item, std::string("cannot read the ") + contact::ToString(kind) +
                                  " profile: " + message);
  };
  contact::Profile profile;
  try {
    profile = contact::ReadProfile(path, kind);
  } catch (const contact::ProfileError& e) {
    // file[:line[:column]] as in ProfileError::what(), inside the deck card's message.
    std::string where = e.file();
    if (e.line() > 0) where += ":" + std::to_string(e.line());
    if (e.line() > 0 && e.column() > 0) where += ":" + std::to_string(e.column());
    throw error(where + ": " + e.message());
  } catch (const std::invalid_argument& e) {
    throw error(path.string() + ": " + e.what());
  }
  source.ProfileRead(item, profile);
  return profile;
}

// WheelsetTrackSetup::IsValid, its reason reported at the value whose value makes the
// set-up invalid: the values are set one at a time onto a valid default set-up (the radius,
// then CANT, then GAUGE with a compatible back-to-back, then B2B).
void CheckSetup(const ProfileContactSource& source, contact::WheelsetTrackSetup setup,
                double inclination, double gauge, double back_to_back) {
  std::string why;
  auto check = [&](Item item, Item fallback) {
    if (setup.IsValid(&why)) return;
    if (source.Has(item)) throw source.Error(item, why);
    if (source.Has(fallback)) throw source.Error(fallback, why);
    throw source.SetupError(why);
  };
  check(Item::kRadius, Item::kRadius);
  setup.rail_inclination_rad = inclination;
  check(Item::kCant, Item::kCant);
  setup.track_gauge_m = gauge;
  setup.back_to_back_m = 0.75 * gauge;
  check(Item::kGauge, Item::kBackToBack);
  setup.back_to_back_m = back_to_back;
  check(Item::kBackToBack, Item::kGauge);
}

// contact::ContactGeometry places the rails by their gauge points; a profile that does not
// reach the measuring depth on its gauge side is an error at its path.
void CheckGeometry(const ProfileContactSource& source, const contact::WheelsetTrackSetup& setup) {
  try {
    const contact::ContactGeometry geometry(setup);
  } catch (const std::invalid_argument& e) {
    const std::string message = e.what();
    const bool left = message.rfind("left ", 0) == 0;
    const bool wheel =
        message.rfind("left wheel", 0) == 0 || message.rfind("right wheel", 0) == 0;
    const Item item = wheel ? (left && source.Has(Item::kWheelLeft) ? Item::kWheelLeft : Item::kWheel)
                            : (left && source.Has(Item::kRailLeft) ? Item::kRailLeft : Item::kRail);
    throw source.Error(item, message);
  }
}

linearize::ContactLinearisation Method(const ProfileContactSource& source) {
  struct Choice {
    const char* name;
    linearize::ContactLinearisation method;
  };
  static constexpr std::array<Choice, 3> kChoices = {{
      {"TANGENT", linearize::ContactLinearisation::kTangent},
      {"KINEMATIC", linearize::ContactLinearisation::kKinematicConicity},
      {"REGRESSION", linearize::ContactLinearisation::kRegressionConicity},
  }};
  int index = 1;  // KINEMATIC
  const bool given = source.Has(Item::kMethod);
  if (given) {
    const std::string text = core::Upper(source.Text(Item::kMethod));
    index = -1;
    for (int k = 0; k < static_cast<int>(kChoices.size()); ++k) {
      if (text == kChoices[k].name) index = k;
    }
    if (index < 0) {
      throw source.Error(Item::kMethod, "expected TANGENT, KINEMATIC or REGRESSION, got '" +
                                            source.Text(Item::kMethod) + "'");
    }
  }
  source.MethodChosen(index + 1, kChoices[index].name, given);
  return kChoices[index].method;
}

}  // namespace

linearize::ProfileContactSettings ReadProfileContact(const ProfileContactSource& source,
                                                     double nominal_radius_m) {
  linearize::ProfileContactSettings pc;
  contact::WheelsetTrackSetup& setup = pc.setup;
  setup.wheel_right = ReadProfile(source, Item::kWheel, contact::ProfileKind::kWheel);
  setup.rail_right = ReadProfile(source, Item::kRail, contact::ProfileKind::kRail);
  setup.wheel_left = source.Has(Item::kWheelLeft)
                         ? ReadProfile(source, Item::kWheelLeft, contact::ProfileKind::kWheel)
                         : setup.wheel_right;
  setup.rail_left = source.Has(Item::kRailLeft)
                        ? ReadProfile(source, Item::kRailLeft, contact::ProfileKind::kRail)
                        : setup.rail_right;
  setup.nominal_radius_left_m = nominal_radius_m;
  setup.nominal_radius_right_m = nominal_radius_m;
  const double cant = source.SiOr(Item::kCant, Quantity::kDimensionless, kDefaultCant);
  const double inclination = cant > 0.0 ? std::atan(1.0 / cant) : 0.0;
  const double gauge = source.SiOr(Item::kGauge, Quantity::kLengthInches, kDefaultGaugeM);
  const double back_to_back =
      source.SiOr(Item::kBackToBack, Quantity::kLengthInches, kDefaultBackToBackM);
  CheckSetup(source, setup, inclination, gauge, back_to_back);
  setup.rail_inclination_rad = inclination;
  setup.track_gauge_m = gauge;
  setup.back_to_back_m = back_to_back;
  CheckGeometry(source, setup);

  pc.method = Method(source);
  if (pc.method == linearize::ContactLinearisation::kTangent) {
    if (source.Has(Item::kAmplitude)) throw source.AmplitudeWithTangent();
  } else {
    pc.amplitude_m = source.SiOr(Item::kAmplitude, Quantity::kLengthInches, kDefaultAmplitudeM);
    if (!(pc.amplitude_m < kMaxAmplitudeM)) {
      const Quantity q = Quantity::kLengthInches;
      // Gravity does not enter a length conversion.
      throw source.Error(Item::kAmplitude,
                         fmt::format("must be < {:.5g} {} (50 mm), got {}",
                                     units::FromSi(q, source.units(), kMaxAmplitudeM, 1.0),
                                     units::DeckUnitName(q, source.units()),
                                     source.Written(Item::kAmplitude)));
    }
  }
  pc.kalker_factor = source.SiOr(Item::kKalker, Quantity::kDimensionless, 1.0);
  return pc;
}

}  // namespace railfreq::general_vehicle
