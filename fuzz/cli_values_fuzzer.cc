// libFuzzer target: the command-line value parsers (app/cli_parsers.h: ParseSpeedWithUnit,
// ParseSpeedRange, ParseSpeedRamp, ParseRampSpeeds, ParseInitial) and the sweep's --param
// ranges (sweep/parameter_range.h: ParseParameter, ParseRange). The first byte chooses the
// parser, the rest is the option's text. Documented: std::invalid_argument. A returned value
// that breaks the header's contract (a NaN or infinite number, 0 < V1 < V2 and dV > 0 for a
// range, texts and values of the same length, distinct values) is a finding, as is any other
// exception.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>

#include "app/cli_parsers.h"
#include "fuzz_support.h"
#include "railfreq/sweep/parameter_range.h"

namespace {

[[noreturn]] void Broken(const char* parser, const std::string& text, const char* what) {
  std::fprintf(stderr, "cli_values_fuzzer: %s('%s'): %s\n", parser, text.c_str(), what);
  std::abort();
}

void CheckFinite(double v, const char* parser, const std::string& text) {
  if (!std::isfinite(v)) Broken(parser, text, "returned a value that is not finite");
}

void CheckOptional(const std::optional<double>& v, const char* parser, const std::string& text) {
  if (v) CheckFinite(*v, parser, text);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace railfreq;
  if (size < 1 || size > 4096) return -1;
  const std::string text(fuzz::AsText(data + 1, size - 1));
  try {
    switch (data[0] % 8) {
      case 0:
        CheckFinite(app::ParseSpeedWithUnit(text, "--speed"), "ParseSpeedWithUnit", text);
        break;
      case 1:
      case 2: {
        const studies::SpeedRange r = app::ParseSpeedRange(text, data[0] % 8 == 1, "--speeds");
        CheckFinite(r.min_mps, "ParseSpeedRange", text);
        CheckFinite(r.max_mps, "ParseSpeedRange", text);
        CheckFinite(r.step_mps, "ParseSpeedRange", text);
        if (!(0.0 < r.min_mps && r.min_mps < r.max_mps && r.step_mps > 0.0)) {
          Broken("ParseSpeedRange", text, "not 0 < V1 < V2, dV > 0");
        }
        break;
      }
      case 3: {
        std::optional<double> duration;
        const auto [v0, v1] = app::ParseSpeedRamp(text, &duration);
        CheckFinite(v0, "ParseSpeedRamp", text);
        CheckFinite(v1, "ParseSpeedRamp", text);
        CheckOptional(duration, "ParseSpeedRamp", text);
        if (duration && !(*duration > 0.0)) Broken("ParseSpeedRamp", text, "duration not > 0");
        break;
      }
      case 4: {
        studies::CriticalRampOptions ramp;
        app::ParseRampSpeeds(text, &ramp);
        CheckOptional(ramp.v_min_mps, "ParseRampSpeeds", text);
        CheckOptional(ramp.v_up_start_mps, "ParseRampSpeeds", text);
        CheckOptional(ramp.v_max_mps, "ParseRampSpeeds", text);
        break;
      }
      case 5: {
        const auto [name, value] = app::ParseInitial(text);
        CheckFinite(value, "ParseInitial", text);
        if (name.empty()) Broken("ParseInitial", text, "empty name");
        break;
      }
      default: {
        // A cap of 1e4 values (the sweep's own is 1e6): the cap is checked before any value
        // is made either way, and a million accepted values cost seconds under the
        // sanitizers (libFuzzer's 10 s timeout, not a defect).
        constexpr std::size_t kFuzzMaxValues = 10'000;
        const sweep::ParameterRange range =
            data[0] % 8 == 6 ? sweep::ParseParameter(text, kFuzzMaxValues)
                             : sweep::ParseRange("P", text, kFuzzMaxValues);
        if (range.values.empty() || range.values.size() != range.texts.size()) {
          Broken("ParseParameter", text, "no values, or values and texts differ in length");
        }
        std::set<double> distinct;
        for (double v : range.values) {
          CheckFinite(v, "ParseParameter", text);
          distinct.insert(v);
        }
        if (distinct.size() != range.values.size()) {
          Broken("ParseParameter", text, "values are not distinct");
        }
        break;
      }
    }
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
