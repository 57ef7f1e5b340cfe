#include "carving/surface_colours.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace srps::carving {

namespace {

struct SurfaceLeaf {
  std::size_t index;
  Eigen::Vector3d centre;
  Eigen::Vector3d outward;  // sum of the exposed faces' normals; zero when they cancel
};

std::vector<SurfaceLeaf> surfaceLeaves(const modeling::VoxelGrid& g, const LeafLattice& lattice) {
  std::vector<SurfaceLeaf> leaves;
  std::size_t index = 0;
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i, ++index) {
        if (!g.occupied[index]) continue;
        const Eigen::Vector3d outward(!g.at(i + 1, j, k) - !g.at(i - 1, j, k),
                                      !g.at(i, j + 1, k) - !g.at(i, j - 1, k),
                                      !g.at(i, j, k + 1) - !g.at(i, j, k - 1));
        if (g.onSurface(i, j, k)) leaves.push_back({index, lattice.leafCentre(i, j, k), outward});
      }
  return leaves;
}

// Where a leaf centre lands in a view: its pixel and depth along the optical axis.
struct Projected {
  int x, y;
  double depth;
};

// `camera_T_world` and `projector` are the camera's, made once per view rather than once per leaf.
std::optional<Projected> projectCentre(const perception::Camera& camera,
                                       const perception::CameraProjector& projector,
                                       const Eigen::Isometry3d& camera_T_world,
                                       const Eigen::Vector3d& centre) {
  const double depth = (camera_T_world * centre).z();
  if (!(depth > 0)) return std::nullopt;
  const auto pixel = projector.project(centre);
  // inImage: the pixel the centre rounds to lies on the image.
  if (!pixel || !camera.inImage(*pixel)) return std::nullopt;
  return Projected{static_cast<int>(std::floor(pixel->x() + 0.5)),
                   static_cast<int>(std::floor(pixel->y() + 0.5)), depth};
}

}  // namespace

std::vector<LeafColour> surfaceColours(const modeling::VoxelGrid& occupancy,
                                       const LeafLattice& lattice,
                                       const std::vector<CarvingView>& views,
                                       const std::vector<perception::ColorImage>& colours) {
  std::vector<LeafColour> out;
  if (colours.size() != views.size()) return out;
  const std::vector<SurfaceLeaf> leaves = surfaceLeaves(occupancy, lattice);
  std::vector<Eigen::Vector3d> sums(leaves.size(), Eigen::Vector3d::Zero());
  std::vector<std::vector<std::uint16_t>> seen(leaves.size());
  const double diagonal = std::sqrt(3.0) * lattice.leaf_size;
  std::vector<float> depth;
  std::vector<std::optional<Projected>> where(leaves.size());
  for (std::size_t v = 0; v < views.size(); ++v) {
    const auto& camera = views[v].camera;
    const auto& image = colours[v];
    if (image.width != camera.width || image.height != camera.height) continue;
    depth.assign(static_cast<std::size_t>(camera.width) * camera.height,
                 std::numeric_limits<float>::infinity());
    // Every surface leaf hides what lies behind its footprint: a square of its projected
    // half-diagonal around its centre's pixel.
    const double focal = std::max(camera.K(0, 0), camera.K(1, 1));
    const Eigen::Isometry3d camera_T_world = camera.cameraTWorld();
    const perception::CameraProjector projector(camera);
    for (std::size_t l = 0; l < leaves.size(); ++l) {
      where[l] = projectCentre(camera, projector, camera_T_world, leaves[l].centre);
      if (!where[l]) continue;
      const int r = static_cast<int>(std::ceil(0.5 * diagonal * focal / where[l]->depth));
      const int x0 = std::max(where[l]->x - r, 0), x1 = std::min(where[l]->x + r, camera.width - 1);
      const int y0 = std::max(where[l]->y - r, 0),
                y1 = std::min(where[l]->y + r, camera.height - 1);
      const float d = static_cast<float>(where[l]->depth);
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
          float& slot = depth[static_cast<std::size_t>(y) * camera.width + x];
          slot = std::min(slot, d);
        }
    }
    const Eigen::Vector3d eye = camera.world_T_camera.translation();
    for (std::size_t l = 0; l < leaves.size(); ++l) {
      if (!where[l]) continue;
      const SurfaceLeaf& leaf = leaves[l];
      if (leaf.outward.squaredNorm() > 0 && leaf.outward.dot(eye - leaf.centre) <= 0) continue;
      const std::size_t pixel = static_cast<std::size_t>(where[l]->y) * camera.width + where[l]->x;
      if (where[l]->depth > depth[pixel] + diagonal) continue;  // another part is in front
      const std::uint8_t* bgr = &image.bgr[3 * pixel];
      sums[l] += Eigen::Vector3d(bgr[2], bgr[1], bgr[0]);
      seen[l].push_back(static_cast<std::uint16_t>(v));
    }
  }
  for (std::size_t l = 0; l < leaves.size(); ++l) {
    if (seen[l].empty()) continue;
    const Eigen::Vector3d mean = sums[l] / static_cast<double>(seen[l].size());
    out.push_back({leaves[l].index,
                   {static_cast<std::uint8_t>(std::lround(mean.x())),
                    static_cast<std::uint8_t>(std::lround(mean.y())),
                    static_cast<std::uint8_t>(std::lround(mean.z()))},
                   std::move(seen[l])});
  }
  return out;
}

}  // namespace srps::carving
