#include "carving/visual_hull.hpp"

#include "carving/detail/silhouette_distance.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <thread>

namespace srps::carving {

namespace {

// Round-off between a corner's projection and a centre's: rectangles are widened by this much
// before rounding to pixels, which can only make a node test more cautious.
constexpr double kRoundingMarginPx = 1e-6;

bool hasDistortion(const perception::Camera& camera) {
  return camera.distortion.cwiseAbs().maxCoeff() > 0;
}

// Pixel a coordinate rounds to: pixel x covers [x - 0.5, x + 0.5).
int pixelOf(double u) { return static_cast<int>(std::floor(u + 0.5)); }

// The centre rule for one view, the pixel asked of `isObject(x, y)` (on the image); a distorted
// camera's pixel is `project(p)` (Camera::project).
template <typename Project, typename IsObject>
bool viewAccepts(const perception::Camera& camera, const perception::ProjectionMatrix& P,
                 bool distorted, const Project& project, const Eigen::Vector3d& p,
                 const IsObject& isObject) {
  double u = 0, v = 0;
  if (distorted) {
    const auto pixel = project(p);
    if (!pixel) return true;
    u = pixel->x();
    v = pixel->y();
  } else {
    const Eigen::Vector3d h = P.leftCols<3>() * p + P.col(3);
    if (!(h.z() > 0)) return true;
    u = h.x() / h.z();
    v = h.y() / h.z();
  }
  if (!std::isfinite(u) || !std::isfinite(v)) return true;
  const int x = pixelOf(u), y = pixelOf(v);
  if (x < 0 || y < 0 || x >= camera.width || y >= camera.height) return true;
  return isObject(x, y);
}

bool viewAccepts(const CarvingView& view, const perception::ProjectionMatrix& P, bool distorted,
                 const Eigen::Vector3d& p) {
  const auto& mask = view.silhouette;
  const auto project = [&](const Eigen::Vector3d& q) { return view.camera.project(q); };
  return viewAccepts(view.camera, P, distorted, project, p, [&](int x, int y) {
    return mask.pixels[static_cast<std::size_t>(y) * mask.width + x] != 0;
  });
}

// One view prepared for node tests: its projection matrix and its silhouette's distance map.
class ViewTester {
 public:
  explicit ViewTester(const CarvingView& view)
      : camera_(&view.camera),
        projector_(view.camera),
        P_(view.camera.projectionMatrix()),
        distorted_(hasDistortion(view.camera)),
        map_(view.silhouette) {}

  // The centre rule (leafInsideHull) for this view, read from the distance map (the same pixels).
  bool accepts(const Eigen::Vector3d& p) const {
    const auto project = [this](const Eigen::Vector3d& q) { return projector_.project(q); };
    return viewAccepts(*camera_, P_, distorted_, project, p,
                       [this](int x, int y) { return map_.object(x, y); });
  }

  using Cover = SilhouetteDistanceMap::Cover;

  // Classifies every centre of the axis-aligned box [lo, hi] (the node's leaf centres) at once.
  Cover classify(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) const {
    // The corners' homogeneous images from the low corner's and the three edge vectors'.
    const Eigen::Vector3d h0 = P_.leftCols<3>() * lo + P_.col(3);
    const Eigen::Vector3d ex = P_.col(0) * (hi.x() - lo.x());
    const Eigen::Vector3d ey = P_.col(1) * (hi.y() - lo.y());
    const Eigen::Vector3d ez = P_.col(2) * (hi.z() - lo.z());
    double umin = std::numeric_limits<double>::infinity(), vmin = umin, umax = -umin, vmax = -umin;
    for (int c = 0; c < 8; ++c) {
      Eigen::Vector3d h = h0;
      if (c & 1) h += ex;
      if (c & 2) h += ey;
      if (c & 4) h += ez;
      if (!(h.z() > 0)) return Cover::partial;
      const double w = 1.0 / h.z();
      const double u = h.x() * w, v = h.y() * w;
      umin = std::min(umin, u);
      umax = std::max(umax, u);
      vmin = std::min(vmin, v);
      vmax = std::max(vmax, v);
    }
    if (!std::isfinite(umin) || !std::isfinite(umax) || !std::isfinite(vmin) ||
        !std::isfinite(vmax))
      return Cover::partial;
    const double margin = distorted_ ? kDistortionMarginPx : kRoundingMarginPx;
    return map_.classify(pixelOf(umin - margin), pixelOf(vmin - margin), pixelOf(umax + margin),
                         pixelOf(vmax + margin));
  }

