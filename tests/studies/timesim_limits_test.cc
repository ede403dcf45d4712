// railfreq-timesim's plausibility and size limits (robustness #6, #7, #13 and the located
// deck errors of #24): every one an error before anything is allocated or integrated,
// naming the card or option, the value or size and the limit.
#include <chrono>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "railfreq/core/numerical_error.h"
#include "railfreq/general_vehicle/vehicle_deck.h"
#include "railfreq/studies/timesim_study.h"
#include "support/deck_error.h"

namespace railfreq::studies {
namespace {

// A conical wheelset on springs (5 lines), then `extra` from line 6.
general_vehicle::VehicleInputs Deck(const std::string& extra) {
  const std::string text = "UNITS SI\nSPEED 10\n"
                           "CONTACT cone TYPE=CONICAL LAMBDA=0.2 R0=0.46 L=0.75 F11=7e6 F22=6e6\n"
                           "WHEELSET ws MASS=1813 IXX=800 IYY=100 IZZ=1120 CONTACT=cone DOF=y+yaw\n"
                           "SPRING ky A=GROUND B=ws KY=2e6 KYAW=4e6\n" + extra;
  return general_vehicle::ParseVehicleDeck(text, "t.deck");
}

std::string DeckError(const std::string& extra, const TimesimOptions& o = {}) {
  return testing::DeckErrorOf([&] { RunTimesim(Deck(extra), o); });
}

std::string OptionError(const std::string& extra, const TimesimOptions& o) {
  try {
    RunTimesim(Deck(extra), o);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "<no error>";
}

TEST(TimesimLimitsTest, ShiftAmplitudeBeyondTenFlangeClearancesIsALocatedError) {
  // Before: AMPLITUDE=1e308 hung (1e50 too); 1e20 "finished". (1e308 is now refused first by
  // the deck's SI magnitude limit, 1e100: units/si_magnitude.h.)
  EXPECT_EQ(DeckError("DURATION 1\nSHIFT AMPLITUDE=1e50 START=1 LENGTH=0.1\n"),
            "t.deck:7:7: error: SHIFT AMPLITUDE: |AMPLITUDE| must be <= 0.1 m (about ten flange "
            "clearances), got 1e50");
  EXPECT_EQ(DeckError("DURATION 1\nSHIFT AMPLITUDE=1e308 START=1 LENGTH=0.1\n"),
            "t.deck:7:7: error: SHIFT AMPLITUDE: 1e+308 m is beyond the limit of 1e+100 on the "
            "magnitude of a value in SI");
  EXPECT_EQ(DeckError("DURATION 1\nSHIFT AMPLITUDE=-0.2 START=1 LENGTH=0.1\n").substr(0, 26),
            "t.deck:7:7: error: SHIFT A");
}

TEST(TimesimLimitsTest, OutputTimesBeyondTheLimitAreLocatedAtTheCard) {
  // Before: std::bad_alloc / "cannot create std::vector larger than max_size()".
  EXPECT_EQ(DeckError("DURATION 1e6\n"),
            "t.deck:6:10: error: DURATION value: DURATION 1e+06 s at an output step of 0.002 s needs "
            "5e+08 output times; the limit is 1e+06 (lengthen OUTPUTSTEP or shorten DURATION)");
  EXPECT_NE(DeckError("DURATION 1\nOUTPUTSTEP 1e-9\n").find("t.deck:7:12: error: OUTPUTSTEP value: "),
            std::string::npos);
  EXPECT_NE(DeckError("DURATION nan\n").find("t.deck:6:10: error: DURATION value:"), std::string::npos);
  EXPECT_NE(DeckError("DURATION inf\n").find("t.deck:6:10: error: DURATION value:"), std::string::npos);
}

TEST(TimesimLimitsTest, ACommandLineDurationBeyondTheLimitNamesTheOption) {
  TimesimOptions o;
  o.duration_s = 1e6;
  EXPECT_EQ(OptionError("", o).rfind("--duration (or the T of --speed-ramp V0:V1:T): 1e+06 s at an output step", 0), 0u);
  EXPECT_NE(OptionError("", o).find("needs 5e+08 output times; the limit is 1e+06"), std::string::npos);
}

TEST(TimesimLimitsTest, ImplausibleSpeedsOfTheCommandLineAreRefused) {
  // Before: --speed-ramp 70:1e308 hung (70:1e307 "finished" in 0.03 s).
  TimesimOptions o;
  o.duration_s = 1.0;
  o.speed_ramp = std::pair{70.0, 1e308};
  EXPECT_EQ(OptionError("", o), "--speed-ramp: 1e+308 m/s is beyond the plausibility limit of 1000 m/s");
  TimesimOptions s;
  s.duration_s = 1.0;
  s.speed_mps = 1001.0;
  EXPECT_EQ(OptionError("", s), "--speed: 1001 m/s is beyond the plausibility limit of 1000 m/s");
}

TEST(TimesimLimitsTest, InitialDisplacementsBeyondOneMetreOrRadianAreLocated) {
  // Before: INITIAL ws.y 1e300 (or --initial ws.y=1e300) overflowed the first step: exit 3
  // from the integrator instead of an input error. The same check holds for STATIC.
  EXPECT_EQ(DeckError("DURATION 1\nINITIAL ws.y 1e300\n"),
            "t.deck:7:14: error: INITIAL value 2: 1e+300 m is beyond the plausibility limit of 1 m for "
            "an initial displacement");
  EXPECT_EQ(DeckError("DURATION 1\nINITIAL ws.y 0.001 ws.yaw -2\n"),
            "t.deck:7:27: error: INITIAL value 4: -2 rad is beyond the plausibility limit of 1 rad for "
            "an initial displacement");
  EXPECT_EQ(DeckError("DURATION 1\nSTATIC ws.y 5\n").substr(0, 34), "t.deck:7:13: error: STATIC value 2");
}

TEST(TimesimLimitsTest, NoDurationIsADeckError) {
  EXPECT_EQ(DeckError(""), "t.deck:5:1: error: DURATION: no duration: give a DURATION card (or --duration)");
}

TEST(TimesimLimitsTest, RampCardErrorsAreLocated) {
  EXPECT_EQ(DeckError("RAMP VMAX=60 VMIN=70\n"), "t.deck:6:14: error: RAMP VMIN: VMIN (70) must be below VMAX (60)");
  EXPECT_EQ(DeckError("RAMP VMAX=1e50\n"),
            "t.deck:6:6: error: RAMP VMAX: 1e50 (1e+50 m/s) is beyond the plausibility limit of 1000 m/s");
  EXPECT_NE(DeckError("RAMP VMAX=60 VUP=60\n").find("t.deck:6:14: error: RAMP VUP: VUP (60) must be below VMAX"),
            std::string::npos);
}

TEST(TimesimLimitsTest, RampLinearRangeErrorsAreLocatedAtTheirOrigin) {
  // Before: "critical ramp: linear critical-speed range: …" without a location, and a scan
  // too large for memory became a warning. Now the stability study's checks, at the card
  // (the deck reader's own check of CRITICAL comes first)…
  EXPECT_EQ(DeckError("CRITICAL 10 120 1e-4\nRAMP VMAX=60 VMIN=20 VUP=50\n"),
            "t.deck:6:17: error: CRITICAL dV: the step dV = 0.0001 m/s gives 1.1e+06 speeds from V1 to "
            "V2, above the limit of 100000 speeds: use a coarser step");
  EXPECT_NE(DeckError("CRITICAL 10 120 1\nTOLERANCE 1e-14\nRAMP VMAX=60 VMIN=20 VUP=50\n")
                .find("t.deck:7:11: error: TOLERANCE value: 1e-14 m/s is below what double precision"),
            std::string::npos);
  // … or at the option.
  TimesimOptions o;
  o.ramp.linear_min_mps = 10.0;
  o.ramp.linear_max_mps = 120.0;
  o.ramp.linear_step_mps = 1e-4;
  EXPECT_EQ(OptionError("RAMP VMAX=60 VMIN=20 VUP=50\n", o).rfind("--critical: the step 0.0001 m/s gives", 0), 0u)
      << OptionError("RAMP VMAX=60 VMIN=20 VUP=50\n", o);
}

TEST(TimesimLimitsTest, RampRecordsBeyondTheLimitNameTheRampCard) {
  // Before: RAMP RATE=1e-9 / HOLD=1e9 allocated until std::bad_alloc. Speeds given, so no
  // linear critical speed is needed for them; the rate and the hold make the records.
  const std::string rate = DeckError("CRITICAL 10 20 5\nRAMP VMAX=60 VMIN=20 VUP=50 RATE=1e-9\n");
  EXPECT_EQ(rate.substr(0, 25), "t.deck:7:1: error: RAMP R") << rate;
  EXPECT_NE(rate.find("output times at the 0.005 s step; the limit is 1e+06"), std::string::npos) << rate;
  const std::string hold = DeckError("CRITICAL 10 20 5\nRAMP VMAX=60 VMIN=20 VUP=50 HOLD=1e9\n");
  EXPECT_EQ(hold.substr(0, 28), "t.deck:7:1: error: RAMP HOLD") << hold;
}

TEST(TimesimLimitsTest, TrackSpectrumTooFineToTabulateIsLocatedAtThePsdCard) {
  // Before: PSD ...,lambda=1e-9:1e9 allocated until std::bad_alloc.
  EXPECT_NE(DeckError("DURATION 1\nPSD ERRI:high:alignment,lambda=1e-9:1e9\n")
                .find("t.deck:7:5: error: PSD value: track spec 'ERRI:high:alignment,lambda=1e-9:1e9': "
                      "expected wavelengths within 0.001..10000 m"),
            std::string::npos)
      << DeckError("DURATION 1\nPSD ERRI:high:alignment,lambda=1e-9:1e9\n");
  // 1 mm is allowed by the spec, but 200 m of track at 25 µm steps is 8e6 points.
  const std::string fine = DeckError("DURATION 20\nPSD ERRI:high:alignment,lambda=0.001:100\n");
  EXPECT_NE(fine.find("t.deck:7:5: error: PSD value: tabulating the track realisation over"), std::string::npos)
      << fine;
  EXPECT_NE(fine.find("; the limit is 1e+06"), std::string::npos) << fine;
  TimesimOptions o;
  o.track_spec = "ERRI:high:alignment,lambda=0.001:100";
  EXPECT_EQ(OptionError("DURATION 20\n", o).substr(0, 41), "--track: tabulating the track realisation");
}

TEST(TimesimLimitsTest, AnOverflowingTrackEndsWithANumericalErrorNamingTheTime) {
  // Past the SHIFT card's check, the integrator's own bound: before, 1e308 (and 1e50) took
  // ever smaller steps for minutes; now the blown-up state ends the run where it happens
  // (the shift starts at s = 1 m, t = 0.1 s at 10 m/s).
  general_vehicle::VehicleInputs in = Deck("DURATION 1\nSHIFT AMPLITUDE=0.01 START=1 LENGTH=0.1\n");
  for (double a : {1e308, 1e50}) {
    in.timesim.shift_amplitude_m = a;
    const auto start = std::chrono::steady_clock::now();
    try {
      RunTimesim(in);
      ADD_FAILURE() << "no error for a shift of " << a;
    } catch (const core::NumericalError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("time integration stopped at t = 0.", 0), 0u) << e.what();
    }
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 2.0) << a;
  }
}

}  // namespace
}  // namespace railfreq::studies
