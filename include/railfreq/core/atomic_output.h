#pragma once
/// Atomic writing of program outputs: either every file is in place, or nothing changed.
///
/// WriteOutputFiles(files, dir), a set of files into one directory:
///  - the names are checked first (plain names: not empty, no '/', no leading '.');
///  - the files are written into a sibling staging directory ".<dir>.staging-<random>"
///    (same file system, so the moves are renames), creating missing parents of `dir`;
///  - if `dir` does not exist, the staging directory is renamed to `dir` in one step;
///    otherwise each file is renamed into `dir` after checking that no destination is a
///    directory: existing files of the same names are replaced, and when `dir` holds a
///    results.json (an earlier run's output directory) its *.json, *.csv, *.svg and *.html
///    files that this run does not write are removed (stale); any other file is the user's
///    and kept;
///  - on failure the staging directory and the parent directories this call created are
///    removed, and `dir` is left untouched (except if a rename of the final per-file step
///    fails: the files moved before it stay replaced).
///
///  - with `standalone` files (e.g. an HTML report given by path): each is checked (a file
///    name, not a directory, in an existing directory; one directly in `dir` joins the
///    directory's files) and staged as ".<name>.tmp-<random>" next to it, and only when
///    every output of the run is staged are they committed (the directory, then the renames);
///    a failure before that leaves every destination untouched.
///  - SIGINT / SIGTERM while staging: the staging files and directories are removed before
///    the process ends by the signal (core/internal/interrupt_cleanup.h).
///  - Text is written by the one encoding rule of every writer: invalid UTF-8 bytes become
///    U+FFFD (core::ValidUtf8), never an exception.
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

/// A file written by path, outside the output directory (or directly in it).
struct StandaloneFile {
  std::filesystem::path path;
  std::string content;
};

/// All or nothing for every output of a run: `files` into `dir` and each standalone file.
/// @throws std::runtime_error as WriteOutputFiles, or if a standalone path is empty, is not a
///         file name, is a directory (or `dir` itself) or its directory does not exist.
void WriteOutputFiles(const std::vector<OutputFile>& files, const std::filesystem::path& dir,
                      const std::vector<StandaloneFile>& standalone);

/// @throws std::runtime_error if the directory does not exist, `file` names a directory, or
///         on I/O failure; no partial or temporary file is left.
void WriteFileAtomically(const std::filesystem::path& file, const std::string& content);

}  // namespace railfreq::core
