#include "fuzz_support.h"

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <system_error>
#include <vector>

namespace railfreq::fuzz {
namespace {

constexpr int kMaxFiles = 16;
constexpr std::string_view kFileMarker = "$$FILE ";

std::filesystem::path* g_dir = nullptr;

void RemoveScratchDir() {
  if (g_dir == nullptr) return;
  std::error_code ignored;
  std::filesystem::remove_all(*g_dir, ignored);
}

std::string SafeName(std::string_view raw) {
  std::string name;
  for (char c : raw) {
    const bool ok = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
                    c == '.' || c == '_' || c == '-';
    if (ok) name += c;
    if (name.size() >= 64) break;
  }
  if (name.empty() || name == "." || name == "..") name = "file";
  return name;
}

}  // namespace

const std::filesystem::path& ScratchDir() {
  if (g_dir == nullptr) {
    std::string templ = (std::filesystem::temp_directory_path() / "railfreq-fuzz-XXXXXX").string();
    std::vector<char> buf(templ.begin(), templ.end());
    buf.push_back('\0');
    if (mkdtemp(buf.data()) == nullptr) std::abort();
    g_dir = new std::filesystem::path(buf.data());
    std::atexit(RemoveScratchDir);
  }
  return *g_dir;
}

std::filesystem::path WriteScratchFile(const std::string& name, std::string_view text) {
  const std::filesystem::path path = ScratchDir() / SafeName(name);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  return path;
}

std::string SplitFiles(std::string_view buffer) {
  const std::filesystem::path& dir = ScratchDir();
  std::error_code ignored;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ignored)) {
    std::filesystem::remove_all(entry.path(), ignored);
  }
  // Positions of the marker lines.
  std::vector<size_t> starts;
  for (size_t pos = 0; pos < buffer.size();) {
    if (buffer.compare(pos, kFileMarker.size(), kFileMarker) == 0) starts.push_back(pos);
    const size_t nl = buffer.find('\n', pos);
    if (nl == std::string_view::npos) break;
    pos = nl + 1;
  }
  if (starts.empty()) return std::string(buffer);
  for (size_t k = 0; k < starts.size() && static_cast<int>(k) < kMaxFiles; ++k) {
    const size_t begin = starts[k] + kFileMarker.size();
    const size_t end = k + 1 < starts.size() ? starts[k + 1] : buffer.size();
    const size_t nl = buffer.find('\n', begin);
    const size_t name_end = std::min(nl == std::string_view::npos ? end : nl, end);
    const size_t body = std::min(name_end + 1, end);
    WriteScratchFile(std::string(buffer.substr(begin, name_end - begin)),
                     buffer.substr(body, end - body));
  }
  return std::string(buffer.substr(0, starts.front()));
}

bool NamesSpecialFile(std::string_view text) {
  for (std::string_view bad : {"dev/", "proc/", "sys/"}) {
    if (text.find(bad) != std::string_view::npos) return true;
  }
  return false;
}

}  // namespace railfreq::fuzz
