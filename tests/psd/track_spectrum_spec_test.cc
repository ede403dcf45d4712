#include "railfreq/psd/track_spectrum_spec.h"

#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "support/compare_matrices.h"

namespace railfreq::psd {
namespace {

using testing::CompareRelative;
using testing::kRoundoffTol;

constexpr double kPi = 3.14159265358979323846;

std::string ParseError(const std::string& text) {
  try {
    ParseTrackSpec(text);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no error)";
}

std::string SpectrumError(const std::string& text, Irregularity c) {
  try {
    Spectrum(ParseTrackSpec(text), c);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(TrackSpectrumSpec, ParsesEveryForm) {
  TrackSpec s = ParseTrackSpec("ERRI:high");
  EXPECT_EQ(s.form, TrackSpec::Form::kErri);
  EXPECT_TRUE(s.high_or_poor);
  EXPECT_FALSE(s.component.has_value());
  s = ParseTrackSpec("erri:LOW:Vertical");
  EXPECT_FALSE(s.high_or_poor);
  EXPECT_EQ(s.component, Irregularity::kVertical);
  s = ParseTrackSpec("FRA:6:alignment");
  EXPECT_EQ(s.form, TrackSpec::Form::kFra);
  EXPECT_EQ(s.track_class, 6);
  EXPECT_EQ(s.component, Irregularity::kAlignment);
  s = ParseTrackSpec("FRA-SEED003:5");
  EXPECT_EQ(s.form, TrackSpec::Form::kFraSeed003);
  EXPECT_EQ(s.track_class, 5);
  s = ParseTrackSpec("FRYBA:3");
  EXPECT_EQ(s.form, TrackSpec::Form::kFryba);
  EXPECT_EQ(s.track_class, 3);
  s = ParseTrackSpec("SNCF:poor");
  EXPECT_EQ(s.form, TrackSpec::Form::kSncf);
  EXPECT_TRUE(s.high_or_poor);
  s = ParseTrackSpec("TABLE:data/a:b.psd,component=gauge");
  EXPECT_EQ(s.form, TrackSpec::Form::kTable);
  EXPECT_EQ(s.path, "data/a:b.psd");
  EXPECT_EQ(s.component, Irregularity::kGauge);
  s = ParseTrackSpec("POWER:1e-7:2.5:omega");
  EXPECT_EQ(s.form, TrackSpec::Form::kPower);
  EXPECT_EQ(s.c, 1e-7);
  EXPECT_EQ(s.exponent, 2.5);
  EXPECT_EQ(s.power_unit, SpatialUnit::kPerRadPerMetre);
  s = ParseTrackSpec("ERRI:high:cross-level,scale=2,lambda=1:120");
  EXPECT_EQ(s.component, Irregularity::kCrossLevel);
  EXPECT_EQ(s.scale, 2.0);
  EXPECT_EQ(s.min_wavelength_m, 1.0);
  EXPECT_EQ(s.max_wavelength_m, 120.0);
}

TEST(TrackSpectrumSpec, SpectrumAppliesScaleAndLimits) {
  const TrackSpectrum s = Spectrum(ParseTrackSpec("ERRI:high,scale=2,lambda=1:120"),
                                   Irregularity::kCrossLevel);
  const TrackSpectrum ref = Erri(true, Irregularity::kCrossLevel);
  EXPECT_TRUE(CompareRelative(s.PerRadPerMetre(0.5), 2 * ref.PerRadPerMetre(0.5), kRoundoffTol));
  EXPECT_EQ(s.PerRadPerMetre(2 * kPi / 0.5), 0.0);
  EXPECT_EQ(s.PerRadPerMetre(2 * kPi / 200.0), 0.0);
  EXPECT_TRUE(CompareRelative(Spectrum(ParseTrackSpec("FRA:4"), Irregularity::kAlignment)
                                  .PerRadPerMetre(0.5),
                              FraHamidYang(4, Irregularity::kAlignment).PerRadPerMetre(0.5),
                              kRoundoffTol));
  EXPECT_TRUE(CompareRelative(Spectrum(ParseTrackSpec("FRA-SEED003:2"), Irregularity::kGauge)
                                  .PerRadPerMetre(0.5),
                              FraSixClassSeed003(2, Irregularity::kGauge).PerRadPerMetre(0.5),
                              kRoundoffTol));
  EXPECT_TRUE(CompareRelative(
      Spectrum(ParseTrackSpec("POWER:1e-6:2"), Irregularity::kVertical).PerCyclePerMetre(0.1),
      1e-6 * 100.0, kRoundoffTol));
  EXPECT_TRUE(CompareRelative(
      Spectrum(ParseTrackSpec("POWER:1e-6:2:omega"), Irregularity::kVertical)
          .PerRadPerMetre(0.1),
      1e-6 * std::pow(2 * kPi / 0.1, 2), kRoundoffTol));
  const TrackSpectrum t = Spectrum(ParseTrackSpec("TABLE:tests/psd/data/power_law_per_cycle.psd"),
                                   Irregularity::kVertical, RAILFREQ_SOURCE_DIR);
  EXPECT_TRUE(CompareRelative(t.PerCyclePerMetre(0.3), 1e-6 / 0.09, kRoundoffTol));
}

TEST(TrackSpectrumSpec, ProvidesTheComponentsOfItsForm) {
  auto p = [](const char* t, Irregularity c) { return Provides(ParseTrackSpec(t), c); };
  for (Irregularity c : {Irregularity::kVertical, Irregularity::kAlignment,
                         Irregularity::kCrossLevel, Irregularity::kGauge}) {
    EXPECT_TRUE(p("ERRI:low", c));
    EXPECT_TRUE(p("FRA-SEED003:1", c));
  }
  EXPECT_TRUE(p("FRA:1", Irregularity::kAlignment));
  EXPECT_FALSE(p("FRA:1", Irregularity::kCrossLevel));
  EXPECT_FALSE(p("ERRI:low:vertical", Irregularity::kAlignment));
  EXPECT_FALSE(p("SNCF:good", Irregularity::kAlignment));
  EXPECT_TRUE(p("POWER:1:2,component=alignment", Irregularity::kAlignment));
  EXPECT_FALSE(p("POWER:1:2,component=alignment", Irregularity::kVertical));
}

TEST(TrackSpectrumSpec, MissingComponentMessages) {
  EXPECT_EQ(SpectrumError("FRA:4", Irregularity::kCrossLevel),
            "track spec 'FRA:4' has no cross-level spectrum (FRA Hamid–Yang gives vertical and "
            "alignment; FRA-SEED003 gives all four)");
  EXPECT_EQ(SpectrumError("ERRI:low:vertical", Irregularity::kGauge),
            "track spec 'ERRI:low:vertical' has no gauge spectrum (it gives vertical only)");
  EXPECT_EQ(SpectrumError("SNCF:poor", Irregularity::kAlignment),
            "track spec 'SNCF:poor' has no alignment spectrum (the form gives vertical only)");
  EXPECT_EQ(SpectrumError("FRYBA:2", Irregularity::kGauge),
            "track spec 'FRYBA:2' has no gauge spectrum (the form gives vertical only)");
  EXPECT_EQ(SpectrumError("POWER:1:2", Irregularity::kAlignment),
            "track spec 'POWER:1:2' has no alignment spectrum (it gives vertical unless "
            "',component=' says otherwise)");
}

TEST(TrackSpectrumSpec, ParseErrorMessages) {
  EXPECT_EQ(ParseError(std::string("TABLE:missing\0.psd", 18)),
            "track spec: character 14 is the control character 0x00");
  EXPECT_EQ(ParseError("ERRI:high\t"), "track spec: character 10 is the control character 0x09");
  EXPECT_EQ(ParseError("ERRI"),
            "track spec 'ERRI': expected a form ERRI:, FRA:, FRA-SEED003:, FRYBA:, SNCF:, "
            "TABLE: or POWER:, got 'ERRI'");
  EXPECT_EQ(ParseError("BOGUS:1"),
            "track spec 'BOGUS:1': expected a form ERRI:, FRA:, FRA-SEED003:, FRYBA:, SNCF:, "
            "TABLE: or POWER:, got 'BOGUS:1'");
  EXPECT_EQ(ParseError("ERRI:medium"),
            "track spec 'ERRI:medium': expected ERRI:low or ERRI:high, got 'ERRI:medium'");
  EXPECT_EQ(ParseError("FRA:7"), "track spec 'FRA:7': expected a track class 1..6, got '7'");
  EXPECT_EQ(ParseError("FRA:"), "track spec 'FRA:': expected a track class 1..6, got ''");
  EXPECT_EQ(ParseError("FRA:4:roll"),
            "track spec 'FRA:4:roll': expected a component vertical, alignment, cross-level or "
            "gauge, got 'roll'");
  EXPECT_EQ(ParseError("FRA:4:vertical:x"),
            "track spec 'FRA:4:vertical:x': expected FRA:class[:component], got "
            "'FRA:4:vertical:x'");
  EXPECT_EQ(ParseError("FRYBA:3:vertical"),
            "track spec 'FRYBA:3:vertical': expected FRYBA:class, got 'FRYBA:3:vertical'");
  EXPECT_EQ(ParseError("SNCF:bad"),
            "track spec 'SNCF:bad': expected SNCF:good or SNCF:poor, got 'SNCF:bad'");
  EXPECT_EQ(ParseError("TABLE:"), "track spec 'TABLE:': expected TABLE:path, got 'TABLE:'");
  EXPECT_EQ(ParseError("POWER:1"),
            "track spec 'POWER:1': expected POWER:C:n[:n|omega], got 'POWER:1'");
  EXPECT_EQ(ParseError("POWER:abc:2"),
            "track spec 'POWER:abc:2': expected a number C >= 0, got 'abc'");
  EXPECT_EQ(ParseError("POWER:-1:2"),
            "track spec 'POWER:-1:2': expected a number C >= 0, got '-1'");
  // Fuzzing (2026-12-21): POWER:2:2.1e49 made the realisation NaN; |n| <= 10 (tracks: 2..4).
  EXPECT_EQ(ParseError("POWER:2:2.1e49"),
            "track spec 'POWER:2:2.1e49': expected an exponent n with |n| <= 10, got '2.1e49'");
  EXPECT_EQ(ParseError("POWER:1:2:f"),
            "track spec 'POWER:1:2:f': expected the PSD variable n (per cycle/m) or omega (per "
            "rad/m), got 'f'");
  EXPECT_EQ(ParseError("ERRI:high,scale=x"),
            "track spec 'ERRI:high,scale=x': expected a scale factor >= 0, got 'x'");
  EXPECT_EQ(ParseError("ERRI:high,scale=-2"),
            "track spec 'ERRI:high,scale=-2': expected a scale factor >= 0, got '-2'");
  EXPECT_EQ(ParseError("ERRI:high,lambda=5"),
            "track spec 'ERRI:high,lambda=5': expected lambda=min:max (wavelengths in m), got "
            "'5'");
  EXPECT_EQ(ParseError("ERRI:high,lambda=120:1"),
            "track spec 'ERRI:high,lambda=120:1': expected lambda=min:max with 0 <= min < max, "
            "got '120:1'");
  EXPECT_EQ(ParseError("ERRI:high,lambda=1:1e"),
            "track spec 'ERRI:high,lambda=1:1e': expected a maximum wavelength in m, got '1e'");
  EXPECT_EQ(ParseError("ERRI:high,speed=3"),
            "track spec 'ERRI:high,speed=3': expected an option scale=, lambda= or component=, "
            "got 'speed=3'");
  EXPECT_EQ(ParseError("ERRI:high,2"),
            "track spec 'ERRI:high,2': expected an option scale=, lambda= or component=, got "
            "'2'");
  EXPECT_EQ(ParseError("ERRI:high:vertical,component=gauge"),
            "track spec 'ERRI:high:vertical,component=gauge': expected one component (already "
            "vertical), got 'component=gauge'");
}

}  // namespace
}  // namespace railfreq::psd
