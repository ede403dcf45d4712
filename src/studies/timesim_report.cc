// The printed report and the output files of railfreq-timesim (studies/timesim_study.h).
#include "railfreq/studies/timesim_study.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <sstream>

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <nlohmann/json.hpp>

#include "railfreq/report/svg_plot.h"

namespace railfreq::studies {

namespace {

std::string Speed(const std::optional<double>& v) { return v ? fmt::format("{:.2f}", *v) : "-"; }
std::string Diff(const std::optional<double>& v, const std::optional<double>& ref) {
  return v && ref ? fmt::format("{:+.2f}%", 100 * (*v / *ref - 1)) : "";
}

void PrintCriticalRamp(std::ostream& out, const CriticalRampComparison& c) {
  fmt::print(out, "\nCRITICAL SPEED, LINEAR AGAINST THE RAMP METHOD (signal {}, rate {:.3g} m/s per s)\n",
             c.signal, c.rate_mps2);
  if (c.down) {
    fmt::print(out, "  ramp down: {:.4g} mm initial, {:.3g} s at {:.2f} m/s, then down to {:.2f} m/s "
                    "({} steps, {:.1f} s wall)\n", c.down_amplitude_m * 1e3, c.hold_s, c.v_max_mps,
               c.v_min_mps, c.down->stats.steps, c.down->wall_time_s);
  }
  if (c.up) {
    fmt::print(out, "  ramp up: {:.4g} mm initial at {:.2f} m/s, up to {:.2f} m/s (atol {:.2g} m; {} steps, "
                    "{:.1f} s wall)\n", c.up_amplitude_m * 1e3, c.v_up_start_mps, c.v_max_mps, c.up->atol_m,
               c.up->stats.steps, c.up->wall_time_s);
  }
  if (c.limit_cycle_amplitude_m > 0.0) {
    fmt::print(out, "  limit cycle at {:.2f} m/s: amplitude {:.3f} mm, {:.3f} Hz\n", c.v_max_mps,
               c.limit_cycle_amplitude_m * 1e3, c.limit_cycle_frequency_hz);
  }
  fmt::print(out, "  {:<46} {:>10} {:>12} {:>11}\n", "quantity", "linear", "time domain", "difference");
  const std::optional<double>& vl = c.linear_critical_mps;
  fmt::print(out, "  {:<46} {:>10} {:>12} {:>11}\n", "Hopf point: ramp-up envelope minimum (m/s)", Speed(vl),
             Speed(c.hopf_mps), Diff(c.hopf_mps, vl));
  if (c.hopf_mps) {
    fmt::print(out, "  {:<46} {:>10.3f} {:>12.3f} {:>11}\n", "  hunting frequency there (Hz)", c.linear_frequency_hz,
               c.hopf_frequency_hz, Diff(c.hopf_frequency_hz, c.linear_frequency_hz));
  }
  fmt::print(out, "  {:<46} {:>10} {:>12} {:>11}\n", "nonlinear critical speed: ramp down (m/s)", Speed(vl),
             Speed(c.nonlinear_critical_mps), Diff(c.nonlinear_critical_mps, vl));
  if (c.nonlinear_critical_mps) {
    fmt::print(out, "  {:<46} {:>10.3f} {:>12.3f} {:>11}\n", "  hunting frequency there (Hz)", c.linear_frequency_hz,
               c.nonlinear_frequency_hz, Diff(c.nonlinear_frequency_hz, c.linear_frequency_hz));
  }
  if (c.jump_mps) {
    fmt::print(out, "  {:<46} {:>10} {:>12} {:>11}\n", "jump to hunting: ramp up (m/s)", Speed(vl),
               Speed(c.jump_mps), Diff(c.jump_mps, vl));
  }
  if (!c.linear_mode.empty()) fmt::print(out, "  linear critical mode: {}\n", c.linear_mode);
  if (!c.deck_linear_contact.empty()) {
    fmt::print(out, "  'linear' is the time-domain model linearised at the centred wheelset (tangent of the contact tables).\n"
                    "  The deck's own linear analysis ({}):\n", c.deck_linear_contact);
    fmt::print(out, "  {:<46} {:>10} {:>12} {:>11}\n", "  nonlinear critical speed against it (m/s)",
               Speed(c.deck_linear_critical_mps), Speed(c.nonlinear_critical_mps),
               Diff(c.nonlinear_critical_mps, c.deck_linear_critical_mps));
    if (c.deck_linear_critical_mps && c.nonlinear_critical_mps) {
      fmt::print(out, "  {:<46} {:>10.3f} {:>12.3f} {:>11}\n", "  hunting frequency (Hz)", c.deck_linear_frequency_hz,
                 c.nonlinear_frequency_hz, Diff(c.nonlinear_frequency_hz, c.deck_linear_frequency_hz));
    }
  }
  fmt::print(out, "  (nonlinear critical speed: last cycle with at least 0.1 of the limit-cycle amplitude;\n"
                  "   both ramps are biased by the rate: halve it to see the bias)\n");
}

}  // namespace

void PrintTimesimReport(std::ostream& out, const TimesimRun& run) {
  fmt::print(out, "RAILFREQ-TIMESIM  nonlinear time integration (CVODE)\n{}\n\n", run.title);
  fmt::print(out, "Speed {:.4g}{} m/s; duration {:.4g} s, output every {:.4g} s; track: {}\n",
             run.speed_start_mps,
             run.speed_end_mps != run.speed_start_mps ? fmt::format(" -> {:.4g}", run.speed_end_mps) : "",
             run.duration_s, run.output_step_s, run.track_description);
  fmt::print(out, "Contact: {}\n", run.contact_description);
  fmt::print(out, "{}", run.equilibrium_text);
  fmt::print(out, "Integrator: {} rtol {:.3g}, atol {:.3g} m (rates /{:.3g} s); {} steps, {} RHS "
                  "evaluations, {} Jacobians, {} error-test failures; wall time {:.3f} s\n",
             run.integrator.method == timesim::Method::kBdf ? "CVODE BDF" : "CVODE Adams",
             run.integrator.relative_tolerance, run.integrator.absolute_tolerance_m,
             run.integrator.rate_time_scale_s, run.stats.steps, run.stats.rhs_evaluations,
             run.stats.jacobian_evaluations, run.stats.error_test_failures, run.wall_time_s);
  for (const std::string& w : run.warnings) fmt::print(out, "WARNING: {}\n", w);
  if (!run.times_s.empty()) fmt::print(out, "\nLateral position relative to the track centre line (mm): max |y - delta|, final\n");
  for (size_t b = 0; b < run.lateral_names.size() && !run.times_s.empty(); ++b) {
    const Eigen::RowVectorXd r = run.lateral_relative.row(b);
    fmt::print(out, "  {:<24} {:>10.4f} {:>10.4f}\n", run.lateral_names[b], r.cwiseAbs().maxCoeff() * 1e3,
               r[r.size() - 1] * 1e3);
  }
  if (!run.wheel_names.empty() && run.wheel_q.cols() > 0) {
    fmt::print(out, "\nWheel-rail forces (Y: wheel on rail, + left; Q: wheel load): maxima over the run\n");
    fmt::print(out, "  {:<24} {:>10} {:>10} {:>10} {:>8}\n", "wheel", "max|Y| kN", "min Q kN", "max Q kN", "max|Y/Q|");
    for (size_t w = 0; w < run.wheel_names.size(); ++w) {
      const Eigen::Index r = static_cast<Eigen::Index>(w);
      const Eigen::RowVectorXd yq = run.wheel_y.row(r).array() / run.wheel_q.row(r).array().max(1.0);
      fmt::print(out, "  {:<24} {:>10.2f} {:>10.2f} {:>10.2f} {:>8.3f}\n", run.wheel_names[w],
                 run.wheel_y.row(r).cwiseAbs().maxCoeff() / 1e3, run.wheel_q.row(r).minCoeff() / 1e3,
                 run.wheel_q.row(r).maxCoeff() / 1e3, yq.cwiseAbs().maxCoeff());
    }
    for (size_t a = 0; a < run.axle_names.size(); ++a) {
      fmt::print(out, "  {:<24} max|sum Y| {:>8.2f} kN (Prud'homme limit 10 + P/3 = {:.2f} kN)\n", run.axle_names[a],
                 run.axle_sum_y.row(static_cast<Eigen::Index>(a)).cwiseAbs().maxCoeff() / 1e3,
                 run.prudhomme_limit_n[a] / 1e3);
    }
  }
  if (run.en14363) {
    fmt::print(out, "\nEN 14363 running safety (filtered, 2 m sliding means; limits and sources in "
                    "analysis/en14363_assessment.h; several limits ASSUMED there):\n");
    std::ostringstream table;
    analysis::PrintEn14363Table(table, *run.en14363);
    out << table.str();
  }
  if (!run.frf.empty()) {
    fmt::print(out, "\nFRF COMPARISON: {} (steady state from rest, 3 periods fitted)\n", run.frf_output);
    fmt::print(out, "  {:>8} {:>12} {:>12} {:>9} {:>10} {:>10} {:>9}\n", "f (Hz)", "|H| linear",
               "|H| time", "diff %", "phase lin", "phase time", "diff deg");
    for (const FrfComparison& c : run.frf) {
      const double pl = std::arg(c.linear) * 180 / M_PI, pt = std::arg(c.time_domain) * 180 / M_PI;
      double dp = pt - pl;
      while (dp > 180) dp -= 360;
      while (dp < -180) dp += 360;
      fmt::print(out, "  {:>8.4g} {:>12.5g} {:>12.5g} {:>+9.3f} {:>10.2f} {:>10.2f} {:>+9.3f}\n",
                 c.frequency_hz, std::abs(c.linear), std::abs(c.time_domain),
                 100 * (std::abs(c.time_domain) / std::abs(c.linear) - 1), pl, pt, dp);
    }
  }
  if (!run.psd.empty()) {
    fmt::print(out, "\nPSD COMPARISON: car body displacement on the random track, band {:.4g}-{:.4g} Hz "
                    "(time record after a 10 % spin-up)\n", run.psd_band_lo_hz, run.psd_band_hi_hz);
    fmt::print(out, "  {:<14} {:>12} {:>12} {:>9} {:>10} {:>12} {:>6}\n", "output", "rms linear",
               "rms time", "diff %", "Gauss SE %", "Welch/lin", "bins");
    for (const PsdComparison& c : run.psd) {
      fmt::print(out, "  {:<14} {:>12.5g} {:>12.5g} {:>+9.2f} {:>10.2f} {:>12.4f} {:>6}\n", c.output,
                 c.rms_linear, c.rms_time, 100 * (c.rms_time / c.rms_linear - 1), 100 * c.gaussian_rms_se,
                 c.welch_mean_ratio, c.welch_bins);
    }
  }
  if (run.critical_ramp) PrintCriticalRamp(out, *run.critical_ramp);
  if (run.decay) {
    const DecayComparison& d = *run.decay;
    fmt::print(out, "\nDECAY COMPARISON: {} (signal {}, initial amplitude {:.3g})\n", d.mode_label, d.dof,
               d.amplitude);
    fmt::print(out, "  {:<22} {:>12} {:>12} {:>12}\n", "quantity", "linear", "time domain", "difference");
    fmt::print(out, "  {:<22} {:>12.5f} {:>12.5f} {:>+11.3f}%\n", "frequency (Hz)", d.linear_frequency_hz,
               d.measured_frequency_hz, 100 * (d.measured_frequency_hz / d.linear_frequency_hz - 1));
    fmt::print(out, "  {:<22} {:>12.5f} {:>12.5f} {:>+11.3f}%\n", "damping ratio", d.linear_damping_ratio,
               d.measured_damping_ratio, 100 * (d.measured_damping_ratio / d.linear_damping_ratio - 1));
    fmt::print(out, "  ({} maxima)\n", d.cycles);
  }
}

namespace {

// A layout run: Y and Q of every wheel against the leading wheelset's position s.
void AddLayoutPlots(const TimesimRun& run, std::vector<core::OutputFile>* files) {
  for (const bool lateral : {true, false}) {
    report::PlotSpec p;
    p.title = lateral ? "Lateral wheel forces Y along the track" : "Vertical wheel forces Q along the track";
    p.subtitle = "TIMESIM: " + run.title;
    p.x_label = "Position of the leading wheelset s (m)";
    p.y_label = lateral ? "Y (kN)" : "Q (kN)";
    p.log_x = p.log_y = false;
    p.id = lateral ? "railfreq-wheel-y" : "railfreq-wheel-q";
    p.notes = {lateral ? "Y: force of the wheel on the rail in the track frame, + left"
                       : "Q: the rail's vertical force on the wheel",
               fmt::format("V = {:.4g} m/s; wheel w of wheelset j meets the track at s − (x_lead − x_j)",
                           run.speed_start_mps)};
    const Eigen::MatrixXd& m = lateral ? run.wheel_y : run.wheel_q;
    for (size_t i = 0; i < run.wheel_names.size(); ++i) {
      report::PlotCurve c;
      c.label = run.wheel_names[i];
      c.x = run.path_m;
      for (Eigen::Index k = 0; k < m.cols(); ++k) c.y.push_back(m(static_cast<Eigen::Index>(i), k) / 1e3);
      p.curves.push_back(c);
    }
    files->push_back({lateral ? "wheel_y.svg" : "wheel_q.svg", report::RenderSvg(p)});
  }
}

void AddTimeHistoryFiles(const TimesimRun& run, std::vector<core::OutputFile>* out) {
  std::vector<core::OutputFile>& files = *out;
  auto csv = [&](const std::vector<std::string>& names, const Eigen::MatrixXd& m, const std::string& unit) {
    std::string s = "time_s";
    for (const std::string& n : names) s += "," + n + " [" + unit + "]";
    s += "\n";
    for (size_t k = 0; k < run.times_s.size(); ++k) {
      s += fmt::format("{}", run.times_s[k]);
      for (Eigen::Index i = 0; i < m.rows(); ++i) s += fmt::format(",{}", m(i, k));
      s += "\n";
    }
    return s;
  };
  files.push_back({"dofs.csv", csv(run.dof_names, run.q, "m or rad")});
  files.push_back({"lateral.csv", csv(run.lateral_names, run.lateral_relative, "m")});
  report::PlotSpec plot;
  plot.title = "Lateral position relative to the track centre line";
  plot.subtitle = "TIMESIM: " + run.title;
  plot.x_label = "Time (s)";
  plot.y_label = "y - delta (mm)";
  plot.log_x = plot.log_y = false;
  plot.notes = {fmt::format("V = {:.4g} m/s; {}", run.speed_start_mps, run.track_description)};
  plot.id = "railfreq-lateral";
  for (size_t b = 0; b < run.lateral_names.size(); ++b) {
    report::PlotCurve c;
    c.label = run.lateral_names[b];
    c.x = run.times_s;
    for (Eigen::Index k = 0; k < run.lateral_relative.cols(); ++k) c.y.push_back(run.lateral_relative(b, k) * 1e3);
    plot.curves.push_back(c);
  }
  files.push_back({"lateral_positions.svg", report::RenderSvg(plot)});
  if (run.wheel_names.empty()) return;
  std::string w = run.layout_run ? "time_s,s_m" : "time_s";
  for (const std::string& n : run.wheel_names) {
    w += fmt::format(",{0}.Y [N],{0}.Q [N],{0}.Y/Q [-],{0}.xi [-],{0}.eta [-],{0}.phi [1/m],{0}.delta [rad],{0}.N_tread [N],{0}.N_flange [N]", n);
  }
  for (const std::string& n : run.axle_names) w += fmt::format(",{}.sumY [N]", n);
  w += "\n";
  for (size_t k = 0; k < run.times_s.size(); ++k) {
    const Eigen::Index c = static_cast<Eigen::Index>(k);
    w += fmt::format("{}", run.times_s[k]);
    if (run.layout_run) w += fmt::format(",{}", run.path_m[k]);
    for (Eigen::Index r = 0; r < run.wheel_y.rows(); ++r) {
      w += fmt::format(",{},{},{},{},{},{},{},{},{}", run.wheel_y(r, c), run.wheel_q(r, c),
                       run.wheel_q(r, c) > 0.0 ? run.wheel_y(r, c) / run.wheel_q(r, c) : 0.0, run.wheel_xi(r, c),
                       run.wheel_eta(r, c), run.wheel_phi(r, c), run.wheel_delta(r, c), run.wheel_tread_n(r, c),
                       run.wheel_flange_n(r, c));
    }
    for (Eigen::Index a = 0; a < run.axle_sum_y.rows(); ++a) w += fmt::format(",{}", run.axle_sum_y(a, c));
    w += "\n";
  }
  files.push_back({"wheel_rail.csv", w});
  report::PlotSpec yq;
  yq.title = "Y/Q per wheel (lateral force on the rail over the wheel load)";
  yq.subtitle = "TIMESIM: " + run.title;
  yq.x_label = "Time (s)";
  yq.y_label = "Y/Q (-)";
  yq.log_x = yq.log_y = false;
  yq.id = "railfreq-y-over-q";
  yq.notes = {"Y: force of the wheel on the rail in the track frame, + left", "a wheel without load (Q = 0) is drawn at 0"};
  for (size_t i = 0; i < run.wheel_names.size(); ++i) {
    report::PlotCurve c;
    c.label = run.wheel_names[i];
    c.x = run.times_s;
    for (Eigen::Index k = 0; k < run.wheel_y.cols(); ++k) {
      const double q = run.wheel_q(static_cast<Eigen::Index>(i), k);
      c.y.push_back(q > 0.0 ? run.wheel_y(static_cast<Eigen::Index>(i), k) / q : 0.0);
    }
    yq.curves.push_back(c);
  }
  files.push_back({"y_over_q.svg", report::RenderSvg(yq)});
  if (run.layout_run) AddLayoutPlots(run, &files);
}

void AddCriticalRampFiles(const CriticalRampComparison& c, std::vector<core::OutputFile>* files) {
  std::string cycles = "ramp,time_s,speed_mps,amplitude_m,frequency_hz\n";
  report::PlotSpec plot;
  plot.title = "Hunting amplitude against speed (ramp method)";
  plot.subtitle = "TIMESIM critical ramp, signal " + c.signal;
  plot.x_label = "Speed (m/s)";
  plot.y_label = "Amplitude, half peak-to-peak (mm)";
  plot.log_x = false;
  plot.log_y = true;
  plot.id = "railfreq-critical-ramp";
  plot.notes = {fmt::format("linear critical speed {} m/s", Speed(c.linear_critical_mps)),
                fmt::format("ramp-up envelope minimum {} m/s", Speed(c.hopf_mps)),
                fmt::format("ramp down: limit cycle lost at {} m/s", Speed(c.nonlinear_critical_mps)),
                fmt::format("rate {:.3g} m/s per s", c.rate_mps2)};
  if (c.deck_linear_critical_mps) {
    plot.notes.push_back(fmt::format("deck's linear analysis {} m/s", Speed(c.deck_linear_critical_mps)));
  }
  for (const auto& [name, rec] : {std::pair<const char*, const std::optional<RampRecord>*>{"down", &c.down},
                                  {"up", &c.up}}) {
    if (!*rec) continue;
    const RampRecord& r = **rec;
    std::string s = "time_s,speed_mps," + c.signal + " [m or rad]\n";
    for (size_t k = 0; k < r.times_s.size(); ++k) {
      s += fmt::format("{},{},{}\n", r.times_s[k], r.speeds_mps[k], r.signal[k]);
    }
    files->push_back({fmt::format("ramp_{}.csv", name), s});
    report::PlotCurve curve;
    curve.label = fmt::format("ramp {}", name);
    for (const timesim::EnvelopeCycle& e : r.cycles) {
      cycles += fmt::format("{},{},{},{},{}\n", name, e.time_s, e.speed_mps, e.amplitude, e.frequency_hz);
      curve.x.push_back(e.speed_mps);
      curve.y.push_back(e.amplitude * 1e3);
    }
    plot.curves.push_back(curve);
  }
  files->push_back({"ramp_cycles.csv", cycles});
  if (c.linear_critical_mps && !plot.curves.empty()) {
    double lo = INFINITY, hi = 0.0;
    for (const report::PlotCurve& k : plot.curves) {
      for (double y : k.y) {
        if (y > 0.0) {
          lo = std::min(lo, y);
          hi = std::max(hi, y);
        }
      }
    }
    if (hi > 0.0) {
      report::PlotCurve mark;
      mark.label = "linear critical speed";
      mark.x = {*c.linear_critical_mps, *c.linear_critical_mps};
      mark.y = {lo, hi};
      plot.curves.push_back(mark);
    }
  }
  files->push_back({"critical_ramp.svg", report::RenderSvg(plot)});
}

nlohmann::json CriticalRampJson(const CriticalRampComparison& c) {
  auto opt = [](const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); };
  nlohmann::json j = {{"signal", c.signal},
                      {"rate_mps2", c.rate_mps2},
                      {"hold_s", c.hold_s},
                      {"v_max_mps", c.v_max_mps},
                      {"v_min_mps", c.v_min_mps},
                      {"v_up_start_mps", c.v_up_start_mps},
                      {"down_amplitude_m", c.down_amplitude_m},
                      {"up_amplitude_m", c.up_amplitude_m},
                      {"linear_critical_speed_mps", opt(c.linear_critical_mps)},
                      {"linear_frequency_hz", c.linear_frequency_hz},
                      {"linear_mode", c.linear_mode},
                      {"deck_linear_critical_speed_mps", opt(c.deck_linear_critical_mps)},
                      {"deck_linear_frequency_hz", c.deck_linear_frequency_hz},
                      {"deck_linear_contact", c.deck_linear_contact},
                      {"limit_cycle_amplitude_m", c.limit_cycle_amplitude_m},
                      {"limit_cycle_frequency_hz", c.limit_cycle_frequency_hz},
                      {"nonlinear_critical_speed_mps", opt(c.nonlinear_critical_mps)},
                      {"nonlinear_frequency_hz", c.nonlinear_frequency_hz},
                      {"hopf_speed_mps", opt(c.hopf_mps)},
                      {"hopf_frequency_hz", c.hopf_frequency_hz},
                      {"hopf_amplitude_m", c.hopf_amplitude_m},
                      {"jump_speed_mps", opt(c.jump_mps)},
                      {"warnings", c.warnings}};
  for (const auto& [name, rec] : {std::pair<const char*, const std::optional<RampRecord>*>{"down", &c.down},
                                  {"up", &c.up}}) {
    if (!*rec) continue;
    j[std::string("ramp_") + name] = {{"steps", (*rec)->stats.steps},
                                      {"wall_time_s", (*rec)->wall_time_s},
                                      {"absolute_tolerance_m", (*rec)->atol_m},
                                      {"cycles", (*rec)->cycles.size()}};
  }
  return j;
}

}  // namespace

