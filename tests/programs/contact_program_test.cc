// Runs railfreq-contact on the example cases of inputs/contact/cases.txt: exit codes, the
// output files, regression against outputs/contact/<case>/, independent checks against the
// EN 15302 reference results, and the error paths (nothing written, message names the
// file or option).
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/program_run.h"
#include "support/en15302_benchmark.h"

namespace railfreq {
namespace {

namespace fs = std::filesystem;

// The reference outputs come from the same code; a rebuild may differ by floating-point
// reassociation only.
constexpr double kRegressionTol = 1e-9;

const fs::path kSource = fs::path(RAILFREQ_SOURCE_DIR);

using testing::ProgramRun;
using testing::Slurp;

fs::path Scratch(const std::string& name) { return testing::ScratchDirectory("contact_" + name); }

/// Runs the program from the repository root (the paths in cases.txt are relative to it).
ProgramRun Execute(const std::string& args, const fs::path& scratch) {
  return testing::RunProgram("contact", args, kSource, scratch);
}

struct Case {
  std::string name, args;
};

std::vector<Case> Cases() {
  std::ifstream in(kSource / "inputs" / "contact" / "cases.txt");
  std::vector<Case> cases;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const auto colon = line.find(':');
    cases.push_back({line.substr(0, colon), line.substr(colon + 1)});
  }
  return cases;
}

::testing::AssertionResult SameNumbers(const nlohmann::json& a, const nlohmann::json& b,
                                       const std::string& where) {
  return testing::SameJsonNumbers(a, b, kRegressionTol, where);
}

/// CSV cells: numbers compared with kRegressionTol, other text exactly.
::testing::AssertionResult SameCsv(const std::string& a, const std::string& b,
                                   const std::string& name) {
  std::istringstream sa(a), sb(b);
  std::string la, lb;
  int line = 0;
  while (true) {
    const bool ga = static_cast<bool>(std::getline(sa, la));
    const bool gb = static_cast<bool>(std::getline(sb, lb));
    ++line;
    if (ga != gb) return ::testing::AssertionFailure() << name << ": line count differs";
    if (!ga) return ::testing::AssertionSuccess();
    std::istringstream ca(la), cb(lb);
    std::string fa, fb;
    while (std::getline(ca, fa, ',')) {
      if (!std::getline(cb, fb, ',')) {
        return ::testing::AssertionFailure() << name << ":" << line << ": fewer cells";
      }
      char* ea = nullptr;
      char* eb = nullptr;
      const double x = std::strtod(fa.c_str(), &ea), y = std::strtod(fb.c_str(), &eb);
      const bool numbers = !fa.empty() && !fb.empty() && *ea == '\0' && *eb == '\0';
      if (numbers ? std::abs(x - y) > kRegressionTol * std::max({1e-12, std::abs(x), std::abs(y)})
                  : fa != fb) {
        return ::testing::AssertionFailure()
               << name << ":" << line << ": \"" << fa << "\" vs reference \"" << fb << "\"";
      }
    }
  }
}

std::set<std::string> FileNames(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  names.erase("report.txt");  // the printed report kept with the references, not produced
  return names;
}

TEST(ContactProgramTest, ExampleCasesMatchTheirReferenceOutputs) {
  const std::vector<Case> cases = Cases();
  ASSERT_EQ(cases.size(), 3u);
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const fs::path scratch = Scratch(c.name);
    const ProgramRun r = Execute(c.args + " --out '" + (scratch / "out").string() + "'", scratch);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("EQUIVALENT CONICITY"), std::string::npos);
    EXPECT_NE(r.out.find("SUMMARY:"), std::string::npos);
    const fs::path ref = kSource / "outputs" / "contact" / c.name;
    ASSERT_TRUE(fs::exists(ref / "results.json")) << "no reference outputs in " << ref;
    EXPECT_EQ(FileNames(scratch / "out"), FileNames(ref));
    auto got = nlohmann::json::parse(Slurp(scratch / "out" / "results.json"));
    const auto want = nlohmann::json::parse(Slurp(ref / "results.json"));
    // Wall times: their shape only; the references hold none (regen-outputs.sh strips them).
    EXPECT_TRUE(testing::HasTimings(got, {"solve"}));
    EXPECT_FALSE(want.contains("timings_s"));
    got.erase("timings_s");
    EXPECT_TRUE(SameNumbers(got, want, "results.json"));
    for (const std::string& f : FileNames(ref)) {
      if (fs::path(f).extension() == ".csv") {
        EXPECT_TRUE(SameCsv(Slurp(scratch / "out" / f), Slurp(ref / f), f));
      } else if (fs::path(f).extension() == ".svg") {
        const std::string svg = Slurp(scratch / "out" / f);
        EXPECT_EQ(svg.rfind("<?xml", 0), 0u) << f;
        EXPECT_NE(svg.find("class=\"curve-segment\""), std::string::npos) << f;
      }
    }
    fs::remove_all(scratch);
  }
}

