#include "railfreq/core/atomic_output.h"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>
#include <stdexcept>
#include <system_error>
#include <utility>

#include <fmt/format.h>

#include "core/internal/interrupt_cleanup.h"
#include "railfreq/core/text.h"

namespace railfreq::core {
namespace {

namespace fs = std::filesystem;

constexpr int kAttempts = 100;  // fresh names tried for a staging directory or temporary file

std::string RandomSuffix() {
  static std::atomic<unsigned> counter{0};
  std::random_device device;
  return fmt::format("{:08x}{:04x}", device(), counter.fetch_add(1) & 0xFFFFu);
}

// Extensions of the files railfreq writes: an earlier run's files of these kinds that the
// current run does not write are removed from an existing output directory.
bool LooksLikeOurs(const fs::path& name) {
  const std::string e = name.extension().string();
  return name.filename().string()[0] != '.' &&
         (e == ".json" || e == ".csv" || e == ".svg" || e == ".html");
}

void WriteFile(const fs::path& path, const std::string& content) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) {
    throw std::runtime_error(
        fmt::format("cannot create {}: {}", path.string(), std::strerror(errno)));
  }
  if (IsValidUtf8(content)) {
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
  } else {
    const std::string valid = ValidUtf8(content);
    out.write(valid.data(), static_cast<std::streamsize>(valid.size()));
  }
  out.close();
  if (!out) {
    throw std::runtime_error(
        fmt::format("cannot write {}: {}", path.string(), std::strerror(errno)));
  }
}

/// Creates a fresh, empty directory next to `target` (mode 0777 & ~umask).
fs::path CreateStaging(const fs::path& target) {
  const fs::path parent = target.parent_path();
  for (int attempt = 0; attempt < kAttempts; ++attempt) {
    fs::path staging = parent / ("." + target.filename().string() + ".staging-" + RandomSuffix());
    std::error_code ec;
    if (fs::create_directory(staging, ec)) return staging;
    if (ec) {
      throw std::runtime_error(
          fmt::format("cannot create staging directory {}: {}", staging.string(), ec.message()));
    }
  }
  throw std::runtime_error(fmt::format("cannot create a staging directory in {}", parent.string()));
}

/// Removes `staging` (if set) and the directories in `created` (deepest first) that are
/// still empty; never throws.
void CleanUp(const fs::path& staging, const std::vector<fs::path>& created) {
  std::error_code ec;
  if (!staging.empty()) fs::remove_all(staging, ec);
  for (auto it = created.rbegin(); it != created.rend(); ++it) fs::remove(*it, ec);
}

/// Creates the missing ancestors of `dir`, recording the ones created (outermost first).
void CreateParents(const fs::path& dir, std::vector<fs::path>* created,
                   internal::InterruptCleanup* cleanup) {
  std::vector<fs::path> missing;
  for (fs::path p = dir; !p.empty() && !fs::exists(p); p = p.parent_path()) {
    missing.push_back(p);
    if (p == p.parent_path()) break;
  }
  for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
    std::error_code ec;
    internal::ScopedSignalBlock atomic_for_the_handler;   // created and registered as one step
    if (fs::create_directory(*it, ec)) {
      created->push_back(*it);
      cleanup->AddDirectory(*it);
    } else if (ec || !fs::is_directory(*it)) {
      throw std::runtime_error(fmt::format("cannot create directory {}: {}", it->string(),
                                           ec ? ec.message() : "exists and is not a directory"));
    }
  }
}

/// The absolute output directory, checked to be usable (not a root, not a file).
fs::path UsableTarget(const fs::path& dir) {
  fs::path target = fs::absolute(dir).lexically_normal();
  if (target.filename().empty()) target = target.parent_path();  // trailing separator
  if (target.filename().empty() || target == target.root_path()) {
    throw std::runtime_error(
        fmt::format("output directory {} is not a usable output directory", dir.string()));
  }
  std::error_code ec;
  const fs::file_status st = fs::status(target, ec);
  if (fs::exists(st) && !fs::is_directory(st)) {
    throw std::runtime_error(
        fmt::format("output directory {} exists and is not a directory", target.string()));
  }
  return target;
}

