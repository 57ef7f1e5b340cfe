// The per-plan analysis of an object's mesh that `srps plan` does before any grasp (its share of
// the time to ten grasps on bunny00 is about two thirds), on the 75k-triangle bunny00 of
// libcgal-demo. Run by hand:
//   <build>/bin/modeling_bench --benchmark_filter='Topology|ConcaveCorners'
#include "modeling/geometry/concave_corners.hpp"
#include "modeling/geometry/mesh_io.hpp"
#include "modeling/geometry/mesh_topology.hpp"
#include "modeling/geometry/vertex_normals.hpp"
#include "tests/support/test_data.hpp"

#include <benchmark/benchmark.h>

namespace srps::modeling {
namespace {

const Mesh* bunny() {
  static const std::optional<Mesh> mesh = []() -> std::optional<Mesh> {
    const auto dir = srps::test::cgalMeshDir();
    if (!dir || !std::filesystem::exists(*dir / "bunny00.off")) return std::nullopt;
    return loadMesh(*dir / "bunny00.off");
  }();
  return mesh ? &*mesh : nullptr;
}

void BM_AnalyzeTopology(benchmark::State& state) {
  const Mesh* mesh = bunny();
  if (!mesh) return state.SkipWithError("libcgal-demo's bunny00.off not found");
  for (auto _ : state) benchmark::DoNotOptimize(analyzeTopology(*mesh));
}
BENCHMARK(BM_AnalyzeTopology)->Unit(benchmark::kMillisecond);

void BM_FindConcaveCorners(benchmark::State& state) {
  const Mesh* mesh = bunny();
  if (!mesh) return state.SkipWithError("libcgal-demo's bunny00.off not found");
  const MeshTopology topology = analyzeTopology(*mesh);
  const std::vector<Eigen::Vector3d> normals = areaWeightedVertexNormals(*mesh);
  for (auto _ : state) benchmark::DoNotOptimize(findConcaveCorners(*mesh, topology, normals));
}
BENCHMARK(BM_FindConcaveCorners)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace srps::modeling
