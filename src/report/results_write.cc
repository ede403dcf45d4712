// Results: atomic writing of results.json, <family>.csv and <figure>.svg.
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "railfreq/core/atomic_output.h"
#include "railfreq/report/results.h"
#include "railfreq/report/svg_plot.h"

namespace railfreq::report {

using core::OutputFile;

std::string RenderResultsJson(const Results& results) {
  // Invalid UTF-8 in text becomes U+FFFD, as in the SVG, instead of an exception.
  return ToJson(results).dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

std::vector<OutputFile> RenderResultFiles(const Results& results) {
  ValidateResults(results);
  std::vector<OutputFile> files;
  files.push_back({"results.json", RenderResultsJson(results)});
  for (const std::string& family : Families(results)) {
    files.push_back({family + ".csv", RenderCsv(results, family)});
  }
  for (const std::string& figure : Figures(results)) {
    try {
      files.push_back({figure + ".svg", RenderSvg(FigurePlot(results, figure))});
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(fmt::format("figure \"{}\": {}", figure, e.what()));
    }
  }
  for (const OutputFile& extra : results.extra_files) {
    for (const OutputFile& f : files) {
      if (f.name == extra.name) {
        throw std::runtime_error(fmt::format("extra output file '{}' clashes with another output", extra.name));
      }
    }
    files.push_back(extra);
  }
  return files;
}

void WriteResults(const Results& results, const std::filesystem::path& dir) {
  // Everything that can fail without I/O first, then the atomic write.
  core::WriteOutputFiles(RenderResultFiles(results), dir);
}

}  // namespace railfreq::report
