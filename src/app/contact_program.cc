#include "app/contact_program.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ostream.h>

#include "app/cli_parsers.h"
#include "app/run_timings.h"
#include "railfreq/contact/delta_r_io.h"
#include "railfreq/contact/profile_io.h"
#include "railfreq/core/numerical_error.h"
#include "railfreq/core/phase_timings.h"
#include "railfreq/studies/contact_study.h"

namespace railfreq::app {
namespace {

using studies::ContactRunInputs;

/// |--y-start| limit, mm: a one-column Δr table starts at −y_max, and no table is wider
/// than contact::kMaxDeltaRExtentM (0.2 m), so ±100 mm is its half.
constexpr double kMaxYStartMm = 100.0;

/// Most wheel-profile samples of one contact table (lateral positions × samples per wheel,
/// each sampled once per roll iteration): 5e7 is 90 times EN 15302's table (201 positions
/// every 0.1 mm × 2801 samples every 0.05 mm, 0.5 s) — about a minute; a --y-step of 1 µm
/// on ±10 mm (5.6e7) would only take longer, not be more accurate.
constexpr double kMaxSearchSamples = 5e7;

/// A usage error: a bad or inconsistent option (exit 1).
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

const char* const kFooter = R"(
Conventions: track frame x forward, y to the LEFT, z up. Profile files give one side's
profile with y towards the FIELD side and z up (two-column files in mm, as EN 15302's
RUIC519*.dat / SUIC519A.dat) or are SIMPACK .prw/.prr files (header applied, z down in the
file). The same file serves both sides (mirrored) unless --wheel-left / --rail-left is given.
Δr = r_left − r_right (EN 15302), increasing with y. Contact angles are positive towards the
flange. Roll φ positive lifts the left wheel.

Outputs in DIR: results.json (y_mm[], delta_r_mm[], contact angles, roll angle, contact
positions, two-point contacts, equivalent_conicity[{amplitude_mm, tan_gamma_e, ...}], ...),
contact_geometry.csv, equivalent_conicity.csv, [contact_patch.csv], SVG plots. Written
atomically; nothing is written on error.
Exit codes: 0 ok, 1 usage or output error, 2 input file error, 3 numerical failure.

Examples:
  railfreq-contact --wheel RUIC519A.dat --rail SUIC519A.dat --gauge 1435.16 \
      --gauge-reference origin --inclination 0 --out e1.out
  railfreq-contact --wheel MBench_S1002_v3.prw --rail MBench_UIC60_v3.prr --gauge 1435 \
      --inclination 0 --flange-back -70 --normal-load 75000
  railfreq-contact --wheel s1002.dat --rail uic60.dat --gauge 1435 --inclination 1/40
  railfreq-contact --delta-r dr_ce_E1.dat --y-start -6.8 --y-step 0.1)";

struct Options {
  std::string wheel, wheel_left, rail, rail_left, delta_r, inclination, out, title;
  std::string gauge_reference = "top", roll = "solve", lateral_reference = "rail",
              interpolation = "cubic";
  double gauge = 0, gauge_depth = 14, back_to_back = 1360, flange_back = 0, flange_back_left = 0,
         radius_right = 460, radius_left = 460, y_max = 10, y_step = 0.1, y_start = 0, e0 = 0,
         r0 = 0, normal_load = 0, sample_step = 0.05, two_point_tol = 0.05;
  std::vector<double> amplitudes;
};

void Require(bool ok, const std::string& message) {
  if (!ok) throw UsageError(message);
}

std::string Stem(const std::string& path) { return std::filesystem::path(path).stem().string(); }

bool Given(const CLI::App& app, const char* name) { return app.count(name) > 0; }

/// A rail inclination "1/40", "1:40", "0.025" (a slope), "0": atan(slope).
/// @throws std::invalid_argument naming the text otherwise (slope must be in [0, 0.2)).
double ParseInclination(const std::string& text) {
  std::string t;
  for (char c : text) {
    if (c != ' ') t += c;
  }
  auto number = [&](const std::string& s, double* v) {
    if (s.empty()) return false;
    char* end = nullptr;
    *v = std::strtod(s.c_str(), &end);
    return end == s.c_str() + s.size() && std::isfinite(*v);
  };
  double slope = 0.0;
  const std::size_t sep = t.find_first_of("/:");
  if (sep != std::string::npos) {
    double a = 0.0, b = 0.0;
    if (!number(t.substr(0, sep), &a) || !number(t.substr(sep + 1), &b) || !(b > 0.0) ||
        !(a >= 0.0)) {
      throw std::invalid_argument(
          fmt::format("rail inclination \"{}\": expected 1/N, 1:N or a slope such as 0.025", text));
    }
    slope = a / b;
  } else if (!number(t, &slope)) {
    throw std::invalid_argument(
        fmt::format("rail inclination \"{}\": expected 1/N, 1:N or a slope such as 0.025", text));
  }
  if (!(slope >= 0.0 && slope < 0.2)) {
    throw std::invalid_argument(
        fmt::format("rail inclination \"{}\": the slope must be in [0, 0.2), got {}", text, slope));
  }
  return std::atan(slope);
}

void AddOptions(CLI::App& app, Options& o) {
  // Profiles mode.
  app.add_option("--wheel", o.wheel,
                 "wheel profile FILE (right wheel, and the left one unless --wheel-left)");
  app.add_option("--wheel-left", o.wheel_left, "left wheel profile FILE, if it differs");
  app.add_option("--rail", o.rail,
                 "rail profile FILE (right rail, and the left one unless --rail-left)");
  app.add_option("--rail-left", o.rail_left, "left rail profile FILE, if it differs");
  app.add_option("--gauge", o.gauge,
                 "track gauge MM, measured horizontally between the gauge faces at "
                 "--gauge-depth below --gauge-reference (required with profiles)")
      ->check(PositiveFinite());
  app.add_option("--gauge-reference", o.gauge_reference,
                 "where the gauge depth is counted from: 'top' (the rail top, EN 13848-1) or "
                 "'origin' (the rail profile's z = 0, EN 15302's benchmark)")
      ->capture_default_str();
  app.add_option("--gauge-depth", o.gauge_depth, "gauge measuring depth MM")
      ->check(PositiveFinite())
      ->capture_default_str();
  app.add_option("--inclination", o.inclination,
                 "rail cant towards the track centre applied to the rail profiles: 1/N, 1:N, a "
                 "slope such as 0.025, or 0 for profiles drawn canted (required with profiles)");
  app.add_option("--back-to-back", o.back_to_back, "wheel back-to-back distance MM")
      ->check(PositiveFinite())
      ->capture_default_str();
  app.add_option("--flange-back", o.flange_back,
                 "profile y (MM) of the flange back of the (right) wheel profile; default: the "
                 "profile's smallest y")
      ->check(FiniteRange(-300.0, 300.0));
  app.add_option("--flange-back-left", o.flange_back_left,
                 "same for the left wheel profile (default: --flange-back, or its smallest y)")
      ->check(FiniteRange(-300.0, 300.0));
  app.add_option("--radius-right", o.radius_right,
                 "nominal rolling radius MM of the right wheel at its wheel profile's origin")
      ->check(PositiveFinite())
      ->capture_default_str();
  app.add_option("--radius-left", o.radius_left, "nominal rolling radius MM of the left wheel")
      ->check(PositiveFinite())
      ->capture_default_str();
  app.add_option("--y-max", o.y_max, "lateral displacements from −y_max to +y_max MM")
      ->check(PositiveFinite())
      ->capture_default_str();
  app.add_option("--y-step", o.y_step,
                 "lateral step MM (profiles; default 0.1), or the grid step of a one-column "
                 "--delta-r file")
      ->check(PositiveFinite());
  app.add_option("--roll", o.roll,
                 "'solve': roll the wheelset so both wheels touch; 'ignore': lower each wheel "
                 "separately (as EN 15302's reference Δr)")
      ->capture_default_str();
  app.add_option("--lateral-reference", o.lateral_reference,
                 "the wheelset point y refers to: 'rail' (the point at rail level, default) or "
                 "'axle' (the axle centre; a roll φ then shifts the treads by r0·φ)")
      ->capture_default_str();
  app.add_option("--interpolation", o.interpolation,
                 "profile interpolation: 'cubic' (monotone-limited cubic Hermite) or 'linear'")
      ->capture_default_str();
  app.add_option("--sample-step", o.sample_step,
                 "wheel profile sampling step MM of the contact search (refined after; at most "
                 "1e5 samples per wheel)")
      ->check(PositiveFinite())
      ->capture_default_str();
  app.add_option("--two-point-tol", o.two_point_tol,
                 "gap MM below which a second local minimum counts as a two-point contact")
      ->check(NonNegativeFinite())
      ->capture_default_str();
  app.add_option("--normal-load", o.normal_load,
                 "normal force N on each contact: Hertz patch (a, b, p0) and Kalker's C11, C22, "
                 "C23, C33 at every contact (steel, E = 210 GPa, ν = 0.3)")
      ->check(PositiveFinite());
  // Δr mode.
  app.add_option("--delta-r", o.delta_r,
                 "start from a Δr FILE (mm): one value per line (give --y-start, --y-step) or "
                 "two columns 'y Δr'");
  app.add_option("--y-start", o.y_start, "y MM of the first value of a one-column --delta-r file")
      ->check(FiniteRange(-kMaxYStartMm, kMaxYStartMm));
  // Both.
  app.add_option("--amplitudes", o.amplitudes,
                 "amplitudes ŷ MM, comma-separated (default 0.1, 0.2, … 10)")
      ->delimiter(',');
  app.add_option("--e0", o.e0,
                 "half the lateral distance of the contact points MM, for the wavelength only "
                 "(tan γe does not depend on it; default: from the wheel placement, or 750)")
      ->check(PositiveFinite());
  app.add_option("--r0", o.r0,
                 "nominal rolling radius MM for the wavelength only (default: mean of the wheel "
                 "radii, or 460)")
      ->check(PositiveFinite());
  app.add_option("--title", o.title, "title written on the report and the plots");
  app.add_option("--out,-o", o.out, "output directory (default ./<wheel or Δr file stem>.out)");
}

/// The options of one mode are not given in the other; each mode's required ones are.
void CheckMode(const CLI::App& app) {
  const char* const profile_only[] = {"--wheel",
                                      "--wheel-left",
                                      "--rail",
                                      "--rail-left",
                                      "--gauge",
                                      "--gauge-reference",
                                      "--gauge-depth",
                                      "--inclination",
                                      "--back-to-back",
                                      "--flange-back",
                                      "--flange-back-left",
                                      "--radius-right",
                                      "--radius-left",
                                      "--y-max",
                                      "--roll",
                                      "--lateral-reference",
                                      "--interpolation",
                                      "--sample-step",
                                      "--two-point-tol",
                                      "--normal-load"};
  if (Given(app, "--delta-r")) {
    for (const char* name : profile_only) {
      Require(!Given(app, name), fmt::format("{} is not used with --delta-r", name));
    }
  } else {
    Require(Given(app, "--wheel"), "--wheel is required (or --delta-r)");
    Require(Given(app, "--rail"), "--rail is required");
    Require(Given(app, "--gauge"), "--gauge is required with profiles");
    Require(Given(app, "--inclination"),
            "--inclination is required with profiles (0 for rail profiles drawn canted)");
    Require(!Given(app, "--y-start"), "--y-start is only used with --delta-r");
  }
}

/// Amplitudes and the wavelength's e0, r0 (both modes).
void SetConicityInputs(const CLI::App& app, const Options& o, ContactRunInputs* in) {
  if (o.amplitudes.empty()) {
    in->amplitudes_m = contact::AmplitudeGrid(1e-4, 1e-4, 1e-2);
  } else {
    for (double a : o.amplitudes) {
      Require(a > 0.0 && a <= 100.0 && std::isfinite(a),
              fmt::format("--amplitudes: each amplitude must be in (0, 100] mm, got {}", a));
      in->amplitudes_m.push_back(a * 1e-3);
    }
  }
  if (Given(app, "--e0")) {
    Require(o.e0 > 0.0 && o.e0 < 2000.0, fmt::format("--e0 must be in (0, 2000) mm, got {}", o.e0));
    in->e0_m = o.e0 * 1e-3;
    in->inputs["conicity_e0_m"] = *in->e0_m;
  }
  if (Given(app, "--r0")) {
    Require(o.r0 > 0.0 && o.r0 < 2000.0, fmt::format("--r0 must be in (0, 2000) mm, got {}", o.r0));
    in->r0_m = o.r0 * 1e-3;
    in->inputs["conicity_r0_m"] = *in->r0_m;
  }
}

/// Δr mode: reads the file; returns the stem of the default output directory.
std::string SetDeltaRInputs(const CLI::App& app, const Options& o, ContactRunInputs* in) {
  contact::DeltaRGrid grid;
  if (Given(app, "--y-start") || Given(app, "--y-step")) {
    Require(Given(app, "--y-start") && Given(app, "--y-step"),
            "--y-start and --y-step go together (one value per line)");
    Require(o.y_step > 0.0 && std::isfinite(o.y_step),
            fmt::format("--y-step must be positive, got {}", o.y_step));
    grid.y_start_m = o.y_start * 1e-3;
    grid.y_step_m = o.y_step * 1e-3;
    in->inputs["y_start_m"] = *grid.y_start_m;
    in->inputs["y_step_m"] = *grid.y_step_m;
  }
  in->inputs["delta_r_file"] = o.delta_r;
  in->delta_r = contact::ReadDeltaRFile(o.delta_r, grid);
  return Stem(o.delta_r);
}

/// The ranges of the profiles-mode options.
void CheckProfileOptions(const Options& o) {
  Require(o.gauge > 1000.0 && o.gauge < 2000.0,
          fmt::format("--gauge must be in (1000, 2000) mm, got {}", o.gauge));
  Require(o.gauge_depth > 0.0 && o.gauge_depth <= 50.0,
          fmt::format("--gauge-depth must be in (0, 50] mm, got {}", o.gauge_depth));
  Require(o.gauge_reference == "top" || o.gauge_reference == "origin",
          fmt::format("--gauge-reference must be 'top' or 'origin', got '{}'", o.gauge_reference));
  Require(o.back_to_back > 0.5 * o.gauge && o.back_to_back < o.gauge,
          fmt::format("--back-to-back must lie between half the gauge and the gauge "
                      "({} … {} mm), got {}",
                      0.5 * o.gauge, o.gauge, o.back_to_back));
  for (const auto& [name, v] :
       {std::pair{"--radius-right", o.radius_right}, std::pair{"--radius-left", o.radius_left}}) {
    Require(v > 100.0 && v < 1000.0, fmt::format("{} must be in (100, 1000) mm, got {}", name, v));
  }
  for (const auto& [name, v] : {std::pair{"--flange-back", o.flange_back},
                                std::pair{"--flange-back-left", o.flange_back_left}}) {
    Require(std::abs(v) < 300.0, fmt::format("{} must be within ±300 mm, got {}", name, v));
  }
  Require(o.y_step > 0.0 && o.y_step <= 5.0,
          fmt::format("--y-step must be in (0, 5] mm, got {}", o.y_step));
  Require(o.y_max >= o.y_step && o.y_max <= 60.0,
          fmt::format("--y-max must be in [y-step, 60] mm, got {}", o.y_max));
  Require(o.roll == "solve" || o.roll == "ignore",
          fmt::format("--roll must be 'solve' or 'ignore', got '{}'", o.roll));
  Require(
      o.lateral_reference == "rail" || o.lateral_reference == "axle",
      fmt::format("--lateral-reference must be 'rail' or 'axle', got '{}'", o.lateral_reference));
  Require(o.interpolation == "cubic" || o.interpolation == "linear",
          fmt::format("--interpolation must be 'cubic' or 'linear', got '{}'", o.interpolation));
  Require(o.sample_step > 0.0 && o.sample_step <= 1.0,
          fmt::format("--sample-step must be in (0, 1] mm, got {}", o.sample_step));
  Require(o.two_point_tol >= 0.0 && o.two_point_tol <= 10.0,
          fmt::format("--two-point-tol must be in [0, 10] mm, got {}", o.two_point_tol));
}

/// The left wheel and rail files: the right ones unless --wheel-left / --rail-left.
std::string LeftWheel(const CLI::App& app, const Options& o) {
  return Given(app, "--wheel-left") ? o.wheel_left : o.wheel;
}
std::string LeftRail(const CLI::App& app, const Options& o) {
  return Given(app, "--rail-left") ? o.rail_left : o.rail;
}

/// The wheelset and track of profiles mode: reads the profile files.
contact::WheelsetTrackSetup ProfileSetup(const CLI::App& app, const Options& o,
                                         double inclination_rad, ContactRunInputs* in) {
  using contact::ProfileKind;
  using contact::ReadProfile;
  const contact::ProfileInterpolation interp = o.interpolation == "linear"
                                                   ? contact::ProfileInterpolation::kLinear
                                                   : contact::ProfileInterpolation::kMonotoneCubic;
  contact::WheelsetTrackSetup s;
  const std::string wl = LeftWheel(app, o);
  const std::string rl = LeftRail(app, o);
  s.wheel_right = ReadProfile(o.wheel, ProfileKind::kWheel, interp, &in->notes);
  s.wheel_left =
      wl == o.wheel ? s.wheel_right : ReadProfile(wl, ProfileKind::kWheel, interp, &in->notes);
  s.rail_right = ReadProfile(o.rail, ProfileKind::kRail, interp, &in->notes);
  s.rail_left =
      rl == o.rail ? s.rail_right : ReadProfile(rl, ProfileKind::kRail, interp, &in->notes);
  s.rail_inclination_rad = inclination_rad;
  s.track_gauge_m = o.gauge * 1e-3;
  s.gauge_measuring_depth_m = o.gauge_depth * 1e-3;
  if (o.gauge_reference == "origin") s.gauge_reference_z_m = 0.0;
  s.back_to_back_m = o.back_to_back * 1e-3;
  if (Given(app, "--flange-back")) s.flange_back_right_y_m = o.flange_back * 1e-3;
  if (Given(app, "--flange-back-left")) {
    s.flange_back_left_y_m = o.flange_back_left * 1e-3;
  } else if (Given(app, "--flange-back") && wl == o.wheel) {
    s.flange_back_left_y_m = s.flange_back_right_y_m;
  }
  s.nominal_radius_right_m = o.radius_right * 1e-3;
  s.nominal_radius_left_m = o.radius_left * 1e-3;
  return s;
}

/// The profiles-mode inputs echoed in results.json (SI).
void EchoProfileInputs(const CLI::App& app, const Options& o, const contact::WheelsetTrackSetup& s,
                       ContactRunInputs* in) {
  nlohmann::json& j = in->inputs;
  j["wheel_right"] = o.wheel;
  j["wheel_left"] = LeftWheel(app, o);
  j["rail_right"] = o.rail;
  j["rail_left"] = LeftRail(app, o);
  j["track_gauge_m"] = s.track_gauge_m;
  j["gauge_measured_from"] = o.gauge_reference == "top" ? "rail top" : "rail profile origin";
  j["gauge_measuring_depth_m"] = s.gauge_measuring_depth_m;
  j["rail_inclination"] = o.inclination;
  j["rail_inclination_rad"] = s.rail_inclination_rad;
  j["back_to_back_m"] = s.back_to_back_m;
  j["flange_back_right_m"] =
      s.flange_back_right_y_m ? *s.flange_back_right_y_m : s.wheel_right.y_min();
  j["flange_back_left_m"] = s.flange_back_left_y_m ? *s.flange_back_left_y_m : s.wheel_left.y_min();
  j["nominal_radius_right_m"] = s.nominal_radius_right_m;
  j["nominal_radius_left_m"] = s.nominal_radius_left_m;
  j["y_max_m"] = o.y_max * 1e-3;
  j["y_step_m"] = o.y_step * 1e-3;
  j["roll"] = o.roll;
  j["lateral_reference"] = o.lateral_reference == "rail" ? "rail level" : "axle centre";
  j["interpolation"] = o.interpolation;
  j["sample_step_m"] = in->search.sample_step_m;
  j["two_point_gap_tolerance_m"] = in->search.two_point_gap_tolerance_m;
  if (in->normal_load_n) j["normal_load_n"] = *in->normal_load_n;
}

/// Profiles mode: checks the options, reads the profiles; returns the stem of the default
/// output directory.
std::string SetProfileInputs(const CLI::App& app, const Options& o, ContactRunInputs* in) {
  CheckProfileOptions(o);
  if (Given(app, "--normal-load")) {
    Require(o.normal_load > 0.0 && o.normal_load < 1e7,
            fmt::format("--normal-load must be in (0, 1e7) N, got {}", o.normal_load));
    in->normal_load_n = o.normal_load;
  }
  double inclination = 0.0;
  try {
    inclination = ParseInclination(o.inclination);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--inclination: ") + e.what());
  }
  try {
    in->y_m = contact::SymmetricGrid(o.y_max * 1e-3, o.y_step * 1e-3);
  } catch (const std::invalid_argument& e) {
    throw UsageError(fmt::format("--y-max {} / --y-step {}: {}", o.y_max, o.y_step, e.what()));
  }
  contact::WheelsetTrackSetup s = ProfileSetup(app, o, inclination, in);
  const double samples = contact::WheelSampleCount(s, o.sample_step * 1e-3);
  if (!(samples <= contact::kMaxWheelSamples)) {
    const double span_mm = 1e3 * std::max(s.wheel_right.y_max() - s.wheel_right.y_min(),
                                          s.wheel_left.y_max() - s.wheel_left.y_min());
    throw UsageError(fmt::format(
        "--sample-step {:g} mm: the contact search would sample the {:.4g} mm wide wheel "
        "profile at {:.3g} points per wheel and lateral position, more than the limit {:g} "
        "(use a step of at least {:.3g} mm)",
        o.sample_step, span_mm, samples, contact::kMaxWheelSamples,
        span_mm / (contact::kMaxWheelSamples - 1.0)));
  }
  const double work = samples * static_cast<double>(in->y_m.size());
  if (!(work <= kMaxSearchSamples)) {
    throw UsageError(fmt::format(
        "--y-max {:g} / --y-step {:g} / --sample-step {:g} mm: {} lateral positions × {:.4g} "
        "wheel samples = {:.3g} gap evaluations per wheel, more than the limit {:g} (use a "
        "coarser --y-step or --sample-step)",
        o.y_max, o.y_step, o.sample_step, in->y_m.size(), samples, work, kMaxSearchSamples));
  }
  in->search.roll =
      o.roll == "solve" ? contact::RollTreatment::kSolve : contact::RollTreatment::kIgnore;
  in->search.lateral_reference = o.lateral_reference == "rail"
                                     ? contact::LateralReference::kRailLevel
                                     : contact::LateralReference::kAxleCentre;
  in->search.sample_step_m = o.sample_step * 1e-3;
  in->search.two_point_gap_tolerance_m = o.two_point_tol * 1e-3;
  EchoProfileInputs(app, o, s, in);
  in->setup = std::move(s);
  return Stem(o.wheel);
}

/// The unit of each input from its name's suffix: _m, _rad, _n; else none.
void SetInputUnits(ContactRunInputs* in) {
  for (auto it = in->inputs.begin(); it != in->inputs.end(); ++it) {
    const std::string& k = it.key();
    const auto ends = [&](const char* suf) {
      const std::string s(suf);
      return k.size() >= s.size() && k.compare(k.size() - s.size(), s.size(), s) == 0;
    };
    in->input_units[k] = ends("_m") ? "m" : ends("_rad") ? "rad" : ends("_n") ? "N" : "";
  }
}

/// Everything after the parse: inputs, run, report, outputs.
/// results.json's timings_s (app/run_timings.h): "setup" (options, reading the profiles or
/// the Δr table), "solve" (studies::RunContact, which also renders the CSV and SVG files),
/// "output" (the printed report) and "total".
int RunParsed(const CLI::App& app, const Options& o, std::ostream& out, std::ostream& err) {
  const auto start = std::chrono::steady_clock::now();
  core::PhaseTimings timings;
  core::ScopedPhase setup_phase(&timings, "setup");
  ContactRunInputs in;
  in.title = o.title;
  CheckMode(app);
  SetConicityInputs(app, o, &in);
  const std::string stem =
      Given(app, "--delta-r") ? SetDeltaRInputs(app, o, &in) : SetProfileInputs(app, o, &in);
  SetInputUnits(&in);
  const std::filesystem::path dir =
      o.out.empty() ? std::filesystem::path(stem + ".out") : std::filesystem::path(o.out);
  setup_phase.Stop();
  studies::ContactRun run = timings.Time("solve", [&] { return studies::RunContact(in); });
  core::ScopedPhase output_phase(&timings, "output");
  studies::PrintContactReport(out, run);
  for (const std::string& w : run.results.warnings) {
    fmt::print(err, "railfreq-contact: warning: {}\n", w);
  }
  output_phase.Stop();
  timings.Add("total", SecondsSince(start));
  run.results.extra["timings_s"] = TimingsJson(timings);
  studies::WriteContactOutputs(run, dir);
  fmt::print(out,
             "\nSUMMARY: {} lateral positions, {} amplitudes; outputs in {}/ "
             "(results.json, {} other files)\n",
             run.delta_r->y().size(), run.kinematic.size(), dir.string(), run.files.size());
  return 0;
}

}  // namespace

