#include "carving/photo_hull.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>

namespace srps::carving {

namespace {

struct SweepView {
  const CarvingView* view;
  const perception::ColorImage* colour;
  perception::ProjectionMatrix P;
  Eigen::Vector3d centre;
  std::vector<std::uint8_t> covered;  // the item buffer: pixels hidden behind kept leaves
};

// Whether the ray from the leaf's centre towards the camera meets another occupied leaf before it
// leaves the leaf's layer: the item buffer only knows the layers swept before, and a grazing ray
// can cross its neighbours in the same layer.
bool hiddenInLayer(const modeling::VoxelGrid& grid, const LeafLattice& lattice,
                   const std::array<int, 3>& leaf, int axis, const Eigen::Vector3d& to_camera) {
  const Eigen::Vector3d direction = to_camera.normalized();
  const double along = std::abs(direction[axis]);
  const double h = 0.5 * lattice.leaf_size;
  const double length = along > 1e-12 ? h / along : 1e300;  // to the layer's face
  const double step = 0.25 * lattice.leaf_size;
  const Eigen::Vector3d start = lattice.leafCentre(leaf[0], leaf[1], leaf[2]);
  for (int s = 1; s * step < length && s < 256; ++s) {
    const Eigen::Vector3d q =
        (start + s * step * direction - lattice.box().min) / lattice.leaf_size;
    const int i = static_cast<int>(std::floor(q.x())), j = static_cast<int>(std::floor(q.y())),
              k = static_cast<int>(std::floor(q.z()));
    if (i == leaf[0] && j == leaf[1] && k == leaf[2]) continue;
    if (grid.at(i, j, k)) return true;
  }
  return false;
}

}  // namespace

PhotoHull carvePhotoHull(const modeling::VoxelGrid& occupancy, const LeafLattice& lattice,
                         const std::vector<CarvingView>& views,
                         const std::vector<perception::ColorImage>& colours,
                         const PhotoHullOptions& options) {
  if (colours.size() != views.size())
    throw CarvingError("photo hull: " + std::to_string(colours.size()) + " colour images for " +
                       std::to_string(views.size()) + " views");
  for (std::size_t v = 0; v < views.size(); ++v)
    if (colours[v].width != views[v].camera.width || colours[v].height != views[v].camera.height ||
        colours[v].bgr.size() != static_cast<std::size_t>(colours[v].width) * colours[v].height * 3)
      throw CarvingError("photo hull: the colour image of view " + std::to_string(v) +
                         " does not match its camera");
  if (occupancy.nx != lattice.count.x() || occupancy.ny != lattice.count.y() ||
      occupancy.nz != lattice.count.z())
    throw CarvingError("photo hull: the occupancy grid does not match the lattice");

  PhotoHull result{occupancy, {}};
  modeling::VoxelGrid& grid = result.occupancy;
  std::vector<SweepView> sweep_views;
  for (std::size_t v = 0; v < views.size(); ++v)
    sweep_views.push_back({&views[v],
                           &colours[v],
                           views[v].camera.projectionMatrix(),
                           views[v].camera.world_T_camera.translation(),
                           {}});
  const double h = 0.5 * lattice.leaf_size;
  const int r = std::max(0, options.sample_radius_px);
  const double cos_max_angle = std::cos(options.max_view_angle);

  for (int pass = 0; pass < options.max_passes; ++pass) {
    std::size_t removed_in_pass = 0;
    for (int axis = 0; axis < 3; ++axis)
      for (const int step : {1, -1}) {
        ++result.stats.sweeps;
        for (auto& sv : sweep_views)
          sv.covered.assign(
              static_cast<std::size_t>(sv.view->camera.width) * sv.view->camera.height, 0);
        const int n = lattice.count[axis];
        const int u = (axis + 1) % 3, w = (axis + 2) % 3;
        for (int s = 0; s < n; ++s) {
          const int layer = step > 0 ? s : n - 1 - s;
          std::vector<std::pair<Eigen::Vector3d, std::vector<int>>>
              kept;  // centre, views it hides the later planes from
          // Decided on the layer as it was when the sweep reached it, applied after: a removal does
          // not expose its neighbours in the same layer to views the layer's own leaves still hide.
          std::vector<std::array<int, 3>> removals;
          for (int b = 0; b < lattice.count[w]; ++b)
            for (int a = 0; a < lattice.count[u]; ++a) {
              std::array<int, 3> idx{};
              idx[axis] = layer;
              idx[u] = a;
              idx[w] = b;
              if (!grid.onSurface(idx[0], idx[1], idx[2])) continue;
              const Eigen::Vector3d centre = lattice.leafCentre(idx[0], idx[1], idx[2]);
              // Outward normal of the leaf's exposed faces: views that graze them would see, at the
              // centre's pixel, surface points far from the leaf.
              const int i0 = idx[0], j0 = idx[1], k0 = idx[2];
              const Eigen::Vector3d normal =
                  Eigen::Vector3d(!grid.at(i0 + 1, j0, k0) - !grid.at(i0 - 1, j0, k0),
                                  !grid.at(i0, j0 + 1, k0) - !grid.at(i0, j0 - 1, k0),
                                  !grid.at(i0, j0, k0 + 1) - !grid.at(i0, j0, k0 - 1));
              const double normal_length = normal.norm();
              const double front = step > 0 ? centre[axis] - h : centre[axis] + h;
              // A kept leaf hides what lies behind it from every camera behind the plane, also from
              // those that do not judge it (grazing its faces, or hidden in its layer).
              std::vector<int> hides_from;
              std::size_t seen = 0;
              Eigen::Vector3d sum = Eigen::Vector3d::Zero(), sum2 = Eigen::Vector3d::Zero();
              for (std::size_t v = 0; v < sweep_views.size(); ++v) {
                const auto& sv = sweep_views[v];
                // Cameras behind the plane only: the leaves beyond it cannot hide this one from
                // them.
                if (step > 0 ? !(sv.centre[axis] < front) : !(sv.centre[axis] > front)) continue;
                hides_from.push_back(static_cast<int>(v));
                const Eigen::Vector3d to_camera = sv.centre - centre;
                if (normal_length > 0 &&
                    normal.dot(to_camera) < cos_max_angle * normal_length * to_camera.norm())
                  continue;
                const Eigen::Vector3d p = sv.P.leftCols<3>() * centre + sv.P.col(3);
                if (!(p.z() > 0)) continue;
                if (hiddenInLayer(grid, lattice, idx, axis, to_camera)) continue;
                const int x = static_cast<int>(std::floor(p.x() / p.z() + 0.5));
                const int y = static_cast<int>(std::floor(p.y() / p.z() + 0.5));
                const int width = sv.view->camera.width, height = sv.view->camera.height;
                if (x < r || y < r || x >= width - r || y >= height - r) continue;
                const std::size_t pixel = static_cast<std::size_t>(y) * width + x;
                if (sv.covered[pixel] || !sv.view->silhouette.pixels[pixel]) continue;
                Eigen::Vector3d mean = Eigen::Vector3d::Zero();
                for (int dy = -r; dy <= r; ++dy)
                  for (int dx = -r; dx <= r; ++dx) {
                    const std::uint8_t* bgr =
                        &sv.colour->bgr[3 * (static_cast<std::size_t>(y + dy) * width + x + dx)];
                    mean += Eigen::Vector3d(bgr[2], bgr[1], bgr[0]);
                  }
                mean /= (2 * r + 1) * (2 * r + 1);
                sum += mean;
                sum2 += mean.cwiseProduct(mean);
                ++seen;
              }
              if (static_cast<int>(seen) >= options.min_views) {
                ++result.stats.checked;
                const double count = static_cast<double>(seen);
                const Eigen::Vector3d variance =
                    (sum2 / count - (sum / count).cwiseProduct(sum / count)).cwiseMax(0.0);
                if (std::sqrt(variance.mean()) > options.max_std_dev) {
                  removals.push_back(idx);
                  continue;
                }
              }
              kept.emplace_back(centre, std::move(hides_from));
            }
          for (const auto& leaf : removals) grid.set(leaf[0], leaf[1], leaf[2], false);
          result.stats.removed += removals.size();
          removed_in_pass += removals.size();
          // The plane's kept surface leaves hide what lies behind them, for the later planes.
          for (const auto& [centre, hidden_views] : kept)
            for (const int v : hidden_views) {
              auto& sv = sweep_views[static_cast<std::size_t>(v)];
              double umin = 1e300, umax = -1e300, vmin = 1e300, vmax = -1e300;
              bool behind = false;
              for (int c = 0; c < 8; ++c) {
                const Eigen::Vector3d corner =
                    centre +
                    h * Eigen::Vector3d((c & 1) ? 1 : -1, (c & 2) ? 1 : -1, (c & 4) ? 1 : -1);
                const Eigen::Vector3d p = sv.P.leftCols<3>() * corner + sv.P.col(3);
                if (!(p.z() > 0)) {
                  behind = true;
                  break;
                }
                umin = std::min(umin, p.x() / p.z());
                umax = std::max(umax, p.x() / p.z());
                vmin = std::min(vmin, p.y() / p.z());
                vmax = std::max(vmax, p.y() / p.z());
              }
              if (behind) continue;
              const int width = sv.view->camera.width, height = sv.view->camera.height;
              const int x0 = std::max(0, static_cast<int>(std::floor(umin + 0.5)));
              const int x1 = std::min(width - 1, static_cast<int>(std::floor(umax + 0.5)));
              const int y0 = std::max(0, static_cast<int>(std::floor(vmin + 0.5)));
              const int y1 = std::min(height - 1, static_cast<int>(std::floor(vmax + 0.5)));
              for (int y = y0; y <= y1; ++y)
                std::fill(sv.covered.begin() +
                              static_cast<std::ptrdiff_t>(static_cast<std::size_t>(y) * width + x0),
                          sv.covered.begin() + static_cast<std::ptrdiff_t>(
                                                   static_cast<std::size_t>(y) * width + x1 + 1),
                          1);
            }
        }
      }
    ++result.stats.passes;
    if (removed_in_pass == 0) break;
  }
  return result;
}

}  // namespace srps::carving
