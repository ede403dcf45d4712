#pragma once
// Helpers shared by the libFuzzer targets of fuzz/ (README "Fuzzing and sanitizers").
//
// Multi-file inputs: a buffer is one main text followed by any number of extra files, each
// introduced by a line "$$FILE name" (a comment for the deck reader, so a seed is a valid
// deck as it stands). SplitFiles() writes the extra files into the process's own temporary
// directory, where INCLUDE, WPROF=, TABLE: etc. of the main text find them.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "railfreq/deck/deck_error.h"

namespace railfreq::fuzz {

/// The per-process scratch directory (created on first use, removed at exit).
const std::filesystem::path& ScratchDir();

/// Removes the previous input's files from ScratchDir(), writes the "$$FILE name" parts of
/// `buffer` there (names reduced to [A-Za-z0-9._-], at most 16 files) and returns the main
/// text (everything before the first "$$FILE" line).
std::string SplitFiles(std::string_view buffer);

/// Writes `text` to ScratchDir()/name and returns the path.
std::filesystem::path WriteScratchFile(const std::string& name, std::string_view text);

/// True if the text names a device or kernel file ("dev/", "proc/", "sys/"): the target
/// skips such inputs, since /dev/stdin as an INCLUDE or a profile path waits for input and
/// /dev/zero costs a 16 MiB read before the deck limit refuses it (robustness case 14).
bool NamesSpecialFile(std::string_view text);

inline std::string_view AsText(const uint8_t* data, size_t size) {
  return std::string_view(reinterpret_cast<const char*>(data), size);
}

/// The whole body of a deck target: skips device names, writes the "$$FILE" parts, calls
/// parse(text, "fuzz.deck", ScratchDir()) and accepts deck::DeckError, the readers' one
/// documented error; anything else escapes to libFuzzer as a finding.
template <typename Parse>
int FuzzDeckReader(const uint8_t* data, size_t size, Parse&& parse) {
  const std::string_view buffer = AsText(data, size);
  if (NamesSpecialFile(buffer)) return -1;
  const std::string text = SplitFiles(buffer);
  try {
    parse(text, "fuzz.deck", ScratchDir());
  } catch (const deck::DeckError&) {
  }
  return 0;
}

}  // namespace railfreq::fuzz
