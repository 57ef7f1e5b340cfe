#pragma once

#include "grasping/planning/grasp_planner.hpp"
#include "modeling/geometry/fingertip_contact.hpp"
#include "modeling/geometry/hole_filling.hpp"
#include "modeling/geometry/mesh.hpp"
#include "modeling/robots/hand_model.hpp"
#include "modeling/world/collision_world.hpp"
#include "modeling/world/scene.hpp"

#include <Eigen/Geometry>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace srps::grasping {

// Where the object to grasp is and what surrounds it: a scene (its support, obstacles and other
// objects, at `object_poses` when given, else at the scene's poses) with the object being scene
// object `object`, or the mesh alone on an optional support plane z = support_z.
struct GraspSurroundings {
  const modeling::Scene* scene = nullptr;
  std::optional<std::size_t> object;  // in `scene`; absent: the mesh is an extra object
  const std::vector<Eigen::Isometry3d>* object_poses = nullptr;  // world_T_object per scene object
};

struct MeshGraspPlan {
  std::unique_ptr<modeling::ContactSurface>
      surface;  // the object as planned on: world frame, outward
  Eigen::Vector3d centre_of_gravity = Eigen::Vector3d::Zero();  // world
  GraspPlan plan;
  GraspPlanningOptions options;      // as planned with (support, untouchable faces filled in)
  std::string no_grasps_reason;      // empty when the plan has grasps
  double depth_below_support = 0.0;  // how far the mesh reaches below the support (m)
  std::vector<modeling::FilledHole> filled_holes;  // closed before planning, when asked to
};

// The least memory planning on a mesh of `triangles` takes at its peak: the collision world's
// and the ray caster's bounding-volume trees, the contact surface's adjacency and the planner's
// grids, about 1.3 kB per triangle (measured).
std::uint64_t planningBytes(std::size_t triangles);

// §4 on a mesh given in world coordinates (metres): checks that it is a solid (closed, with
// volume, within options.memory_limit_bytes; errors name `source`), orients it outward, puts it
// with its surroundings into a collision world (a scene object keeps its centre of gravity and
// touchable faces; the scene's support, when horizontal, becomes the support plane) and runs
// planGrasps, with the reason when it finds none. With `fill_holes`, an open mesh whose holes are
// small (fillHoles) is closed first, and the patches' triangles are untouchable: they were never
// measured, so no fingertip is planned onto them. A mesh that stays open is refused, naming why its
// holes could not be filled.
MeshGraspPlan planGraspsOnWorldMesh(
    modeling::Mesh mesh, const std::string& source, const modeling::HandModel& hand,
    GraspPlanningOptions options, const GraspSurroundings& surroundings = {},
    const std::optional<modeling::HoleFillingOptions>& fill_holes = std::nullopt);

}  // namespace srps::grasping
