// core::WriteOutputFiles and core::WriteFileAtomically: everything or nothing.
#include "railfreq/core/atomic_output.h"
#include "support/scratch_files.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace railfreq::core {
namespace {

namespace fs = std::filesystem;

std::string ReadFile(const fs::path& path) { return testing::ReadFileBytes(path); }

std::set<std::string> Listing(const fs::path& dir) { return testing::DirectoryListing(dir); }

class AtomicOutputTest : public ::testing::Test {
 protected:
  testing::ScratchDirectory scratch_{"core"};
  const fs::path& root_ = scratch_.path();
};

const std::vector<OutputFile> kFiles = {{"a.csv", "x,y\n1,2\n"}, {"b.svg", "<svg/>\n"}};

TEST_F(AtomicOutputTest, NewDirectoryWithMissingParentsGetsEveryFile) {
  const fs::path dir = root_ / "p" / "q" / "out";
  WriteOutputFiles(kFiles, dir);
  EXPECT_EQ(Listing(dir), (std::set<std::string>{"a.csv", "b.svg"}));
  EXPECT_EQ(ReadFile(dir / "a.csv"), "x,y\n1,2\n");
  EXPECT_EQ(Listing(root_ / "p" / "q"), (std::set<std::string>{"out"}));  // no staging left
}

TEST_F(AtomicOutputTest, ExistingDirectoryKeepsOtherFilesAndReplacesOurs) {
  const fs::path dir = root_ / "out";
  fs::create_directories(dir);
  std::ofstream(dir / "mine.txt") << "keep";
  std::ofstream(dir / "a.csv") << "old";
  WriteOutputFiles(kFiles, dir);
  EXPECT_EQ(Listing(dir), (std::set<std::string>{"a.csv", "b.svg", "mine.txt"}));
  EXPECT_EQ(ReadFile(dir / "a.csv"), "x,y\n1,2\n");
  EXPECT_EQ(ReadFile(dir / "mine.txt"), "keep");
  EXPECT_EQ(Listing(root_), (std::set<std::string>{"out"}));
}

TEST_F(AtomicOutputTest, FailureInTheLastStepLeavesNothingHalfWritten) {
  // A destination that is a directory is found after staging: nothing in `dir` changes,
  // the staging directory goes.
  const fs::path dir = root_ / "out";
  fs::create_directories(dir / "b.svg");
  std::ofstream(dir / "a.csv") << "old";
  EXPECT_THROW(WriteOutputFiles(kFiles, dir), std::runtime_error);
  EXPECT_EQ(ReadFile(dir / "a.csv"), "old");
  EXPECT_TRUE(fs::is_directory(dir / "b.svg"));
  EXPECT_EQ(Listing(root_), (std::set<std::string>{"out"}));
}

TEST_F(AtomicOutputTest, BadNamesAndUnusableTargetsAreRejectedBeforeAnyIo) {
  for (const char* name : {"", "sub/a.csv", ".hidden"}) {
    EXPECT_THROW(WriteOutputFiles({{name, "x"}}, root_ / "out"), std::runtime_error) << name;
  }
  std::ofstream(root_ / "file") << "not a directory";
  EXPECT_THROW(WriteOutputFiles(kFiles, root_ / "file"), std::runtime_error);
  EXPECT_EQ(ReadFile(root_ / "file"), "not a directory");
  EXPECT_THROW(WriteOutputFiles(kFiles, "/"), std::runtime_error);
  EXPECT_EQ(Listing(root_), (std::set<std::string>{"file"}));
}

TEST_F(AtomicOutputTest, ParentThatIsAFileFailsAndCreatesNothing) {
  std::ofstream(root_ / "blocker") << "x";
  EXPECT_THROW(WriteOutputFiles(kFiles, root_ / "blocker" / "out"), std::runtime_error);
  EXPECT_EQ(Listing(root_), (std::set<std::string>{"blocker"}));
}

TEST_F(AtomicOutputTest, SingleFileIsReplacedAndNoTemporaryIsLeft) {
  const fs::path file = root_ / "report.html";
  WriteFileAtomically(file, "first");
  WriteFileAtomically(file, "second");
  EXPECT_EQ(ReadFile(file), "second");
  EXPECT_EQ(Listing(root_), (std::set<std::string>{"report.html"}));
}

TEST_F(AtomicOutputTest, SingleFileNeedsAnExistingDirectoryAndIsNotADirectory) {
  EXPECT_THROW(WriteFileAtomically(root_ / "missing" / "r.html", "x"), std::runtime_error);
  fs::create_directories(root_ / "d");
  EXPECT_THROW(WriteFileAtomically(root_ / "d", "x"), std::runtime_error);
  EXPECT_EQ(Listing(root_), (std::set<std::string>{"d"}));
  EXPECT_TRUE(fs::is_empty(root_ / "d"));
}

}  // namespace
}  // namespace railfreq::core
