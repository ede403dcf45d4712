#include "app/cli_parsers.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "railfreq/analysis/critical_speed.h"
#include "railfreq/analysis/plausible_speed.h"
#include "railfreq/deck/field_value.h"
#include "railfreq/timesim/run_limits.h"

namespace railfreq::app {

int ParseErrorExit(const CLI::App& app, const CLI::ParseError& error) {
  if (error.get_exit_code() == 0) return app.exit(error);  // --help, --help-all, --version
  fmt::print(stderr, "{}: error: {}\nRun with --help for the options.\n", app.get_name(),
             error.what());
  return 1;
}

namespace {

CLI::Validator NumberCheck(std::string description, std::function<std::string(double)> check) {
  return CLI::Validator(
      [check](std::string& text) -> std::string {
        const auto x = deck::ParseReal(text);
        if (!x) return fmt::format("'{}' is not a number", text);
        return check(*x);
      },
      std::move(description));
}

}  // namespace

CLI::Validator PositiveFinite() {
  return NumberCheck("POSITIVE", [](double x) -> std::string {
    if (std::isfinite(x) && x > 0.0) return {};
    return fmt::format("must be a finite number > 0, got {:g}", x);
  });
}

CLI::Validator NonNegativeFinite() {
  return NumberCheck("NONNEGATIVE", [](double x) -> std::string {
    if (std::isfinite(x) && x >= 0.0) return {};
    return fmt::format("must be a finite number >= 0, got {:g}", x);
  });
}

CLI::Validator FiniteRange(double lo, double hi) {
  return NumberCheck(fmt::format("[{:g} - {:g}]", lo, hi), [lo, hi](double x) -> std::string {
    if (x >= lo && x <= hi) return {};
    return fmt::format("must be in [{:g}, {:g}], got {:g}", lo, hi, x);
  });
}

double ParseSpeedWithUnit(const std::string& text, const std::string& what) {
  size_t pos = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &pos);
  } catch (const std::exception&) {
    throw std::invalid_argument(fmt::format("{}: expected a speed such as 55, 55m/s, 198km/h or "
                                            "125mph, got '{}'", what, text));
  }
  std::string unit = text.substr(pos);
  for (char& c : unit) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  double factor = 0.0;
  if (unit.empty() || unit == "m/s") factor = 1.0;
  else if (unit == "km/h" || unit == "kmh" || unit == "kph") factor = 1.0 / 3.6;
  else if (unit == "mph") factor = 0.44704;
  if (factor == 0.0) {
    throw std::invalid_argument(
        fmt::format("{}: unknown speed unit '{}' in '{}' (m/s, km/h or mph)", what, unit, text));
  }
  if (!(v > 0.0) || !std::isfinite(v)) {
    throw std::invalid_argument(fmt::format("{}: the speed must be > 0, got '{}'", what, text));
  }
  return v * factor;
}

