// Load times of the mesh readers on real files. Run from the repository root (the default CGAL
// folder is relative to it) or set SRPS_CGAL_MESHES and SRPS_DATA; see docs/benchmarks.md.

#include "modeling/geometry/mesh_io.hpp"

#include "tests/support/test_data.hpp"

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <system_error>

namespace {

namespace fs = std::filesystem;

fs::path cgalFolder() {
  const char* value = std::getenv("SRPS_CGAL_MESHES");
  return value != nullptr && *value != '\0' ? fs::path(value)
                                            : fs::path("build/test-data/cgal/data/meshes");
}

std::optional<fs::path> sharedFile(const fs::path& relative) {
  const auto folder = srps::test::sharedDataDir();
  if (!folder) return std::nullopt;
  return *folder / relative;
}

void loadRepeatedly(benchmark::State& state, const std::optional<fs::path>& file) {
  std::error_code ec;
  if (!file || !fs::is_regular_file(*file, ec)) {
    const std::string why = (file ? file->string() : std::string("$SRPS_DATA")) +
                            " not found (set SRPS_CGAL_MESHES / SRPS_DATA)";
    state.SkipWithError(why.c_str());
    return;
  }
  const auto bytes = static_cast<std::int64_t>(fs::file_size(*file));
  std::size_t vertices = 0;
  std::size_t triangles = 0;
  for (auto _ : state) {
    const srps::modeling::Mesh mesh = srps::modeling::loadMesh(*file);
    benchmark::DoNotOptimize(mesh.triangles.data());
    vertices = mesh.vertexCount();
    triangles = mesh.triangleCount();
  }
  state.SetBytesProcessed(state.iterations() * bytes);
  state.SetLabel(file->filename().string() + ": " + std::to_string(vertices) + " vertices, " +
                 std::to_string(triangles) + " triangles");
}

void BM_LoadBunnyOff(benchmark::State& state) {
  loadRepeatedly(state, cgalFolder() / "bunny00.off");
}
void BM_LoadPigBinaryStl(benchmark::State& state) {
  loadRepeatedly(state, cgalFolder() / "pig.stl");
}
void BM_LoadStanfordBunnyAsciiPly(benchmark::State& state) {
  loadRepeatedly(state, sharedFile("stanford_bunny/bun_zipper.ply"));
}
void BM_LoadYcbPowerDrillObj(benchmark::State& state) {
  loadRepeatedly(state, sharedFile("ycb_meshes/YcbPowerDrill.obj"));
}

}  // namespace

BENCHMARK(BM_LoadBunnyOff)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LoadPigBinaryStl)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LoadStanfordBunnyAsciiPly)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LoadYcbPowerDrillObj)->Unit(benchmark::kMillisecond);
