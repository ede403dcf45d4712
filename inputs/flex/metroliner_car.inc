$ ============================================================================================
$ metroliner_car.inc -- car cards for program FLEX (Table 5-1) shared by all FLEX example
$ decks: a Budd Metroliner-class 85 ft electric multiple-unit car (stainless-steel body, two
$ motored 2-axle trucks, 59 ft 6 in truck centres).
$
$ Holds: XBAR LL D L A W1 W2 K1 K2 BETA2 G.  The including deck gives UNITS US first, and
$ itself gives B, WT, KT, BETAT (hanging mass), VLTEST/VORLAM, INCODE and its data, ECCEN,
$ the print/plot codes and the frequencies.
$
$ Sources (facts and figures only):
$  [S2] Wikipedia, "Budd Metroliner" (infobox): car length 85 ft 0 in, weight 166,000 lb,
$       Bo'Bo', outboard-bearing equalized trucks, 4 traction motors of 300 hp (coaches);
$       in service 125 mph, later 90 mph.
$  [S3] FRA, "Metroliner Truck Improvement Program" (Seely, 1980, FRA eLib L17721): steel
$       equalizer springs (primary), bolster air springs (secondary).
$  [S4] Manchester benchmark vehicle 1 (Iwnicki 1998): bogie frame 5,765 lb, wheelset 3,997 lb
$       (order-of-magnitude check only).
$  [S5] TSC report Table 5-1 (cards, units), Eq. 5-42a (C2 = 2 M2 sqrt(K2/M2) BETA2).
$
$ Weight breakdown (lb), total = 166,000 [S2]:
$   car body W2 110,000 + transformer WT 12,000 (transformer decks; see transformer_tuned.deck)
$   + 2 trucks x (W1 12,000 + 2 motored wheelsets x 5,000) = 44,000.
$   In the INCODE example decks the transformer is removed (WT 0) and W2 stays 110,000 lb.
$
$ Hand estimates (g = 386.4 in/s^2): m1 = 31.056, m2 = 284.679, mT = 31.056 lb s^2/in
$   car bounce  sqrt(2K2/m2)/2pi             = 1.055 Hz (no hanging mass)
$               sqrt(2K2/(m2+mT))/2pi        = 1.001 Hz (12,000 lb transformer riding along)
$               with K1 in series            = 0.977 / 0.928 Hz
$   car pitch   sqrt(G) x bounce, G = a^2/rho^2 = 1.470 (rho = LL/sqrt 12 for INCODE 1)
$                                            = 1.279 Hz (1.185 Hz with K1 in series)
$   truck bounce sqrt((K1+K2)/m1)/2pi        = 6.008 Hz
$   static deflections: primary 73,000/K1 = 1.92 in; secondary 61,000/K2 = 9.76 in
$   (air-spring equivalent, consistent with [S3]).
$ ============================================================================================

LL    85.0      $ car (beam) length, ft: 85 ft 0 in [S2].
XBAR  42.5      $ car CG from the leading end, ft: symmetric car (LL/2).  INCODE 2-4 compute
$               $ x-bar from the M(I) table (Eq. 5-39); the tables in the example decks are
$               $ symmetric, so they give 42.5 ft too.
D     12.75     $ truck-centre inset from each end, ft = (85 - 59.5)/2.
L     8.5       $ truck wheelbase, ft: 8 ft 6 in, typical US passenger truck (project brief).
A     29.75     $ half the vehicle wheelbase, ft: truck centres 59 ft 6 in (usual US practice for
$               $ 85 ft cars; project brief).  Check: LL - 2D = 59.5 = 2A.
W1    12000.0   $ truck weight less wheelsets, lb.  ENGINEERING ESTIMATE for a motored truck:
$               $ ~7,000 lb frame/bolster/equalizers/brakes (cf. 5,765 lb frame in [S4]) plus
$               $ ~5,000 lb frame-borne share of two 300 hp traction motors and gear units [S2].
W2    110000.0  $ car body weight, lb (without trucks and without the hanging transformer).
$               $ Derived: 166,000 [S2] - 12,000 (WT) - 2 x (12,000 + 2 x 5,000) = 110,000.
$               $ 5,000 lb per motored wheelset (36 in wheels, axle, gear, axle-hung part of
$               $ the drive) is an ENGINEERING ESTIMATE.
K1    38000.0   $ primary (equalizer) spring constant per truck, lb/in.  ENGINEERING ESTIMATE:
$               $ truck bounce sqrt((K1+K2)/m1)/2pi = 6.01 Hz, kept below the 7.75 Hz
$               $ transformer mount and the 9 Hz bending mode so the peaks stay distinct.
K2    6250.0    $ secondary (bolster air spring) constant per truck, lb/in.  ENGINEERING
$               $ ESTIMATE: body bounce sqrt(2K2/(m2+mT))/2pi = 1.00 Hz with the transformer
$               $ aboard (project brief: secondary ~1 Hz).
BETA2 0.2       $ secondary damping ratio (Eq. 5-42a definition), a mid value of the FULL sweep;
$               $ effective body-bounce ratio ~ sqrt(2) x 0.2 = 0.28.  ENGINEERING ESTIMATE.
G     32.2      $ gravity, ft/s^2 (Table 5-1 unit).
