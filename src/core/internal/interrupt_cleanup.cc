#include "core/internal/interrupt_cleanup.h"

#include <pthread.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <mutex>
#include <stdexcept>

namespace railfreq::core::internal {
namespace {

// Per slot: a null-terminated array of entries "f<path>" (unlink) or "d<path>" (rmdir).
std::atomic<const char* const*> g_lists[InterruptCleanup::kSlots];
std::once_flag g_install_once;

void OnInterrupt(int sig) {
  for (auto& slot : g_lists) {
    const char* const* list = slot.load();
    if (list == nullptr) continue;
    for (const char* const* e = list; *e != nullptr; ++e) {
      if ((*e)[0] == 'f') unlink(*e + 1);
    }
    for (const char* const* e = list; *e != nullptr; ++e) {
      if ((*e)[0] == 'd') rmdir(*e + 1);
    }
  }
  struct sigaction dfl {};
  dfl.sa_handler = SIG_DFL;
  sigemptyset(&dfl.sa_mask);
  sigaction(sig, &dfl, nullptr);
  raise(sig);   // delivered when the handler returns: the default action ends the process
}

void InstallHandlers() {
  for (int sig : {SIGINT, SIGTERM}) {
    struct sigaction old {};
    if (sigaction(sig, nullptr, &old) != 0) continue;
    if ((old.sa_flags & SA_SIGINFO) != 0 || old.sa_handler != SIG_DFL) continue;
    struct sigaction act {};
    act.sa_handler = OnInterrupt;
    sigemptyset(&act.sa_mask);
    sigaddset(&act.sa_mask, SIGINT);
    sigaddset(&act.sa_mask, SIGTERM);
    sigaction(sig, &act, nullptr);
  }
}

const char* const kEmpty[] = {nullptr};

}  // namespace

InterruptCleanup::InterruptCleanup() {
  std::call_once(g_install_once, InstallHandlers);
  for (int i = 0; i < kSlots; ++i) {
    const char* const* expected = nullptr;
    if (g_lists[i].compare_exchange_strong(expected, kEmpty)) {
      slot_ = i;
      return;
    }
  }
  throw std::runtime_error("more than 8 output writes at once");
}

InterruptCleanup::~InterruptCleanup() { g_lists[slot_].store(nullptr); }

void InterruptCleanup::AddFile(const std::filesystem::path& file) {
  files_.push_back("f" + file.string());
  Publish();
}

void InterruptCleanup::AddDirectory(const std::filesystem::path& dir) {
  dirs_.push_back("d" + dir.string());
  Publish();
}

void InterruptCleanup::Clear() {
  files_.clear();
  dirs_.clear();
  g_lists[slot_].store(kEmpty);
}

void InterruptCleanup::Publish() {
  storage_.emplace_back(files_);
  storage_.back().insert(storage_.back().end(), dirs_.rbegin(), dirs_.rend());   // deepest first
  std::vector<const char*> list;
  for (const std::string& s : storage_.back()) list.push_back(s.c_str());
  list.push_back(nullptr);
  published_.push_back(std::move(list));
  g_lists[slot_].store(published_.back().data());
}

ScopedSignalBlock::ScopedSignalBlock() {
  sigset_t block;
  sigemptyset(&block);
  sigaddset(&block, SIGINT);
  sigaddset(&block, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &block, &old_);
}

ScopedSignalBlock::~ScopedSignalBlock() { pthread_sigmask(SIG_SETMASK, &old_, nullptr); }

}  // namespace railfreq::core::internal
