#include "apps/srps/scene_drawing.hpp"

#include "modeling/geometry/primitive_meshes.hpp"
#include "perception/overlay_meshes.hpp"

#include <variant>

namespace srps::app {
namespace {

void add(SceneDrawing& drawing, modeling::Mesh mesh, const Eigen::Isometry3d& world_T_mesh,
         perception::Rgb colour, double alpha) {
  drawing.meshes.push_back(std::move(mesh));
  drawing.items.push_back({&drawing.meshes.back(), world_T_mesh, colour, alpha, true});
}

void addBox(SceneDrawing& drawing, const modeling::OrientedBox& box, perception::Rgb colour,
            double alpha) {
  add(drawing, modeling::makeBox(-box.half_extents, box.half_extents), box.world_T_box, colour,
      alpha);
}

}  // namespace

void drawScene(const modeling::Scene& scene, const std::vector<Eigen::Isometry3d>& object_poses,
               double alpha, SceneDrawing& drawing) {
  const perception::Rgb support_colour{150, 120, 90}, obstacle_colour{140, 140, 150},
      object_colour{255, 150, 30};
  if (scene.support)
    if (const auto* box = std::get_if<modeling::OrientedBox>(&scene.support->shape))
      addBox(drawing, *box, support_colour, alpha);
  for (const modeling::Obstacle& obstacle : scene.obstacles) {
    if (const auto* box = std::get_if<modeling::OrientedBox>(&obstacle.shape)) {
      addBox(drawing, *box, obstacle_colour, alpha);
    } else if (const auto* cylinder = std::get_if<modeling::Cylinder>(&obstacle.shape)) {
      add(drawing, perception::makeCylinder(cylinder->radius, cylinder->length),
          cylinder->world_T_cylinder, obstacle_colour, alpha);
    } else {
      const auto& placed = std::get<modeling::PlacedMesh>(obstacle.shape);
      add(drawing, placed.mesh, placed.world_T_mesh, obstacle_colour, alpha);
    }
  }
  for (std::size_t i = 0; i < scene.objects.size(); ++i)
    add(drawing, scene.objects[i].mesh,
        i < object_poses.size() ? object_poses[i] : scene.objects[i].world_T_object, object_colour,
        alpha);
}

void drawRobot(const modeling::RobotModel& robot, const modeling::PumaJoints& arm,
               const modeling::HandConfiguration& hand, double alpha, SceneDrawing& drawing) {
  const perception::Rgb arm_colour{230, 230, 235}, hand_colour{60, 90, 200};
  for (const modeling::RobotBody& body : robot.bodies(arm, hand)) {
    const perception::Rgb colour =
        body.link == modeling::RobotModel::kHandLink ? hand_colour : arm_colour;
    if (const auto* capsule = std::get_if<modeling::Capsule>(&body.shape)) {
      add(drawing, perception::makeCapsule(capsule->a, capsule->b, capsule->radius),
          Eigen::Isometry3d::Identity(), colour, alpha);
    } else if (const auto* sphere = std::get_if<modeling::Sphere>(&body.shape)) {
      add(drawing, perception::makeContactMarker(sphere->centre, sphere->radius),
          Eigen::Isometry3d::Identity(), colour, alpha);
    } else {
      addBox(drawing, std::get<modeling::OrientedBox>(body.shape), colour, alpha);
    }
  }
}

}  // namespace srps::app