 private:
  const perception::Camera* camera_;
  perception::CameraProjector projector_;
  perception::ProjectionMatrix P_;
  bool distorted_ = false;
  SilhouetteDistanceMap map_;
};

// The views still to test below a node, on the stack: no allocation per node.
constexpr std::size_t kMaxViews = 1024;
struct ViewList {
  std::array<std::uint16_t, kMaxViews> views;
  int count = 0;
};

// A cube of 2^level leaves inside the hull at lattice index `min` of its first leaf; at level 1,
// `leaves` says which of its eight leaves are (bit i + 2 j + 4 k for leaf min + (i, j, k)).
struct InsideNode {
  Eigen::Vector3i min;
  std::uint8_t level;
  std::uint8_t leaves;
};

// Per-thread carving state and output.
struct Carver {
  const LeafLattice& lattice;
  const std::vector<ViewTester>& testers;
  std::vector<InsideNode> inside;
  VisualHullStats stats;
  // The view that carved the last node: neighbouring nodes are mostly carved by the same view, so
  // it is asked first.
  int last_carver = -1;

  // Tests `pending` views on the box of leaf centres [lo, hi]: false when one carves it, else the
  // views that still see it partially in `still`.
  bool survives(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, const ViewList& pending,
                ViewList& still) {
    still.count = 0;
    const auto test = [&](int v) {
      ++stats.node_tests;
      switch (testers[static_cast<std::size_t>(v)].classify(lo, hi)) {
        case ViewTester::Cover::outside:
          last_carver = v;
          return false;
        case ViewTester::Cover::partial:
          still.views[static_cast<std::size_t>(still.count++)] = static_cast<std::uint16_t>(v);
          break;
        case ViewTester::Cover::inside:
          break;
      }
      return true;
    };
    return everyViewPasses(pending, test);
  }

  // The centre rule for one leaf with the views still to ask.
  bool leafSurvives(const Eigen::Vector3d& centre, const ViewList& pending) {
    const auto test = [&](int v) {
      ++stats.leaf_tests;
      if (testers[static_cast<std::size_t>(v)].accepts(centre)) return true;
      last_carver = v;
      return false;
    };
    return everyViewPasses(pending, test);
  }

  // `test` of every pending view, the last carver first; stops at the first that fails.
  template <typename Test>
  bool everyViewPasses(const ViewList& pending, const Test& test) const {
    int first = -1;
    for (int p = 0; p < pending.count && first < 0; ++p)
      if (pending.views[static_cast<std::size_t>(p)] == last_carver) first = p;
    if (first >= 0 && !test(last_carver)) return false;
    for (int p = 0; p < pending.count; ++p)
      if (p != first && !test(pending.views[static_cast<std::size_t>(p)])) return false;
    return true;
  }

