// railfreq-psd's plausibility limits (robustness #24): implausible speeds and spectrum scales
// are input errors (exit 1 on the command line, located for the deck), an overflowing
// result is a NumericalError raised by the run (exit 3), never the JSON writer's guard.
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "railfreq/core/numerical_error.h"
#include "railfreq/general_vehicle/vehicle_deck.h"
#include "railfreq/studies/psd_study.h"
#include "support/deck_error.h"

namespace railfreq::studies {
namespace {

// A car body on two conical wheelsets; the PSD card on line 3.
std::string Deck(const std::string& psd_card, const std::string& role = " ROLE=CARBODY") {
  return "UNITS SI\nSPEED 30\n" + psd_card +
         "\nPSDFREQ 0.2 50 100\n"
         "CONTACT c TYPE=CONICAL LAMBDA=0.2 R0=0.45 L=0.75 F11=1e7 F22=1e7 F23=0 F33=0 KN=1e9\n"
         "BODY car" + role + " MASS=30000 IXX=5e4 IYY=1.5e6 IZZ=1.5e6 X=0 Z=1.5 DOF=y+z+roll+pitch+yaw\n"
         "WHEELSET w1 MASS=1500 IXX=800 IYY=100 IZZ=800 X=8 CONTACT=c DOF=y+z+yaw\n"
         "WHEELSET w2 MASS=1500 IXX=800 IYY=100 IZZ=800 X=-8 CONTACT=c DOF=y+z+yaw\n"
         "SPRING p1 A=w1 B=car X=8 Y=1 Z=0.45 KX=5e6 KY=2.5e6 KZ=1e6 CY=1e4 CZ=1.5e4 MIRROR=Y\n"
         "SPRING p2 A=w2 B=car X=-8 Y=1 Z=0.45 KX=5e6 KY=2.5e6 KZ=1e6 CY=1e4 CZ=1.5e4 MIRROR=Y\n";
}

PsdRun RunText(const std::string& text, const PsdOptions& o = {}) {
  return RunPsd(general_vehicle::ParseVehicleDeck(text, "p.deck"), o);
}

std::string OptionError(const PsdOptions& o) {
  try {
    RunText(Deck("PSD ERRI:high"), o);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "<no error>";
}

TEST(PsdLimitsTest, ImplausibleCommandLineSpeedAndScaleAreOptionErrors) {
  // Before: exit 1 from the JSON writer's guard ("extra.… is not finite (inf / -nan)").
  PsdOptions speed;
  speed.speed_mps = 1e308;
  EXPECT_EQ(OptionError(speed), "--speed: 1e+308 m/s is outside the plausible range 0..1000 m/s");
  PsdOptions scale;
  scale.track_spec = "ERRI:high,scale=1e308";
  EXPECT_EQ(OptionError(scale),
            "--track: track spec 'ERRI:high,scale=1e308': expected a scale factor <= 10000 (a "
            "plausibility limit: 100x the amplitude), got '1e308'");
}

TEST(PsdLimitsTest, ImplausibleDeckScaleIsLocatedAtThePsdCard) {
  EXPECT_EQ(testing::DeckErrorOf([] { RunText(Deck("PSD ERRI:high,scale=1e308")); }).substr(0, 55),
            "p.deck:3:5: error: PSD value: track spec 'ERRI:high,sca");
}

TEST(PsdLimitsTest, AnOverflowingResultIsANumericalErrorOfTheRun) {
  // C = 1e300 m^3 per cycle/m: S(λ) = C λ² overflows at the long wavelengths of the band.
  EXPECT_THROW(RunText(Deck("PSD POWER:1e300:2")), core::NumericalError);
  try {
    RunText(Deck("PSD POWER:1e300:2"));
  } catch (const core::NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("is not finite"), std::string::npos) << e.what();
  }
}

TEST(PsdLimitsTest, NoCarBodyIsADeckErrorAtTheFirstBody) {
  EXPECT_EQ(testing::DeckErrorOf([] { RunText(Deck("PSD ERRI:high", "")); }),
            "p.deck:6:1: error: BODY ROLE: railfreq-psd rates car-body points: the deck needs a "
            "ROLE=CARBODY body or RIDEPOINT cards with BODY=");
}

}  // namespace
}  // namespace railfreq::studies
