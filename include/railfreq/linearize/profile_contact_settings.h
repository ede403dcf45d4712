#pragma once
/// The wheel–rail contact of a wheelset given by profiles, as a deck describes it: the
/// wheelset–track set-up (profiles, gauge, rail inclination, back-to-back, nominal radii)
/// and how linearize::QuasiLineariseContact linearises it. Read by the profile-contact
/// cards of LATERAL and the general deck's CONTACT TYPE=PROFILE
/// (general_vehicle/profile_contact_reader.h).
#include "railfreq/contact/contact_geometry.h"
#include "railfreq/linearize/quasi_linear_contact.h"

namespace railfreq::linearize {

struct ProfileContactSettings {
  contact::WheelsetTrackSetup setup;   ///< profiles read, gauge, cant, back-to-back, nominal radii
  ContactLinearisation method = ContactLinearisation::kKinematicConicity;
  double amplitude_m = 3e-3;           ///< ŷ of KINEMATIC and REGRESSION, m
  double kalker_factor = 1.0;          ///< factor on the creep coefficients (LATERAL's KALKER)
};

}  // namespace railfreq::linearize
