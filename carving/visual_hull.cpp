#include "carving/visual_hull.hpp"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <atomic>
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

// OctoMap keys are 16 bits centred on 0: world leaf indices must stay in [-32768, 32767].
constexpr long kKeyHalfRange = 32768;
// Round-off between a corner's projection and a centre's: rectangles are widened by this much
// before rounding to pixels, which can only make a node test more cautious.
constexpr double kRoundingMarginPx = 1e-6;

bool hasDistortion(const perception::Camera& camera) {
  return camera.distortion.cwiseAbs().maxCoeff() > 0;
}

// Pixel a coordinate rounds to: pixel x covers [x - 0.5, x + 0.5).
int pixelOf(double u) { return static_cast<int>(std::floor(u + 0.5)); }

bool viewAccepts(const CarvingView& view, const perception::ProjectionMatrix& P, bool distorted,
                 const Eigen::Vector3d& p) {
  double u = 0, v = 0;
  if (distorted) {
    const auto pixel = view.camera.project(p);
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
  const auto& mask = view.silhouette;
  if (x < 0 || y < 0 || x >= mask.width || y >= mask.height) return true;
  return mask.pixels[static_cast<std::size_t>(y) * mask.width + x] != 0;
}

std::uint64_t wordAt(const std::uint8_t* p) {
  std::uint64_t w;
  std::memcpy(&w, p, sizeof w);
  return w;
}

// Mask rows are mostly background: skip them eight pixels at a time.
const std::uint8_t* firstNonZero(const std::uint8_t* p, const std::uint8_t* end) {
  while (end - p >= 8 && wordAt(p) == 0) p += 8;
  while (p != end && *p == 0) ++p;
  return p;
}

// One view prepared for node tests: its projection matrix and the integral image of its mask.
class ViewTester {
 public:
  explicit ViewTester(const CarvingView& view) : view_(&view), P_(view.camera.projectionMatrix()) {
    const auto& mask = view.silhouette;
    width_ = mask.width;
    height_ = mask.height;
    distorted_ = hasDistortion(view.camera);
    // The integral image covers only the silhouette's bounding rectangle: outside it every sum is
    // 0, and the smaller table is what keeps a carve's set-up cheap.
    bx0_ = width_;
    by0_ = height_;
    bx1_ = -1;
    by1_ = -1;
    for (int y = 0; y < height_; ++y) {
      const std::uint8_t* row = &mask.pixels[static_cast<std::size_t>(y) * width_];
      const std::uint8_t* end = row + width_;
      const std::uint8_t* first = firstNonZero(row, end);
      if (first == end) continue;
      const std::uint8_t* last = end - 1;
      while (last - 8 >= first && wordAt(last - 7) == 0) last -= 8;
      while (*last == 0) --last;
      bx0_ = std::min(bx0_, static_cast<int>(first - row));
      bx1_ = std::max(bx1_, static_cast<int>(last - row));
      by0_ = std::min(by0_, y);
      by1_ = y;
    }
    if (bx1_ < 0) return;  // empty silhouette: every sum is 0
    bw_ = bx1_ - bx0_ + 1;
    const int bh = by1_ - by0_ + 1;
    integral_.assign(static_cast<std::size_t>(bw_ + 1) * (bh + 1), 0);
    for (int y = 0; y < bh; ++y) {
      std::int32_t sum = 0;
      const std::uint8_t* row = &mask.pixels[static_cast<std::size_t>(y + by0_) * width_ + bx0_];
      for (int x = 0; x < bw_; ++x) {
        sum += row[x] != 0;
        integral_[index(x + 1, y + 1)] = integral_[index(x + 1, y)] + sum;
      }
    }
  }

  // Object pixels in [x0, x1] × [y0, y1] (inclusive, within the image).
  long objectPixels(int x0, int y0, int x1, int y1) const {
    if (bx1_ < 0) return 0;
    x0 = std::max(x0, bx0_) - bx0_;
    y0 = std::max(y0, by0_) - by0_;
    x1 = std::min(x1, bx1_) - bx0_;
    y1 = std::min(y1, by1_) - by0_;
    if (x0 > x1 || y0 > y1) return 0;
    return static_cast<long>(integral_[index(x1 + 1, y1 + 1)]) - integral_[index(x0, y1 + 1)] -
           integral_[index(x1 + 1, y0)] + integral_[index(x0, y0)];
  }

  // The centre rule (leafInsideHull) for this view.
  bool accepts(const Eigen::Vector3d& p) const { return viewAccepts(*view_, P_, distorted_, p); }

  enum class Cover { inside, outside, partial };

  // Classifies every centre of the axis-aligned box [lo, hi] (the node's leaf centres) at once.
  Cover classify(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) const {
    double umin = std::numeric_limits<double>::infinity(), vmin = umin, umax = -umin, vmax = -umin;
    for (int c = 0; c < 8; ++c) {
      const Eigen::Vector3d p((c & 1) ? hi.x() : lo.x(), (c & 2) ? hi.y() : lo.y(),
                              (c & 4) ? hi.z() : lo.z());
      const Eigen::Vector3d h = P_.leftCols<3>() * p + P_.col(3);
      if (!(h.z() > 0)) return Cover::partial;
      const double u = h.x() / h.z(), v = h.y() / h.z();
      if (!std::isfinite(u) || !std::isfinite(v)) return Cover::partial;
      umin = std::min(umin, u);
      umax = std::max(umax, u);
      vmin = std::min(vmin, v);
      vmax = std::max(vmax, v);
    }
    const double margin = distorted_ ? kDistortionMarginPx : kRoundingMarginPx;
    const int x0 = pixelOf(umin - margin), x1 = pixelOf(umax + margin);
    const int y0 = pixelOf(vmin - margin), y1 = pixelOf(vmax + margin);
    const bool on_image = x0 >= 0 && y0 >= 0 && x1 < width_ && y1 < height_;
    const int cx0 = std::max(x0, 0), cy0 = std::max(y0, 0);
    const int cx1 = std::min(x1, width_ - 1), cy1 = std::min(y1, height_ - 1);
    if (cx0 > cx1 || cy0 > cy1)
      return Cover::inside;  // entirely off the image: this view cannot carve
    const long area = static_cast<long>(cx1 - cx0 + 1) * (cy1 - cy0 + 1);
    const long sum = objectPixels(cx0, cy0, cx1, cy1);
    if (sum == area) return Cover::inside;
    if (sum == 0 && on_image) return Cover::outside;
    return Cover::partial;
  }

 private:
  std::size_t index(int x, int y) const { return static_cast<std::size_t>(y) * (bw_ + 1) + x; }

  const CarvingView* view_;
  perception::ProjectionMatrix P_;
  int width_ = 0, height_ = 0;
  bool distorted_ = false;
  int bx0_ = 0, by0_ = 0, bx1_ = -1, by1_ = -1, bw_ = 0;  // the silhouette's bounding rectangle
  std::vector<std::int32_t> integral_;
};

void checkViews(const std::vector<CarvingView>& views) {
  if (views.empty()) throw CarvingError("carving needs at least one view");
  for (std::size_t v = 0; v < views.size(); ++v) {
    const auto& view = views[v];
    if (view.silhouette.empty() ||
        view.silhouette.pixels.size() !=
            static_cast<std::size_t>(view.silhouette.width) * view.silhouette.height)
      throw CarvingError("view " + std::to_string(v) + ": empty or inconsistent silhouette mask");
    if (view.camera.width != view.silhouette.width || view.camera.height != view.silhouette.height)
      throw CarvingError("view " + std::to_string(v) + ": the silhouette is " +
                         std::to_string(view.silhouette.width) + "x" +
                         std::to_string(view.silhouette.height) + " but the camera is " +
                         std::to_string(view.camera.width) + "x" +
                         std::to_string(view.camera.height));
  }
}

// The views still to test below a node, on the stack: no allocation per node.
constexpr std::size_t kMaxViews = 1024;
struct ViewList {
  std::array<std::uint16_t, kMaxViews> views;
  int count = 0;
};

// Per-thread carving state and output.
struct Carver {
  const LeafLattice& lattice;
  const std::vector<ViewTester>& testers;
  std::vector<HullNode> inside;
  VisualHullStats stats;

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
      const Eigen::Vector3d centre = lattice.leafCentre(min.x(), min.y(), min.z());
      for (int p = 0; p < pending.count; ++p) {
        const int v = pending.views[static_cast<std::size_t>(p)];
        ++stats.leaf_tests;
        if (!testers[static_cast<std::size_t>(v)].accepts(centre)) {
          ++stats.outside_nodes;
          return;
        }
      }
      ++stats.inside_nodes;
      inside.push_back({0, min});
      return;
    }

    // The box spanned by the centres of the node's leaves inside the lattice.
    const Eigen::Vector3d c_lo = lattice.leafCentre(lo.x(), lo.y(), lo.z());
    const Eigen::Vector3d c_hi = lattice.leafCentre(hi.x(), hi.y(), hi.z());
    ViewList still;
    for (int p = 0; p < pending.count; ++p) {
      const int v = pending.views[static_cast<std::size_t>(p)];
      ++stats.node_tests;
      switch (testers[static_cast<std::size_t>(v)].classify(c_lo, c_hi)) {
        case ViewTester::Cover::outside:
          ++stats.outside_nodes;
          return;
        case ViewTester::Cover::partial:
          still.views[static_cast<std::size_t>(still.count++)] = static_cast<std::uint16_t>(v);
          break;
        case ViewTester::Cover::inside:
          break;
      }
    }
    if (still.count == 0 && !clipped) {
      ++stats.inside_nodes;
      inside.push_back({level, min});
      return;
    }
    ++stats.partial_nodes;
    const int half = size / 2;
    for (int c = 0; c < 8; ++c)
      carve(level - 1,
            min + Eigen::Vector3i((c & 1) ? half : 0, (c & 2) ? half : 0, (c & 4) ? half : 0),
            still);
  }
};

