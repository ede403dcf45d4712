// Results: atomic WriteResults.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "railfreq/report/results.h"
#include "railfreq/report/svg_plot.h"
#include "support/scratch_files.h"

namespace railfreq::report {
namespace {

namespace fs = std::filesystem;

std::string ReadFile(const fs::path& path) { return testing::ReadFileBytes(path); }

void WriteFile(const fs::path& path, const std::string& content) {
  std::ofstream out(path, std::ios::binary);
  out << content;
}

std::set<std::string> Listing(const fs::path& dir) { return testing::DirectoryListing(dir); }

ResponseCurve Curve(std::string family, std::string figure, double beta, std::size_t n) {
  ResponseCurve c;
  c.family = std::move(family);
  c.figure = std::move(figure);
  c.title = "Vertical Car-Center Displacement due to Sinusoidal Track Irregularity";
  c.variable = "z2/v0";
  c.unit = "1";
  c.beta = beta;
  for (std::size_t i = 0; i < n; ++i) {
    c.magnitude.push_back(1.0 / (1.0 + static_cast<double>(i) * beta));
    c.phase_deg.push_back(-5.0 * static_cast<double>(i));
  }
  return c;
}

Results Sample() {
  Results r;
  r.program = "FULL";
  r.title = "Regression deck";
  r.inputs = {{"V", 26.8224}, {"BETA", {0.1, 0.25}}};
  r.frequencies_hz = {0.1, 0.3, 1.0, 3.0, 10.0};
  r.responses.push_back(Curve("displacement", "fig4-6", 0.1, 5));
  r.responses.push_back(Curve("displacement", "fig4-6", 0.25, 5));
  ResponseCurve acc = Curve("acceleration", "fig4-9", 0.1, 5);
  acc.variable = "z2_ddot/v0";
  acc.unit = "g/m";
  r.responses.push_back(acc);
  r.extra = {{"FM", 7.5}};
  return r;
}

class ResultsWriteTest : public ::testing::Test {
 protected:
  testing::ScratchDirectory scratch_{"report"};
  const fs::path& root_ = scratch_.path();
};

TEST_F(ResultsWriteTest, WritesEveryFileIntoANewDirectory) {
  const Results r = Sample();
  const fs::path dir = root_ / "a" / "b" / "out";
  WriteResults(r, dir);

  EXPECT_EQ(Listing(dir), (std::set<std::string>{"results.json", "displacement.csv",
                                                 "acceleration.csv", "fig4-6.svg", "fig4-9.svg"}));
  EXPECT_EQ(Listing(root_ / "a" / "b"), (std::set<std::string>{"out"}));  // no staging left

  const std::string json_text = ReadFile(dir / "results.json");
  EXPECT_EQ(nlohmann::json::parse(json_text), ToJson(r));
  EXPECT_EQ(json_text, ToJson(r).dump(2) + "\n");  // pretty, 2-space indent
  EXPECT_EQ(json_text.substr(0, 5), "{\n  \"");
  EXPECT_EQ(ReadFile(dir / "displacement.csv"), RenderCsv(r, "displacement"));
  EXPECT_EQ(ReadFile(dir / "acceleration.csv"), RenderCsv(r, "acceleration"));

  const std::string svg = ReadFile(dir / "fig4-6.svg");
  EXPECT_EQ(svg, RenderSvg(FigurePlot(r, "fig4-6")));
  std::size_t polylines = 0;
  for (std::size_t p = svg.find("<polyline"); p != std::string::npos;
       p = svg.find("<polyline", p + 1)) {
    ++polylines;
  }
  EXPECT_EQ(polylines, 2u);  // one per beta
  EXPECT_NE(svg.find(">β = 0.10<"), std::string::npos);
  EXPECT_NE(svg.find(">β = 0.25<"), std::string::npos);
  EXPECT_NE(svg.find(">z2/v0 (1)<"), std::string::npos);
  EXPECT_NE(svg.find(">Frequency (Hz)<"), std::string::npos);
  EXPECT_NE(ReadFile(dir / "fig4-9.svg").find(">z2_ddot/v0 (g/m)<"), std::string::npos);
}

TEST_F(ResultsWriteTest, ReplacesExistingFilesAndKeepsOthers) {
  const fs::path dir = root_ / "out";
  fs::create_directories(dir);
  WriteFile(dir / "results.json", "old");
  WriteFile(dir / "fig4-6.svg", "old");
  WriteFile(dir / "keep.txt", "mine");

  Results r = Sample();
  WriteResults(r, dir);
  EXPECT_EQ(ReadFile(dir / "results.json"), ToJson(r).dump(2) + "\n");
  EXPECT_EQ(ReadFile(dir / "fig4-6.svg"), RenderSvg(FigurePlot(r, "fig4-6")));
  EXPECT_EQ(ReadFile(dir / "keep.txt"), "mine");
  EXPECT_EQ(Listing(root_), (std::set<std::string>{"out"}));

  // A second run over the first replaces again.
  r.title = "second run";
  WriteResults(r, dir / "");  // trailing separator is the same directory
  EXPECT_EQ(nlohmann::json::parse(ReadFile(dir / "results.json")).at("title"), "second run");
  EXPECT_EQ(Listing(root_), (std::set<std::string>{"out"}));
}

TEST_F(ResultsWriteTest, InconsistentLengthsLeaveNoDirectory) {
  Results r = Sample();
  r.responses[1].magnitude.pop_back();
  const fs::path dir = root_ / "missing_parent" / "out";
  EXPECT_THROW(WriteResults(r, dir), std::runtime_error);
  EXPECT_FALSE(fs::exists(dir));
  EXPECT_FALSE(fs::exists(root_ / "missing_parent"));
  EXPECT_TRUE(Listing(root_).empty());
}

TEST_F(ResultsWriteTest, NonFiniteValueLeavesExistingDirectoryUntouched) {
  const fs::path dir = root_ / "out";
  fs::create_directories(dir);
  WriteFile(dir / "results.json", "old");
  Results r = Sample();
  r.responses[2].magnitude[4] = std::numeric_limits<double>::infinity();
  try {
    WriteResults(r, dir);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("magnitude[4]"), std::string::npos) << e.what();
  }
  EXPECT_EQ(Listing(dir), (std::set<std::string>{"results.json"}));
  EXPECT_EQ(ReadFile(dir / "results.json"), "old");
  EXPECT_EQ(Listing(root_), (std::set<std::string>{"out"}));
}

TEST_F(ResultsWriteTest, FailureAfterStagingRemovesTheStagingDirectory) {
  // A directory where results.json should go makes the final step fail after all
  // files were staged; nothing in `dir` may change and the staging directory must go.
  const fs::path dir = root_ / "out";
  fs::create_directories(dir / "results.json");
  WriteFile(dir / "fig4-6.svg", "old");
  EXPECT_THROW(WriteResults(Sample(), dir), std::runtime_error);
  EXPECT_EQ(ReadFile(dir / "fig4-6.svg"), "old");
  EXPECT_EQ(Listing(dir), (std::set<std::string>{"results.json", "fig4-6.svg"}));
  EXPECT_TRUE(fs::is_directory(dir / "results.json"));
  EXPECT_EQ(Listing(root_), (std::set<std::string>{"out"}));
}

TEST_F(ResultsWriteTest, TargetThatIsAFileIsRejected) {
  const fs::path file = root_ / "out";
  WriteFile(file, "not a directory");
  EXPECT_THROW(WriteResults(Sample(), file), std::runtime_error);
  EXPECT_EQ(ReadFile(file), "not a directory");
  EXPECT_THROW(WriteResults(Sample(), file / "sub"), std::runtime_error);
  EXPECT_EQ(Listing(root_), (std::set<std::string>{"out"}));
}

TEST_F(ResultsWriteTest, ResultsWithoutResponsesWriteOnlyJson) {
  Results r;
  r.program = "FLEX";
  const fs::path dir = root_ / "out";
  WriteResults(r, dir);
  EXPECT_EQ(Listing(dir), (std::set<std::string>{"results.json"}));
  const nlohmann::json j = nlohmann::json::parse(ReadFile(dir / "results.json"));
  EXPECT_TRUE(j.at("responses").is_array());
  EXPECT_TRUE(j.at("responses").empty());
}

}  // namespace
}  // namespace railfreq::report

namespace railfreq::report {
namespace {

TEST(ResultsNoFigureTest, CurveWithoutFigureIsWrittenToCsvButNotPlotted) {
  Results r;
  r.program = "TEST";
  r.frequencies_hz = {1.0, 2.0};
  ResponseCurve plotted{"fam", "fig_a", "A", "a", "1", std::nullopt, {1.0, 2.0}, {0.0, 0.0}};
  ResponseCurve hidden{"fam", "", "B", "b", "1", std::nullopt, {3.0, 4.0}, {0.0, 0.0}};
  r.responses = {plotted, hidden};
  const auto dir = std::filesystem::temp_directory_path() /
                   ("railfreq_nofig_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  WriteResults(r, dir);
  int svgs = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) svgs += e.path().extension() == ".svg";
  EXPECT_EQ(svgs, 1);
  EXPECT_TRUE(std::filesystem::exists(dir / "fig_a.svg"));
  std::ifstream csv(dir / "fam.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_NE(header.find("b [1]"), std::string::npos) << header;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace railfreq::report
