#include "apps/srps/output_check.hpp"

#include <unistd.h>

#include <stdexcept>
#include <string>

namespace srps::app {

void checkOutputFile(const std::filesystem::path& file) {
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::path folder = file.parent_path().empty() ? fs::path(".") : file.parent_path();
  if (!fs::exists(folder, error))
    throw std::runtime_error(file.string() + ": cannot write it: the folder " + folder.string() + " does not exist");
  if (!fs::is_directory(folder, error))
    throw std::runtime_error(file.string() + ": cannot write it: " + folder.string() + " is not a folder");
  if (::access(folder.c_str(), W_OK) != 0)
    throw std::runtime_error(file.string() + ": cannot write it: the folder " + folder.string() + " is not writable");
  if (fs::is_directory(file, error)) throw std::runtime_error(file.string() + ": cannot write it: it is a folder");
}

}  // namespace srps::app
