#pragma once

#include <filesystem>
#include <functional>
#include <ostream>
#include <stdexcept>
#include <string_view>

namespace srps::modeling {

class FileWriteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Writes a file so that readers see either the old content or the complete new one, never a
// part: `write` fills a temporary file beside `path`, which is flushed and renamed over it.
// On any failure the temporary file is removed and FileWriteError names `path`.
void writeFileAtomically(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write);
void writeFileAtomically(const std::filesystem::path& path, std::string_view content);

}  // namespace srps::modeling