  // Node of 2^level leaves at lattice index `min` (may stick out of the lattice), with the views
  // not yet known to contain it.
  void carve(int level, const Eigen::Vector3i& min, const ViewList& pending) {
    const int size = 1 << level;
    const Eigen::Vector3i max = min + Eigen::Vector3i::Constant(size - 1);
    const Eigen::Vector3i lo = min.cwiseMax(Eigen::Vector3i::Zero());
    const Eigen::Vector3i hi = max.cwiseMin(lattice.count - Eigen::Vector3i::Ones());
    if ((lo.array() > hi.array()).any()) return;
    const bool clipped = lo != min || hi != max;

    if (level == 0) {
      if (leafSurvives(lattice.leafCentre(min.x(), min.y(), min.z()), pending)) keep(0, min, 1);
      return;
    }

    if (level == 1) {
      // The eight leaves decided here, view by view, without a test of their cube first (it
      // would cost as many projections): one record for all of them.
      std::uint8_t leaves = 0;
      for (int c = 0; c < 8; ++c) {
        const Eigen::Vector3i leaf = min + Eigen::Vector3i(c & 1, (c >> 1) & 1, (c >> 2) & 1);
        if ((leaf.array() >= lo.array()).all() && (leaf.array() <= hi.array()).all())
          leaves = static_cast<std::uint8_t>(leaves | (1 << c));
      }
      const int inside_lattice = std::popcount(leaves);
      // The centres exactly as the dense loop computes them, so that the leaves are the same.
      std::array<Eigen::Vector3d, 8> centres;
      for (int c = 0; c < 8; ++c)
        centres[static_cast<std::size_t>(c)] = lattice.leafCentre(
            min.x() + (c & 1), min.y() + ((c >> 1) & 1), min.z() + ((c >> 2) & 1));
      everyViewPasses(pending, [&](int v) {
        const ViewTester& tester = testers[static_cast<std::size_t>(v)];
        const std::uint8_t before = leaves;
        for (int c = 0; c < 8; ++c)
          if ((leaves >> c) & 1) {
            ++stats.leaf_tests;
            if (!tester.accepts(centres[static_cast<std::size_t>(c)]))
              leaves = static_cast<std::uint8_t>(leaves & ~(1 << c));
          }
        if (leaves != before) last_carver = v;
        return leaves != 0;
      });
      stats.outside_nodes += static_cast<std::size_t>(inside_lattice - std::popcount(leaves));
      if (leaves) keep(1, min, leaves);
      return;
    }
    // The box spanned by the centres of the node's leaves inside the lattice.
    ViewList still;
    if (!survives(lattice.leafCentre(lo.x(), lo.y(), lo.z()),
                  lattice.leafCentre(hi.x(), hi.y(), hi.z()), pending, still)) {
      ++stats.outside_nodes;
      return;
    }
    if (still.count == 0 && !clipped) {
      keep(level, min, 0xff);
      return;
    }
    ++stats.partial_nodes;
    const int half = size / 2;
    for (int c = 0; c < 8; ++c)
      carve(level - 1,
            min + Eigen::Vector3i((c & 1) ? half : 0, (c & 2) ? half : 0, (c & 4) ? half : 0),
            still);
  }

