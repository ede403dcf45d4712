#pragma once
// Removal of an output write's staging files when the process is interrupted (SIGINT,
// SIGTERM): while an InterruptCleanup is alive, the signal handler unlinks its files and
// removes its directories (rmdir, the last added first) from a list published before the
// files exist, then restores the default action and re-raises the signal, so the process
// still ends as interrupted (exit status 128 + signal in a shell). The handler uses only
// unlink, rmdir, sigaction and raise (async-signal-safe) on C strings built beforehand.
// The handlers are installed once, for the signals whose action is still the default
// (a program's own handler, or an ignored signal, is left alone).
#include <signal.h>

#include <filesystem>
#include <string>
#include <vector>

namespace railfreq::core::internal {

class InterruptCleanup {
 public:
  /// @throws std::runtime_error if more than kSlots writes are registered at once.
  InterruptCleanup();
  ~InterruptCleanup();
  InterruptCleanup(const InterruptCleanup&) = delete;
  InterruptCleanup& operator=(const InterruptCleanup&) = delete;

  /// Adds a file (unlinked on interrupt) or a directory (rmdir'ed after the files, the last
  /// added first: add a directory's parents before it) and publishes the new list.
  void AddFile(const std::filesystem::path& file);
  void AddDirectory(const std::filesystem::path& dir);
  /// Forgets everything (the write is committed or cleaned up normally).
  void Clear();

  static constexpr int kSlots = 8;   // concurrent atomic writes (one per program in practice)

 private:
  void Publish();
  int slot_ = -1;
  std::vector<std::string> files_, dirs_;
  // Every list ever published stays alive until destruction: the handler may hold one.
  std::vector<std::vector<const char*>> published_;
  std::vector<std::vector<std::string>> storage_;
};

/// Holds SIGINT and SIGTERM pending in this thread while alive, so that creating a staging
/// file or directory and adding it to an InterruptCleanup happen as one step for the
/// handler: an interrupt between the two left the new directory behind (a robustness
/// reproducer's SIGTERM, sent when the staging directory appears, hit that window under
/// load). The signal is delivered when the block ends.
class ScopedSignalBlock {
 public:
  ScopedSignalBlock();
  ~ScopedSignalBlock();
  ScopedSignalBlock(const ScopedSignalBlock&) = delete;
  ScopedSignalBlock& operator=(const ScopedSignalBlock&) = delete;

 private:
  sigset_t old_;
};

}  // namespace railfreq::core::internal
