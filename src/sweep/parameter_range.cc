#include "railfreq/sweep/parameter_range.h"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <map>
#include <stdexcept>
#include <string_view>

#include <fmt/format.h>

#include "railfreq/core/text.h"
#include "railfreq/deck/field_value.h"
#include "railfreq/units/si_magnitude.h"

namespace railfreq::sweep {
namespace {

// Generated values within this relative distance (of the range span) of their
// 15-significant-digit rounding take the rounded value: 0.1:0.5:5 gives 0.3, not
// 0.30000000000000004.
constexpr double kRoundingTol = 1e-13;

using core::Trim;
using core::Lower;

std::vector<std::string> Split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t at = text.find(separator, start);
    parts.push_back(Trim(std::string_view(text).substr(
        start, at == std::string::npos ? std::string::npos : at - start)));
    if (at == std::string::npos) return parts;
    start = at + 1;
  }
}

bool IsParamName(const std::string& name) {
  if (name.empty() || std::isalpha(static_cast<unsigned char>(name[0])) == 0) return false;
  for (char c : name) {
    if (std::isalnum(static_cast<unsigned char>(c)) == 0 && c != '_') return false;
  }
  return true;
}

[[noreturn]] void Fail(const std::string& name, const std::string& range,
                       const std::string& why) {
  throw std::invalid_argument(fmt::format("--param {}={}: {}", name, range, why));
}

double Number(const std::string& name, const std::string& range, const std::string& text) {
  const std::optional<double> v = deck::ParseReal(text);
  if (!v || !std::isfinite(*v)) Fail(name, range, fmt::format("bad number '{}'", text));
  // The deck's own bound on a value (units/si_magnitude.h): a swept value beyond it would be
  // refused in the deck anyway, and a:b:n interpolates (a (m − k) + b k) / m, which
  // overflowed to inf for b = 1e308 (fuzzing, cli_values, 2026-12-21).
  if (std::abs(*v) > units::kMaxSiMagnitude) {
    Fail(name, range, fmt::format("{} is beyond the limit of {:g} on the magnitude of a deck value", text,
                                  units::kMaxSiMagnitude));
  }
  return *v;
}

/// `candidate` rounded to 15 significant digits when that is within round-off of it.
double Tidy(double candidate, double span) {
  const double rounded = std::strtod(fmt::format("{:.15g}", candidate).c_str(), nullptr);
  return std::abs(rounded - candidate) <= kRoundingTol * span ? rounded : candidate;
}

}  // namespace

std::string SpacingName(Spacing spacing) {
  switch (spacing) {
    case Spacing::kLinear: return "linear";
    case Spacing::kLog: return "log";
    case Spacing::kList: return "list";
  }
  return "list";
}

Spacing ParseSpacing(const std::string& text) {
  if (text == "linear") return Spacing::kLinear;
  if (text == "log") return Spacing::kLog;
  if (text == "list") return Spacing::kList;
  throw std::invalid_argument(
      fmt::format("unknown spacing '{}' (expected linear, log or list)", text));
}

