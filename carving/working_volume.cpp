#include "carving/working_volume.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace srps::carving {

modeling::AlignedBox workingVolumeFromViews(const std::vector<CarvingView>& views) {
  checkCarvingViews(views);
  struct Cone {
    perception::ProjectionMatrix P;
    int x0, y0, x1, y1;  // silhouette bounding rectangle, pixels
    // Linear functions of the homogeneous point, positive on the cone's side.
    std::array<Eigen::Vector4d, 5> planes;
  };
  std::vector<Cone> cones;
  Eigen::Vector3d centres_min = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d centres_max = -centres_min;
  for (const auto& view : views) {
    centres_min = centres_min.cwiseMin(view.camera.world_T_camera.translation());
    centres_max = centres_max.cwiseMax(view.camera.world_T_camera.translation());
    const auto quality = perception::assessSilhouette(view.silhouette);
    if (quality.empty || quality.touches_border) continue;
    Cone cone{
        view.camera.projectionMatrix(), view.silhouette.width, view.silhouette.height, -1, -1, {}};
    for (int y = 0; y < view.silhouette.height; ++y)
      for (int x = 0; x < view.silhouette.width; ++x)
        if (view.silhouette.at(x, y)) {
          cone.x0 = std::min(cone.x0, x);
          cone.y0 = std::min(cone.y0, y);
          cone.x1 = std::max(cone.x1, x);
          cone.y1 = std::max(cone.y1, y);
        }
    const Eigen::Vector4d u = cone.P.row(0).transpose(), v = cone.P.row(1).transpose(),
                          w = cone.P.row(2).transpose();
    cone.planes = {w, u - (cone.x0 - 1) * w, (cone.x1 + 1) * w - u, v - (cone.y0 - 1) * w,
                   (cone.y1 + 1) * w - v};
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
            // The cone is the intersection of half-spaces through the camera centre: in front of
            // it, and inside each edge of the rectangle (one pixel grown). A cell wholly outside
            // one of them holds no point of the object; unlike a test on projected corners this
            // also settles cells that straddle the camera's principal plane.
            for (const auto& plane : cone.planes) {
              bool outside = true;
              for (int c = 0; c < 8 && outside; ++c) {
                const Eigen::Vector3d p((c & 1) ? b.x() : a.x(), (c & 2) ? b.y() : a.y(),
                                        (c & 4) ? b.z() : a.z());
                outside = plane.head<3>().dot(p) + plane[3] <= 0;
              }
              if (outside) {
                possible = false;
                break;
              }
            }
            if (!possible) break;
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

}  // namespace srps::carving