  void keep(int level, const Eigen::Vector3i& min, std::uint8_t leaves) {
    ++stats.inside_nodes;
    inside.push_back({min, static_cast<std::uint8_t>(level), leaves});
  }
};

// Sets the node's leaves that lie in the lattice; returns how many.
std::size_t fill(modeling::VoxelGrid& grid, const LeafLattice& lattice, const InsideNode& node) {
  if (node.level == 1 && node.leaves != 0xff) {
    std::size_t set = 0;
    for (int c = 0; c < 8; ++c) {
      if (!(node.leaves & (1 << c))) continue;
      const Eigen::Vector3i leaf = node.min + Eigen::Vector3i(c & 1, (c >> 1) & 1, (c >> 2) & 1);
      grid.occupied[static_cast<std::size_t>(leaf.x()) +
                    static_cast<std::size_t>(grid.nx) *
                        (static_cast<std::size_t>(leaf.y()) +
                         static_cast<std::size_t>(grid.ny) * static_cast<std::size_t>(leaf.z()))] =
          true;
      ++set;
    }
    return set;
  }
  const int size = 1 << node.level;
  const Eigen::Vector3i lo = node.min.cwiseMax(Eigen::Vector3i::Zero());
  const Eigen::Vector3i hi = (node.min + Eigen::Vector3i::Constant(size)).cwiseMin(lattice.count);
  for (int k = lo.z(); k < hi.z(); ++k)
    for (int j = lo.y(); j < hi.y(); ++j) {
      const std::size_t row =
          static_cast<std::size_t>(grid.nx) * (j + static_cast<std::size_t>(grid.ny) * k);
      std::fill(grid.occupied.begin() + static_cast<std::ptrdiff_t>(row + lo.x()),
                grid.occupied.begin() + static_cast<std::ptrdiff_t>(row + hi.x()), true);
    }
  return static_cast<std::size_t>(hi.x() - lo.x()) * static_cast<std::size_t>(hi.y() - lo.y()) *
         static_cast<std::size_t>(hi.z() - lo.z());
}

long floorDiv(long a, long b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

}  // namespace

bool leafInsideHull(const std::vector<CarvingView>& views, const Eigen::Vector3d& centre) {
  for (const auto& view : views)
    if (!viewAccepts(view, view.camera.projectionMatrix(), hasDistortion(view.camera), centre))
      return false;
  return true;
}

VisualHull carveVisualHull(const std::vector<CarvingView>& views, const LeafLattice& lattice,
                           const VisualHullOptions& options) {
  checkCarvingViews(views);
  const unsigned requested = options.threads > 0
                                 ? static_cast<unsigned>(options.threads)
                                 : std::max(1u, std::thread::hardware_concurrency());
  // The views' distance maps are built in parallel too: at moderate resolutions they cost as
  // much as the carving.
  std::vector<std::optional<ViewTester>> slots(views.size());
  {
    const unsigned builders = std::clamp(requested, 1u, static_cast<unsigned>(views.size()));
    auto build = [&](unsigned first) {
      for (std::size_t v = first; v < views.size(); v += builders) slots[v].emplace(views[v]);
    };
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < builders; ++t) pool.emplace_back(build, t);
    build(0);
    for (auto& thread : pool) thread.join();
  }
  std::vector<ViewTester> testers;
  testers.reserve(views.size());
  for (auto& slot : slots) testers.push_back(std::move(*slot));

  // Top-level blocks: aligned on multiples of 2^block_level in world leaf indices.
  const long block = 1L << lattice.block_level;
  Eigen::Vector3i block_first, block_count;
  for (int a = 0; a < 3; ++a) {
    const long b0 = floorDiv(lattice.first[a], block);
    const long b1 = floorDiv(lattice.first[a] + lattice.count[a] - 1, block);
    block_first[a] = static_cast<int>(b0);
    block_count[a] = static_cast<int>(b1 - b0 + 1);
  }
  const int blocks = block_count.prod();
  if (views.size() > kMaxViews)
    throw CarvingError("at most " + std::to_string(kMaxViews) + " views, got " +
                       std::to_string(views.size()));
  ViewList all;
  for (std::size_t v = 0; v < views.size(); ++v) all.views[v] = static_cast<std::uint16_t>(v);
  all.count = static_cast<int>(views.size());

