#include "carving/depth_fusion.hpp"

#include "carving/detail/model_silhouette.hpp"
#include "carving/detail/pinhole.hpp"

#include "modeling/geometry/mesh_from_occupancy.hpp"
#include "modeling/parallel_jobs.hpp"

#include <opencv2/imgproc.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

namespace srps::carving {
namespace {

double logOdds(double p) { return std::log(p / (1.0 - p)); }

// Max (dilate) or min (erode) of `bits` over a cube of 2 radius + 1 voxels, one axis at a time;
// beyond the grid the nearest voxel on it counts.
void cubeFilter(std::vector<bool>& bits, int nx, int ny, int nz, int radius, bool dilate) {
  const std::array<int, 3> size{nx, ny, nz};
  const std::array<std::size_t, 3> stride{1, static_cast<std::size_t>(nx),
                                          static_cast<std::size_t>(nx) * ny};
  std::vector<int> count;  // trues on the line before each voxel
  for (int axis = 0; axis < 3; ++axis) {
    const int n = size[axis];
    // The lines along `axis` start on the lattice's face where that coordinate is 0; the other
    // two coordinates run over it.
    const int a = axis == 0 ? 1 : 0, b = axis == 2 ? 1 : 2;
    count.assign(static_cast<std::size_t>(n) + 1, 0);
    for (int v = 0; v < size[b]; ++v)
      for (int u = 0; u < size[a]; ++u) {
        const std::size_t start = u * stride[a] + v * stride[b];
        for (int t = 0; t < n; ++t) count[t + 1] = count[t] + bits[start + t * stride[axis]];
        for (int t = 0; t < n; ++t) {
          const int lo = std::max(0, t - radius), hi = std::min(n - 1, t + radius);
          const int trues = count[hi + 1] - count[lo];
          bits[start + t * stride[axis]] = dilate ? trues > 0 : trues == hi - lo + 1;
        }
      }
  }
}

// Every ray through a silhouette pixel meets the object: the carving may not uncover a pixel of a
// view's silhouette that the hull covered there. The carved leaves whose projected cube (the
// bounding rectangle of its corners) reaches such a pixel are put back.
//
// A pixel the hull covers is covered by a leaf on the hull's surface (a ray into a solid crosses
// its boundary), and the carving uncovered it only if every hull leaf it meets went, that surface
// leaf too. So the pixels at stake are those the carved surface leaves cover: rendering those
// instead of the whole hull took the dino's fusion at 256 from 3.5 s to 3.0 s.
void keepSilhouettes(const modeling::VoxelGrid& hull, const std::vector<CarvingView>& views,
                     unsigned threads, DepthFusion& result) {
  modeling::VoxelGrid carved_surface = hull;
  for (int k = 0; k < hull.nz; ++k)
    for (int j = 0; j < hull.ny; ++j)
      for (int i = 0; i < hull.nx; ++i) {
        const std::size_t p =
            static_cast<std::size_t>(i) +
            static_cast<std::size_t>(hull.nx) *
                (static_cast<std::size_t>(j) + static_cast<std::size_t>(hull.ny) * k);
        carved_surface.occupied[p] = !result.occupancy.occupied[p] && hull.onSurface(i, j, k);
      }
  const OccupancySilhouette carved_silhouette(carved_surface), model_silhouette(result.occupancy);
  std::vector<cv::Mat1i> lost_sum(views.size());  // integral image of the uncovered pixels
  forEachParallel(views.size(), threads, [&](std::size_t v) {
    const perception::Camera& camera = views[v].camera;
    perception::Mask at_stake = carved_silhouette.inView(camera);
    bool any = false;
    for (std::size_t p = 0; p < at_stake.pixels.size(); ++p) {
      at_stake.pixels[p] = at_stake.pixels[p] && views[v].silhouette.pixels[p];
      any = any || at_stake.pixels[p];
    }
    if (!any) return;
    const perception::Mask kept = model_silhouette.inView(camera);
    cv::Mat1b lost(camera.height, camera.width, std::uint8_t{0});
    std::size_t count = 0;
    for (int y = 0; y < camera.height; ++y)
      for (int x = 0; x < camera.width; ++x)
        if (at_stake.at(x, y) && !kept.at(x, y)) {
          lost(y, x) = 1;
          ++count;
        }
    if (count > 0) cv::integral(lost, lost_sum[v], CV_32S);
  });
  if (std::all_of(lost_sum.begin(), lost_sum.end(), [](const cv::Mat1i& m) { return m.empty(); }))
    return;
  std::vector<perception::CameraProjector> projectors;
  for (const CarvingView& view : views) projectors.emplace_back(view.camera);
  const double size = hull.voxel_size;
  std::vector<std::uint8_t> put_back(hull.occupied.size(), 0);
  forEachParallel(static_cast<std::size_t>(hull.nz), threads, [&](std::size_t layer) {
    const int k = static_cast<int>(layer);
    for (int j = 0; j < hull.ny; ++j)
      for (int i = 0; i < hull.nx; ++i) {
        if (!hull.at(i, j, k) || result.occupancy.at(i, j, k)) continue;
        const Eigen::Vector3d low = hull.origin + size * Eigen::Vector3d(i, j, k);
        bool restore = false;
        for (std::size_t v = 0; v < views.size() && !restore; ++v) {
          if (lost_sum[v].empty()) continue;
          double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
          bool visible = true;
          for (int c = 0; c < 8 && visible; ++c) {
            const auto pixel = projectors[v].project(
                low + size * Eigen::Vector3d(c & 1, (c >> 1) & 1, (c >> 2) & 1));
            if (!pixel)
              visible = false;
            else {
              x0 = std::min(x0, pixel->x());
              y0 = std::min(y0, pixel->y());
              x1 = std::max(x1, pixel->x());
              y1 = std::max(y1, pixel->y());
            }
          }
          if (!visible) continue;
          const int width = lost_sum[v].cols - 1, height = lost_sum[v].rows - 1;
          const int xa = std::clamp(static_cast<int>(std::floor(x0 + 0.5)), 0, width);
          const int ya = std::clamp(static_cast<int>(std::floor(y0 + 0.5)), 0, height);
          const int xb = std::clamp(static_cast<int>(std::floor(x1 + 0.5)) + 1, 0, width);
          const int yb = std::clamp(static_cast<int>(std::floor(y1 + 0.5)) + 1, 0, height);
          if (xb <= xa || yb <= ya) continue;
          const cv::Mat1i& sum = lost_sum[v];
          restore = sum(yb, xb) - sum(ya, xb) - sum(yb, xa) + sum(ya, xa) > 0;
        }
        if (restore)
          put_back[static_cast<std::size_t>(i) +
                   static_cast<std::size_t>(hull.nx) *
                       (static_cast<std::size_t>(j) + static_cast<std::size_t>(hull.ny) * k)] = 1;
      }
  });
  for (std::size_t p = 0; p < put_back.size(); ++p)
    if (put_back[p]) {
      result.occupancy.occupied[p] = true;
      ++result.stats.silhouette_kept;
    }
}

}  // namespace

DepthFusion fuseDepthMaps(const modeling::VoxelGrid& occupancy, const LeafLattice& lattice,
                          const std::vector<CarvingView>& views,
                          const std::vector<DepthMap>& depth_maps,
                          const DepthFusionOptions& options) {
  if (depth_maps.size() != views.size())
    throw CarvingError("depth fusion got " + std::to_string(depth_maps.size()) +
                       " depth maps for " + std::to_string(views.size()) + " views");
  for (std::size_t v = 0; v < views.size(); ++v)
    if (depth_maps[v].width != views[v].camera.width ||
        depth_maps[v].height != views[v].camera.height)
      throw CarvingError("view " + std::to_string(v) + ": its depth map does not match its camera");

  DepthFusion result{occupancy, {}};
  const double leaf = lattice.leaf_size;
  std::vector<Pinhole> pinholes;
  for (const CarvingView& view : views) pinholes.emplace_back(view.camera);

  // The depths another view confirms, a view to a job.
  const unsigned threads = threadCount(options.threads);
  std::vector<cv::Mat1f> consistent(views.size());
  std::vector<std::size_t> confirmed(views.size(), 0);
  forEachParallel(views.size(), threads, [&](std::size_t r) {
    const DepthMap& map = depth_maps[r];
    consistent[r] = cv::Mat1f(map.height, map.width, 0.0f);
    if (map.depths == 0) return;
    for (int y = 0; y < map.height; ++y)
      for (int x = 0; x < map.width; ++x) {
        const float depth = map.at(x, y);
        if (depth <= 0) continue;
        const Eigen::Vector3d X = pinholes[r].point(x, y, depth);
        int agree = 0;
        for (std::size_t s = 0; s < views.size() && agree < options.min_consistent_views; ++s) {
          if (s == r || depth_maps[s].depths == 0) continue;
          double z = 0;
          int u = 0, v = 0;
          if (!pinholes[s].project(X, z, u, v)) continue;
          const float other = depth_maps[s].at(u, v);
          const double tolerance = options.consistency_leaves * leaf + depth_maps[s].plane_spacing;
          if (other > 0 && std::abs(other - z) <= tolerance) ++agree;
        }
        if (agree >= options.min_consistent_views) {
          consistent[r](y, x) = depth;
          ++confirmed[r];
        }
      }
  });
  for (std::size_t r = 0; r < views.size(); ++r) {
    result.stats.depths += depth_maps[r].depths;
    result.stats.consistent_depths += confirmed[r];
    result.stats.views_with_depth += depth_maps[r].depths > 0;
  }

  // The nearest consistent depth over a leaf's footprint: a leaf is free along a ray only when it
  // lies in front of every surface its projection covers (a leaf on the rim of a hole covers
  // both the rim and the floor).
  std::vector<cv::Mat1f> nearest(views.size());
  for (std::size_t r = 0; r < views.size(); ++r) {
    cv::Mat1f depth = consistent[r].clone();
    double near = std::numeric_limits<double>::infinity();
    for (float& d : depth) {
      if (d > 0)
        near = std::min(near, static_cast<double>(d));
      else
        d = std::numeric_limits<float>::infinity();
    }
    if (!std::isfinite(near)) continue;
    const double focal = std::max(pinholes[r].K(0, 0), pinholes[r].K(1, 1));
    const int radius = static_cast<int>(std::ceil(focal * leaf * std::sqrt(3.0) / 2 / near));
    cv::erode(depth, nearest[r],
              cv::getStructuringElement(cv::MORPH_RECT, {2 * radius + 1, 2 * radius + 1}),
              cv::Point(-1, -1), 1, cv::BORDER_REPLICATE);
  }

  const double hit = logOdds(options.probability_hit), miss = logOdds(options.probability_miss);
  const auto& grid = occupancy;
  // Leaves the evidence says are free, a layer of leaves to a job.
  std::vector<std::uint8_t> free_evidence(grid.occupied.size(), 0);
  forEachParallel(static_cast<std::size_t>(grid.nz), threads, [&](std::size_t layer) {
    const int k = static_cast<int>(layer);
    for (int j = 0; j < grid.ny; ++j)
      for (int i = 0; i < grid.nx; ++i) {
        if (!grid.at(i, j, k)) continue;
        const Eigen::Vector3d centre = lattice.leafCentre(i, j, k);
        int hits = 0, misses = 0;
        for (std::size_t r = 0; r < views.size(); ++r) {
          if (nearest[r].empty()) continue;
          double z = 0;
          int x = 0, y = 0;
          if (!pinholes[r].project(centre, z, x, y)) continue;
          const double margin = options.free_margin_leaves * leaf + depth_maps[r].plane_spacing;
          const float in_front_of = nearest[r](y, x);
          const float surface = consistent[r](y, x);
          if (std::isfinite(in_front_of) && z < in_front_of - margin)
            ++misses;
          else if (surface > 0 && std::abs(z - surface) <= margin)
            ++hits;
        }
        if (misses >= options.min_free_views && hit * hits + miss * misses < 0)
          free_evidence[static_cast<std::size_t>(i) +
                        static_cast<std::size_t>(grid.nx) *
                            (static_cast<std::size_t>(j) + static_cast<std::size_t>(grid.ny) * k)] =
              1;
      }
  });

  // Space a camera saw through is connected to the cameras: a leaf is carved only when free
  // leaves join it to the space outside the hull (the empty leaves joined to the lattice's
  // border). A wrong depth deep inside the object would otherwise hollow it out, and an empty
  // leaf enclosed by the hull (a pixel hole in one silhouette) would seed a cavity no view sees.
  std::vector<bool> passable = grid.occupied;
  for (std::size_t p = 0; p < passable.size(); ++p) passable[p] = !passable[p] || free_evidence[p];
  const std::vector<bool> reached = modeling::reachableFromBorder(grid, passable);
  for (std::size_t p = 0; p < reached.size(); ++p)
    if (reached[p] && grid.occupied[p]) {
      result.occupancy.occupied[p] = false;
      ++result.stats.removed;
    }

  if (options.keep_silhouettes) keepSilhouettes(grid, views, threads, result);

  // Closing the model (a dilation, then an erosion, of its leaves by a cube) takes back the pits
  // narrower than the cube that single wrong depths dug into the surface; it adds back only
  // leaves of the hull.
  if (options.closing_leaves > 0) {
    std::vector<bool> closed = result.occupancy.occupied;
    cubeFilter(closed, grid.nx, grid.ny, grid.nz, options.closing_leaves, true);
    cubeFilter(closed, grid.nx, grid.ny, grid.nz, options.closing_leaves, false);
    for (std::size_t p = 0; p < closed.size(); ++p)
      if (closed[p] && grid.occupied[p] && !result.occupancy.occupied[p]) {
        result.occupancy.occupied[p] = true;
        ++result.stats.closed_back;
      }
  }

  // An object is connected: where the carving split a component of the hull, the largest part is
  // the object and the rest are fragments left between the rays (leaves that too few rays passed
  // to decide, surrounded by carved space). They go too, counted apart.
  const modeling::VoxelComponents hull_parts = modeling::labelVoxelComponents(grid);
  const modeling::VoxelComponents parts = modeling::labelVoxelComponents(result.occupancy);
  std::vector<int> largest_part(hull_parts.sizes.size(), -1);
  for (std::size_t p = 0; p < parts.label.size(); ++p) {
    const int part = parts.label[p];
    if (part < 0) continue;
    int& largest = largest_part[static_cast<std::size_t>(hull_parts.label[p])];
    if (largest < 0 || parts.sizes[static_cast<std::size_t>(part)] >
                           parts.sizes[static_cast<std::size_t>(largest)])
      largest = part;
  }
  for (std::size_t p = 0; p < parts.label.size(); ++p) {
    const int part = parts.label[p];
    if (part >= 0 && part != largest_part[static_cast<std::size_t>(hull_parts.label[p])]) {
      result.occupancy.occupied[p] = false;
      ++result.stats.fragments_removed;
    }
  }
  return result;
}

}  // namespace srps::carving
