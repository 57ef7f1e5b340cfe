#include "grasping/planning/scene_grasp_planning.hpp"

#include "grasping/planning/detail/plan_diagnosis.hpp"
#include "modeling/available_memory.hpp"
#include "modeling/error.hpp"
#include "modeling/geometry/mesh_measures.hpp"
#include "modeling/geometry/mesh_topology.hpp"

#include <cstdint>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace srps::grasping {

// Measured as the peak resident set of `srps plan` on closed spheres of 0.25 M and 1.0 M
// triangles: 1,310 bytes more per triangle. The bound takes a little less, so that it refuses
// only what cannot fit.
std::uint64_t planningBytes(std::size_t triangles) {
  constexpr std::uint64_t kBytesPerTriangle = 1200;
  return static_cast<std::uint64_t>(triangles) * kBytesPerTriangle;
}

MeshGraspPlan planGraspsOnWorldMesh(modeling::Mesh mesh, const std::string& source,
                                    const modeling::HandModel& hand, GraspPlanningOptions options,
                                    const GraspSurroundings& surroundings,
                                    const std::optional<modeling::HoleFillingOptions>& fill_holes) {
  // The ray caster and the planner's grids work in metres around a robot cell: a coordinate that
  // is not finite or lies farther out than this is a corrupt file or a mesh in other units, and
  // is refused before anything is built for it (a vertex at 1e30 m broke the ray caster; one at
  // 1e6 m grew the sharp-edge grid past 8 GB).
  constexpr double kMaxCoordinate = 100.0;  // m
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Eigen::Vector3d& v = mesh.vertices[i];
    if (!v.allFinite() || v.cwiseAbs().maxCoeff() > kMaxCoordinate) {
      std::ostringstream why;
      why.precision(17);
      why << source << ": vertex " << i << " at (" << v.x() << ", " << v.y() << ", " << v.z()
          << ") m lies outside the " << kMaxCoordinate
          << " m the planner works in around the world's origin"
          << " (a corrupt coordinate, or a mesh in other units than metres: --scale converts)";
      throw Error(why.str());
    }
  }
  const std::optional<std::uint64_t> available =
      options.memory_limit_bytes > 0 ? std::optional<std::uint64_t>(options.memory_limit_bytes)
                                     : modeling::availableMemoryBytes();
  if (available && planningBytes(mesh.triangleCount()) > *available)
    throw Error(source + ": the mesh's " + std::to_string(mesh.triangleCount()) +
                " triangles need at least " +
                modeling::formatBytes(planningBytes(mesh.triangleCount())) + " to plan on; " +
                modeling::formatBytes(*available) +
                (options.memory_limit_bytes > 0 ? " is the limit" : " of memory is available") +
                " (decimate the mesh first)");
  const modeling::MeshTopology topology = modeling::analyzeTopology(mesh);
  modeling::orientOutward(mesh);
  const std::size_t measured_triangles = mesh.triangleCount();
  std::vector<modeling::FilledHole> filled_holes;
  if (!topology.closed()) {
    const std::string not_closed =
        source + ": the mesh is not closed (" + std::to_string(topology.boundary_edges.size()) +
        " boundary and " + std::to_string(topology.nonmanifold_edges.size()) +
        " non-manifold edges): grasp stars need a solid";
    if (!fill_holes || !topology.nonmanifold_edges.empty()) throw Error(not_closed);
    try {
      modeling::HoleFilling filled = modeling::fillHoles(mesh, *fill_holes);
      mesh = std::move(filled.mesh);
      filled_holes = std::move(filled.holes);
    } catch (const std::invalid_argument& e) {
      throw Error(not_closed + ", and its holes cannot be filled: " + e.what());
    }
    modeling::orientOutward(mesh);
  }
  const auto centre = modeling::volumeCentroid(mesh);
  if (!centre) throw Error(source + ": the mesh encloses no volume");
  if (!(options.mu >= 0.0)) throw Error("the friction coefficient must be non-negative");

  MeshGraspPlan result;
  result.filled_holes = filled_holes;
  result.centre_of_gravity = *centre;
  modeling::CollisionWorld world;
  std::size_t object_body = 0;
  if (const modeling::Scene* scene = surroundings.scene) {
    const modeling::SceneBodies bodies = modeling::addToCollisionWorld(*scene, world);
    if (surroundings.object_poses)
      for (std::size_t i = 0; i < bodies.objects.size() && i < surroundings.object_poses->size();
           ++i)
        world.setPose(bodies.objects[i], (*surroundings.object_poses)[i]);
    if (surroundings.object) {
      const std::size_t index = *surroundings.object;
      const modeling::SceneObject& object = scene->objects.at(index);
      const Eigen::Isometry3d world_T_object =
          surroundings.object_poses ? surroundings.object_poses->at(index) : object.world_T_object;
      object_body = bodies.objects.at(index);
      result.centre_of_gravity = world_T_object * object.centre_of_gravity;
      options.untouchable_triangles.clear();
      for (const bool touchable : object.touchable)
        options.untouchable_triangles.push_back(!touchable);
    } else {
      object_body = world.addMesh("object", mesh);
    }
    if (!options.support_z && scene->support &&
        scene->support->up.isApprox(Eigen::Vector3d::UnitZ()))
      options.support_z = scene->support->height;
  } else {
    object_body = world.addMesh("object", mesh);
    if (options.support_z)
      world.addHalfSpace("support",
                         modeling::HalfSpace{Eigen::Vector3d::UnitZ(), *options.support_z});
  }
  if (!filled_holes.empty()) {
    options.untouchable_triangles.resize(measured_triangles, false);
    options.untouchable_triangles.resize(mesh.triangleCount(), true);
  }
  result.depth_below_support = depthBelowSupport(mesh, options.support_z);
  result.surface = std::make_unique<modeling::ContactSurface>(std::move(mesh));
  const GraspPlanningProblem problem{*result.surface, result.centre_of_gravity, hand, world,
                                     object_body};
  result.plan = planGrasps(problem, options);
  result.no_grasps_reason = emptyPlanReason(problem, options, result.plan);
  result.options = std::move(options);
  return result;
}

}  // namespace srps::grasping