ParameterRange ParseRange(const std::string& name, const std::string& range,
                          std::size_t max_values) {
  if (!IsParamName(name)) {
    Fail(name, range,
         fmt::format("invalid parameter name '{}' (a letter, then letters, digits or '_')",
                     name));
  }
  ParameterRange p;
  p.name = name;
  if (range.find(':') != std::string::npos) {
    const std::vector<std::string> parts = Split(range, ':');
    if (parts.size() != 3 && parts.size() != 4) {
      Fail(name, range, "expected a:b:n, a:b:n:log or a comma-separated list");
    }
    const bool log = parts.size() == 4;
    if (log && Lower(parts[3]) != "log") {
      Fail(name, range, fmt::format("expected 'log' after a:b:n, got '{}'", parts[3]));
    }
    const double a = Number(name, range, parts[0]);
    const double b = Number(name, range, parts[1]);
    const std::optional<long> n = deck::ParseInteger(parts[2]);
    if (!n) Fail(name, range, fmt::format("bad number of values '{}' (an integer)", parts[2]));
    if (*n < 1) Fail(name, range, fmt::format("number of values {} is less than 1", *n));
    if (static_cast<unsigned long>(*n) > max_values) {
      Fail(name, range, fmt::format("{} values would make the sweep exceed its limit of {} points "
                                    "(with the --param before it: at most {} values here)",
                                    *n, kMaxSweepValues, max_values));
    }
    if (*n == 1 && a != b) Fail(name, range, "n = 1 needs a = b");
    if (*n > 1 && a == b) Fail(name, range, fmt::format("a = b needs n = 1, got n = {}", *n));
    if (log && !(a > 0.0 && b > 0.0)) {
      Fail(name, range, "a log range needs both ends > 0");
    }
    p.spacing = log ? Spacing::kLog : Spacing::kLinear;
    const long count = *n;
    for (long k = 0; k < count; ++k) {
      double v;
      if (k == 0) {
        v = a;
      } else if (k == count - 1) {
        v = b;
      } else if (log) {
        const double la = std::log10(a), lb = std::log10(b);
        const double t = static_cast<double>(k) / static_cast<double>(count - 1);
        v = Tidy(std::pow(10.0, la + (lb - la) * t), std::abs(b - a));
      } else {
        const double m = static_cast<double>(count - 1);
        const double kk = static_cast<double>(k);
        v = Tidy((a * (m - kk) + b * kk) / m, std::abs(b - a));
      }
      p.values.push_back(v);
      p.texts.push_back(deck::FormatNumber(v));
    }
  } else {
    p.spacing = Spacing::kList;
    if (Trim(range).empty()) Fail(name, range, "empty list of values");
    const std::vector<std::string> items = Split(range, ',');
    if (items.size() > max_values) {
      Fail(name, range, fmt::format("{} values would make the sweep exceed its limit of {} points",
                                    items.size(), kMaxSweepValues));
    }
    for (const std::string& item : items) {
      if (item.empty()) Fail(name, range, "empty entry in the list of values");
      p.values.push_back(Number(name, range, item));
      p.texts.push_back(item);
    }
  }
  std::map<double, std::size_t> seen;
  for (std::size_t k = 0; k < p.values.size(); ++k) {
    const auto [it, fresh] = seen.emplace(p.values[k], k);
    if (!fresh) {
      Fail(name, range, fmt::format("value {} appears twice (entries {} and {})",
                                    deck::FormatNumber(p.values[k]), it->second + 1, k + 1));
    }
  }
  return p;
}

ParameterRange ParseParameter(const std::string& option, std::size_t max_values) {
  const std::size_t eq = option.find('=');
  if (eq == std::string::npos) {
    throw std::invalid_argument(
        fmt::format("--param {}: expected NAME=RANGE (e.g. K1=1e5:1e6:10:log)", option));
  }
  return ParseRange(Trim(std::string_view(option).substr(0, eq)), Trim(option.substr(eq + 1)),
                    max_values);
}

std::vector<ParameterRange> ParseParameters(const std::vector<std::string>& options) {
  std::vector<ParameterRange> out;
  std::size_t points = 1;
  for (const std::string& o : options) {
    out.push_back(ParseParameter(o, kMaxSweepValues / points));
    points *= out.back().values.size();
  }
  return out;
}

void CheckDistinctNames(const std::vector<ParameterRange>& parameters) {
  std::map<std::string, std::string> seen;  // lower-case name -> as given
  for (const ParameterRange& p : parameters) {
    const auto [it, fresh] = seen.emplace(Lower(p.name), p.name);
    if (!fresh) {
      throw std::invalid_argument(fmt::format(
          "--param: parameter '{}' given twice{}", p.name,
          it->second == p.name ? "" : fmt::format(" (also as '{}')", it->second)));
    }
  }
}

}  // namespace railfreq::sweep
