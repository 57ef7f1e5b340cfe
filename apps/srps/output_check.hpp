#pragma once

#include <filesystem>

namespace srps::app {

// Checked before a command does its work, so that a result is never computed only to be lost:
// `file` can be created or replaced (its folder exists, is a folder and may be written, and the
// file itself is not a folder). Throws std::runtime_error naming the file and the reason.
void checkOutputFile(const std::filesystem::path& file);

// An output folder written all at once, so that a command that fails leaves none of its files:
// they go into a hidden staging folder (beside the target, or beside its nearest existing
// ancestor when the target's folders do not exist yet), and commit() moves them into the target,
// made when missing, replacing files of the same name. Without commit() the destructor removes
// the staging folder. Checked on construction, before any work: the target is a folder or does
// not exist yet, and where it would go can be written; throws std::runtime_error naming it.
class StagedOutputFolder {
 public:
  explicit StagedOutputFolder(std::filesystem::path target);
  ~StagedOutputFolder();
  StagedOutputFolder(const StagedOutputFolder&) = delete;
  StagedOutputFolder& operator=(const StagedOutputFolder&) = delete;

  // Where the command writes its files until commit().
  const std::filesystem::path& path() const { return staging_; }
  void commit();

 private:
  std::filesystem::path target_, staging_;
  bool committed_ = false;
};

}  // namespace srps::app
