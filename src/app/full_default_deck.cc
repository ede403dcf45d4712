// The embedded default deck of railfreq-full: inputs/full/intercity_1970s.deck
// with its INCLUDE of amfleet_car.inc inlined. tests/app/full_default_deck_test.cc
// checks that it reads to the same inputs as the deck in inputs/.
#include "app/default_decks.h"

namespace railfreq::app {

const char* const kFullDefaultDeckName = "intercity_1970s";

const char* const kFullDefaultDeck = R"DECK($ ============================================================================================
$ intercity_1970s.deck -- program FULL, constant speed.
$
$ WHAT THIS CASE SHOWS
$   A 1970s US intercity coach (Budd Amfleet I / Metroliner-trailer class, vehicle cards in
$   amfleet_car.inc, every value sourced there) running at a constant 80 mph over sinusoidal
$   vertical track irregularities of every wavelength, 0.1-30 Hz, for five secondary damping
$   ratios.  It is the basic ride-quality study FULL was written for (report Sec. 4.1): rigid
$   body bounce and pitch on two trucks, valid up to the first body bending mode (6-12 Hz).
$
$ EXPECTED NATURAL FREQUENCIES (hand estimates, derivation in amfleet_car.inc)
$   body bounce  1.00 Hz (sqrt(2K2/m2)/2pi; 0.95 Hz with the primary in series)
$   body pitch   1.21 Hz (sqrt(G) x bounce, G = a^2/rho^2 = 1.47; 1.15 Hz with primary)
$   truck bounce 7.50 Hz (sqrt((K1+K2)/m1)/2pi)
$
$ WHAT A DYNAMICIST SHOULD LOOK FOR
$   1. Transmissibilities z2/vbar and a.phi/vdelta (report Figs 4-4, 4-5) do not depend on
$      speed: peaks near 0.95 Hz (bounce) and 1.15 Hz (pitch), falling with beta; with the
$      report's beta definition the bounce peak of |z2/vbar| is ~8.6 (beta 0.05), 4.4 (0.1),
$      2.4 (0.2), 1.8 (0.3), 1.4 (0.5), moving from 0.94 down to ~0.90 Hz (our 2-DOF check).
$      A second, small resonance at the truck bounce ~7.5 Hz.  Heavy damping (0.5) raises the
$      response above ~2 Hz: the classic trade-off between resonance control and isolation.
$   2. Geometric (wheelbase) filtering in the responses to v0 (Figs 4-6..4-10).  At
$      V = 80 mph = 117.33 ft/s the in-phase input |vbar/v0| = |cos(pi L f/V) cos(pi 2a f/V)|
$      vanishes at f = V(2n+1)/(2 x 59.5) = 0.986, 2.958, 4.930, 6.902, 8.874 ... Hz and at
$      f = V(2n+1)/(2 x 8.5) = 6.902, 20.706 Hz; the anti-phase input |vdelta/v0| =
$      |cos(pi L f/V) sin(pi 2a f/V)| vanishes at f = n V/59.5 = 1.972, 3.944, 5.916 ... Hz.
$      So at 80 mph the body BOUNCE resonance (~1 Hz) is almost not excited (its input zero is
$      at 0.986 Hz) while PITCH is excited at its maximum: expect z2/v0 to show a notch, not a
$      peak, near 1 Hz, and the response over the truck (z2 + a.phi)/v0 to be pitch-dominated.
$      (Truck centres 59.5 ft = 7 x 8.5 ft, so the truck-wheelbase zero 6.902 Hz coincides with
$      the 7th truck-centre zero.)  ~81 mph is the speed that puts the first bounce zero
$      exactly on the 1.00 Hz bounce frequency.
$   3. Acceleration responses (x (2 pi f)^2/g) and acceleration spectra (x wavelength) rise with
$      frequency; above ~20 Hz the rigid-body model is no longer credible (report Sec. 4.1).
$ ============================================================================================

TITLE Amfleet-class 85 ft intercity coach, FULL, 80 mph, 5 secondary damping ratios
UNITS US

$ --- begin of amfleet_car.inc (inlined: the embedded deck cannot INCLUDE) ---
$ ============================================================================================
$ amfleet_car.inc -- vehicle cards for program FULL (Table 4-1): a 1970s US intercity
$ passenger coach of the Budd Amfleet I / Metroliner-trailer class, 85 ft over the body,
$ 59 ft 6 in truck centres, two 2-axle trucks with equalizer-spring primary and bolster
$ (air) spring secondary suspension.
$
$ Included by intercity_1970s.deck and constant_wavelength.deck.  Expects UNITS US to have
$ been given by the including deck (lb, in, ft, mph, Hz; G in ft/s^2).  Holds no TITLE, no
$ speed/wavelength and no frequency cards.
$
$ Sources (facts and figures only):
$  [S1] Wikipedia, "Amfleet" (infobox): car length 85 ft 4 in, weight 106,000-113,000 lb,
$       stainless-steel body, Budd Pioneer trucks, 125 mph maximum speed.
$  [S2] Wikipedia, "Budd Metroliner" (infobox): 85 ft 0 in, outboard-bearing equalized trucks;
$       the Amfleet body was derived from the Metroliner.
$  [S3] FRA, "Metroliner Truck Improvement Program", R.M. Seely, Sept. 1980 (FRA eLib L17721),
$       abstract: primary suspension = steel equalizer springs, secondary = bolster air
$       springs (Sumiride / Firestone); best ride with a minimum of damping.  This supports
$       the FULL model's architecture (k1 = equalizer, k2 = bolster spring), not the numbers.
$  [S4] Manchester benchmark vehicle 1 (Iwnicki, "The Manchester benchmarks for rail vehicle
$       simulation", Vehicle System Dynamics 30, 1998): bogie frame
$       2615 kg (5,765 lb), wheelset 1813 kg (3,997 lb), car body 32,000 kg with
$       Iyy = 1.97e6 kg m^2 (rho = 7.85 m on a ~24.5 m body, rho/length ~ 0.31).
$       Used only as an order-of-magnitude check on truck, wheelset and pitch-inertia values.
$  [S5] TSC report (US DOT, "Frequency domain computer programs for prediction and analysis
$       of rail vehicle dynamics", Vol. I) Table 4-1: meaning and units of every card below.
$
$ Hand estimates that follow from these values (g = 386.4 in/s^2):
$   m1 = W1/g = 18.116 lb s^2/in (per truck),  m2 = W2/g = 212.215 lb s^2/in,  mu = m2/m1 = 11.71
$   car bounce   sqrt(2 K2/m2)/2pi      = 1.001 Hz  (rigid primary)
$                with K1 in series      = 0.948 Hz  (exact undamped 2-DOF in-phase: 0.947 Hz)
$   car pitch    sqrt(G) x bounce, G = a^2/rho^2 = 1.4700:
$                                       = 1.214 Hz  (rigid primary); exact 2-DOF: 1.147 Hz
$   truck bounce sqrt((K1+K2)/m1)/2pi   = 7.497 Hz  (exact 2-DOF: 7.504 in-phase, 7.508 anti)
$   static deflections: primary (W2/2+W1)/K1 = 1.33 in; secondary (W2/2)/K2 = 9.76 in.
$   A 1 Hz body bounce means ~9.8 in of equivalent static deflection; only an air spring (whose
$   dynamic rate is independent of its static deflection) gives that -- consistent with [S3].
$ ============================================================================================

L     8.5       $ truck wheelbase, ft.  8 ft 6 in: typical US passenger-truck wheelbase (value
$               $ from the project brief; no primary source found in the library -- the
$               $ Manchester bogie [S4] has 2 x 1.28 m = 8.40 ft, a close cross-check).
A2    59.5      $ vehicle wheelbase 2a = truck-centre distance, ft.  59 ft 6 in on an 85 ft car:
$               $ usual US practice (project brief; not located in a primary source).
$               $ Overhang each end = (85 - 59.5)/2 = 12.75 ft.
W1    7000.0    $ truck weight LESS wheelsets, lb (frame, bolster, equalizers, brake rigging).
$               $ ENGINEERING ESTIMATE: the Manchester bogie frame alone is 5,765 lb [S4]; a US
$               $ truck with swing bolster and equalizers is heavier, so 7,000 lb.
W2    82000.0   $ car body weight, lb.  Derived: total car 110,000 lb (mid-range of
$               $ 106,000-113,000 lb [S1]) minus 2 complete trucks of 14,000 lb each
$               $ (W1 = 7,000 + 2 wheelsets x 3,500 lb; wheelset 3,500 lb = ENGINEERING ESTIMATE
$               $ for 36 in wheels + axle + bearings + 2 brake discs, cf. 3,997 lb in [S4]).
K1    36000.0   $ equalizer (primary) spring constant PER TRUCK, lb/in.  ENGINEERING ESTIMATE:
$               $ chosen so that the truck bounce frequency sqrt((K1+K2)/m1)/2pi = 7.50 Hz
$               $ (brief: primary 5-8 Hz); static deflection 1.33 in is typical of coil
$               $ equalizer springs.  Kept off 6.90 Hz, where at 80 mph both wheelbase
$               $ filters have a zero (see intercity_1970s.deck).
K2    4200.0    $ bolster (secondary) spring constant PER TRUCK, lb/in.  ENGINEERING ESTIMATE:
$               $ K2 = m2 (2pi x 1.0 Hz)^2 / 2 = 4,189 lb/in, rounded up, so that the body
$               $ bounce sqrt(2 K2/m2)/2pi = 1.001 Hz (brief: secondary ~1 Hz).
BETA  0.05 0.1 0.2 0.3 0.5  $ secondary damping ratios (report definition, our reading:
$               $ beta = c2/(2 m2 w2), w2^2 = k2/m2).  Because the body sits on 2 k2 and 2 c2,
$               $ the effective body-bounce damping ratio is sqrt(2) beta = 0.07 ... 0.71.
$               $ Span from lightly damped (air spring with orifice only, cf. [S3]) to heavily
$               $ damped hydraulic dampers.  Values from the project brief.
RHO   24.54     $ car body centroidal radius of gyration, ft.  ENGINEERING ESTIMATE: uniform
$               $ slender body, rho = 85/sqrt(12) = 24.537 ft (rho/length = 0.289; [S4] gives
$               $ 0.31).  The same value FLEX uses for INCODE 1 (I2 = M2 L^2/12, Eq. 5-36).
I1    15706.5   $ truck pitch inertia, lb in s^2 (optional card).  = m1 L^2/12 with L = 102 in,
$               $ i.e. the program default; it does not affect any car-body response.
G     32.2      $ gravity, ft/s^2 (= 386.4 in/s^2, the value used in all hand estimates above).
$ --- end of amfleet_car.inc ---

V     80.0      $ vehicle speed, mph.  Typical 1970s Northeast-Corridor / intercity running speed
$               $ (project brief; the Amfleet maximum is 125 mph, Wikipedia "Amfleet").
$               $ 80 mph = 117.333 ft/s; wavelength at f: lambda = 1408 in / f[Hz].

FREQ  0.1 30.0 190   $ 190 log-spaced frequencies, 0.1-30 Hz (brief); ratio 1.031 per step,
$                    $ fine enough to resolve the lightly damped 1 Hz peaks.  Within the
$                    $ report's limits (0.1-100 Hz, at most 198 frequencies, Sec. 4.5.1).
PRINT F         $ no matrix / solution-vector diagnostics
)DECK";

}  // namespace railfreq::app
