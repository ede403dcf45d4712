#include "app/run_timings.h"

#include <stdexcept>
#include <utility>

namespace railfreq::app {

nlohmann::json TimingsJson(const core::PhaseTimings& timings) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [phase, seconds] : timings.phases()) j[phase] = seconds;
  return j;
}

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void ReplaceFile(std::vector<core::OutputFile>* files, const std::string& name,
                 std::string content) {
  for (core::OutputFile& f : *files) {
    if (f.name == name) {
      f.content = std::move(content);
      return;
    }
  }
  throw std::logic_error("no output file named " + name);
}

void WriteTimedResults(report::Results results, core::PhaseTimings timings,
                       std::chrono::steady_clock::time_point start,
                       const std::filesystem::path& dir) {
  core::ScopedPhase output(&timings, "output");
  std::vector<core::OutputFile> files = report::RenderResultFiles(results);
  output.Stop();
  timings.Add("total", SecondsSince(start));
  results.extra["timings_s"] = TimingsJson(timings);
  ReplaceFile(&files, "results.json", report::RenderResultsJson(results));
  core::WriteOutputFiles(files, dir);
}

}  // namespace railfreq::app
