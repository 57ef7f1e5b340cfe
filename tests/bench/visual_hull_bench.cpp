// The hierarchical visual hull against the naive dense loop (every leaf centre projected into the
// views, stopping at the first that rejects it), on the same leaves: all 16 views of
// dinoSparseRing, the README's tight box, 128³, 256³ and 512³ leaf-equivalent resolutions.
// Occupancy is compared once, outside the timing; a mismatch fails the benchmark. Also the photo
// hull and stereo's depth maps with their fusion. Run by hand:
//   build/bin/carving_bench --benchmark_filter=Hull
//   build/bin/carving_bench --benchmark_filter=Stereo
#include "carving/carving_input.hpp"
#include "carving/depth_fusion.hpp"
#include "carving/depth_maps.hpp"
#include "carving/photo_hull.hpp"
#include "carving/visual_hull.hpp"
#include "perception/multiview_dataset.hpp"
#include "tests/support/test_data.hpp"

#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <optional>

namespace srps::carving {
namespace {

struct Dino {
  CarvingInput input;
  modeling::AlignedBox box{{-0.061897, -0.018874, -0.057845}, {0.010897, 0.068227, 0.015495}};
};

const Dino* dino() {
  static const std::unique_ptr<Dino> loaded = []() -> std::unique_ptr<Dino> {
    const auto data = srps::test::sharedDataDir();
    if (!data) return nullptr;
    auto d = std::make_unique<Dino>();
    CarvingInputOptions options;
    options.good_views_only = false;  // all 16 views
    options.load_colour = true;
    d->input =
        prepareCarvingInput(perception::loadDataset(*data / "middlebury_dinoSparseRing"), options);
    return d;
  }();
  return loaded.get();
}

// Once per resolution, outside any timing: both algorithms give the same leaves.
bool sameLeaves(int resolution) {
  static std::map<int, bool> checked;
  if (const auto it = checked.find(resolution); it != checked.end()) return it->second;
  const LeafLattice lattice = makeLattice(dino()->box, resolution);
  const bool same =
      carveVisualHull(dino()->input.views, lattice, {.threads = 2, .progress = {}})
          .occupancy.occupied == denseVisualHull(dino()->input.views, lattice).occupied;
  return checked[resolution] = same;
}

void BM_HierarchicalHull(benchmark::State& state) {
  if (!dino()) return state.SkipWithError("shared data absent");
  const int resolution = static_cast<int>(state.range(0));
  if (!sameLeaves(resolution)) return state.SkipWithError("hierarchical and dense leaves differ");
  const LeafLattice lattice = makeLattice(dino()->box, resolution);
  for (auto _ : state) {
    VisualHull hull = carveVisualHull(dino()->input.views, lattice, {.threads = 2, .progress = {}});
    benchmark::DoNotOptimize(hull);
    state.counters["leaves"] = static_cast<double>(hull.stats.occupied_leaves);
    state.counters["tests"] = static_cast<double>(hull.stats.node_tests + hull.stats.leaf_tests);
  }
}

void BM_DenseHull(benchmark::State& state) {
  if (!dino()) return state.SkipWithError("shared data absent");
  const int resolution = static_cast<int>(state.range(0));
  if (!sameLeaves(resolution)) return state.SkipWithError("hierarchical and dense leaves differ");
  const LeafLattice lattice = makeLattice(dino()->box, resolution);
  for (auto _ : state) {
    modeling::VoxelGrid grid = denseVisualHull(dino()->input.views, lattice);
    benchmark::DoNotOptimize(grid);
  }
}

void BM_PhotoHull(benchmark::State& state) {
  if (!dino()) return state.SkipWithError("shared data absent");
  const LeafLattice lattice = makeLattice(dino()->box, static_cast<int>(state.range(0)));
  const VisualHull hull =
      carveVisualHull(dino()->input.views, lattice, {.threads = 2, .progress = {}});
  for (auto _ : state) {
    PhotoHull photo =
        carvePhotoHull(hull.occupancy, lattice, dino()->input.views, dino()->input.colours);
    benchmark::DoNotOptimize(photo);
    state.counters["removed"] = static_cast<double>(photo.stats.removed);
    state.counters["sweeps"] = static_cast<double>(photo.stats.sweeps);
  }
}

// Stereo's photo-consistent model: the depth maps of the 16 views and their fusion into the hull
// (both stages, 2 threads), from the visual hull of the same lattice.
void BM_StereoFusion(benchmark::State& state) {
  if (!dino()) return state.SkipWithError("shared data absent");
  const LeafLattice lattice = makeLattice(dino()->box, static_cast<int>(state.range(0)));
  const VisualHull hull =
      carveVisualHull(dino()->input.views, lattice, {.threads = 2, .progress = {}});
  DepthMapOptions map_options;
  map_options.threads = 2;
  DepthFusionOptions fusion_options;
  fusion_options.threads = 2;
  for (auto _ : state) {
    const auto maps = planeSweepDepthMaps(dino()->input.views, dino()->input.colours,
                                          hull.occupancy, lattice, map_options);
    DepthFusion fused =
        fuseDepthMaps(hull.occupancy, lattice, dino()->input.views, maps, fusion_options);
    benchmark::DoNotOptimize(fused);
    state.counters["removed"] = static_cast<double>(fused.stats.removed);
    state.counters["consistent_depths"] = static_cast<double>(fused.stats.consistent_depths);
  }
}

BENCHMARK(BM_HierarchicalHull)
    ->Arg(128)
    ->Arg(256)
    ->Arg(512)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_DenseHull)
    ->Arg(128)
    ->Arg(256)
    ->Arg(512)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);
BENCHMARK(BM_PhotoHull)
    ->Arg(64)
    ->Arg(128)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);
BENCHMARK(BM_StereoFusion)->Arg(256)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

}  // namespace
}  // namespace srps::carving
