#pragma once
/// The general 3-D vehicle deck (railfreq-stability, railfreq-sweep). Free-field cards in
/// the reader's grammar (deck/reader.h: TITLE, UNITS, INCLUDE, PARAM anywhere, '$', '&');
/// each element card names itself and takes NAME=value fields. UNITS SI (recommended):
/// m, kg, kg·m², N/m, N·s/m, N·m/rad, N·m·s/rad, m/s. UNITS US (the default of the
/// reader): lengths and positions in inches, masses as weights in lb, lb/in, lb·s/in,
/// in·lb/rad, in·lb·s/rad, lb·in·s², speeds in mph.
///
/// Analysis cards (top level, each at most once, all optional):
///   GRAVITY g                    acceleration of gravity (SI m/s², US ft/s²; 9.81 m/s²)
///   SPEED V                      design speed: the eigenvalue table is given there
///   CRITICAL V1 V2 [dV]          critical-speed scan range and step (default dV 1 m/s)
///   THRESHOLD ζ*                 damping-ratio threshold of the critical speed (default 0)
///   TOLERANCE dV                 width of the final critical-speed bracket (default 0.01 m/s)
///   FMAX f                       highest damped frequency (Hz) of the modes tracked for the
///                                critical speed and minimum damping (default 30 Hz: leaves
///                                out the wheelset modes on the contact stiffness, ~200 Hz,
///                                which have almost no damping at any speed)
/// Random response (railfreq-psd; the other programs ignore them):
///   PSD spec [SCALE=s] [LAMBDA=min:max] [COMPONENT=c]   track spectrum (psd/track_spectrum_spec.h,
///                                e.g. PSD ERRI:high, PSD FRA:4 LAMBDA=1:300); its vertical,
///                                alignment and cross-level components drive every wheelset
///   PSDFREQ f1 f2 [n]            frequency grid, Hz, n log-spaced points (default 0.1 100 1000)
///   PSDBAND f_lo f_hi            the chosen band of the band rms, Hz (default 0.4 10)
///   OCTAVE 1/b                   band width of the band tables: 1, 3/4, 2/3, 1/2, 1/3 (default), 1/4
///   RIDEPOINT name [BODY=] [X= Y= Z=]   a car-body point (vehicle frame) whose vertical and
///                                lateral accelerations are rated; repeatable; BODY defaults to
///                                the first ROLE=CARBODY body. Without RIDEPOINT cards: the car
///                                body centre and the points above each bogie, at the car
///                                body's centre-of-mass height, y = 0.
/// Bodies (positions of the centre of mass, x forward, y left, z up from the rail top):
///   BODY name MASS= IXX= IYY= IZZ= [IXY= IXZ= IYZ=] [X= Y= Z=] [DOF=ALL|y+roll+yaw…]
///        [ROLE=CARBODY|BOGIE|OTHER] [LENGTH= WIDTH=]
///     I·· about the CoM; products are the inertia-tensor entries (I_xy = −∫xy dm).
///     DOF: the active axes, '+'-separated (x y z roll pitch yaw), default ALL.
///     LENGTH, WIDTH: the outline drawn in the report's plan view.
///   WHEELSET name MASS= IXX= IYY= IZZ= CONTACT=contact [X= Y=0 Z=r0] [SPIN=I0] [DOF=]
///     Z defaults to the contact's rolling radius; SPIN defaults to IYY (the gyroscopic
///     moment uses it; SPIN=0 removes it).
/// Wheel–rail contact (shared by wheelsets):
///   CONTACT name TYPE=CONICAL LAMBDA= R0= L= [F11= F22= F23= F33=] [KG=] [RRAIL=0.3]
///   CONTACT name TYPE=PROFILE WPROF= RPROF= [WPROFL= RPROFL=] [R0=0.46] [GAUGE=1.435]
///        [CANT=40] [B2B=1.360] [METHOD=TANGENT|KINEMATIC|REGRESSION] [YHAT=0.003]
///   both: [CREEP=1] [KA=0] [KN=] [LOAD=]
///     L: half the lateral distance of the contact points. Creep coefficients not given
///     are Kalker's for the Hertz ellipse at the wheel load (cone: wheel radius R0 in the
///     rolling direction, rail-head radius RRAIL across), times CREEP. KN: normal contact
///     stiffness per wheel, default the Hertz tangent 1.5 N/δ. LOAD: vertical wheel load,
///     default g × (total vehicle mass) / (2 × number of wheelsets). Profile paths are
///     relative to the file holding the card; CANT is N of 1:N (0: profile already canted).
///     The profile fields are read as LATERAL's profile cards
///     (general_vehicle/profile_contact_reader.h: defaults, checks, error locations).
/// Suspension elements (points X= Y= Z= in the vehicle or assembly frame, default 0;
/// bodies A= and B=, GROUND for the ground; MIRROR=Y adds the mirror image at −Y, the
/// two named name.left and name.right by the sign of Y):
///   SPRING name A= B= [X= Y= Z=] [KX KY KZ KROLL KPITCH KYAW] [CX … CYAW] [Kij= Cij=]
///     6×6 linear bushing, f = −K w − C ẇ, w = [d_B − d_A at the point; θ_B − θ_A];
///     Kij/Cij (i < j in 1..6 = x y z roll pitch yaw) set the symmetric off-diagonal pair.
///   ANTIROLL name A= B= K= [C=]          relative roll (N·m/rad, N·m·s/rad)
///   SERIES name A= B= AXIS=x|y|z C= K= [X= Y= Z=]   damper c in series with stiffness k
///   ROD name A= B= K= [C=] [X= Y= Z=] [XB= YB= ZB=]  axial spring–damper from the A point
///     to the B point (default: the B point is the A point moved 1 m along x)
///   BUMPSTOP name A= B= AXIS= [X= Y= Z=] d1 F1 d2 F2 …   symmetric force table with
///     clearance d1 (F1 = 0); the linear analyses use the tangent at the reference
///     position, zero inside the clearance.
///   DAMPER name A= B= AXIS=x|y|z [X= Y= Z=] v1 F1 v2 F2 …   force–velocity table (m/s, N;
///     US in/s, lb), ≥ 2 pairs, v strictly increasing, F non-decreasing, F(0) = 0; or along
///     the line X= Y= Z= → XB= YB= ZB= instead of AXIS= (model::TabulatedDamper).
///   FRICTION name A= B= AXIS=x|y|z [X= Y= Z=] F0= [V0=0.001] [K=0]   dry friction
///     F0 tanh(v/v0) (N, m/s; US lb, in/s) with a parallel spring K; or along a line as
///     DAMPER (model::DryFriction). The linear analyses see the viscous c = F0/v0.
///   BLOCK body axis…                     eliminates those DOFs (held at rest)
/// Sub-assemblies (defined once, placed any number of times):
///   ASSEMBLY name … END                  cards between are a template (BODY, WHEELSET,
///                                        CONTACT, elements, BLOCK, PLACE of another one)
///   PLACE assembly AS instance [X= Y= Z=]   places the template shifted by (X, Y, Z);
///     names defined inside become "instance.name"; A=, B=, CONTACT= inside resolve to
///     the instance's own names first, then outwards.
/// The element cards are a registry, one file per kind (general_vehicle/elements/<kind>.h).
/// Every error is a deck::DeckError at the offending card or field; an unknown card or
/// NAME= field names the nearest one ("SPRNG: unknown card (did you mean SPRING?)",
/// deck/suggest.h), else the list of those accepted.
#include <filesystem>
#include <map>
#include <string>
#include <string_view>

#include "railfreq/general_vehicle/vehicle_inputs.h"

namespace railfreq::general_vehicle {

/// @throws deck::DeckError on any user error.
VehicleInputs ReadVehicleDeck(const std::filesystem::path& path,
                              const std::map<std::string, std::string>& param_overrides = {});
/// Same from text; INCLUDE and profile paths are relative to `base_dir`.
VehicleInputs ParseVehicleDeck(std::string_view text, const std::string& file_name,
                               const std::filesystem::path& base_dir = ".",
                               const std::map<std::string, std::string>& param_overrides = {});

}  // namespace railfreq::general_vehicle
