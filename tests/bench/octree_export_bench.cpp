// model.bt of the dino's visual hull (all 16 dinoSparseRing views, the README's tight box): the
// export, which grows the pruned tree top-down from block states, against OctoMap's own way, one
// updateNode per lattice leaf (occupied or free) and prune(), in the same run. The trees are
// compared once, outside the timing (same leaf count, same bytes); a mismatch fails the benchmark.
// Run by hand:  build/bin/carving_bench --benchmark_filter=Octree
#include "carving/carving_input.hpp"
#include "carving/detail/octree_export.hpp"
#include "carving/visual_hull.hpp"
#include "perception/multiview_dataset.hpp"
#include "tests/support/test_data.hpp"

#include <benchmark/benchmark.h>
#include <octomap/OcTree.h>

#include <map>
#include <memory>
#include <sstream>

namespace srps::carving {
namespace {

struct DinoHull {
  LeafLattice lattice;
  modeling::VoxelGrid occupancy{1, 1, 1, 1.0, Eigen::Vector3d::Zero()};
  LeafStates states;  // every leaf decided by the hull: occupied or free
};

const DinoHull* dinoHull(int resolution) {
  static std::map<int, std::unique_ptr<DinoHull>> hulls;
  if (const auto it = hulls.find(resolution); it != hulls.end()) return it->second.get();
  const auto data = srps::test::sharedDataDir();
  if (!data) return nullptr;
  CarvingInputOptions options;
  options.good_views_only = false;
  const CarvingInput input =
      prepareCarvingInput(perception::loadDataset(*data / "middlebury_dinoSparseRing"), options);
  auto hull = std::make_unique<DinoHull>();
  hull->lattice =
      makeLattice({{-0.061897, -0.018874, -0.057845}, {0.010897, 0.068227, 0.015495}}, resolution);
  hull->occupancy =
      carveVisualHull(input.views, hull->lattice, {.threads = 2, .progress = {}}).occupancy;
  hull->states = statesOfOccupancy(hull->occupancy);
  return (hulls[resolution] = std::move(hull)).get();
}

// OctoMap's insertion of every lattice leaf, then prune(): the baseline.
std::string insertAndPrune(const DinoHull& hull) {
  octomap::OcTree tree(hull.lattice.leaf_size);
  const modeling::VoxelGrid& g = hull.occupancy;
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        const Eigen::Vector3d c = hull.lattice.leafCentre(i, j, k);
        tree.updateNode(c.x(), c.y(), c.z(), g.at(i, j, k), true);
      }
  tree.updateInnerOccupancy();
  tree.prune();
  std::ostringstream out(std::ios::binary);
  out.precision(17);
  tree.writeBinary(out);
  return out.str();
}

bool sameTrees(int resolution) {
  static std::map<int, bool> checked;
  if (const auto it = checked.find(resolution); it != checked.end()) return it->second;
  const DinoHull& hull = *dinoHull(resolution);
  return checked[resolution] = octreeBinary(hull.states, hull.lattice) == insertAndPrune(hull);
}

void BM_OctreeGrownFromBlocks(benchmark::State& state) {
  const int resolution = static_cast<int>(state.range(0));
  if (!dinoHull(resolution)) return state.SkipWithError("shared data absent");
  if (!sameTrees(resolution)) return state.SkipWithError("the two trees differ");
  const DinoHull& hull = *dinoHull(resolution);
  for (auto _ : state) {
    std::string bytes = octreeBinary(hull.states, hull.lattice);
    benchmark::DoNotOptimize(bytes);
    state.counters["bytes"] = static_cast<double>(bytes.size());
  }
}

void BM_OctreeInsertedAndPruned(benchmark::State& state) {
  const int resolution = static_cast<int>(state.range(0));
  if (!dinoHull(resolution)) return state.SkipWithError("shared data absent");
  if (!sameTrees(resolution)) return state.SkipWithError("the two trees differ");
  for (auto _ : state) {
    std::string bytes = insertAndPrune(*dinoHull(resolution));
    benchmark::DoNotOptimize(bytes);
  }
}

BENCHMARK(BM_OctreeGrownFromBlocks)
    ->Arg(128)
    ->Arg(256)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_OctreeInsertedAndPruned)
    ->Arg(128)
    ->Arg(256)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);

}  // namespace
}  // namespace srps::carving
