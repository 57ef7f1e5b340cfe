#pragma once

#include "modeling/geometry/mesh.hpp"
#include "modeling/robots/robot_model.hpp"
#include "modeling/world/scene.hpp"
#include "perception/overlay_renderer.hpp"

#include <Eigen/Geometry>

#include <deque>
#include <vector>

namespace srps::app {

// What `srps overlay --scene` draws over a photograph: the scene's support, obstacles and
// objects and the robot, as meshes with colours (the items point into `meshes`).
struct SceneDrawing {
  std::deque<modeling::Mesh> meshes;
  std::vector<perception::OverlayItem> items;
};

// The support box (a half-space table is not drawn), the obstacles and the objects, each object
// at `object_poses[i]` (its scene pose when the list is shorter).
void drawScene(const modeling::Scene& scene, const std::vector<Eigen::Isometry3d>& object_poses,
               double alpha, SceneDrawing& drawing);

// The arm's link capsules, the palm, phalanges and fingertips at a configuration.
void drawRobot(const modeling::RobotModel& robot, const modeling::PumaJoints& arm,
               const modeling::HandConfiguration& hand, double alpha, SceneDrawing& drawing);

}  // namespace srps::app
