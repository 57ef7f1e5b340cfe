#pragma once

#include "modeling/geometry/mesh.hpp"
#include "modeling/geometry/shapes.hpp"
#include "modeling/world/collision_world.hpp"

#include <Eigen/Geometry>

#include <filesystem>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace srps::modeling {

// A triangle mesh placed in the world (its vertices are in its own frame).
struct PlacedMesh {
  Mesh mesh;
  Eigen::Isometry3d world_T_mesh = Eigen::Isometry3d::Identity();
};

// The surface things rest on: a half-space (an endless floor or table top) or a box (a table
// of finite size). Its top plane is up·x = height in either case.
struct Support {
  std::string name = "table";
  std::variant<HalfSpace, OrientedBox> shape;
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();  // unit, the plane's outward normal
  double height = 0.0;                            // m, the plane's offset along `up`
};

// A fixed body the robot must not touch.
struct Obstacle {
  std::string name;
  std::variant<OrientedBox, Cylinder, PlacedMesh> shape;
};

// The paper's orientation constraint on a held object (§3): while the hand holds it, the
// object's `axis` (its own frame, unit) stays within `max_angle` of the world's up, so that a
// cup of coffee or an open bottle is carried upright.
struct OrientationConstraint {
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  double max_angle = 0.0;  // rad
};

// An object the hand may grasp: the paper's extended polygonal model (§2, §3) — a mesh with its
// friction coefficient, mass, centre of gravity, the contact material of eq. (2) and the faces
// that may be touched. The mesh is in the object's own frame; world_T_object places it (and is
// the frame `FRAME f = OBJECT name` pushes).
struct SceneObject {
  std::string name;
  Mesh mesh;
  std::string mesh_source;  // the file it came from, or "box" for a generated one
  Eigen::Isometry3d world_T_object = Eigen::Isometry3d::Identity();
  double mu = 0.5;
  double mass = 0.1;                                            // kg
  Eigen::Vector3d centre_of_gravity = Eigen::Vector3d::Zero();  // object frame, m
  double stiffness = 2000.0;                                    // Kc of eq. (2), N/m^0.5
  double damping = 0.0;                                         // Bc of eq. (2), N·s/m^1.5
  std::vector<bool> touchable;  // per triangle; all true when the file says `all`
  std::optional<OrientationConstraint> orientation_constraint;
};

// A camera of the scene, by name: its calibration file (the perception module reads it).
struct SceneCamera {
  std::string name;
  std::filesystem::path file;
};

// The world the SRPS simulator runs in (DESIGN.md: objects, obstacles, support, robot base,
// cameras). World z is up; gravity is −9.81 m/s² along it.
struct Scene {
  std::string source;  // the scene file
  std::optional<Support> support;
  std::vector<Obstacle> obstacles;
  std::vector<SceneObject> objects;
  Eigen::Isometry3d world_T_base = Eigen::Isometry3d::Identity();
  std::filesystem::path robot_file;
  std::filesystem::path hand_file;
  std::vector<SceneCamera> cameras;

  const SceneObject* findObject(const std::string& name) const;  // case-insensitive
};

// Indices of a scene's bodies in the collision world built from it.
struct SceneBodies {
  std::optional<std::size_t> support;
  std::vector<std::size_t> obstacles;
  std::vector<std::size_t> objects;  // same order as Scene::objects
};

// Adds the support, the obstacles and the objects (at their poses) to `world`.
SceneBodies addToCollisionWorld(const Scene& scene, CollisionWorld& world);

}  // namespace srps::modeling
