#include "apps/srps/output_check.hpp"

#include <stdlib.h>
#include <unistd.h>

#include <cerrno>
#include <stdexcept>
#include <string>
#include <system_error>

namespace srps::app {

void checkOutputFile(const std::filesystem::path& file) {
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::path folder = file.parent_path().empty() ? fs::path(".") : file.parent_path();
  if (!fs::exists(folder, error))
    throw std::runtime_error(file.string() + ": cannot write it: the folder " + folder.string() +
                             " does not exist");
  if (!fs::is_directory(folder, error))
    throw std::runtime_error(file.string() + ": cannot write it: " + folder.string() +
                             " is not a folder");
  if (::access(folder.c_str(), W_OK) != 0)
    throw std::runtime_error(file.string() + ": cannot write it: the folder " + folder.string() +
                             " is not writable");
  if (fs::is_directory(file, error))
    throw std::runtime_error(file.string() + ": cannot write it: it is a folder");
}

StagedOutputFolder::StagedOutputFolder(std::filesystem::path target) : target_(std::move(target)) {
  namespace fs = std::filesystem;
  std::error_code error;
  if (fs::exists(target_, error) && !fs::is_directory(target_, error))
    throw std::runtime_error(target_.string() +
                             ": cannot write the outputs there: it is a file, not a folder");
  fs::path existing = fs::absolute(target_, error).parent_path();
  while (!existing.empty() && !fs::exists(existing, error) && existing != existing.parent_path())
    existing = existing.parent_path();
  if (!fs::is_directory(existing, error))
    throw std::runtime_error(target_.string() + ": cannot write the outputs there: " +
                             existing.string() + " is not a folder");
  if (::access(existing.c_str(), W_OK) != 0)
    throw std::runtime_error(target_.string() + ": cannot write the outputs there: the folder " +
                             existing.string() + " is not writable");
  std::string pattern =
      (existing / ("." + target_.filename().string() + ".partial-XXXXXX")).string();
  if (::mkdtemp(pattern.data()) == nullptr)
    throw std::runtime_error(target_.string() + ": cannot make a staging folder in " +
                             existing.string() + ": " + std::generic_category().message(errno));
  staging_ = pattern;
}

StagedOutputFolder::~StagedOutputFolder() {
  if (committed_) return;
  std::error_code ignored;
  std::filesystem::remove_all(staging_, ignored);
}

void StagedOutputFolder::commit() {
  namespace fs = std::filesystem;
  std::error_code error;
  if (!fs::exists(target_, error)) {
    fs::create_directories(fs::absolute(target_).parent_path());
    fs::rename(staging_, target_);
  } else {
    for (const fs::directory_entry& entry : fs::directory_iterator(staging_)) {
      const fs::path destination = target_ / entry.path().filename();
      if (fs::exists(destination, error)) fs::remove_all(destination);
      fs::rename(entry.path(), destination);
    }
    fs::remove(staging_);
  }
  committed_ = true;
}

}  // namespace srps::app
