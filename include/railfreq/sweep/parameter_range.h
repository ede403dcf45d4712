#pragma once
/// One swept deck parameter: a PARAM name and the values it takes (railfreq-sweep
/// --param NAME=RANGE). RANGE is one of
///   a:b:n        n equally spaced values from a to b inclusive: v_k = a + (b − a)·k/(n − 1),
///                n ≥ 2 with a ≠ b, or n = 1 with a = b;
///   a:b:n:log    n geometrically spaced values, v_k = a·(b/a)^(k/(n − 1)), a, b > 0;
///   v1,v2,…      the listed values (at least one), in the given order.
/// Numbers use the deck's spellings (deck::ParseReal: "1.5e6", "2D3", ".5"); n is an integer.
/// The end values a and b are kept exactly. Values must be distinct.
/// Each value is kept as a double (for tables and plots) and as the text handed to the deck
/// as a PARAM override: deck::FormatNumber (shortest round trip) for generated values, the
/// user's own text for list values.
#include <cstddef>
#include <string>
#include <vector>

namespace railfreq::sweep {

/// At most this many values in one --param, and points in the whole sweep (the product):
/// SweepPlan's kMaxSweepPoints (sweep_plan.h) is this limit, 1e6: 100x a 100 x 100 map, and
/// about 14 h of critical speeds at 50 ms each (a guard against typos such as 1:2:1000000
/// twice). It was 1e7; making and formatting 3.3e6 values of one --param took > 10 s under
/// the sanitizers (fuzz/regressions/cli_values).
constexpr std::size_t kMaxSweepValues = 1'000'000;

enum class Spacing { kLinear, kLog, kList };

/// "linear", "log", "list".
std::string SpacingName(Spacing spacing);
/// Inverse of SpacingName. @throws std::invalid_argument for other text.
Spacing ParseSpacing(const std::string& text);

struct ParameterRange {
  std::string name;                 ///< PARAM name as given (deck names are case-insensitive)
  Spacing spacing = Spacing::kList;
  std::vector<double> values;       ///< at least one, distinct
  std::vector<std::string> texts;   ///< deck text of each value, same length
};

/// Parses RANGE for parameter `name`, with at most max_values values (checked from a:b:n
/// before any value is generated; the caller passes what the sweep's point limit leaves).
/// @throws std::invalid_argument naming the parameter and the text, e.g.
///   "--param K1=1:x:5: bad number 'x'", for: an invalid name (a letter, then letters,
///   digits, '_'), a bad number, n < 1, n = 1 with a ≠ b, a = b with n > 1, a log range with
///   an end ≤ 0, an empty list or list entry, a repeated value, a malformed range, more
///   than max_values values.
ParameterRange ParseRange(const std::string& name, const std::string& range,
                          std::size_t max_values = kMaxSweepValues);

/// Parses "NAME=RANGE" (the text of one --param option).
/// @throws std::invalid_argument as ParseRange, or when there is no '='.
ParameterRange ParseParameter(const std::string& option, std::size_t max_values = kMaxSweepValues);

/// Parses every --param text in order; the product of their value counts may not exceed
/// kMaxSweepValues (the sweep's point limit), checked before each parameter's values are made.
/// @throws std::invalid_argument as ParseParameter, naming the sweep's point count.
std::vector<ParameterRange> ParseParameters(const std::vector<std::string>& options);

/// @throws std::invalid_argument if two parameters have the same name, compared
///         case-insensitively ("--param: parameter 'k1' given twice (also as 'K1')").
void CheckDistinctNames(const std::vector<ParameterRange>& parameters);

}  // namespace railfreq::sweep
