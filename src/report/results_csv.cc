// Results: one CSV table per response family (scheme in results.h).
#include <cstddef>
#include <iterator>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "railfreq/core/csv.h"
#include "railfreq/report/results.h"

namespace railfreq::report {
namespace {

/// RFC 4180 field: quoted (with "" for ") only if it holds ',', '"', CR or LF.
using core::CsvField;

}  // namespace

std::string RenderCsv(const Results& results, const std::string& family) {
  ValidateResults(results);
  std::vector<const std::vector<double>*> columns;
  std::string out = "frequency_hz";
  for (const ResponseCurve& r : results.responses) {
    if (r.family != family) continue;
    for (const std::string& name : CsvColumns(r)) out += "," + CsvField(name);
    columns.push_back(&r.magnitude);
    if (!r.phase_deg.empty()) columns.push_back(&r.phase_deg);
  }
  if (columns.empty()) {
    throw std::runtime_error(fmt::format("RenderCsv: no response has family \"{}\"", family));
  }
  out += '\n';
  for (std::size_t i = 0; i < results.frequencies_hz.size(); ++i) {
    // fmt "{}" is the shortest representation that reads back as the same double.
    fmt::format_to(std::back_inserter(out), "{}", results.frequencies_hz[i]);
    for (const std::vector<double>* column : columns) {
      fmt::format_to(std::back_inserter(out), ",{}", (*column)[i]);
    }
    out += '\n';
  }
  return out;
}

}  // namespace railfreq::report
