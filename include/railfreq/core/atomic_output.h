#pragma once
/// Atomic writing of program outputs: either every file is in place, or nothing changed.
///
/// WriteOutputFiles(files, dir), a set of files into one directory:
///  - the names are checked first (plain names: not empty, no '/', no leading '.');
///  - the files are written into a sibling staging directory ".<dir>.staging-<random>"
///    (same file system, so the moves are renames), creating missing parents of `dir`;
///  - if `dir` does not exist, the staging directory is renamed to `dir` in one step;
///    otherwise each file is renamed into `dir` after checking that no destination is a
///    directory (existing files of the same names are replaced, others kept);
///  - on failure the staging directory and the parent directories this call created are
///    removed, and `dir` is left untouched (except if a rename of the final per-file step
///    fails: the files moved before it stay replaced).
///
/// WriteFileAtomically(file, content), one file: written to ".<name>.tmp-<random>" in the
/// same directory (created exclusively), then renamed over `file`; the directory must exist.
#include <filesystem>
#include <string>
#include <vector>

namespace railfreq::core {

struct OutputFile {
  std::string name;      ///< plain file name (no directory part)
  std::string content;
};

/// @throws std::runtime_error (std::filesystem::filesystem_error is one) on I/O failure,
///         an unusable directory or a bad file name.
void WriteOutputFiles(const std::vector<OutputFile>& files, const std::filesystem::path& dir);

/// @throws std::runtime_error if the directory does not exist, `file` names a directory, or
///         on I/O failure; no partial or temporary file is left.
void WriteFileAtomically(const std::filesystem::path& file, const std::string& content);

}  // namespace railfreq::core
