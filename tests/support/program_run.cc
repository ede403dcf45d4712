#include "support/program_run.h"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace railfreq::testing {

namespace fs = std::filesystem;

std::string Slurp(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path ScratchDirectory(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("railfreq_test_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

ProgramRun RunProgram(const std::string& program, const std::string& args, const fs::path& cwd,
                      const fs::path& scratch) {
  const fs::path exe = fs::path(RAILFREQ_BINARY_DIR) / "bin" / ("railfreq-" + program);
  const std::string cmd = "cd '" + cwd.string() + "' && '" + exe.string() + "' " + args +
                          " > '" + (scratch / "stdout.txt").string() + "' 2> '" +
                          (scratch / "stderr.txt").string() + "'";
  ProgramRun r;
  const int status = std::system(cmd.c_str());
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = Slurp(scratch / "stdout.txt");
  r.err = Slurp(scratch / "stderr.txt");
  return r;
}

::testing::AssertionResult HasTimings(const nlohmann::json& results,
                                      const std::vector<std::string>& phases) {
  if (!results.contains("timings_s") || !results["timings_s"].is_object()) {
    return ::testing::AssertionFailure() << "no timings_s object";
  }
  const nlohmann::json& t = results["timings_s"];
  for (const char* required : {"setup", "output", "total"}) {
    if (!t.contains(required)) return ::testing::AssertionFailure() << "no phase " << required;
  }
  double sum = 0.0;
  for (const auto& [phase, seconds] : t.items()) {
    const bool known = phase == "setup" || phase == "output" || phase == "total" ||
                       std::find(phases.begin(), phases.end(), phase) != phases.end();
    if (!known) return ::testing::AssertionFailure() << "unexpected phase " << phase;
    if (!seconds.is_number() || !(seconds.get<double>() >= 0.0)) {
      return ::testing::AssertionFailure() << phase << ": " << seconds << " is not a number >= 0";
    }
    if (phase != "total") sum += seconds.get<double>();
  }
  if (!(sum <= t["total"].get<double>() + 1e-6)) {
    return ::testing::AssertionFailure()
           << "the phases add up to " << sum << " s, more than total " << t["total"] << " s";
  }
  return ::testing::AssertionSuccess();
}

::testing::AssertionResult SameJsonNumbers(const nlohmann::json& a, const nlohmann::json& b,
                                           double tol, const std::string& where) {
  if (a.is_number() && b.is_number()) {
    const double x = a.get<double>(), y = b.get<double>();
    if (std::abs(x - y) <= tol * std::max({1e-12, std::abs(x), std::abs(y)})) {
      return ::testing::AssertionSuccess();
    }
    return ::testing::AssertionFailure() << where << ": " << x << " vs reference " << y;
  }
  if (a.type() != b.type()) return ::testing::AssertionFailure() << where << ": type differs";
  if (a.is_array()) {
    if (a.size() != b.size()) return ::testing::AssertionFailure() << where << ": size differs";
    for (size_t i = 0; i < a.size(); ++i) {
      auto r = SameJsonNumbers(a[i], b[i], tol, where + "[" + std::to_string(i) + "]");
      if (!r) return r;
    }
    return ::testing::AssertionSuccess();
  }
  if (a.is_object()) {
    if (a.size() != b.size()) return ::testing::AssertionFailure() << where << ": keys differ";
    for (auto it = b.begin(); it != b.end(); ++it) {
      if (!a.contains(it.key())) {
        return ::testing::AssertionFailure() << where << ": missing key " << it.key();
      }
      auto r = SameJsonNumbers(a[it.key()], it.value(), tol, where + "." + it.key());
      if (!r) return r;
    }
    return ::testing::AssertionSuccess();
  }
  if (a != b) return ::testing::AssertionFailure() << where << ": " << a << " vs " << b;
  return ::testing::AssertionSuccess();
}

}  // namespace railfreq::testing
