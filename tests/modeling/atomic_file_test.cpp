#include "modeling/atomic_file.hpp"

#include "tests/support/test_data.hpp"
#include "tests/support/thrown_message.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace srps::modeling {
namespace {

namespace fs = std::filesystem;

using srps::test::slurp;

TEST(AtomicFile, WritesAndReplacesLeavingNoTemporaryFile) {
  const fs::path dir = test::scratchDir("atomic");
  const fs::path file = dir / "result.json";
  writeFileAtomically(file, "first");
  EXPECT_EQ(slurp(file), "first");
  writeFileAtomically(file, std::string(100000, 'x'));
  EXPECT_EQ(slurp(file), std::string(100000, 'x'));
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 1u);
  fs::remove_all(dir);
}

TEST(AtomicFile, AMissingFolderIsNamedAndTheOldFileSurvives) {
  const fs::path dir = test::scratchDir("atomic-missing");
  const fs::path nowhere = dir / "no" / "such" / "out.json";
  EXPECT_THAT(
      srps::test::thrownMessage<FileWriteError>([&] { writeFileAtomically(nowhere, "data"); }),
      ::testing::HasSubstr(nowhere.string() + ": cannot write:"));
  // A folder in the way of the target: the rename fails, the temporary file is cleaned up.
  fs::create_directories(dir / "taken" / "inner");
  EXPECT_THROW(writeFileAtomically(dir / "taken", "data"), FileWriteError);
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 1u);
  fs::remove_all(dir);
}

TEST(AtomicFile, ASetOfFilesAppearsWholeOrNotAtAll) {
  const fs::path dir = test::scratchDir("atomic-set");
  writeFilesAtomically({{dir / "grasps.json", "{}"}, {dir / "grasps.png", "png"}});
  EXPECT_EQ(slurp(dir / "grasps.json"), "{}");
  EXPECT_EQ(slurp(dir / "grasps.png"), "png");
  // The second cannot be written: the first keeps its old content, and nothing is left behind.
  EXPECT_THAT(srps::test::thrownMessage<FileWriteError>([&] {
                writeFilesAtomically(
                    {{dir / "grasps.json", "new"}, {dir / "missing" / "grasps.png", "png"}});
              }),
              ::testing::HasSubstr((dir / "missing" / "grasps.png").string() + ": cannot write:"));
  EXPECT_EQ(slurp(dir / "grasps.json"), "{}");
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 2u);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace srps::modeling
