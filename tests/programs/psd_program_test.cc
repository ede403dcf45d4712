// railfreq-psd end to end: an example deck with a command-line override, and the error
// contract (exit codes, located messages, nothing written).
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

const std::string kDeck =
    "UNITS SI\nSPEED 40\nPSD ERRI:high\nPSDFREQ 0.5 40 100\n"
    + testing::suspended_wheelset::DeckCards("", "", "100", " F23=0 F33=0") +
    "RIDEPOINT axle BODY=ws X=0 Z=0.46\n";

TEST(PsdProgramTest, OverridesAreUsedAndEveryFileIsWritten) {
  const fs::path work = ScratchDirectory("psd_override");
  std::ofstream(work / "ws.deck") << kDeck;
  const testing::ProgramRun r =
      RunProgram("psd", "ws.deck --track ERRI:low:alignment --speed 108km/h --out o", work, work);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("Ride table"), std::string::npos);
  EXPECT_NE(r.out.find("V = 30 m/s (108 km/h)"), std::string::npos) << r.out;
  const auto j = nlohmann::json::parse(Slurp(work / "o" / "results.json"));
  EXPECT_EQ(j["program"], "PSD");
  EXPECT_EQ(j["random_response"]["track_spec"], "ERRI:low:alignment");
  EXPECT_DOUBLE_EQ(j["random_response"]["speed_mps"].get<double>(), 30.0);
  EXPECT_EQ(j["ride"]["points"].size(), 1u);
  for (const char* f : {"acceleration_psd.csv", "acceleration_psd_by_component.csv",
                        "track_psd.csv", "psd_lateral_acceleration.svg", "track_psd.svg",
                        "axle_lateral_octaves.csv", "axle_lateral_octaves.svg"}) {
    EXPECT_TRUE(fs::exists(work / "o" / f)) << f;
  }
  // A zero spectrum (vertical, no vertical DOF) gets no plot and no band files.
  EXPECT_FALSE(fs::exists(work / "o" / "psd_vertical_acceleration.svg"));
  fs::remove_all(work);
}

TEST(PsdProgramTest, ErrorsAreLocatedExitNonZeroAndWriteNothing) {
  const fs::path work = ScratchDirectory("psd_errors");
  std::string bad = kDeck;
  bad.replace(bad.find("PSD ERRI:high"), 13, "PSD ERRI:hihg");
  std::ofstream(work / "bad.deck") << bad;
  testing::ProgramRun r = RunProgram("psd", "bad.deck --out o", work, work);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("bad.deck:3:5: error: PSD value:"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(work / "o"));
  std::ofstream(work / "ok.deck") << kDeck;
  r = RunProgram("psd", "ok.deck --speed 30knots --out o", work, work);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("unknown speed unit 'knots'"), std::string::npos) << r.err;
  r = RunProgram("psd", "ok.deck --track FRA:9 --out o", work, work);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--track:"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(work / "o"));
  fs::remove_all(work);
}

TEST(PsdProgramTest, ImplausibleSpeedAndScaleAreUsageErrorsNotWriterFailures) {
  // Robustness #24: --speed 1e308 and scale=1e308 exited 1 from the JSON writer's guard
  // ("extra.… is not finite (inf / -nan)") after the whole run.
  const fs::path work = ScratchDirectory("psd_limits");
  std::ofstream(work / "ok.deck") << kDeck;
  testing::ProgramRun r = RunProgram("psd", "ok.deck --track ERRI:high --speed 1e308 --out o", work, work);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("railfreq-psd: error: --speed: 1e+308 m/s is outside the plausible range 0..1000 m/s"),
            std::string::npos) << r.err;
  r = RunProgram("psd", "ok.deck --track ERRI:high,scale=1e308 --speed 30 --out o", work, work);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--track: track spec 'ERRI:high,scale=1e308': expected a scale factor <= 10000"),
            std::string::npos) << r.err;
  r = RunProgram("psd", "ok.deck --track POWER:1e300:2,component=alignment --out o", work, work);
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("railfreq-psd: numerical error: random response at V = 40 m/s:"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(work / "o"));
  fs::remove_all(work);
}

}  // namespace
}  // namespace railfreq
