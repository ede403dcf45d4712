#include "railfreq/core/text.h"
#include "railfreq/psd/track_spectrum_spec.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

namespace railfreq::psd {
namespace {

using core::Lower;

std::vector<std::string> Split(const std::string& s, char sep) {
  std::vector<std::string> out;
  size_t start = 0;
  while (true) {
    const size_t p = s.find(sep, start);
    out.push_back(s.substr(start, p == std::string::npos ? std::string::npos : p - start));
    if (p == std::string::npos) break;
    start = p + 1;
  }
  return out;
}

[[noreturn]] void Fail(const std::string& text, const std::string& expected,
                       const std::string& got) {
  throw std::invalid_argument(
      fmt::format("track spec '{}': expected {}, got '{}'", text, expected, got));
}

double Number(const std::string& text, const std::string& what, const std::string& s) {
  size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(s, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (s.empty() || used != s.size() || !std::isfinite(v)) Fail(text, what, s);
  return v;
}

int Class(const std::string& text, const std::string& s) {
  if (s.size() != 1 || s[0] < '1' || s[0] > '6') Fail(text, "a track class 1..6", s);
  return s[0] - '0';
}

Irregularity Component(const std::string& text, const std::string& s) {
  const std::string l = Lower(s);
  if (l == "vertical") return Irregularity::kVertical;
  if (l == "alignment") return Irregularity::kAlignment;
  if (l == "cross-level" || l == "crosslevel") return Irregularity::kCrossLevel;
  if (l == "gauge") return Irregularity::kGauge;
  Fail(text, "a component vertical, alignment, cross-level or gauge", s);
}

}  // namespace

TrackSpec ParseTrackSpec(const std::string& text) {
  // A control character (a NUL from a deck or a fuzzer) would cut the messages that quote
  // the spec or its TABLE path (fuzz/regressions/track_spectrum/nul_in_table_path).
  for (size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c < 0x20 || c == 0x7f) {
      throw std::invalid_argument(fmt::format(
          "track spec: character {} is the control character 0x{:02x}", i + 1, c));
    }
  }
  TrackSpec spec;
  spec.text = text;
  const std::vector<std::string> parts = Split(text, ',');
  const std::string& form_text = parts[0];
  const size_t colon = form_text.find(':');
  const std::string kind = Lower(form_text.substr(0, colon));
  const std::string rest = colon == std::string::npos ? "" : form_text.substr(colon + 1);
  const std::vector<std::string> args =
      colon == std::string::npos ? std::vector<std::string>{} : Split(rest, ':');
  const std::string kForms = "ERRI:, FRA:, FRA-SEED003:, FRYBA:, SNCF:, TABLE: or POWER:";
  if (colon == std::string::npos) Fail(text, "a form " + kForms, form_text);
  auto optional_component = [&](size_t index, const std::string& usage) {
    if (args.size() > index + 1) Fail(text, usage, form_text);
    if (args.size() == index + 1) spec.component = Component(text, args[index]);
  };
  if (kind == "erri") {
    spec.form = TrackSpec::Form::kErri;
    const std::string level = args.empty() ? "" : Lower(args[0]);
    if (level != "low" && level != "high") Fail(text, "ERRI:low or ERRI:high", form_text);
    spec.high_or_poor = level == "high";
    optional_component(1, "ERRI:level[:component]");
  } else if (kind == "fra" || kind == "fra-seed003") {
    spec.form = kind == "fra" ? TrackSpec::Form::kFra : TrackSpec::Form::kFraSeed003;
    spec.track_class = Class(text, args.empty() ? "" : args[0]);
    optional_component(1, Lower(kind) == "fra" ? "FRA:class[:component]"
                                               : "FRA-SEED003:class[:component]");
  } else if (kind == "fryba") {
    spec.form = TrackSpec::Form::kFryba;
    if (args.size() != 1) Fail(text, "FRYBA:class", form_text);
    spec.track_class = Class(text, args[0]);
  } else if (kind == "sncf") {
    spec.form = TrackSpec::Form::kSncf;
    const std::string level = args.size() == 1 ? Lower(args[0]) : "";
    if (level != "good" && level != "poor") Fail(text, "SNCF:good or SNCF:poor", form_text);
    spec.high_or_poor = level == "poor";
  } else if (kind == "table") {
    spec.form = TrackSpec::Form::kTable;
    if (rest.empty()) Fail(text, "TABLE:path", form_text);
    spec.path = rest;
  } else if (kind == "power") {
    spec.form = TrackSpec::Form::kPower;
    if (args.size() != 2 && args.size() != 3) Fail(text, "POWER:C:n[:n|omega]", form_text);
    spec.c = Number(text, "a number C >= 0", args[0]);
    if (spec.c < 0.0) Fail(text, "a number C >= 0", args[0]);
    // Measured track PSDs fall as n^-2..n^-4; an exponent of 2.1e49 made n^-k over the
    // wavelengths 1 mm..10 km 0 or inf and the realisation NaN (fuzzing, track_spectrum,
    // 2026-12-21). A large C overflows as a numerical error of the run (psd_limits_test).
    spec.exponent = Number(text, "an exponent n with |n| <= 10", args[1]);
    if (std::abs(spec.exponent) > 10.0) Fail(text, "an exponent n with |n| <= 10", args[1]);
    if (args.size() == 3) {
      const std::string u = Lower(args[2]);
      if (u == "n") {
        spec.power_unit = SpatialUnit::kPerCyclePerMetre;
      } else if (u == "omega") {
        spec.power_unit = SpatialUnit::kPerRadPerMetre;
      } else {
        Fail(text, "the PSD variable n (per cycle/m) or omega (per rad/m)", args[2]);
      }
    }
  } else {
    Fail(text, "a form " + kForms, form_text);
  }
  for (size_t i = 1; i < parts.size(); ++i) {
    const std::string& opt = parts[i];
    const size_t eq = opt.find('=');
    const std::string key = Lower(opt.substr(0, eq));
    const std::string value = eq == std::string::npos ? "" : opt.substr(eq + 1);
    if (eq == std::string::npos) {
      Fail(text, "an option scale=, lambda= or component=", opt);
    } else if (key == "scale") {
      spec.scale = Number(text, "a scale factor >= 0", value);
      if (spec.scale < 0.0) Fail(text, "a scale factor >= 0", value);
      if (spec.scale > kMaxSpectrumScale) {
        Fail(text, fmt::format("a scale factor <= {:g} (a plausibility limit: {:g}x the amplitude)",
                               kMaxSpectrumScale, std::sqrt(kMaxSpectrumScale)), value);
      }
    } else if (key == "lambda") {
      const std::vector<std::string> mm = Split(value, ':');
      if (mm.size() != 2) Fail(text, "lambda=min:max (wavelengths in m)", value);
      const double lo = Number(text, "a minimum wavelength in m", mm[0]);
      const double hi = Number(text, "a maximum wavelength in m", mm[1]);
      if (!(lo >= 0.0) || !(hi > lo)) Fail(text, "lambda=min:max with 0 <= min < max", value);
      if ((lo > 0.0 && lo < kMinSpecWavelengthM) || hi > kMaxSpecWavelengthM) {
        Fail(text, fmt::format("wavelengths within {:g}..{:g} m (plausibility limits)", kMinSpecWavelengthM,
                               kMaxSpecWavelengthM), value);
      }
      spec.min_wavelength_m = lo;
      spec.max_wavelength_m = hi;
    } else if (key == "component") {
      const Irregularity c = Component(text, value);
      if (spec.component && *spec.component != c) {
        Fail(text, fmt::format("one component (already {})", ToString(*spec.component)), opt);
      }
      spec.component = c;
    } else {
      Fail(text, "an option scale=, lambda= or component=", opt);
    }
  }
  return spec;
}

bool Provides(const TrackSpec& spec, Irregularity c) {
  if (spec.component) return *spec.component == c;
  switch (spec.form) {
    case TrackSpec::Form::kErri:
    case TrackSpec::Form::kFraSeed003:
      return true;
    case TrackSpec::Form::kFra:
      return c == Irregularity::kVertical || c == Irregularity::kAlignment;
    case TrackSpec::Form::kFryba:
    case TrackSpec::Form::kSncf:
    case TrackSpec::Form::kTable:
    case TrackSpec::Form::kPower:
      return c == Irregularity::kVertical;
  }
  return false;
}

TrackSpectrum Spectrum(const TrackSpec& spec, Irregularity c,
                       const std::filesystem::path& base_dir) {
  if (!Provides(spec, c)) {
    std::string why;
    if (spec.component) {
      why = fmt::format("it gives {} only", ToString(*spec.component));
    } else if (spec.form == TrackSpec::Form::kFra) {
      why = "FRA Hamid–Yang gives vertical and alignment; FRA-SEED003 gives all four";
    } else if (spec.form == TrackSpec::Form::kTable || spec.form == TrackSpec::Form::kPower) {
      why = "it gives vertical unless ',component=' says otherwise";
    } else {
      why = "the form gives vertical only";
    }
    throw std::invalid_argument(
        fmt::format("track spec '{}' has no {} spectrum ({})", spec.text, ToString(c), why));
  }
  auto make = [&]() -> TrackSpectrum {
    switch (spec.form) {
      case TrackSpec::Form::kErri: return Erri(spec.high_or_poor, c);
      case TrackSpec::Form::kFra: return FraHamidYang(spec.track_class, c);
      case TrackSpec::Form::kFraSeed003: return FraSixClassSeed003(spec.track_class, c);
      case TrackSpec::Form::kFryba: return FraFryba(spec.track_class);
      case TrackSpec::Form::kSncf: return Sncf(spec.high_or_poor, c);
      case TrackSpec::Form::kTable: {
        std::filesystem::path p(spec.path);
        if (p.is_relative() && !base_dir.empty()) p = base_dir / p;
        return ReadTabulated(p, c);
      }
      case TrackSpec::Form::kPower: return PowerLaw(spec.c, spec.exponent, c, spec.power_unit);
    }
    throw std::logic_error("Spectrum: unknown form");
  };
  TrackSpectrum s = make();
  if (spec.scale != 1.0) s = s.Scaled(spec.scale);
  if (spec.min_wavelength_m) s = s.Limited(*spec.min_wavelength_m, *spec.max_wavelength_m);
  return s;
}

}  // namespace railfreq::psd