studies::SpeedRange ParseSpeedRange(const std::string& text, bool require_step, const std::string& what) {
  std::vector<std::string> parts;
  std::string cur;
  for (char c : text + ":") {
    if (c == ':') {
      parts.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  const bool ok_count = parts.size() == 3 || (!require_step && parts.size() == 2);
  auto fail = [&](const std::string& why) {
    return std::invalid_argument(fmt::format("{} '{}': {} (expected {} in m/s)", what,
                                             text, why, require_step ? "V1:V2:dV" : "V1:V2[:dV]"));
  };
  if (!ok_count) throw fail("wrong number of fields");
  double v[3] = {0, 0, 1.0};
  for (size_t i = 0; i < parts.size(); ++i) {
    const auto x = deck::ParseReal(parts[i]);
    if (!x) throw fail(fmt::format("'{}' is not a number", parts[i]));
    v[i] = *x;
  }
  if (!(v[0] > 0.0)) throw fail("V1 must be > 0");
  if (!(v[1] > v[0])) throw fail("V2 must be greater than V1");
  if (!(v[2] > 0.0)) throw fail("dV must be > 0");
  if (v[1] > analysis::kMaxPlausibleSpeedMps) {
    throw fail(fmt::format("V2 = {:g} m/s is above the plausibility limit of {:g} m/s", v[1],
                           analysis::kMaxPlausibleSpeedMps));
  }
  analysis::CriticalSpeedOptions o;
  o.v_min_mps = v[0];
  o.v_max_mps = v[1];
  o.v_step_mps = v[2];
  const double points = analysis::CriticalScanPointCount(o);
  if (points > analysis::kMaxCriticalScanPoints) {
    throw fail(fmt::format("dV = {:g} m/s gives {:g} speeds, above the limit of {:g}", v[2],
                           points, analysis::kMaxCriticalScanPoints));
  }
  return {v[0], v[1], v[2]};
}

std::vector<double> ParseSpeedList(const std::string& text, const std::string& what) {
  if (text.find(':') != std::string::npos) {
    const studies::SpeedRange r = ParseSpeedRange(text, true, what);
    analysis::CriticalSpeedOptions o;
    o.v_min_mps = r.min_mps;
    o.v_max_mps = r.max_mps;
    o.v_step_mps = r.step_mps;
    return analysis::ScanSpeeds(o);
  }
  std::vector<double> speeds;
  size_t begin = 0;
  while (begin <= text.size()) {
    const size_t end = std::min(text.find(',', begin), text.size());
    const double v = ParseSpeedWithUnit(text.substr(begin, end - begin), what);
    if (v > analysis::kMaxPlausibleSpeedMps) {
      throw std::invalid_argument(fmt::format("{}: {:g} m/s is above the plausibility limit of "
                                              "{:g} m/s", what, v, analysis::kMaxPlausibleSpeedMps));
    }
    speeds.push_back(v);
    begin = end + 1;
  }
  return speeds;
}

std::pair<double, double> ParseSpeedRamp(const std::string& text, std::optional<double>* duration_s) {
  const size_t c = text.find(':');
  if (c == std::string::npos) {
    throw std::invalid_argument(fmt::format("--speed-ramp: expected V0:V1[:T], got '{}'", text));
  }
  const size_t c2 = text.find(':', c + 1);
  const std::string v1 = c2 == std::string::npos ? text.substr(c + 1) : text.substr(c + 1, c2 - c - 1);
  if (c2 != std::string::npos) {
    const std::string t = text.substr(c2 + 1);
    size_t pos = 0;
    double d = 0.0;
    try {
      d = std::stod(t, &pos);
    } catch (const std::exception&) {
      pos = 0;
    }
    if (pos == 0 || pos != t.size() || !(d > 0.0) || !std::isfinite(d)) {
      throw std::invalid_argument(fmt::format("--speed-ramp: T must be a duration > 0 (s), got '{}'", t));
    }
    if (duration_s) *duration_s = d;
  }
  return {ParseSpeedWithUnit(text.substr(0, c), "--speed-ramp V0"), ParseSpeedWithUnit(v1, "--speed-ramp V1")};
}

void ParseRampSpeeds(const std::string& text, studies::CriticalRampOptions* ramp) {
  const size_t a = text.find(':'), b = a == std::string::npos ? a : text.find(':', a + 1);
  if (b == std::string::npos || text.find(':', b + 1) != std::string::npos) {
    throw std::invalid_argument(fmt::format("--ramp-speeds: expected VMIN:VUP:VMAX, got '{}'", text));
  }
  ramp->v_min_mps = ParseSpeedWithUnit(text.substr(0, a), "--ramp-speeds VMIN");
  ramp->v_up_start_mps = ParseSpeedWithUnit(text.substr(a + 1, b - a - 1), "--ramp-speeds VUP");
  ramp->v_max_mps = ParseSpeedWithUnit(text.substr(b + 1), "--ramp-speeds VMAX");
}

std::pair<std::string, double> ParseInitial(const std::string& text) {
  const size_t e = text.find('=');
  if (e == std::string::npos || e == 0) {
    throw std::invalid_argument(fmt::format("--initial: expected NAME=VALUE, got '{}'", text));
  }
  size_t pos = 0;
  double v = 0.0;
  try {
    v = std::stod(text.substr(e + 1), &pos);
  } catch (const std::exception&) {
    pos = 0;
  }
  if (pos == 0 || pos != text.size() - e - 1 || !std::isfinite(v)) {
    throw std::invalid_argument(fmt::format("--initial: '{}' is not a number (m or rad)", text.substr(e + 1)));
  }
  if (std::abs(v) > timesim::kMaxInitialDisplacement) {
    throw std::invalid_argument(fmt::format("--initial: {:g} is beyond the plausibility limit of {:g} m or rad for an "
                                            "initial displacement", v, timesim::kMaxInitialDisplacement));
  }
  return {text.substr(0, e), v};
}

}  // namespace railfreq::app
