#include "apps/srps/grasp_picture.hpp"

#include "apps/srps/scene_drawing.hpp"

#include "modeling/geometry/mesh_measures.hpp"
#include "modeling/geometry/primitive_meshes.hpp"
#include "modeling/number_text.hpp"
#include "perception/camera.hpp"
#include "perception/image.hpp"
#include "perception/overlay_meshes.hpp"
#include "perception/overlay_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <string>

namespace srps::app {
namespace {

constexpr int kTileWidth = 480, kTileHeight = 360, kLegendHeight = 64;
constexpr double kHalfFov = 0.42;  // rad, vertical

const perception::Rgb kContactColour{200, 30, 30}, kConeColour{240, 200, 40},
    kHandColour{60, 90, 200};

// A camera looking at `target` from `direction`, far enough for a ball of `radius` to fit.
perception::Camera viewCamera(const Eigen::Vector3d& target, double radius) {
  const double half_fov = kHalfFov;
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
                                 const grasping::PlannedGrasp& planned, double mu,
                                 const GraspPictureContext& context, std::size_t rank) {
  std::deque<modeling::Mesh> meshes;  // stable addresses for the items
  std::vector<perception::OverlayItem> items;
  const auto add = [&](modeling::Mesh mesh, const Eigen::Isometry3d& pose, perception::Rgb colour,
                       double alpha, bool outline) {
    meshes.push_back(std::move(mesh));
    items.push_back({&meshes.back(), pose, colour, alpha, outline});
  };
  items.push_back({&object, Eigen::Isometry3d::Identity(), {205, 200, 190}, 1.0, true});

  const modeling::AlignedBox box = modeling::boundingBox(object);
  const double size = (box.max - box.min).norm();
  for (const grasping::Contact& contact : planned.grasp.contacts) {
    // Large enough to see beside the hand: the view is framed on the hand and the object together.
    add(perception::makeContactMarker(contact.position, 0.03 * size), Eigen::Isometry3d::Identity(),
        kContactColour, 1.0, false);
    add(perception::makeFrictionCone(contact.position, contact.normal, mu, 0.3 * size),
        Eigen::Isometry3d::Identity(), kConeColour, 0.55, true);
  }
  const modeling::HandBodies bodies =
      hand.bodies(planned.hand.world_T_palm, planned.hand.configuration);
  add(modeling::makeBox(-bodies.palm.half_extents, bodies.palm.half_extents),
      bodies.palm.world_T_box, kHandColour, 0.45, true);
  for (const auto& phalanx : bodies.phalanges)
    add(perception::makeCapsule(phalanx.capsule.a, phalanx.capsule.b, phalanx.capsule.radius),
        Eigen::Isometry3d::Identity(), kHandColour, 0.45, true);
  for (const auto& tip : bodies.fingertips)
    add(perception::makeContactMarker(tip.sphere.centre, tip.sphere.radius),
        Eigen::Isometry3d::Identity(), kHandColour, 0.45, true);
  // What the plan was made against: the scene's support and obstacles, or a support plane.
  SceneDrawing surroundings;
  if (context.scene) {
    modeling::Scene fixed_bodies = *context.scene;
    fixed_bodies.objects.clear();
    drawScene(fixed_bodies, {}, 0.35, surroundings);
  } else if (context.support_z) {
    const Eigen::Vector3d middle = 0.5 * (box.min + box.max);
    surroundings.meshes.push_back(modeling::makeBox(
        Eigen::Vector3d(middle.x() - size, middle.y() - size, *context.support_z - 0.004),
        Eigen::Vector3d(middle.x() + size, middle.y() + size, *context.support_z)));
    surroundings.items.push_back(
        {&surroundings.meshes.back(), Eigen::Isometry3d::Identity(), {150, 120, 90}, 0.35, true});
  }
  items.insert(items.end(), surroundings.items.begin(), surroundings.items.end());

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
  perception::ColorImage tile =
      perception::renderOverlay(background, viewCamera(centre, radius), items).image;

  // The caption, and a 2 cm scale bar at the depth of the framed centre.
  perception::fillRect(tile, 0, 0, kTileWidth - 1, 44, 255, 255, 255, 0.75);
  perception::drawText(tile, 8, 19,
                       "rank " + std::to_string(rank) + "   " + grasping::toString(planned.type) +
                           "   epsilon " + modeling::fixedDecimals(planned.quality.epsilon, 4),
                       13, 20, 20, 20);
  perception::drawText(
      tile, 8, 38,
      "clearance " + modeling::fixedDecimals(1000.0 * planned.hand.min_clearance, 1) + " mm", 11,
      60, 60, 60);
  const double focal = 0.5 * kTileHeight / std::tan(kHalfFov);
  const double depth = radius / std::sin(kHalfFov);
  const int bar = static_cast<int>(std::lround(focal * 0.02 / depth));
  const int x1 = kTileWidth - 12, x0 = x1 - bar, y = kTileHeight - 14;
  perception::fillRect(tile, x0, y - 3, x1, y, 20, 20, 20);
  perception::drawText(tile, x0 - perception::textWidth("2 cm", 11) - 6, y, "2 cm", 11, 20, 20, 20);
  return tile;
}

// The colours and what the grasps were planned against, in a band under the tiles.
void drawLegend(perception::ColorImage& sheet, int top, double mu,
                const GraspPictureContext& context) {
  perception::fillRect(sheet, 0, top, sheet.width - 1, sheet.height - 1, 255, 255, 255);
  int x = 10;
  const auto swatch = [&](const perception::Rgb& colour, const std::string& label) {
    perception::fillRect(sheet, x, top + 10, x + 14, top + 24, colour.r, colour.g, colour.b);
    perception::drawText(sheet, x + 20, top + 23, label, 12, 30, 30, 30);
    x += 20 + perception::textWidth(label, 12) + 22;
  };
  swatch(kContactColour, "contact");
  swatch(kConeColour, "friction cone, mu " + modeling::fixedDecimals(mu, 2));
  swatch(kHandColour, "hand");
  std::string against = "planned in free space";
  if (context.scene) {
    against = "against: ";
    against +=
        context.scene->support
            ? "support z = " + modeling::fixedDecimals(context.scene->support->height, 3) + " m"
            : "no support";
    against += ", " + std::to_string(context.scene->obstacles.size()) + " obstacles (brown, grey)";
  } else if (context.support_z) {
    against = "against: support plane z = " + modeling::fixedDecimals(*context.support_z, 3) +
              " m (brown)";
  }
  perception::drawText(sheet, 10, top + 50, against, 12, 30, 30, 30);
}

}  // namespace

perception::ColorImage drawGraspPicture(const modeling::Mesh& object,
                                        const modeling::HandModel& hand,
                                        const std::vector<grasping::PlannedGrasp>& grasps,
                                        double mu, const GraspPictureContext& context) {
  const int tiles =
      static_cast<int>(std::min<std::size_t>(std::max<std::size_t>(grasps.size(), 1), 4));
  const int columns = tiles == 1 ? 1 : 2, rows = (tiles + 1) / 2;
  perception::ColorImage sheet(columns * kTileWidth, rows * kTileHeight + kLegendHeight, 235);
  drawLegend(sheet, rows * kTileHeight, mu, context);
  for (int t = 0; t < static_cast<int>(grasps.size()) && t < tiles; ++t) {
    const perception::ColorImage tile =
        drawGrasp(object, hand, grasps[static_cast<std::size_t>(t)], mu, context,
                  context.first_rank + static_cast<std::size_t>(t));
    const int x0 = (t % columns) * kTileWidth, y0 = (t / columns) * kTileHeight;
    for (int y = 0; y < kTileHeight; ++y)
      std::copy_n(tile.pixel(0, y), 3 * kTileWidth, sheet.pixel(x0, y0 + y));
  }
  return sheet;
}

void writeGraspPicture(const std::filesystem::path& path, const modeling::Mesh& object,
                       const modeling::HandModel& hand,
                       const std::vector<grasping::PlannedGrasp>& grasps, double mu,
                       const GraspPictureContext& context) {
  perception::saveImage(drawGraspPicture(object, hand, grasps, mu, context), path);
}

}  // namespace srps::app
