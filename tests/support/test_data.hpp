#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace srps::test {

// Folder of libcgal-demo's real meshes unpacked by the build, or nullopt when the package is
// absent (tests then GTEST_SKIP with the reason).
std::optional<std::filesystem::path> cgalMeshDir();

// A file under the CGAL mesh folder; skips the calling test when it is missing.
std::optional<std::filesystem::path> cgalMesh(const std::string& name);

// $SRPS_DATA (default ../shared/data beside the repository root), or nullopt when absent.
std::optional<std::filesystem::path> sharedDataDir();

// A fresh empty temporary folder for one test.
std::filesystem::path scratchDir(const std::string& name);

// The whole content of `file`, byte for byte; empty when it cannot be read.
std::string slurp(const std::filesystem::path& file);

}  // namespace srps::test

// Skip the current test with a clear message when an optional data folder is missing.
#define SRPS_REQUIRE_DATA(opt, what)                                                           \
  do {                                                                                         \
    if (!(opt)) GTEST_SKIP() << what << " not found; install it with scripts/install-deps.sh"; \
  } while (0)
