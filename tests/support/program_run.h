#pragma once
/// Support for the end-to-end program tests: run an executable of the build with its
/// output captured, read files, and compare JSON documents number by number.
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace railfreq::testing {

struct ProgramRun {
  int exit_code = -1;
  std::string out, err;
};

/// The whole file as text ("" if it cannot be read).
std::string Slurp(const std::filesystem::path& path);

/// A fresh, empty scratch directory under the system temp dir, unique to this process.
std::filesystem::path ScratchDirectory(const std::string& name);

/// Runs build/bin/railfreq-<program> with `args` (shell syntax) from `cwd`; stdout and
/// stderr go to files in `scratch` and are returned.
ProgramRun RunProgram(const std::string& program, const std::string& args,
                      const std::filesystem::path& cwd, const std::filesystem::path& scratch);

/// results.json's `timings_s` (issue 16, app/run_timings.h) has its shape: an object of
/// numbers ≥ 0 with "setup", "output" and "total", every other phase among `phases`, and the
/// phases other than "total" (disjoint intervals of the run) adding up to at most "total"
/// (1e-6 s for round-off). Says nothing about how long anything took.
::testing::AssertionResult HasTimings(const nlohmann::json& results,
                                      const std::vector<std::string>& phases);

/// Same structure, same strings, numbers equal within `relative_tol` · max(|a|, |b|, 1e-12).
::testing::AssertionResult SameJsonNumbers(const nlohmann::json& a, const nlohmann::json& b,
                                           double relative_tol, const std::string& where);

}  // namespace railfreq::testing
