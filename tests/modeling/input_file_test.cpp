#include "modeling/input_file.hpp"

#include "tests/support/test_data.hpp"

#include <gtest/gtest.h>

#include <fstream>

namespace srps::modeling {
namespace {

TEST(InputFile, FoldersDevicesAndOversizedFilesAreRefusedBeforeReading) {
  const auto dir = test::scratchDir("input-file");
  std::ofstream(dir / "small.txt") << std::string(3 << 20, 'x');  // 3 MiB
  EXPECT_FALSE(inputFileProblem(dir / "small.txt", "program file", 4u << 20));
  EXPECT_EQ(
      inputFileProblem(dir / "small.txt", "program file", 2u << 20).value_or(""),
      (dir / "small.txt").string() + ": 3145728 bytes; a program file may have at most 2 MiB");
  EXPECT_EQ(inputFileProblem(dir, "grasp file", 1u << 20).value_or(""),
            dir.string() + ": not a grasp file (a folder or a device)");
  EXPECT_EQ(inputFileProblem("/dev/zero", "grasp file", 1u << 20).value_or(""),
            "/dev/zero: not a grasp file (a folder or a device)");
  EXPECT_FALSE(inputFileProblem(dir / "absent.txt", "program file",
                                1u << 20));  // the reader says "cannot open"
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace srps::modeling