using BenchmarkRow = testing::En15302BenchmarkRow;

std::vector<BenchmarkRow> ReadBenchmark(int c) { return testing::ReadEn15302Benchmark(c); }

TEST(ContactProgramTest, OutputsAgreeWithTheStandard) {
  // Independent of the reference outputs: the committed E1 and E4 runs against EN 15302's
  // reference results (ben_En.dat), and the documented shape of results.json.
  const auto e1 = nlohmann::json::parse(
      Slurp(kSource / "outputs" / "contact" / "en15302_e1" / "results.json"));
  EXPECT_EQ(e1.at("program"), "CONTACT");
  EXPECT_EQ(e1.at("mode"), "profiles");
  const auto& y = e1.at("y_mm");
  const auto& dr = e1.at("delta_r_mm");
  ASSERT_EQ(y.size(), 201u);  // −10 … 10 mm in 0.1 mm steps
  ASSERT_EQ(dr.size(), y.size());
  EXPECT_DOUBLE_EQ(y.at(0).get<double>(), -10.0);
  EXPECT_DOUBLE_EQ(y.at(100).get<double>(), 0.0);
  for (std::size_t i = 0; i < y.size(); ++i) {
    EXPECT_NEAR(dr.at(i).get<double>(), -dr.at(y.size() - 1 - i).get<double>(), 1e-9);
  }
  for (const char* key : {"contact_angle_left_rad", "contact_angle_right_rad", "roll_angle_rad",
                          "wheel_contact_left_mm", "rail_contact_right_mm"}) {
    EXPECT_EQ(e1[key].size(), y.size()) << key;
  }
  const auto& ec = e1.at("equivalent_conicity");
  ASSERT_EQ(ec.size(), 100u);  // ŷ = 0.1 … 10 mm
  const std::vector<BenchmarkRow> ben1 = ReadBenchmark(1);
  ASSERT_FALSE(ben1.empty());
  int checked = 0;
  for (const BenchmarkRow& b : ben1) {
    for (const auto& p : ec) {
      if (std::abs(p.at("amplitude_mm").get<double>() - b.amplitude_mm) > 1e-9) continue;
      ASSERT_TRUE(p.contains("tan_gamma_e")) << b.amplitude_mm;
      const double t = p.at("tan_gamma_e").get<double>();
      EXPECT_LE(t, b.upper + 5e-4) << "ŷ = " << b.amplitude_mm;
      EXPECT_GE(t, b.lower - 5e-4) << "ŷ = " << b.amplitude_mm;
      ++checked;
    }
  }
  EXPECT_EQ(checked, static_cast<int>(ben1.size()));

  const auto e4 = nlohmann::json::parse(
      Slurp(kSource / "outputs" / "contact" / "en15302_e4_delta_r" / "results.json"));
  EXPECT_EQ(e4.at("mode"), "delta_r");
  const std::vector<BenchmarkRow> ben4 = ReadBenchmark(4);
  checked = 0;
  for (const BenchmarkRow& b : ben4) {
    for (const auto& p : e4.at("equivalent_conicity")) {
      if (std::abs(p.at("amplitude_mm").get<double>() - b.amplitude_mm) > 1e-9) continue;
      if (b.amplitude_mm > 7.1 + 1e-9) {
        EXPECT_EQ(p.at("status"), "out_of_range");  // needs Δr beyond the file
        continue;
      }
      EXPECT_NEAR(p.at("tan_gamma_e").get<double>(), b.tan_gamma_e, 1e-3) << b.amplitude_mm;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 62);

  const auto m = nlohmann::json::parse(
      Slurp(kSource / "outputs" / "contact" / "manchester_s1002_uic60" / "results.json"));
  const auto& patches = m.at("contact_patch");
  ASSERT_FALSE(patches.empty());
  for (const auto& p : patches) {
    EXPECT_GT(p.at("a_mm").get<double>(), 0.0);
    EXPECT_GT(p.at("b_mm").get<double>(), 0.0);
    EXPECT_GT(p.at("c11").get<double>(), 0.0);
    EXPECT_GT(p.at("c22").get<double>(), 0.0);
    EXPECT_GT(p.at("c33").get<double>(), 0.0);
  }
}

TEST(ContactProgramTest, BadInputIsReportedAndNothingIsWritten) {
  const fs::path scratch = Scratch("errors");
  const std::string out = " --out '" + (scratch / "out").string() + "'";
  const std::string rail = " --rail inputs/contact/SUIC519A.dat";
  struct Bad {
    std::string args;
    int exit_code;
    std::string message;
  };
  std::ofstream(scratch / "bad.dat") << "-70 -9.5\n-69.9 oops\n";
  {
    // R-UIC519-A in µm (38 s before, then exit 0 with nonsense; > 60 s in LATERAL's WPROF).
    std::ifstream in(kSource / "inputs" / "contact" / "RUIC519A.dat");
    std::ofstream um(scratch / "um.dat");
    double y = 0.0, z = 0.0;
    while (in >> y >> z) um << y * 1e3 << ' ' << z * 1e3 << '\n';
  }
  const std::vector<Bad> bad = {
      {"--wheel no_such_wheel.dat" + rail + " --gauge 1435 --inclination 0", 2,
       "no_such_wheel.dat: error: cannot open"},
      {"--wheel '" + (scratch / "bad.dat").string() + "'" + rail + " --gauge 1435 --inclination 0",
       2, "bad.dat:2:7: error: z value \"oops\" is not a finite number"},
      {"--wheel inputs/contact/RUIC519A.dat" + rail + " --gauge 3000 --inclination 0", 1,
       "--gauge must be in (1000, 2000) mm, got 3000"},
      {"--wheel inputs/contact/RUIC519A.dat" + rail + " --gauge 1435", 1,
       "--inclination is required"},
      {"--wheel inputs/contact/RUIC519A.dat" + rail + " --gauge 1435 --inclination 1/x", 1,
       "--inclination: rail inclination \"1/x\""},
      {"--wheel inputs/contact/RUIC519A.dat" + rail + " --gauge 1435 --inclination 0 --y-max 1 "
       "--y-step 0.3", 1, "--y-max 1 / --y-step 0.3"},
      {"--delta-r inputs/contact/dr_ce_E4.dat", 2,
       "dr_ce_E4.dat: error: one Δr value per line: the grid (y start and y step) must be given"},
      {"--delta-r inputs/contact/dr_ce_E4.dat --y-start -7.1 --y-step 0.1 --gauge 1435", 1,
       "--gauge is not used with --delta-r"},
      {"--delta-r inputs/contact/dr_ce_E4.dat --y-start -7.1 --y-step 0.1 --amplitudes 1,-2", 1,
       "--amplitudes: each amplitude must be in (0, 100] mm, got -2"},
      {"--rail inputs/contact/SUIC519A.dat --gauge 1435 --inclination 0", 1,
       "--wheel is required"},
      {"--bogus", 1, "--bogus"},
      // Robustness (issue 15 #4, #8, #12, #25): refused before any search.
      {"--wheel '" + (scratch / "um.dat").string() + "'" + rail + " --gauge 1435 --inclination 0",
       2, "um.dat:1: error: the profile spans 135000 mm in y"},
      {"--wheel inputs/contact/RUIC519A.dat" + rail +
           " --gauge 1435 --inclination 0 --sample-step 1e-7",
       1, "railfreq-contact: error: --sample-step 1e-07 mm: the contact search would sample the "
          "135 mm wide wheel profile at 1.35e+09 points"},
      {"--wheel inputs/contact/RUIC519A.dat" + rail +
           " --gauge 1435 --inclination 0 --y-max 10 --y-step 0.001",
       1, "--y-max 10 / --y-step 0.001 / --sample-step 0.05 mm: 20001 lateral positions × 2701 "
          "wheel samples = 5.4e+07 gap evaluations per wheel, more than the limit 5e+07"},
      {"--delta-r inputs/contact/dr_ce_E4.dat --y-start nan --y-step 0.1", 1,
       "railfreq-contact: error: --y-start: 'nan' is not a number"},
      {"--delta-r inputs/contact/dr_ce_E4.dat --y-start -7.1 --y-step inf", 1,
       "railfreq-contact: error: --y-step: 'inf' is not a number"},
      {"--wheel inputs/contact/RUIC519A.dat" + rail + " --gauge 1435 --inclination 0 --e0 nan", 1,
       "railfreq-contact: error: --e0: 'nan' is not a number"},
  };
  for (const Bad& b : bad) {
    const ProgramRun r = Execute(b.args + out, scratch);
    EXPECT_EQ(r.exit_code, b.exit_code) << b.args << "\n" << r.err;
    EXPECT_NE(r.err.find(b.message), std::string::npos) << b.args << "\n" << r.err;
    EXPECT_FALSE(fs::exists(scratch / "out")) << b.args;
    // No staging directory is left behind either.
    for (const auto& e : fs::directory_iterator(scratch)) {
      EXPECT_EQ(e.path().filename().string().find(".out.staging"), std::string::npos);
    }
  }
  fs::remove_all(scratch);
}

TEST(ContactProgramTest, HelpDocumentsEveryOptionAndOutputsReplaceOnlyTheirFiles) {
  const fs::path scratch = Scratch("help");
  const ProgramRun help = Execute("--help", scratch);
  EXPECT_EQ(help.exit_code, 0);
  for (const char* option :
       {"--wheel", "--wheel-left", "--rail", "--rail-left", "--gauge", "--gauge-reference",
        "--gauge-depth", "--inclination", "--back-to-back", "--flange-back", "--flange-back-left",
        "--radius-right", "--radius-left", "--y-max", "--y-step", "--roll", "--lateral-reference",
        "--interpolation", "--sample-step", "--two-point-tol", "--normal-load", "--delta-r",
        "--y-start", "--amplitudes", "--e0", "--r0", "--title", "--out"}) {
    EXPECT_NE(help.out.find(option), std::string::npos) << option;
  }
  EXPECT_NE(help.out.find("Exit codes"), std::string::npos);
  // An existing directory keeps files that are not ours.
  fs::create_directories(scratch / "out");
  std::ofstream(scratch / "out" / "mine.txt") << "keep";
  const ProgramRun r = Execute("--delta-r inputs/contact/dr_ce_E4.dat --y-start -7.1 --y-step 0.1 "
                        "--amplitudes 1,3 --out '" + (scratch / "out").string() + "'",
                        scratch);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(scratch / "out" / "mine.txt"));
  const auto j = nlohmann::json::parse(Slurp(scratch / "out" / "results.json"));
  ASSERT_EQ(j["equivalent_conicity"].size(), 2u);
  EXPECT_EQ(j["equivalent_conicity"][0]["status"], "infinite_wavelength");
  EXPECT_EQ(j["equivalent_conicity"][0]["tan_gamma_e"], 0.0);
  fs::remove_all(scratch);
}

}  // namespace
}  // namespace railfreq
