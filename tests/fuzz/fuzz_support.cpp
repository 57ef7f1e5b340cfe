#include "tests/fuzz/fuzz_support.hpp"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <system_error>

#include <unistd.h>

namespace srps::fuzz {

namespace fs = std::filesystem;

namespace {

void removeScratchFolder() {
  std::error_code ignored;
  fs::remove_all(scratchFolder(), ignored);
}

}  // namespace

const fs::path& scratchFolder() {
  static const fs::path folder = [] {
    std::string pattern = (fs::temp_directory_path() / "srps-fuzz-XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) {
      std::perror("srps fuzz: cannot make a scratch folder");
      std::abort();
    }
    std::atexit(removeScratchFolder);
    return fs::path(pattern);
  }();
  return folder;
}

fs::path writeScratchFile(const fs::path& relative, std::string_view bytes) {
  const fs::path path = scratchFolder() / relative;
  fs::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) {
    std::fprintf(stderr, "srps fuzz: cannot write %s\n", path.c_str());
    std::abort();
  }
  return path;
}

std::vector<std::string_view> splitParts(std::string_view input, std::size_t count) {
  std::vector<std::string_view> parts;
  constexpr std::string_view separator = "\n%%\n";
  while (parts.size() + 1 < count) {
    const std::size_t at = input.find(separator);
    if (at == std::string_view::npos) break;
    parts.push_back(input.substr(0, at));
    input.remove_prefix(at + separator.size());
  }
  parts.push_back(input);
  parts.resize(count);
  return parts;
}

}  // namespace srps::fuzz