std::vector<core::OutputFile> TimesimOutputFiles(const TimesimRun& run) {
  std::vector<core::OutputFile> files;
  if (!run.times_s.empty()) AddTimeHistoryFiles(run, &files);
  if (run.critical_ramp) AddCriticalRampFiles(*run.critical_ramp, &files);
  files.push_back({"results.json", TimesimResultsJson(run)});
  return files;
}

std::string TimesimResultsJson(const TimesimRun& run) {
  nlohmann::json j;
  j["program"] = "TIMESIM";
  j["title"] = run.title;
  j["speed_mps"] = {run.speed_start_mps, run.speed_end_mps};
  j["duration_s"] = run.duration_s;
  j["output_step_s"] = run.output_step_s;
  j["track"] = run.track_description;
  j["contact"] = run.contact_description;
  j["integrator"] = {{"method", run.integrator.method == timesim::Method::kBdf ? "CVODE BDF" : "CVODE Adams"},
                     {"relative_tolerance", run.integrator.relative_tolerance},
                     {"absolute_tolerance_m", run.integrator.absolute_tolerance_m},
                     {"steps", run.stats.steps},
                     {"rhs_evaluations", run.stats.rhs_evaluations},
                     {"jacobian_evaluations", run.stats.jacobian_evaluations},
                     {"error_test_failures", run.stats.error_test_failures}};
  j["wall_time_s"] = run.wall_time_s;
  nlohmann::json lat = nlohmann::json::array();
  for (size_t b = 0; b < run.lateral_names.size() && !run.times_s.empty(); ++b) {
    const Eigen::RowVectorXd r = run.lateral_relative.row(b);
    lat.push_back({{"body", run.lateral_names[b]},
                   {"max_abs_m", r.cwiseAbs().maxCoeff()},
                   {"final_m", r[r.size() - 1]}});
  }
  j["lateral_relative"] = lat;
  if (!run.wheel_names.empty() && run.wheel_q.cols() > 0) {
    nlohmann::json wr = nlohmann::json::array();
    for (size_t w = 0; w < run.wheel_names.size(); ++w) {
      const Eigen::Index r = static_cast<Eigen::Index>(w);
      const Eigen::RowVectorXd yq = run.wheel_y.row(r).array() / run.wheel_q.row(r).array().max(1.0);
      wr.push_back({{"wheel", run.wheel_names[w]},
                    {"max_abs_y_n", run.wheel_y.row(r).cwiseAbs().maxCoeff()},
                    {"min_q_n", run.wheel_q.row(r).minCoeff()},
                    {"max_q_n", run.wheel_q.row(r).maxCoeff()},
                    {"max_abs_y_over_q", yq.cwiseAbs().maxCoeff()}});
    }
    j["wheel_rail"] = wr;
    nlohmann::json ax = nlohmann::json::array();
    for (size_t a = 0; a < run.axle_names.size(); ++a) {
      ax.push_back({{"wheelset", run.axle_names[a]},
                    {"max_abs_sum_y_n", run.axle_sum_y.row(static_cast<Eigen::Index>(a)).cwiseAbs().maxCoeff()},
                    {"prudhomme_limit_n", run.prudhomme_limit_n[a]}});
    }
    j["axles"] = ax;
  }
  if (run.decay) {
    const DecayComparison& d = *run.decay;
    j["decay_comparison"] = {{"mode", d.mode_label},
                             {"signal", d.dof},
                             {"amplitude", d.amplitude},
                             {"linear_frequency_hz", d.linear_frequency_hz},
                             {"measured_frequency_hz", d.measured_frequency_hz},
                             {"linear_damping_ratio", d.linear_damping_ratio},
                             {"measured_damping_ratio", d.measured_damping_ratio},
                             {"maxima", d.cycles}};
  }
  if (!run.frf.empty()) {
    nlohmann::json a = nlohmann::json::array();
    for (const FrfComparison& c : run.frf) {
      a.push_back({{"frequency_hz", c.frequency_hz},
                   {"linear", {c.linear.real(), c.linear.imag()}},
                   {"time_domain", {c.time_domain.real(), c.time_domain.imag()}},
                   {"spin_up_periods", c.spin_up_periods},
                   {"wall_time_s", c.wall_time_s}});
    }
    j["frf_comparison"] = {{"output", run.frf_output}, {"points", a}};
  }
  if (run.critical_ramp) j["critical_ramp"] = CriticalRampJson(*run.critical_ramp);
  if (run.en14363) j["en14363"] = analysis::ToJson(*run.en14363);
  j["equilibrium"] = run.equilibrium.is_null() ? nlohmann::json{{"enabled", false}} : run.equilibrium;
  j["warnings"] = run.warnings;
  nlohmann::json timings = nlohmann::json::object();
  for (const auto& [phase, seconds] : run.timings.phases()) timings[phase] = seconds;
  j["timings_s"] = timings;
  // Invalid UTF-8 in text becomes U+FFFD (core::ValidUtf8, the rule of every writer).
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

}  // namespace railfreq::studies
