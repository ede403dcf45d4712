#include "railfreq/studies/curving_study.h"

#include <algorithm>
#include <chrono>
#include <optional>
#include <filesystem>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <nlohmann/json.hpp>

#include "railfreq/contact/creep_force_law.h"
#include "railfreq/core/csv.h"
#include "railfreq/core/numerical_error.h"
#include "railfreq/general_vehicle/general_vehicle.h"
#include "railfreq/report/svg_plot.h"

namespace railfreq::studies {
namespace {

using general_vehicle::CurveCase;
using general_vehicle::CurvingEquilibrium;
using general_vehicle::CurvingWheel;
using general_vehicle::CurvingWheelset;

double YOverQ(const CurvingWheel& w) { return w.q_n > 0.0 ? w.y_n / w.q_n : 0.0; }

void CheckOptions(const CurvingOptions& o) {
  if (o.radii_m.empty() || o.speeds_mps.empty()) {
    throw std::invalid_argument("curving: give at least one radius and one speed");
  }
  if (o.radii_m.size() * o.speeds_mps.size() > static_cast<size_t>(kMaxCurvingCases)) {
    throw std::invalid_argument(fmt::format("curving: {} radii x {} speeds is more than {} cases",
                                            o.radii_m.size(), o.speeds_mps.size(), kMaxCurvingCases));
  }
  for (double r : o.radii_m) {
    if (std::isnan(r) || (r != 0.0 && std::abs(r) < 1.0)) {
      throw std::invalid_argument(fmt::format("curving: a radius must be at least 1 m (or 0 / inf for "
                                              "straight track), got {}", r));
    }
  }
  for (double v : o.speeds_mps) {
    if (!(v > 0.0) || !std::isfinite(v)) {
      throw std::invalid_argument(fmt::format("curving: a speed must be > 0, got {}", v));
    }
  }
  if (!(o.friction_coefficient > 0.0) || !std::isfinite(o.friction_coefficient)) {
    throw std::invalid_argument("curving: the friction coefficient must be > 0");
  }
}

// The leading wheelset: the largest x (the vehicle runs towards +x).
const CurvingWheelset& Leading(const CurvingEquilibrium& c) {
  return *std::max_element(c.wheelsets.begin(), c.wheelsets.end(),
                           [](const CurvingWheelset& a, const CurvingWheelset& b) { return a.x_m < b.x_m; });
}

nlohmann::json CaseJson(const CurvingEquilibrium& c) {
  nlohmann::json wheelsets = nlohmann::json::array();
  for (const CurvingWheelset& w : c.wheelsets) {
    nlohmann::json wheels = nlohmann::json::array();
    for (const CurvingWheel& h : w.wheels) {
      nlohmann::json contacts = nlohmann::json::array();
      for (const general_vehicle::CurvingContact& k : h.contacts) {
        contacts.push_back({{"kind", k.kind}, {"normal_kN", 1e-3 * k.normal_n},
                            {"contact_angle_mrad", 1e3 * k.contact_angle_rad},
                            {"rolling_radius_m", k.rolling_radius_m},
                            {"creepage_long", k.creepage_long}, {"creepage_lat", k.creepage_lat},
                            {"spin_1_per_m", k.spin_1_per_m}, {"creep_long_kN", 1e-3 * k.creep_long_n},
                            {"creep_lat_kN", 1e-3 * k.creep_lat_n}, {"saturation", k.saturation}});
      }
      wheels.push_back({{"side", h.side}, {"outer", h.outer}, {"Q_kN", 1e-3 * h.q_n}, {"Y_kN", 1e-3 * h.y_n},
                        {"Y_over_Q", YOverQ(h)}, {"longitudinal_kN", 1e-3 * h.longitudinal_n},
                        {"contacts", contacts}});
    }
    wheelsets.push_back({{"name", w.name}, {"x_m", w.x_m}, {"lateral_shift_mm", 1e3 * w.lateral_shift_m},
                         {"yaw_mrad", 1e3 * w.yaw_rad}, {"spin_rate_perturbation_rad_s", w.pitch_rate_rad_s},
                         {"sum_Y_kN", 1e-3 * w.sum_y_n}, {"wheels", wheels}});
  }
  nlohmann::json bodies = nlohmann::json::array();
  for (const auto& [name, shift] : c.body_shift) {
    bodies.push_back({{"name", name}, {"lateral_shift_mm", 1e3 * shift[0]}, {"yaw_mrad", 1e3 * shift[1]}});
  }
  const bool straight = c.curve.Curve().curvature_1_per_m == 0.0;
  return {{"radius_m", straight ? nlohmann::json(nullptr) : nlohmann::json(c.curve.radius_m)},
          {"cant_m", c.curve.cant_m}, {"speed_mps", c.curve.speed_mps},
          {"cant_deficiency_mm", 1e3 * c.cant_deficiency_m},
          {"lateral_acceleration_mps2", c.lateral_acceleration_mps2},
          {"largest_Y_over_Q", LargestYOverQ(c)}, {"traction_kN", 1e-3 * c.traction_n},
          {"speed_held_by", c.held_dof}, {"newton_iterations", c.iterations},
          {"continuation_steps", c.continuation_steps}, {"residual", c.residual},
          {"wheelsets", wheelsets}, {"bodies", bodies}, {"notes", c.notes}};
}

std::string WheelsCsv(const CurvingRun& run) {
  std::string s =
      "radius_m,cant_m,speed_mps,wheelset,side,outer,lateral_shift_mm,yaw_mrad,Q_kN,Y_kN,Y_over_Q,"
      "longitudinal_kN,contact,normal_kN,contact_angle_mrad,creepage_long,creepage_lat,spin_1_per_m,"
      "creep_long_kN,creep_lat_kN\n";
  for (const CurvingEquilibrium& c : run.cases) {
    for (const CurvingWheelset& w : c.wheelsets) {
      for (const CurvingWheel& h : w.wheels) {
        for (const general_vehicle::CurvingContact& k : h.contacts) {   // a row per loaded patch
        s += fmt::format("{:.10g},{:.10g},{:.10g},{},{},{},{:.8g},{:.8g},{:.8g},{:.8g},{:.8g},{:.8g},{},{:.8g},"
                         "{:.8g},{:.8g},{:.8g},{:.8g},{:.8g},{:.8g}\n",
                         c.curve.radius_m, c.curve.cant_m, c.curve.speed_mps, core::CsvField(w.name), h.side,
                         h.outer ? 1 : 0, 1e3 * w.lateral_shift_m, 1e3 * w.yaw_rad, 1e-3 * h.q_n, 1e-3 * h.y_n,
                         YOverQ(h), 1e-3 * h.longitudinal_n, k.kind, 1e-3 * k.normal_n,
                         1e3 * k.contact_angle_rad, k.creepage_long, k.creepage_lat, k.spin_1_per_m,
                         1e-3 * k.creep_long_n, 1e-3 * k.creep_lat_n);
        }
      }
    }
  }
  return s;
}

std::string DiagramCsv(const CurvingRun& run) {
  std::string s =
      "radius_m,cant_m,speed_mps,cant_deficiency_mm,largest_Y_over_Q,leading_sum_Y_kN,"
      "leading_lateral_shift_mm,leading_yaw_mrad,traction_kN\n";
  for (const CurvingEquilibrium& c : run.cases) {
    const CurvingWheelset& lead = Leading(c);
    s += fmt::format("{:.10g},{:.10g},{:.10g},{:.8g},{:.8g},{:.8g},{:.8g},{:.8g},{:.8g}\n", c.curve.radius_m,
                     c.curve.cant_m, c.curve.speed_mps, 1e3 * c.cant_deficiency_m, LargestYOverQ(c),
                     1e-3 * lead.sum_y_n, 1e3 * lead.lateral_shift_m, 1e3 * lead.yaw_rad, 1e-3 * c.traction_n);
  }
  return s;
}

// Largest Y/Q against the radius, one curve per speed.
std::string DiagramSvg(const CurvingRun& run) {
  report::PlotSpec p;
  p.title = "Quasi-static curving: largest Y/Q";
  p.subtitle = run.title;
  p.x_label = "Curve radius |R| (m)";
  p.y_label = "Largest Y/Q of any wheel (-)";
  p.log_x = true;
  p.log_y = false;
  p.id = "railfreq-curving";
  std::vector<double> speeds;
  for (const CurvingEquilibrium& c : run.cases) {
    if (std::find(speeds.begin(), speeds.end(), c.curve.speed_mps) == speeds.end()) speeds.push_back(c.curve.speed_mps);
  }
  for (double v : speeds) {
    report::PlotCurve curve;
    curve.label = fmt::format("V = {:.4g} m/s ({:.4g} km/h)", v, 3.6 * v);
    for (const CurvingEquilibrium& c : run.cases) {
      if (c.curve.speed_mps != v || c.curve.Curve().curvature_1_per_m == 0.0) continue;
      curve.x.push_back(std::abs(c.curve.radius_m));
      curve.y.push_back(LargestYOverQ(c));
    }
    p.curves.push_back(curve);
  }
  p.notes.push_back(fmt::format("cant {:.0f} mm, mu = {:.3g}, {}", 1e3 * run.cases.front().curve.cant_m,
                                run.friction_coefficient,
                                contact::CreepLawName(run.creep_law)));
  if (!run.failures.empty()) {
    std::string missing;
    for (const auto& [c, why] : run.failures) {
      missing += fmt::format("{}R = {:g} m at {:g} m/s", missing.empty() ? "" : "; ", c.radius_m, c.speed_mps);
    }
    p.notes.push_back("no steady state (left out): " + missing);
  }
  return report::RenderSvg(p);
}

}  // namespace

double LargestYOverQ(const CurvingEquilibrium& c) {
  double best = -1e300;
  for (const CurvingWheelset& w : c.wheelsets) {
    for (const CurvingWheel& h : w.wheels) best = std::max(best, YOverQ(h));
  }
  return best;
}

CurvingRun RunCurving(const general_vehicle::VehicleInputs& inputs, const CurvingOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  CheckOptions(o);
  CurvingRun run;
  run.title = inputs.title;
  run.deck = inputs.deck_file;
  run.friction_coefficient = o.friction_coefficient;
  general_vehicle::GeneralVehicleOptions go;
  go.nonlinear_profile_contact = true;
  go.friction_coefficient = o.friction_coefficient;
  go.creep_law = o.creep_law;
  go.fastsim_grid = o.fastsim_grid;
  run.creep_law = o.creep_law;
  const general_vehicle::GeneralVehicle gv =
      run.timings.Time("setup", [&] { return general_vehicle::BuildGeneralVehicle(inputs, go); });
  core::ScopedPhase solve(&run.timings, "solve");
  // FASTSIM and Polach near saturation: when Newton fails from straight track, the state of
  // the same case with Shen–Hedrick–Elkins (smooth, analytic Jacobian) is its start.
  std::optional<general_vehicle::GeneralVehicle> smooth;
  for (double r : o.radii_m) {
    for (double v : o.speeds_mps) {
      CurveCase c{r, o.cant_m, v, o.rail_distance_m};
      try {
        run.cases.push_back(general_vehicle::SolveCurvingEquilibrium(gv, c));
      } catch (const core::NumericalError& e) {
        if (o.creep_law == contact::CreepLaw::kShenHedrickElkins) {
          run.failures.emplace_back(c, e.what());
          continue;
        }
        bool smooth_solved = false;
        try {
          if (!smooth) {
            general_vehicle::GeneralVehicleOptions so = go;
            so.creep_law = contact::CreepLaw::kShenHedrickElkins;
            smooth = general_vehicle::BuildGeneralVehicle(inputs, so);
          }
          const general_vehicle::CurvingEquilibrium start = general_vehicle::SolveCurvingEquilibrium(*smooth, c);
          smooth_solved = true;
          c.q_start = start.q;
          c.qd_start = start.qd;
          general_vehicle::CurvingEquilibrium eq = general_vehicle::SolveCurvingEquilibrium(gv, c);
          eq.notes.push_back(fmt::format("solved from the Shen-Hedrick-Elkins state of the same case ({} failed from "
                                         "straight track)", contact::CreepLawName(o.creep_law)));
          run.cases.push_back(std::move(eq));
        } catch (const core::NumericalError&) {
          run.failures.emplace_back(
              c, smooth_solved ? fmt::format("{}; also from the Shen-Hedrick-Elkins state of the same case, which "
                                             "exists (--creep-law she solves it)",
                                             e.what())
                               : std::string(e.what()));
        }
      }
    }
  }
  solve.Stop();
  if (run.cases.empty()) {
    throw core::NumericalError(core::SolveStatus::kNoConvergence,
                               "no case has a quasi-static curving state: " + run.failures.front().second);
  }
  run.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

void PrintCurvingReport(std::ostream& out, const CurvingRun& run) {
  fmt::print(out, "railfreq-curving: {}\n", run.title);
  fmt::print(out, "quasi-static curving, nonlinear profile contact ({}, mu = {:.3g}); Y: wheel on rail, "
                  "towards the field side; sum Y: wheelset on track, towards the outside\n",
             contact::CreepLawName(run.creep_law),
             run.friction_coefficient);
  for (const CurvingEquilibrium& c : run.cases) {
    const bool straight = c.curve.Curve().curvature_1_per_m == 0.0;
    fmt::print(out, "\n{}, cant {:.1f} mm, V = {:.3f} m/s ({:.1f} km/h): cant deficiency {:.1f} mm, "
                    "a_y {:+.4f} m/s2; traction {:.3f} kN ({}); {} Newton iterations\n",
               straight ? std::string("straight track") : fmt::format("R = {:.1f} m", c.curve.radius_m),
               1e3 * c.curve.cant_m, c.curve.speed_mps, 3.6 * c.curve.speed_mps, 1e3 * c.cant_deficiency_m,
               c.lateral_acceleration_mps2, 1e-3 * c.traction_n, c.held_dof.empty() ? "none held" : c.held_dof,
               c.iterations);
    fmt::print(out, "  {:<14} {:>9} {:>9} {:>8} | {:<5} {:>3} {:>8} {:>8} {:>6} {:>8} {:>7} {:>6} {:>9} {:>9}\n",
               "wheelset", "y (mm)", "yaw(mrad)", "sumY kN", "wheel", "out", "Q (kN)", "Y (kN)", "Y/Q",
               "Fx (kN)", "delta", "kind", "xi", "eta");
    for (const CurvingWheelset& w : c.wheelsets) {
      for (int s = 0; s < 2; ++s) {
        const CurvingWheel& h = w.wheels[s];
        const general_vehicle::CurvingContact& k = h.contacts.front();
        const std::string head = s == 0 ? fmt::format("  {:<14} {:>9.3f} {:>9.3f} {:>8.2f}", w.name,
                                                      1e3 * w.lateral_shift_m, 1e3 * w.yaw_rad, 1e-3 * w.sum_y_n)
                                        : fmt::format("  {:<14} {:>9} {:>9} {:>8}", "", "", "", "");
        fmt::print(out, "{} | {:<5} {:>3} {:>8.2f} {:>8.2f} {:>6.3f} {:>8.2f} {:>7.1f} {:>6} {:>9.2e} {:>9.2e}\n", head,
                   h.side, h.outer ? "yes" : "", 1e-3 * h.q_n, 1e-3 * h.y_n, YOverQ(h), 1e-3 * h.longitudinal_n,
                   1e3 * k.contact_angle_rad, k.kind, k.creepage_long, k.creepage_lat);
        for (size_t i = 1; i < h.contacts.size(); ++i) {   // the other loaded patch (two-point)
          const general_vehicle::CurvingContact& o = h.contacts[i];
          fmt::print(out, "  {:<14} {:>9} {:>9} {:>8} | {:<5} {:>3} {:>8} {:>8} {:>6} {:>8} {:>7.1f} {:>6} {:>9.2e} {:>9.2e}\n",
                     "", "", "", "", "", "", fmt::format("N {:.2f}", 1e-3 * o.normal_n), "", "", "",
                     1e3 * o.contact_angle_rad, o.kind, o.creepage_long, o.creepage_lat);
        }
      }
    }
    for (const std::string& n : c.notes) fmt::print(out, "  note: {}\n", n);
  }
  for (const auto& [c, why] : run.failures) {
    fmt::print(out, "\nR = {} m, V = {} m/s: no steady state ({})\n", c.radius_m, c.speed_mps, why);
  }
  fmt::print(out, "\n(delta: contact angle, mrad; a wheel in two-point contact has a second line with its other "
                  "patch's normal force N (kN), angle, kind and creepages; without patches a contact is 'flange' "
                  "above {:.0f} mrad)\n",
             1e3 * general_vehicle::kFlangeContactAngleRad);
}

std::string CurvingResultsJson(const CurvingRun& run) {
  nlohmann::json j = CaseJson(run.cases.front());
  nlohmann::json cases = nlohmann::json::array();
  for (const CurvingEquilibrium& c : run.cases) cases.push_back(CaseJson(c));
  nlohmann::json failures = nlohmann::json::array();
  for (const auto& [c, why] : run.failures) {
    failures.push_back({{"radius_m", c.radius_m}, {"speed_mps", c.speed_mps}, {"message", why}});
  }
  j["program"] = "railfreq-curving";
  j["title"] = run.title;
  j["deck"] = std::filesystem::path(run.deck).filename().string();
  j["friction_coefficient"] = run.friction_coefficient;
  j["creep_law"] = contact::CreepLawName(run.creep_law);
  j["units"] = "SI; forces kN, shifts mm, angles mrad where the key says so";
  j["conventions"] = {{"radius", "> 0 curve to the left, < 0 to the right"},
                      {"Y", "lateral force of the wheel on the rail, positive towards the field side"},
                      {"sum_Y", "lateral force of the wheelset on the track, positive towards the outside "
                                "of the curve (to the right on straight track)"},
                      {"lateral_shift", "relative to the track centre line, positive to the left"},
                      {"yaw", "relative to the track tangent, positive nose to the left"}};
  j["cases"] = cases;
  j["failures"] = failures;
  nlohmann::json timings = nlohmann::json::object();
  for (const auto& [phase, seconds] : run.timings.phases()) timings[phase] = seconds;
  j["timings_s"] = timings;
  return j.dump(2) + "\n";
}

std::vector<core::OutputFile> CurvingOutputFiles(const CurvingRun& run) {
  std::vector<core::OutputFile> files = {{"results.json", CurvingResultsJson(run)},
                                         {"wheels.csv", WheelsCsv(run)}};
  if (run.cases.size() > 1) {
    files.push_back({"curving_diagram.csv", DiagramCsv(run)});
    files.push_back({"curving_yq.svg", DiagramSvg(run)});
  }
  return files;
}

}  // namespace railfreq::studies