int ContactProgramMain(int argc, char** argv, std::ostream& out, std::ostream& err) {
  CLI::App app{
      "railfreq-contact: rigid wheel–rail contact geometry of a wheelset on straight track "
      "(contact points, rolling radius difference Δr(y), contact angles, roll, two-point "
      "contact; optionally Hertz patches and Kalker coefficients) and EN 15302 equivalent "
      "conicity tan γe(ŷ) by the Standard's kinematic method and by Annex C's regression. "
      "Either from wheel and rail profiles, or from a given Δr function (--delta-r).",
      "railfreq-contact"};
  app.footer(kFooter);
  Options o;
  AddOptions(app, o);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    out << app.help();
    return 0;
  } catch (const CLI::ParseError& e) {
    fmt::print(err, "railfreq-contact: error: {}\nRun with --help for the options.\n", e.what());
    return 1;
  }
  try {
    return RunParsed(app, o, out, err);
  } catch (const UsageError& e) {
    fmt::print(err, "railfreq-contact: error: {}\n", e.what());
    return 1;
  } catch (const contact::ProfileError& e) {
    fmt::print(err, "{}\n", e.what());
    return 2;
  } catch (const core::NumericalError& e) {
    fmt::print(err, "railfreq-contact: numerical error: {}\n", e.what());
    return 3;
  } catch (const std::exception& e) {
    // std::invalid_argument and every other error: exit 1.
    fmt::print(err, "railfreq-contact: error: {}\n", e.what());
    return 1;
  }
}

}  // namespace railfreq::app
