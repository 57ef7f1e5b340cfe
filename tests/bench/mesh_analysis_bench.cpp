// The per-plan analysis of an object's mesh that `srps plan` does before any grasp (its share of
// the time to ten grasps on bunny00 is about two thirds), on the 75k-triangle bunny00 of
// libcgal-demo; and the self-intersection check that srps mesh-info and every carve run, on the
// bunny and on a carved-like mesh of the demo's size. Run by hand:
//   <build>/bin/modeling_bench --benchmark_filter='Topology|ConcaveCorners|SelfIntersections'
#include "modeling/geometry/concave_corners.hpp"
#include "modeling/geometry/detail/mesh_self_intersection.hpp"
#include "modeling/geometry/mesh_from_occupancy.hpp"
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

// A ball of radius 20 voxels through meshFromOccupancy with the carve's smoothing, decimated to
// the 4,000 triangles of `srps demo`'s carved block.
const Mesh* carvedBall() {
  static const Mesh mesh = [] {
    VoxelGrid grid(44, 44, 44, 0.001, Eigen::Vector3d::Zero());
    for (int k = 0; k < 44; ++k)
      for (int j = 0; j < 44; ++j)
        for (int i = 0; i < 44; ++i)
          grid.set(i, j, k, Eigen::Vector3d(i - 21.5, j - 21.5, k - 21.5).norm() < 20.0);
    OccupancyMeshOptions options;
    options.target_triangles = 4000;
    return meshFromOccupancy(grid, options);
  }();
  return &mesh;
}

void BM_FindSelfIntersections(benchmark::State& state, const Mesh* (*source)()) {
  const Mesh* mesh = source();
  if (!mesh) return state.SkipWithError("libcgal-demo's bunny00.off not found");
  state.counters["triangles"] = static_cast<double>(mesh->triangleCount());
  for (auto _ : state) benchmark::DoNotOptimize(findSelfIntersections(*mesh));
}
BENCHMARK_CAPTURE(BM_FindSelfIntersections, bunny, bunny)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FindSelfIntersections, carved, carvedBall)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace srps::modeling
