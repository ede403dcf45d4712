// core::WriteOutputFiles and core::WriteFileAtomically: everything or nothing.
#include "railfreq/core/atomic_output.h"
#include "support/scratch_files.h"

#include <signal.h>
#include <sys/wait.h>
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

TEST_F(AtomicOutputTest, AnUnwritableStandaloneFileLeavesEveryDestinationUntouched) {
  // Robustness #18: --report to an unwritable place used to exit 1 with --out written.
  fs::create_directories(root_ / "adir");
  const std::vector<fs::path> bad = {root_ / "missing" / "r.html", root_ / "adir", root_ / ".", "",
                                     "/proc/x.html", root_ / "out"};
  for (const fs::path& report : bad) {
    EXPECT_THROW(WriteOutputFiles(kFiles, root_ / "out", {{report, "<html/>"}}), std::runtime_error)
        << report;
    EXPECT_EQ(Listing(root_), (std::set<std::string>{"adir"})) << report;
  }
  EXPECT_TRUE(fs::is_empty(root_ / "adir"));
}

TEST_F(AtomicOutputTest, StandaloneFilesAreWrittenWithTheDirectory) {
  WriteOutputFiles(kFiles, root_ / "out", {{root_ / "r.html", "report"}, {root_ / "out" / "in.html", "inside"}});
  EXPECT_EQ(Listing(root_), (std::set<std::string>{"out", "r.html"}));
  EXPECT_EQ(Listing(root_ / "out"), (std::set<std::string>{"a.csv", "b.svg", "in.html"}));
  EXPECT_EQ(ReadFile(root_ / "r.html"), "report");
  EXPECT_EQ(ReadFile(root_ / "out" / "in.html"), "inside");
}

TEST_F(AtomicOutputTest, StaleFilesOfAnEarlierRunAreRemovedOthersKept) {
  // Robustness: an earlier run's outputs (its results.json marks the directory) that this run
  // does not write go; the user's other files stay.
  const fs::path dir = root_ / "out";
  fs::create_directories(dir);
  for (const char* name : {"results.json", "old_family.csv", "old_figure.svg", "old.html", "notes.txt"}) {
    std::ofstream(dir / name) << "old";
  }
  WriteOutputFiles({{"results.json", "{}\n"}, {"a.csv", "x\n"}}, dir);
  EXPECT_EQ(Listing(dir), (std::set<std::string>{"results.json", "a.csv", "notes.txt"}));
  EXPECT_EQ(ReadFile(dir / "results.json"), "{}\n");
}

TEST_F(AtomicOutputTest, InvalidUtf8IsWrittenAsReplacementCharacters) {
  WriteOutputFiles({{"t.json", "\"A\xff" "B\"\n"}}, root_ / "out", {{root_ / "r.html", "\xc3("}});
  EXPECT_EQ(ReadFile(root_ / "out" / "t.json"), "\"A\xEF\xBF\xBD" "B\"\n");
  EXPECT_EQ(ReadFile(root_ / "r.html"), "\xEF\xBF\xBD(");
}

TEST_F(AtomicOutputTest, SigtermWhileWritingLeavesNoStagingBehind) {
  // Robustness #19: an interrupted write left ".out.staging-XXXX" (hundreds of MB) behind.
  // A child writes 64 files of 2 MB; the parent sends SIGTERM once the staging directory
  // holds a file, and the child must end by the signal with nothing left.
  const fs::path dir = root_ / "out";
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    std::vector<OutputFile> big;
    for (int k = 0; k < 64; ++k) big.push_back({"f" + std::to_string(k) + ".csv", std::string(2 << 20, 'x')});
    try {
      WriteOutputFiles(big, dir);
    } catch (...) {
      _exit(2);
    }
    _exit(0);
  }
  bool sent = false;
  for (int poll = 0; poll < 20000 && !sent; ++poll) {
    for (const auto& e : fs::directory_iterator(root_)) {
      std::error_code ec;
      if (e.path().filename().string().rfind(".out.staging-", 0) == 0 && !fs::is_empty(e.path(), ec)) {
        kill(child, SIGTERM);
        sent = true;
        break;
      }
    }
    if (!sent) usleep(50);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(sent) << "the staging directory never appeared";
  if (WIFEXITED(status)) GTEST_SKIP() << "the write finished before the signal (exit " << WEXITSTATUS(status) << ")";
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_EQ(WTERMSIG(status), SIGTERM);
  EXPECT_EQ(Listing(root_), (std::set<std::string>{}));
}

}  // namespace
}  // namespace railfreq::core
