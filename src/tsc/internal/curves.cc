#include "tsc/internal/curves.h"

#include <cmath>

namespace railfreq::tsc::internal {

report::ResponseCurve MakeCurve(std::string family, std::string figure, std::string title,
                                std::string variable, std::string unit, std::optional<double> beta,
                                const Eigen::VectorXcd& values, const std::vector<double>& scale) {
  report::ResponseCurve c;
  c.family = std::move(family);
  c.figure = std::move(figure);
  c.title = std::move(title);
  c.variable = std::move(variable);
  c.unit = std::move(unit);
  c.beta = beta;
  c.magnitude.resize(values.size());
  c.phase_deg.resize(values.size());
  for (Eigen::Index i = 0; i < values.size(); ++i) {
    c.magnitude[i] = std::abs(values[i]) * scale[i];
    c.phase_deg[i] = std::arg(values[i]) * 180.0 / M_PI;
  }
  return c;
}

std::vector<double> AccelerationScale(const std::vector<double>& f, double g) {
  std::vector<double> s(f.size());
  for (size_t i = 0; i < f.size(); ++i) {
    const double w = 2.0 * M_PI * f[i];
    s[i] = w * w / g;
  }
  return s;
}

std::vector<double> SpectraScale(const std::vector<double>& f, double g,
                                 const std::vector<double>& wavelength) {
  std::vector<double> s = AccelerationScale(f, g);
  for (size_t i = 0; i < f.size(); ++i) s[i] *= wavelength[i];
  return s;
}

std::vector<double> Ones(size_t n) { return std::vector<double>(n, 1.0); }

}  // namespace railfreq::tsc::internal

#include <ostream>

#include <fmt/format.h>
#include <fmt/ostream.h>

namespace railfreq::tsc::internal {

nlohmann::json EchoToJson(const deck::InputEcho& echo, nlohmann::json* units) {
  nlohmann::json j = nlohmann::json::object();
  for (const deck::InputValue& v : echo.values) {
    if (v.values_si.size() == 1) {
      j[v.card] = v.values_si[0];
    } else {
      j[v.card] = v.values_si;
    }
    if (units) (*units)[v.card] = v.unit_si;
  }
  return j;
}

void StartResults(const std::string& program, const std::string& title,
                  const deck::InputEcho& echo, report::Results* results) {
  results->program = program;
  results->title = title;
  nlohmann::json units = nlohmann::json::object();
  results->inputs = EchoToJson(echo, &units);
  results->extra["input_units"] = units;
}

std::string ModeLabel(const linearize::LinearSystem& system, const analysis::Mode& mode) {
  if (mode.dominant_dof < 0 || mode.dominant_dof >= static_cast<int>(system.dof_names.size())) {
    return "";
  }
  std::string name = system.dof_names[mode.dominant_dof];
  const auto dot = name.rfind('.');
  if (dot == std::string::npos) return name;
  std::string body = name.substr(0, dot), axis = name.substr(dot + 1);
  if (axis == "z") axis = "bounce";
  if (axis == "y") axis = "lateral";
  return body + " " + axis;
}

void AppendModes(const linearize::LinearSystem& system, const analysis::ModesResult& modes,
                 std::optional<double> beta, report::Results* results) {
  for (const analysis::Mode& m : modes.modes) {
    report::ModeSummary s;
    s.frequency_hz = m.damped_frequency_hz;
    s.damping_ratio = m.damping_ratio;
    s.beta = beta;
    s.label = ModeLabel(system, m);
    results->modes.push_back(s);
  }
}

void PrintMatrix(std::ostream& out, const std::string& title, const Eigen::MatrixXd& m,
                 const std::vector<std::string>& names) {
  fmt::print(out, "\n{}\n{:>14}", title, "");
  for (const auto& n : names) fmt::print(out, " {:>13}", n.substr(0, 13));
  fmt::print(out, "\n");
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    fmt::print(out, "{:>14}", names[i].substr(0, 14));
    for (Eigen::Index j = 0; j < m.cols(); ++j) fmt::print(out, " {:>13.6g}", m(i, j));
    fmt::print(out, "\n");
  }
}

void PrintEcho(std::ostream& out, const deck::InputEcho& echo) {
  fmt::print(out, "{:<10} {:<44} {:>24} {:<12} {:>24} {}\n", "CARD", "DESCRIPTION", "DECK VALUE",
             "DECK UNIT", "SI VALUE", "SI UNIT");
  for (const deck::InputValue& v : echo.values) {
    const size_t n = std::max(v.values_si.size(), v.values_deck.size());
    for (size_t i = 0; i < n; ++i) {
      const std::string deck_value =
          i < v.values_deck.size() ? fmt::format("{:.10g}", v.values_deck[i]) : "";
      const std::string si_value =
          i < v.values_si.size() ? fmt::format("{:.10g}", v.values_si[i]) : "";
      fmt::print(out, "{:<10} {:<44} {:>24} {:<12} {:>24} {}\n", i == 0 ? v.card : "",
                 i == 0 ? v.description.substr(0, 44) : "", deck_value,
                 i == 0 ? v.unit_deck : "", si_value, i == 0 ? v.unit_si : "");
    }
  }
}

void PrintModes(std::ostream& out, const linearize::LinearSystem& system,
                const analysis::ModesResult& modes) {
  fmt::print(out, "  {:>4} {:>14} {:>14} {:>12}  {}\n", "MODE", "NATURAL (HZ)", "DAMPED (HZ)",
             "DAMPING", "DOMINANT MOTION");
  int k = 1;
  for (const analysis::Mode& m : modes.modes) {
    // Print an exactly-undamped mode as 0, not as round-off "-0.00000".
    const double zeta = std::abs(m.damping_ratio) < 5e-7 ? 0.0 : m.damping_ratio;
    fmt::print(out, "  {:>4} {:>14.5f} {:>14.5f} {:>12.5f}  {}\n", k++, m.natural_frequency_hz,
               m.damped_frequency_hz, zeta, ModeLabel(system, m));
  }
}

void PrintResponseTable(std::ostream& out, const std::vector<double>& f_hz,
                        const std::vector<const report::ResponseCurve*>& curves, bool with_units,
                        const std::function<std::string(size_t)>& row_end,
                        const std::function<void(size_t)>& after_row) {
  fmt::print(out, "\n{:>10}", "FREQ(HZ)");
  for (const auto* rc : curves) fmt::print(out, " {:>12}", rc->variable.substr(0, 12));
  if (with_units) {
    fmt::print(out, "\n{:>10}", "");
    for (const auto* rc : curves) fmt::print(out, " {:>12}", "[" + rc->unit + "]");
  }
  fmt::print(out, "\n");
  for (size_t i = 0; i < f_hz.size(); ++i) {
    fmt::print(out, "{:>10.4f}", f_hz[i]);
    for (const auto* rc : curves) fmt::print(out, " {:>12.5e}", rc->magnitude[i]);
    fmt::print(out, "{}\n", row_end ? row_end(i) : std::string());
    if (after_row) after_row(i);
  }
}

void PrintSolutionVector(std::ostream& out, const std::string& heading,
                         const std::vector<std::string>& names, const Eigen::MatrixXcd& q,
                         Eigen::Index column) {
  fmt::print(out, "{:>10} {}:", "", heading);
  for (Eigen::Index d = 0; d < q.rows(); ++d) {
    fmt::print(out, " {}=({:.4e},{:.4e})", names[d], q(d, column).real(), q(d, column).imag());
  }
  fmt::print(out, "\n");
}

}  // namespace railfreq::tsc::internal