std::size_t fill(modeling::VoxelGrid& grid, const LeafLattice& lattice, const HullNode& node) {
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

modeling::AlignedBox LeafLattice::box() const {
  modeling::AlignedBox b;
  b.min = leaf_size * first.cast<double>();
  b.max = leaf_size * (first + count).cast<double>();
  return b;
}

modeling::VoxelGrid LeafLattice::emptyGrid() const {
  return modeling::VoxelGrid(count.x(), count.y(), count.z(), leaf_size, box().min);
}

LeafLattice makeLattice(const modeling::AlignedBox& volume, int resolution) {
  if (!volume.min.allFinite() || !volume.max.allFinite() ||
      (volume.max.array() <= volume.min.array()).any()) {
    std::ostringstream s;
    s.precision(17);
    s << "working volume (" << volume.min.transpose() << ") .. (" << volume.max.transpose()
      << ") is empty or not finite";
    throw CarvingError(s.str());
  }
  if (resolution < 1)
    throw CarvingError("resolution must be at least 1, got " + std::to_string(resolution));
  LeafLattice lattice;
  lattice.leaf_size = (volume.max - volume.min).maxCoeff() / resolution;
  for (int a = 0; a < 3; ++a) {
    const double lo = std::floor(volume.min[a] / lattice.leaf_size);
    const double hi = std::ceil(volume.max[a] / lattice.leaf_size);
    if (lo < -kKeyHalfRange || hi > kKeyHalfRange)
      throw CarvingError("working volume is beyond the octree's key range at leaf size " +
                         std::to_string(lattice.leaf_size) +
                         " m (more than 32768 leaves from the origin)");
    lattice.first[a] = static_cast<int>(lo);
    lattice.count[a] = std::max(1, static_cast<int>(hi - lo));
  }
  // Top-level blocks a quarter of the longest side or so: enough blocks for the threads to share,
  // large enough for the hierarchy to pay.
  int level = 0;
  while ((2 << level) * 4 <= lattice.count.maxCoeff()) ++level;
  lattice.block_level = level;
  return lattice;
}

bool leafInsideHull(const std::vector<CarvingView>& views, const Eigen::Vector3d& centre) {
  for (const auto& view : views)
    if (!viewAccepts(view, view.camera.projectionMatrix(), hasDistortion(view.camera), centre))
      return false;
  return true;
}

VisualHull carveVisualHull(const std::vector<CarvingView>& views, const LeafLattice& lattice,
                           const VisualHullOptions& options) {
  checkViews(views);
  const unsigned requested = options.threads > 0
                                 ? static_cast<unsigned>(options.threads)
                                 : std::max(1u, std::thread::hardware_concurrency());
  // The views' integral images are built in parallel too: at moderate resolutions they cost as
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
  auto work = [&](Carver& carver) {
    for (int b = next++; b < blocks; b = next++) {
      const Eigen::Vector3i bi(b % block_count.x(), (b / block_count.x()) % block_count.y(),
                               b / (block_count.x() * block_count.y()));
      const Eigen::Vector3i min =
          ((block_first + bi).cast<long>() * block - lattice.first.cast<long>()).cast<int>();
      carver.carve(lattice.block_level, min, all);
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

  VisualHull hull{lattice, {}, lattice.emptyGrid(), {}};
  std::size_t nodes = 0;
  for (const auto& carver : carvers) nodes += carver.inside.size();
  hull.inside.reserve(nodes);
  for (auto& carver : carvers) {
    hull.inside.insert(hull.inside.end(), carver.inside.begin(), carver.inside.end());
    hull.stats.node_tests += carver.stats.node_tests;
    hull.stats.leaf_tests += carver.stats.leaf_tests;
    hull.stats.inside_nodes += carver.stats.inside_nodes;
    hull.stats.outside_nodes += carver.stats.outside_nodes;
    hull.stats.partial_nodes += carver.stats.partial_nodes;
  }
  // The inside cubes are disjoint, so their leaves add up.
  for (const auto& node : hull.inside)
    hull.stats.occupied_leaves += fill(hull.occupancy, lattice, node);
  return hull;
}

modeling::VoxelGrid denseVisualHull(const std::vector<CarvingView>& views,
                                    const LeafLattice& lattice) {
  checkViews(views);
  std::vector<ViewTester> testers;
  testers.reserve(views.size());
  for (const auto& view : views) testers.emplace_back(view);
  modeling::VoxelGrid grid = lattice.emptyGrid();
  std::size_t index = 0;
  for (int k = 0; k < lattice.count.z(); ++k)
    for (int j = 0; j < lattice.count.y(); ++j)
      for (int i = 0; i < lattice.count.x(); ++i, ++index) {
        const Eigen::Vector3d centre = lattice.leafCentre(i, j, k);
        bool keep = true;
        for (const auto& tester : testers)
          if (!tester.accepts(centre)) {
            keep = false;
            break;
          }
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

modeling::AlignedBox workingVolumeFromViews(const std::vector<CarvingView>& views) {
  checkViews(views);
  struct Cone {
    perception::ProjectionMatrix P;
    int x0, y0, x1, y1;  // silhouette bounding rectangle, pixels
  };
  std::vector<Cone> cones;
  Eigen::Vector3d centres_min = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d centres_max = -centres_min;
  for (const auto& view : views) {
    centres_min = centres_min.cwiseMin(view.camera.world_T_camera.translation());
    centres_max = centres_max.cwiseMax(view.camera.world_T_camera.translation());
    const auto quality = perception::assessSilhouette(view.silhouette);
    if (quality.empty || quality.touches_border) continue;
    Cone cone{view.camera.projectionMatrix(), view.silhouette.width, view.silhouette.height, -1,
              -1};
    for (int y = 0; y < view.silhouette.height; ++y)
      for (int x = 0; x < view.silhouette.width; ++x)
        if (view.silhouette.at(x, y)) {
          cone.x0 = std::min(cone.x0, x);
          cone.y0 = std::min(cone.y0, y);
          cone.x1 = std::max(cone.x1, x);
          cone.y1 = std::max(cone.y1, y);
        }
    cones.push_back(cone);
  }
  if (cones.size() < 2)
    throw CarvingError(
        "cannot find the working volume from the views: fewer than two silhouettes lie wholly "
        "inside their images; give it with --bbox");
  // The cameras look at the object, so it lies within the cameras' spread around their centroid.
  const Eigen::Vector3d middle = 0.5 * (centres_min + centres_max);
  const double reach = std::max((centres_max - centres_min).maxCoeff(), 1e-9);
  modeling::AlignedBox box{middle - Eigen::Vector3d::Constant(reach),
                           middle + Eigen::Vector3d::Constant(reach)};
  constexpr int kCells = 48;
  for (int round = 0; round < 6; ++round) {
    const Eigen::Vector3d cell = (box.max - box.min) / kCells;
    Eigen::Vector3i lo = Eigen::Vector3i::Constant(kCells), hi = Eigen::Vector3i::Constant(-1);
    for (int k = 0; k < kCells; ++k)
      for (int j = 0; j < kCells; ++j)
        for (int i = 0; i < kCells; ++i) {
          const Eigen::Vector3d a = box.min + cell.cwiseProduct(Eigen::Vector3d(i, j, k));
          const Eigen::Vector3d b = a + cell;
          bool possible = true;
          for (const auto& cone : cones) {
            double umin = std::numeric_limits<double>::infinity(), vmin = umin, umax = -umin,
                   vmax = -umin;
            bool behind = false;
            for (int c = 0; c < 8 && !behind; ++c) {
              const Eigen::Vector3d p((c & 1) ? b.x() : a.x(), (c & 2) ? b.y() : a.y(),
                                      (c & 4) ? b.z() : a.z());
              const Eigen::Vector3d h = cone.P.leftCols<3>() * p + cone.P.col(3);
              if (!(h.z() > 0)) {
                behind = true;
                break;
              }
              umin = std::min(umin, h.x() / h.z());
              umax = std::max(umax, h.x() / h.z());
              vmin = std::min(vmin, h.y() / h.z());
              vmax = std::max(vmax, h.y() / h.z());
            }
            if (behind) continue;  // straddles the camera plane: cannot be excluded by this cone
            if (umax < cone.x0 - 1 || umin > cone.x1 + 1 || vmax < cone.y0 - 1 ||
                vmin > cone.y1 + 1) {
              possible = false;
              break;
            }
          }
          if (!possible) continue;
          lo = lo.cwiseMin(Eigen::Vector3i(i, j, k));
          hi = hi.cwiseMax(Eigen::Vector3i(i, j, k));
        }
    if ((hi.array() < 0).any())
      throw CarvingError("the silhouettes' viewing cones do not intersect: the cameras disagree");
    modeling::AlignedBox next;
    // One coarse cell of margin keeps every possible point inside.
    next.min = box.min + cell.cwiseProduct((lo.array() - 1).matrix().cast<double>());
    next.max = box.min + cell.cwiseProduct((hi.array() + 2).matrix().cast<double>());
    const bool stable = ((next.max - next.min) - (box.max - box.min)).cwiseAbs().maxCoeff() <
                        0.02 * (box.max - box.min).maxCoeff();
    box = next;
    if (stable) break;
  }
  return box;
}

perception::Mask projectOccupancy(const modeling::VoxelGrid& grid,
                                  const perception::Camera& camera) {
  cv::Mat image(camera.height, camera.width, CV_8U, cv::Scalar(0));
  const double s = grid.voxel_size;
  for (int k = 0; k < grid.nz; ++k)
    for (int j = 0; j < grid.ny; ++j)
      for (int i = 0; i < grid.nx; ++i) {
        if (!grid.at(i, j, k)) continue;
        if (grid.at(i - 1, j, k) && grid.at(i + 1, j, k) && grid.at(i, j - 1, k) &&
            grid.at(i, j + 1, k) && grid.at(i, j, k - 1) && grid.at(i, j, k + 1))
          continue;
        std::vector<cv::Point2f> corners;
        bool behind = false;
        for (int c = 0; c < 8 && !behind; ++c) {
          const Eigen::Vector3d p =
              grid.origin +
              s * Eigen::Vector3d(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1));
          const auto pixel = camera.project(p);
          if (!pixel)
            behind = true;
          else
            corners.emplace_back(static_cast<float>(pixel->x()), static_cast<float>(pixel->y()));
        }
        if (behind) continue;
        std::vector<cv::Point2f> hull;
        cv::convexHull(corners, hull);
        // Fixed point with 8 fractional bits, pixel centres at integers as in Camera.
        std::vector<cv::Point> fixed;
        for (const auto& q : hull) fixed.emplace_back(cvRound(q.x * 256.0), cvRound(q.y * 256.0));
        cv::fillConvexPoly(image, fixed, cv::Scalar(255), cv::LINE_8, 8);
      }
  perception::Mask mask;
  mask.width = camera.width;
  mask.height = camera.height;
  mask.pixels.assign(image.datastart, image.dataend);
  return mask;
}

double maskIoU(const perception::Mask& a, const perception::Mask& b) {
  if (a.width != b.width || a.height != b.height)
    throw CarvingError("maskIoU: masks of different sizes " + std::to_string(a.width) + "x" +
                       std::to_string(a.height) + " and " + std::to_string(b.width) + "x" +
                       std::to_string(b.height));
  std::size_t both = 0, either = 0;
  for (std::size_t p = 0; p < a.pixels.size(); ++p) {
    const bool x = a.pixels[p] != 0, y = b.pixels[p] != 0;
    both += x && y;
    either += x || y;
  }
  return either ? static_cast<double>(both) / static_cast<double>(either) : 1.0;
}

}  // namespace srps::carving
