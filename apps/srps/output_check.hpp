#pragma once

#include <filesystem>

namespace srps::app {

// Checked before a command does its work, so that a result is never computed only to be lost:
// `file` can be created or replaced (its folder exists, is a folder and may be written, and the
// file itself is not a folder). Throws std::runtime_error naming the file and the reason.
void checkOutputFile(const std::filesystem::path& file);

}  // namespace srps::app
