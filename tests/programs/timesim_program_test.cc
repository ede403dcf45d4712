// railfreq-timesim end to end: the robustness reproducers (#6, #7, #13, #15) end at once with
// the documented exit code and message, and write nothing when they fail.
#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/program_run.h"
#include "support/suspended_wheelset.h"

namespace railfreq {
namespace {

namespace fs = std::filesystem;
using testing::RunProgram;
using testing::ScratchDirectory;
using testing::Slurp;

// The suspended wheelset of inputs/stability (closed-form critical speed 64.84 m/s).
const std::string kWheelset =
    "UNITS SI\nSPEED 50\nCRITICAL 10 120 1\n" + testing::suspended_wheelset::DeckCards();

struct Timed {
  testing::ProgramRun run;
  double seconds = 0.0;
};

Timed RunTimed(const std::string& args, const fs::path& work) {
  const auto start = std::chrono::steady_clock::now();
  Timed t{RunProgram("timesim", args, work, work), 0.0};
  t.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return t;
}

TEST(TimesimProgramTest, HugeShiftIsALocatedErrorNotAHang) {
  // Robustness #6 (timesim_shift_amplitude_1e308_hang.deck): hung for > 60 s.
  const fs::path work = ScratchDirectory("timesim_shift");
  std::ofstream(work / "s.deck") << kWheelset << "DURATION 3\nSHIFT AMPLITUDE=1e308 START=1 LENGTH=0.1\n";
  const Timed t = RunTimed("s.deck --out o", work);
  EXPECT_EQ(t.run.exit_code, 2) << t.run.err;
  EXPECT_NE(t.run.err.find("s.deck:9:7: error: SHIFT AMPLITUDE: 1e+308 m is beyond the limit"), std::string::npos)
      << t.run.err;
  EXPECT_LT(t.seconds, 5.0);
  EXPECT_FALSE(fs::exists(work / "o"));
  fs::remove_all(work);
}

TEST(TimesimProgramTest, ImplausibleSpeedRampAndDurationsAreUsageErrors) {
  // Robustness #7 (--speed-ramp 70:1e308 hung) and #13 (--duration 1e6: std::bad_alloc).
  const fs::path work = ScratchDirectory("timesim_options");
  std::ofstream(work / "w.deck") << kWheelset << "DURATION 1\n";
  Timed t = RunTimed("w.deck --speed-ramp 70:1e308 --out o", work);
  EXPECT_EQ(t.run.exit_code, 1) << t.run.err;
  EXPECT_NE(t.run.err.find("railfreq-timesim: error: --speed-ramp: 1e+308 m/s is beyond the plausibility limit of 1000 m/s"),
            std::string::npos)
      << t.run.err;
  t = RunTimed("w.deck --duration 1e6 --out o", work);
  EXPECT_EQ(t.run.exit_code, 1) << t.run.err;
  EXPECT_NE(t.run.err.find("needs 5e+08 output times; the limit is 1e+06"), std::string::npos) << t.run.err;
  t = RunTimed("w.deck --duration nan --out o", work);
  EXPECT_EQ(t.run.exit_code, 1) << t.run.err;
  EXPECT_NE(t.run.err.find("--duration"), std::string::npos) << t.run.err;
  EXPECT_FALSE(fs::exists(work / "o"));
  fs::remove_all(work);
}

TEST(TimesimProgramTest, InvalidUtf8InTheTitleIsALocatedErrorBeforeTheRun) {
  // Robustness #15 (timesim_title_invalid_utf8.deck): after the whole simulation, exit 1 with
  // "[json.exception.type_error.316] invalid UTF-8 byte". Now the deck reader's encoding rule
  // (deck/reader.h: UTF-8 outside comments) refuses it before anything runs; the writers'
  // own U+FFFD replacement is tested in tests/core.
  const fs::path work = ScratchDirectory("timesim_utf8");
  std::ofstream(work / "t.deck") << "TITLE WHEELSET \x80LINEAR\n" << kWheelset;
  const Timed t = RunTimed("t.deck --duration 0.1 --out o", work);
  EXPECT_EQ(t.run.exit_code, 2) << t.run.err;
  EXPECT_NE(t.run.err.find("t.deck:1:16: error: TITLE: byte 0x80 is not UTF-8"), std::string::npos)
      << t.run.err;
  EXPECT_FALSE(fs::exists(work / "o"));
  fs::remove_all(work);
}

TEST(TimesimProgramTest, ResultsHaveTheWallTimeOfEachPhase) {
  // results.json's timings_s (issue 16): setup, integration, output, total, in shape.
  const fs::path work = ScratchDirectory("timesim_timings");
  std::ofstream(work / "w.deck") << kWheelset << "DURATION 0.2\nINITIAL WS.y 0.001\n";
  const Timed t = RunTimed("w.deck --out o", work);
  ASSERT_EQ(t.run.exit_code, 0) << t.run.err;
  const nlohmann::json j = nlohmann::json::parse(Slurp(work / "o" / "results.json"));
  EXPECT_TRUE(testing::HasTimings(j, {"integration"}));
  EXPECT_TRUE(j["timings_s"].contains("integration"));
  fs::remove_all(work);
}

}  // namespace
}  // namespace railfreq
