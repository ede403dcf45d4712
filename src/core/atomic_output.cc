#include "railfreq/core/atomic_output.h"

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>
#include <stdexcept>
#include <system_error>

#include <fmt/format.h>

namespace railfreq::core {
namespace {

namespace fs = std::filesystem;

constexpr int kAttempts = 100;  // fresh names tried for a staging directory or temporary file

std::string RandomSuffix() {
  static std::atomic<unsigned> counter{0};
  std::random_device device;
  return fmt::format("{:08x}{:04x}", device(), counter.fetch_add(1) & 0xFFFFu);
}

void WriteFile(const fs::path& path, const std::string& content) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) {
    throw std::runtime_error(
        fmt::format("cannot create {}: {}", path.string(), std::strerror(errno)));
  }
  out.write(content.data(), static_cast<std::streamsize>(content.size()));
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
void CreateParents(const fs::path& dir, std::vector<fs::path>* created) {
  std::vector<fs::path> missing;
  for (fs::path p = dir; !p.empty() && !fs::exists(p); p = p.parent_path()) {
    missing.push_back(p);
    if (p == p.parent_path()) break;
  }
  for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
    std::error_code ec;
    if (fs::create_directory(*it, ec)) {
      created->push_back(*it);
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
  for (const OutputFile& f : files) fs::rename(staging / f.name, target / f.name);
  std::error_code ec;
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
      throw std::runtime_error(
          fmt::format("cannot create {}: {}", temp->string(), std::strerror(errno)));
    }
  }
  throw std::runtime_error(fmt::format("cannot create a temporary file in {}", dir.string()));
}

}  // namespace

void WriteOutputFiles(const std::vector<OutputFile>& files, const std::filesystem::path& dir) {
  for (const OutputFile& f : files) {
    if (f.name.empty() || f.name.find('/') != std::string::npos || f.name[0] == '.') {
      throw std::runtime_error(fmt::format("WriteOutputFiles: bad file name '{}'", f.name));
    }
  }
  const fs::path target = UsableTarget(dir);
  std::vector<fs::path> created_parents;
  fs::path staging;
  try {
    CreateParents(target.parent_path(), &created_parents);
    staging = CreateStaging(target);
    for (const OutputFile& f : files) WriteFile(staging / f.name, f.content);
    MoveIntoPlace(files, staging, target);
  } catch (...) {
    CleanUp(staging, created_parents);
    throw;
  }
}

void WriteFileAtomically(const std::filesystem::path& file, const std::string& content) {
  const fs::path target = fs::absolute(file).lexically_normal();
  if (target.filename().empty()) {
    throw std::runtime_error(fmt::format("{} is not a file name", file.string()));
  }
  const fs::path dir = target.parent_path();
  {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) {
      throw std::runtime_error(fmt::format("directory {} does not exist", dir.string()));
    }
    if (fs::is_directory(target, ec)) {
      throw std::runtime_error(fmt::format("{} is a directory", target.string()));
    }
  }
  fs::path temp;
  std::FILE* f = CreateTemporary(target, &temp);
  const auto fail = [&](const std::string& what, int err) {
    std::error_code ec;
    fs::remove(temp, ec);
    throw std::runtime_error(fmt::format("{} {}: {}", what, temp.string(), std::strerror(err)));
  };
  const bool written = std::fwrite(content.data(), 1, content.size(), f) == content.size();
  const int write_errno = errno;
  const bool flushed = std::fflush(f) == 0;
  const int flush_errno = errno;
  const bool closed = std::fclose(f) == 0;
  const int close_errno = errno;
  if (!written) fail("cannot write", write_errno);
  if (!flushed) fail("cannot write", flush_errno);
  if (!closed) fail("cannot close", close_errno);

  std::error_code ec;
  fs::rename(temp, target, ec);
  if (ec) {
    std::error_code ignore;
    fs::remove(temp, ignore);
    throw std::runtime_error(
        fmt::format("cannot rename {} to {}: {}", temp.string(), target.string(), ec.message()));
  }
}

}  // namespace railfreq::core
