#pragma once

#include "modeling/geometry/mesh.hpp"
#include "modeling/robots/robot_model.hpp"
#include "modeling/world/scene.hpp"

#include <string>
#include <utility>
#include <vector>

namespace srps::modeling {

// Joint speeds a URDF's <limit> elements carry (rad/s). The robot descriptions hold no torques,
// so every effort limit is written as 0 (unknown).
struct UrdfJointSpeeds {
  double arm = 1.0;
  double finger = 1.0;
};

// A URDF robot description (ROS's Unified Robot Description Format, read by rviz, MoveIt,
// PyBullet and Gazebo) and the mesh files it refers to.
struct UrdfDocument {
  std::string xml;
  // Paths relative to the URDF file ("meshes/0_<obstacle>.obj"), each with its mesh in its own
  // frame (the <origin> of the geometry places it).
  std::vector<std::pair<std::string, Mesh>> meshes;
  std::size_t links = 0;
  std::size_t joints = 0;
};

// The robot as URDF: a fixed `world` link, the arm's base at world_T_base, one revolute joint
// per DH joint (named after it, axis z, limits of the description), the palm fixed on the flange
// and per finger an abduction joint (axis x) and three flexion joints (axis y), as in
// HandModel. Link frames are the DH frames turned by their joint: link i's frame is frame i−1
// rotated by θ_i about z, so that each joint's origin carries the previous link's d, a and α.
//
// Collision (and visual) geometry is the simulator's: each capsule of RobotModel::bodies
// becomes a cylinder with a sphere at each end (URDF has no capsule), the fingertips spheres,
// the palm a box. With a scene, its fixed bodies hang from `world` by fixed joints, each its own
// link (support_<name>, obstacle_<name>): the support (a box, or a half-space as a 20 m square slab
// 0.1 m thick below its plane, URDF having no planes) and the obstacles (box, cylinder, or mesh in
// meshes/). The objects are not part of it: they move.
UrdfDocument robotUrdf(const RobotModel& robot, const Scene* scene = nullptr,
                       const UrdfJointSpeeds& speeds = {});

}  // namespace srps::modeling