  const unsigned threads = std::clamp(requested, 1u, static_cast<unsigned>(blocks));
  std::vector<Carver> carvers;
  carvers.reserve(threads);
  for (unsigned t = 0; t < threads; ++t) carvers.push_back(Carver{lattice, testers, {}, {}});
  std::atomic<int> next{0};
  int done = 0;  // guarded by progress_mutex
  std::mutex progress_mutex;
  VisualHull hull{lattice, lattice.emptyGrid(), {}};
  std::mutex grid_mutex;
  auto work = [&](Carver& carver) {
    for (int b = next++; b < blocks; b = next++) {
      const Eigen::Vector3i bi(b % block_count.x(), (b / block_count.x()) % block_count.y(),
                               b / (block_count.x() * block_count.y()));
      const Eigen::Vector3i min =
          ((block_first + bi).cast<long>() * block - lattice.first.cast<long>()).cast<int>();
      carver.last_carver = -1;  // the statistics must not depend on which thread took a block
      carver.carve(lattice.block_level, min, all);
      // Each block's nodes go into the grid as soon as it is carved, so the per-thread list stays
      // one block long (fresh memory is slow to fault in) and the filling overlaps the other
      // threads' carving. The grid's bits share words across blocks: one writer at a time.
      {
        std::lock_guard lock(grid_mutex);
        // The inside nodes are disjoint, so their leaves add up.
        for (const auto& node : carver.inside)
          carver.stats.occupied_leaves += fill(hull.occupancy, lattice, node);
      }
      carver.inside.clear();
      if (options.progress) {
        std::lock_guard lock(progress_mutex);
        options.progress(static_cast<double>(++done) / blocks);
      }
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work, std::ref(carvers[t]));
  work(carvers[0]);
  for (auto& thread : pool) thread.join();

  for (const auto& carver : carvers) {
    hull.stats.node_tests += carver.stats.node_tests;
    hull.stats.leaf_tests += carver.stats.leaf_tests;
    hull.stats.inside_nodes += carver.stats.inside_nodes;
    hull.stats.outside_nodes += carver.stats.outside_nodes;
    hull.stats.partial_nodes += carver.stats.partial_nodes;
    hull.stats.occupied_leaves += carver.stats.occupied_leaves;
  }
  return hull;
}

modeling::VoxelGrid denseVisualHull(const std::vector<CarvingView>& views,
                                    const LeafLattice& lattice) {
  checkCarvingViews(views);
  std::vector<perception::ProjectionMatrix> P;
  std::vector<bool> distorted;
  for (const auto& view : views) {
    P.push_back(view.camera.projectionMatrix());
    distorted.push_back(hasDistortion(view.camera));
  }
  modeling::VoxelGrid grid = lattice.emptyGrid();
  std::size_t index = 0;
  for (int k = 0; k < lattice.count.z(); ++k)
    for (int j = 0; j < lattice.count.y(); ++j)
      for (int i = 0; i < lattice.count.x(); ++i, ++index) {
        const Eigen::Vector3d centre = lattice.leafCentre(i, j, k);
        bool keep = true;
        for (std::size_t v = 0; v < views.size() && keep; ++v)
          keep = viewAccepts(views[v], P[v], distorted[v], centre);
        grid.occupied[index] = keep;
      }
  return grid;
}

std::size_t countUnseenLeaves(const modeling::VoxelGrid& occupancy, const LeafLattice& lattice,
                              const std::vector<CarvingView>& views) {
  std::vector<perception::ProjectionMatrix> P;
  for (const auto& view : views) P.push_back(view.camera.projectionMatrix());
  std::size_t unseen = 0, index = 0;
  for (int k = 0; k < occupancy.nz; ++k)
    for (int j = 0; j < occupancy.ny; ++j)
      for (int i = 0; i < occupancy.nx; ++i, ++index) {
        if (!occupancy.occupied[index]) continue;
        const Eigen::Vector3d centre = lattice.leafCentre(i, j, k);
        bool seen = false;
        for (std::size_t v = 0; v < views.size() && !seen; ++v) {
          const Eigen::Vector3d h = P[v].leftCols<3>() * centre + P[v].col(3);
          if (!(h.z() > 0)) continue;
          const int x = pixelOf(h.x() / h.z()), y = pixelOf(h.y() / h.z());
          seen =
              x >= 0 && y >= 0 && x < views[v].silhouette.width && y < views[v].silhouette.height;
        }
        unseen += !seen;
      }
  return unseen;
}

std::size_t countOccupied(const modeling::VoxelGrid& grid) {
  return static_cast<std::size_t>(std::count(grid.occupied.begin(), grid.occupied.end(), true));
}

}  // namespace srps::carving
