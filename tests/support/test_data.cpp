#include "tests/support/test_data.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <system_error>

#include <unistd.h>

namespace srps::test {
namespace fs = std::filesystem;

namespace {
std::optional<fs::path> existingDir(const char* env_name, const fs::path& fallback) {
  const char* value = std::getenv(env_name);
  fs::path dir = value && *value ? fs::path(value) : fallback;
  std::error_code ec;
  if (!dir.empty() && fs::is_directory(dir, ec)) return dir;
  return std::nullopt;
}
}  // namespace

std::optional<fs::path> cgalMeshDir() {
  return existingDir("SRPS_CGAL_MESHES", SRPS_DEFAULT_CGAL_MESHES);
}

std::optional<fs::path> cgalMesh(const std::string& name) {
  auto dir = cgalMeshDir();
  if (!dir) return std::nullopt;
  fs::path file = *dir / name;
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) return std::nullopt;
  return file;
}

std::optional<fs::path> sharedDataDir() {
  return existingDir("SRPS_DATA", SRPS_DEFAULT_SHARED_DATA);
}

fs::path scratchDir(const std::string& name) {
  fs::path dir =
      fs::temp_directory_path() / ("srps-test-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string slurp(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace srps::test
