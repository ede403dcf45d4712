#pragma once
// Helpers shared by the TSC programs (FULL, FLEX, LATERAL, HALF) to turn complex responses into
// report curves and to print tables.
#include <complex>
#include <functional>
#include <ostream>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <nlohmann/json.hpp>

#include "railfreq/report/results.h"

namespace railfreq::tsc::internal {

/// Curve with |values[i]| · scale[i] and arg(values[i]) in degrees.
report::ResponseCurve MakeCurve(std::string family, std::string figure, std::string title,
                                std::string variable, std::string unit, std::optional<double> beta,
                                const Eigen::VectorXcd& values, const std::vector<double>& scale);

/// (2π f)² / g at each frequency: displacement per unit v0 → acceleration in g per unit v0.
std::vector<double> AccelerationScale(const std::vector<double>& f_hz, double g_mps2);

/// (2π f)² λ(f) / g: acceleration spectra for v0 = a1 λ (TSC eq. 4-21).
std::vector<double> SpectraScale(const std::vector<double>& f_hz, double g_mps2,
                                 const std::vector<double>& wavelength_m);

std::vector<double> Ones(size_t n);

}  // namespace railfreq::tsc::internal

#include "railfreq/analysis/complex_modes.h"
#include "railfreq/linearize/linear_system.h"
#include "railfreq/deck/input_echo.h"

namespace railfreq::tsc::internal {

/// Sets program, title, inputs (EchoToJson) and extra.input_units of a new result set.
void StartResults(const std::string& program, const std::string& title,
                  const deck::InputEcho& echo, report::Results* results);

/// {card: SI value (number, or array for several)}; units go to `units` {card: unit}.
nlohmann::json EchoToJson(const deck::InputEcho& echo, nlohmann::json* units);

/// Human label of a mode from its dominant DOF name: "car.z" → "car bounce",
/// "car.pitch" → "car pitch", "car.bending" → "car bending", "x.node" → "x node".
std::string ModeLabel(const linearize::LinearSystem& system, const analysis::Mode& mode);

/// Appends the modes (with beta) to results.modes.
void AppendModes(const linearize::LinearSystem& system, const analysis::ModesResult& modes,
                 std::optional<double> beta, report::Results* results);

/// Prints a matrix with row/column DOF names.
void PrintMatrix(std::ostream& out, const std::string& title, const Eigen::MatrixXd& m,
                 const std::vector<std::string>& names);

/// Prints the input echo in deck units and SI.
void PrintEcho(std::ostream& out, const deck::InputEcho& echo);

/// Prints the modes table.
void PrintModes(std::ostream& out, const linearize::LinearSystem& system,
                const analysis::ModesResult& modes);

/// Prints the response table of FULL, FLEX and LATERAL: "FREQ(HZ)" and each curve's variable
/// (its first 12 characters), with `with_units` a line of "[unit]"; then per frequency k a
/// row f_hz[k], |response| of each curve, row_end(k) (if given) and a line break, followed
/// by after_row(k) (if given).
void PrintResponseTable(std::ostream& out, const std::vector<double>& f_hz,
                        const std::vector<const report::ResponseCurve*>& curves, bool with_units,
                        const std::function<std::string(size_t)>& row_end = {},
                        const std::function<void(size_t)>& after_row = {});

/// Prints one column of a complex solution, a line "<heading>: name=(re,im) …" indented by
/// ten blanks; names[d] labels row d of q.
void PrintSolutionVector(std::ostream& out, const std::string& heading,
                         const std::vector<std::string>& names, const Eigen::MatrixXcd& q,
                         Eigen::Index column);

}  // namespace railfreq::tsc::internal
