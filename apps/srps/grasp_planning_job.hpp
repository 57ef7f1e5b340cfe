#pragma once

#include "grasping/planning/grasp_planner.hpp"
#include "modeling/geometry/fingertip_contact.hpp"
#include "modeling/geometry/mesh.hpp"
#include "modeling/robots/hand_model.hpp"
#include "modeling/world/scene.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

namespace srps::app {

// What `srps plan` (and `srps demo`) ask of the grasp planner.
struct GraspPlanRequest {
  double mu = 0.5;
  std::size_t count = 10;
  std::uint64_t seed = 1;
  std::optional<double> support_z;  // the table plane z = support_z, if the object stands on one
  std::string hand_file;            // empty: the built-in data/robots/hand.yaml
  // Planning in a scene: its support, obstacles and other objects surround the object, which is
  // `scene->objects[object]` when given (its mesh at its pose, μ, centre of gravity, touchable
  // faces); otherwise the mesh is an extra object of the scene.
  const modeling::Scene* scene = nullptr;
  std::optional<std::size_t> object;
};

struct GraspPlanOutcome {
  modeling::HandModel hand;
  std::unique_ptr<modeling::ContactSurface> surface;  // the object as planned on (outward)
  grasping::GraspPlan plan;
  // The grasps file: only what the inputs and the seed determine, so the same call writes the
  // same bytes (timings go to stderr).
  nlohmann::json json;
};

// Plans on a mesh in metres, in world coordinates: checks that it is a solid (closed, with
// volume; errors name `source`; small holes are filled first, with a warning naming them),
// orients it outward, puts it with its surroundings (the support
// plane, or the request's scene) into a collision world and runs the planner. Progress and
// timings go to stderr.
GraspPlanOutcome planGraspsOnMesh(modeling::Mesh mesh, const std::string& source,
                                  const GraspPlanRequest& request);

}  // namespace srps::app
