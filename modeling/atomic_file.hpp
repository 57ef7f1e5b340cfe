#pragma once

#include "modeling/error.hpp"

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace srps::modeling {

class FileWriteError : public Error {
 public:
  using Error::Error;
};

// Writes a file so that readers see either the old content or the complete new one, never a
// part: the bytes go to a fresh file beside `path` (same file system, so the rename is atomic),
// which is synced to disk and renamed over `path`. On failure the temporary file is removed and
// FileWriteError says "<path>: cannot write: <reason>".
void writeFileAtomically(const std::filesystem::path& path, std::string_view content);

// Files that appear together or not at all (a command's outputs): each is staged beside its path
// as above, and only when every one is on disk are they renamed into place (renames need no
// space). A failure to stage removes every staged file and throws for the file that failed.
void writeFilesAtomically(const std::vector<std::pair<std::filesystem::path, std::string>>& files);

}  // namespace srps::modeling