/// Moves the staged files into `target`: the whole directory in one rename if `target`
/// does not exist, else file by file.
void MoveIntoPlace(const std::vector<OutputFile>& files, const fs::path& staging,
                   const fs::path& target) {
  if (!fs::exists(target)) {
    std::error_code ec;
    fs::rename(staging, target, ec);
    if (!ec) return;  // the staging directory became `target` in one step
    if (!fs::is_directory(target)) {
      throw std::runtime_error(fmt::format("cannot rename {} to {}: {}", staging.string(),
                                           target.string(), ec.message()));
    }
    // Someone created `target` meanwhile: fall through to the per-file moves.
  }
  for (const OutputFile& f : files) {
    std::error_code ec;
    const fs::file_status st = fs::symlink_status(target / f.name, ec);
    if (fs::is_directory(st)) {
      throw std::runtime_error(
          fmt::format("cannot replace {}: it is a directory", (target / f.name).string()));
    }
  }
  // An earlier run's output directory (it holds a results.json): its files of our kinds
  // that this run does not write are stale; other files are the user's and kept.
  std::vector<fs::path> stale;
  std::error_code ec;
  if (fs::is_regular_file(target / "results.json", ec)) {
    for (const fs::directory_entry& e : fs::directory_iterator(target, ec)) {
      const std::string name = e.path().filename().string();
      const bool written = std::any_of(files.begin(), files.end(),
                                       [&](const OutputFile& f) { return f.name == name; });
      if (!written && LooksLikeOurs(name) && e.is_regular_file(ec) && !e.is_symlink(ec)) {
        stale.push_back(e.path());
      }
    }
  }
  for (const OutputFile& f : files) fs::rename(staging / f.name, target / f.name);
  for (const fs::path& p : stale) fs::remove(p, ec);
  fs::remove(staging, ec);  // empty now
}

/// Creates a fresh temporary file next to `target` exclusively ("x": fails if it exists).
std::FILE* CreateTemporary(const fs::path& target, fs::path* temp) {
  const fs::path dir = target.parent_path();
  for (int attempt = 0; attempt < kAttempts; ++attempt) {
    *temp = dir / ("." + target.filename().string() + ".tmp-" + RandomSuffix());
    std::FILE* f = std::fopen(temp->c_str(), "wbx");
    if (f != nullptr) return f;
    if (errno != EEXIST) {
      throw std::runtime_error(fmt::format("cannot write {}: cannot create {}: {}",
                                           target.string(), temp->string(),
                                           std::strerror(errno)));
    }
  }
  throw std::runtime_error(fmt::format("cannot write {}: cannot create a temporary file in {}",
                                       target.string(), dir.string()));
}

/// Plain file names only: not empty, no '/', no leading '.', no name twice.
void CheckNames(const std::vector<OutputFile>& files) {
  for (size_t k = 0; k < files.size(); ++k) {
    const OutputFile& f = files[k];
    if (f.name.empty() || f.name.find('/') != std::string::npos || f.name[0] == '.') {
      throw std::runtime_error(fmt::format("WriteOutputFiles: bad file name '{}'", f.name));
    }
    for (size_t i = 0; i < k; ++i) {
      if (files[i].name == f.name) throw std::runtime_error(fmt::format("output file '{}' given twice", f.name));
    }
  }
}

/// The absolute path of a single output file: a file name in an existing directory, not a
/// directory itself.
fs::path UsableFile(const fs::path& file) {
  if (file.empty()) throw std::runtime_error("an output file name is empty");
  const fs::path target = fs::absolute(file).lexically_normal();
  const std::string name = target.filename().string();
  if (name.empty() || name == "." || name == "..") {
    throw std::runtime_error(fmt::format("{} is not a file name", file.string()));
  }
  std::error_code ec;
  if (!fs::is_directory(target.parent_path(), ec)) {
    throw std::runtime_error(fmt::format("cannot write {}: directory {} does not exist", file.string(),
                                         target.parent_path().string()));
  }
  if (fs::is_directory(target, ec)) {
    throw std::runtime_error(fmt::format("cannot write {}: it is a directory", target.string()));
  }
  return target;
}

