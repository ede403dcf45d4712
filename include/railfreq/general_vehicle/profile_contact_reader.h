#pragma once
/// The profile-contact settings of a deck (linearize::ProfileContactSettings), read one way
/// for LATERAL's cards (WPROF RPROF WPROFL RPROFL GAUGE CANT B2B LINEARISE YHAT KALKER,
/// tsc/lateral/lateral_deck.h) and the general deck's CONTACT TYPE=PROFILE fields (WPROF=
/// RPROF= WPROFL= RPROFL= GAUGE= CANT= B2B= METHOD= YHAT=, general_vehicle/vehicle_deck.h).
/// The deck supplies the values and locates the errors through a ProfileContactSource.
///   profiles  WPROF, RPROF (right; and left unless WPROFL, RPROFL), paths relative to
///             Directory(); "cannot read the wheel profile: file:line: message" at the path
///   CANT      N of 1:N, atan(1/N) (default 40; 0: the rail profile is inclined already)
///   GAUGE     track gauge (default 1.435 m); B2B back-to-back (default 1.360 m)
///   set-up    contact::WheelsetTrackSetup::IsValid, its reason at the value that makes the
///             set-up invalid (the radius, then CANT, GAUGE with a compatible B2B, B2B)
///   geometry  contact::ContactGeometry must locate the gauge points: its reason at the
///             profile concerned
///   method    TANGENT | KINEMATIC (default) | REGRESSION, any case
///   YHAT      ŷ of KINEMATIC and REGRESSION (default 3 mm, < 50 mm); an error with TANGENT
///   KALKER    factor on the creep coefficients (default 1)
#include <filesystem>
#include <string>

#include "railfreq/contact/profile.h"
#include "railfreq/deck/deck_error.h"
#include "railfreq/linearize/profile_contact_settings.h"
#include "railfreq/units/quantity.h"

namespace railfreq::general_vehicle {

/// The values a profile contact is read from.
enum class ProfileContactItem {
  kWheel, kRail, kWheelLeft, kRailLeft,   // profile paths
  kRadius,                                // nominal rolling radius (blamed by the set-up check)
  kGauge, kCant, kBackToBack, kMethod, kAmplitude, kKalker,
};

/// Where a deck keeps those values: LATERAL's cards or a CONTACT card's NAME= fields.
class ProfileContactSource {
 public:
  virtual ~ProfileContactSource() = default;
  virtual bool Has(ProfileContactItem item) const = 0;
  /// The text given for a path or the method.
  virtual std::string Text(ProfileContactItem item) const = 0;
  /// The value in SI, range-checked as the deck declares it; `fallback_si` when not given
  /// (a source may echo it as a default). `q`: the quantity of a length (unused otherwise).
  virtual double SiOr(ProfileContactItem item, units::Quantity q, double fallback_si) const = 0;
  /// The value as written, for messages.
  virtual std::string Written(ProfileContactItem item) const = 0;
  /// The directory relative paths of `item` are taken from: that of the file holding it.
  virtual std::filesystem::path Directory(ProfileContactItem item) const = 0;
  /// An error at the value of `item` (given).
  virtual deck::DeckError Error(ProfileContactItem item, const std::string& message) const = 0;
  /// An error of the set-up with no value given to blame.
  virtual deck::DeckError SetupError(const std::string& message) const = 0;
  /// YHAT given with TANGENT.
  virtual deck::DeckError AmplitudeWithTangent() const = 0;
  virtual units::UnitSystem units() const = 0;
  /// Echo hooks: a profile read; the method chosen (code 1 TANGENT, 2 KINEMATIC, 3 REGRESSION).
  virtual void ProfileRead(ProfileContactItem /*item*/, const contact::Profile& /*profile*/) const {}
  virtual void MethodChosen(int /*code*/, const char* /*name*/, bool /*given*/) const {}
};

/// Reads the settings; WPROF and RPROF must be given (the caller says how when not).
/// `nominal_radius_m`: the rolling radius at the profile origins, both wheels.
/// @throws deck::DeckError as listed above.
linearize::ProfileContactSettings ReadProfileContact(const ProfileContactSource& source,
                                                     double nominal_radius_m);

}  // namespace railfreq::general_vehicle
