#include "apps/srps/grasp_picture.hpp"

#include "modeling/geometry/mesh_measures.hpp"
#include "modeling/geometry/primitive_meshes.hpp"
#include "perception/camera.hpp"
#include "perception/image.hpp"
#include "perception/overlay_meshes.hpp"
#include "perception/overlay_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <deque>

namespace srps::app {
namespace {

constexpr int kTileWidth = 480, kTileHeight = 360;

// A camera looking at `target` from `direction`, far enough for a ball of `radius` to fit.
perception::Camera viewCamera(const Eigen::Vector3d& target, double radius) {
  const double half_fov = 0.42;  // rad, vertical
  const double focal = 0.5 * kTileHeight / std::tan(half_fov);
  perception::Camera camera;
  camera.width = kTileWidth;
  camera.height = kTileHeight;
  camera.K << focal, 0, 0.5 * (kTileWidth - 1), 0, focal, 0.5 * (kTileHeight - 1), 0, 0, 1;
  const Eigen::Vector3d forward = -Eigen::Vector3d(1.0, -1.3, 0.9).normalized();
  const Eigen::Vector3d eye = target - forward * (radius / std::sin(half_fov));
  // OpenCV axes: z forward, y down the image (against the world's up), x to the right.
  const Eigen::Vector3d down = (-Eigen::Vector3d::UnitZ() + forward.z() * forward).normalized();
  camera.world_T_camera.linear().col(0) = down.cross(forward);
  camera.world_T_camera.linear().col(1) = down;
  camera.world_T_camera.linear().col(2) = forward;
  camera.world_T_camera.translation() = eye;
  return camera;
}

perception::ColorImage drawGrasp(const modeling::Mesh& object, const modeling::HandModel& hand,
                                 const grasping::PlannedGrasp& planned, double mu) {
  std::deque<modeling::Mesh> meshes;  // stable addresses for the items
  std::vector<perception::OverlayItem> items;
  const auto add = [&](modeling::Mesh mesh, const Eigen::Isometry3d& pose, perception::Rgb colour, double alpha,
                       bool outline) {
    meshes.push_back(std::move(mesh));
    items.push_back({&meshes.back(), pose, colour, alpha, outline});
  };
  items.push_back({&object, Eigen::Isometry3d::Identity(), {205, 200, 190}, 1.0, true});

  const modeling::AlignedBox box = modeling::boundingBox(object);
  const double size = (box.max - box.min).norm();
  for (const grasping::Contact& contact : planned.grasp.contacts) {
    add(perception::makeContactMarker(contact.position, 0.015 * size), Eigen::Isometry3d::Identity(), {200, 30, 30},
        1.0, false);
    add(perception::makeFrictionCone(contact.position, contact.normal, mu, 0.12 * size), Eigen::Isometry3d::Identity(),
        {240, 200, 40}, 0.55, true);
  }
  const modeling::HandBodies bodies = hand.bodies(planned.hand.world_T_palm, planned.hand.configuration);
  add(modeling::makeBox(-bodies.palm.half_extents, bodies.palm.half_extents), bodies.palm.world_T_box, {60, 90, 200},
      0.45, true);
  for (const auto& phalanx : bodies.phalanges)
    add(perception::makeCapsule(phalanx.capsule.a, phalanx.capsule.b, phalanx.capsule.radius),
        Eigen::Isometry3d::Identity(), {60, 90, 200}, 0.45, true);
  for (const auto& tip : bodies.fingertips)
    add(perception::makeContactMarker(tip.sphere.centre, tip.sphere.radius), Eigen::Isometry3d::Identity(),
        {60, 90, 200}, 0.45, true);

  // Frame the object and the hand together.
  Eigen::Vector3d lo = box.min, hi = box.max;
  const auto include = [&](const Eigen::Vector3d& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  };
  for (const auto& phalanx : bodies.phalanges) include(phalanx.capsule.b);
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3d sign(corner & 1 ? 1 : -1, corner & 2 ? 1 : -1, corner & 4 ? 1 : -1);
    include(bodies.palm.world_T_box * sign.cwiseProduct(bodies.palm.half_extents));
  }
  const Eigen::Vector3d centre = 0.5 * (lo + hi);
  const double radius = 0.45 * (hi - lo).norm();
  const perception::ColorImage background(kTileWidth, kTileHeight, 235);
  return perception::renderOverlay(background, viewCamera(centre, radius), items).image;
}

}  // namespace

void writeGraspPicture(const std::filesystem::path& path, const modeling::Mesh& object, const modeling::HandModel& hand,
                       const std::vector<grasping::PlannedGrasp>& grasps, double mu) {
  const int tiles = static_cast<int>(std::min<std::size_t>(std::max<std::size_t>(grasps.size(), 1), 4));
  const int columns = tiles == 1 ? 1 : 2, rows = (tiles + 1) / 2;
  perception::ColorImage sheet(columns * kTileWidth, rows * kTileHeight, 235);
  for (int t = 0; t < static_cast<int>(grasps.size()) && t < tiles; ++t) {
    const perception::ColorImage tile = drawGrasp(object, hand, grasps[static_cast<std::size_t>(t)], mu);
    const int x0 = (t % columns) * kTileWidth, y0 = (t / columns) * kTileHeight;
    for (int y = 0; y < kTileHeight; ++y)
      std::copy_n(tile.pixel(0, y), 3 * kTileWidth, sheet.pixel(x0, y0 + y));
  }
  perception::saveImage(sheet, path);
}

}  // namespace srps::app