/// Writes `content` (as ValidUtf8) to a fresh temporary file next to `target`, registered
/// with `cleanup`; returns its path. No temporary file is left on failure.
fs::path StageFile(const fs::path& target, const std::string& content, internal::InterruptCleanup* cleanup) {
  fs::path temp;
  std::FILE* f = nullptr;
  {
    internal::ScopedSignalBlock atomic_for_the_handler;   // created and registered as one step
    f = CreateTemporary(target, &temp);
    cleanup->AddFile(temp);
  }
  const auto fail = [&](const std::string& what, int err) {
    std::error_code ec;
    fs::remove(temp, ec);
    throw std::runtime_error(fmt::format("{} {}: {}", what, temp.string(), std::strerror(err)));
  };
  const std::string valid = IsValidUtf8(content) ? std::string() : ValidUtf8(content);
  const std::string& text = valid.empty() ? content : valid;
  const bool written = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  const int write_errno = errno;
  const bool flushed = std::fflush(f) == 0;
  const int flush_errno = errno;
  const bool closed = std::fclose(f) == 0;
  const int close_errno = errno;
  if (!written) fail("cannot write", write_errno);
  if (!flushed) fail("cannot write", flush_errno);
  if (!closed) fail("cannot close", close_errno);
  return temp;
}

/// Renames the staged `temp` over `target`; removes `temp` if that fails.
void Commit(const fs::path& temp, const fs::path& target) {
  std::error_code ec;
  fs::rename(temp, target, ec);
  if (ec) {
    std::error_code ignore;
    fs::remove(temp, ignore);
    throw std::runtime_error(
        fmt::format("cannot rename {} to {}: {}", temp.string(), target.string(), ec.message()));
  }
}

}  // namespace

void WriteOutputFiles(const std::vector<OutputFile>& files, const std::filesystem::path& dir) {
  WriteOutputFiles(files, dir, {});
}

void WriteOutputFiles(const std::vector<OutputFile>& dir_files, const std::filesystem::path& dir,
                      const std::vector<StandaloneFile>& standalone) {
  const fs::path target = UsableTarget(dir);
  std::vector<OutputFile> files = dir_files;
  std::vector<std::pair<fs::path, const std::string*>> singles;   // outside `dir`
  for (const StandaloneFile& f : standalone) {
    if (f.path.empty()) throw std::runtime_error("an output file name is empty");
    const fs::path path = fs::absolute(f.path).lexically_normal();
    if (path == target || path == target / "") {
      throw std::runtime_error(fmt::format("cannot write {}: it is the output directory", f.path.string()));
    }
    if (path.parent_path() == target && !path.filename().empty()) {
      files.push_back({path.filename().string(), f.content});   // joins the directory (may not exist yet)
    } else {
      singles.emplace_back(UsableFile(f.path), &f.content);
    }
  }
  CheckNames(files);
  internal::InterruptCleanup cleanup;
  std::vector<fs::path> created_parents, temps;
  fs::path staging;
  try {
    CreateParents(target.parent_path(), &created_parents, &cleanup);
    {
      internal::ScopedSignalBlock atomic_for_the_handler;   // created and registered as one step
      staging = CreateStaging(target);
      cleanup.AddDirectory(staging);
    }
    for (const OutputFile& f : files) {
      cleanup.AddFile(staging / f.name);
      WriteFile(staging / f.name, f.content);
    }
    for (const auto& [path, content] : singles) temps.push_back(StageFile(path, *content, &cleanup));
    // Every output is staged: commit.
    MoveIntoPlace(files, staging, target);
    for (size_t k = 0; k < singles.size(); ++k) Commit(temps[k], singles[k].first);
  } catch (...) {
    std::error_code ec;
    for (const fs::path& t : temps) fs::remove(t, ec);
    CleanUp(staging, created_parents);
    cleanup.Clear();
    throw;
  }
  cleanup.Clear();
}

void WriteFileAtomically(const std::filesystem::path& file, const std::string& content) {
  const fs::path target = UsableFile(file);
  internal::InterruptCleanup cleanup;
  Commit(StageFile(target, content, &cleanup), target);
  cleanup.Clear();
}

}  // namespace railfreq::core
