#pragma once

// An object set up for grasp planning as `srps plan` sets it up, for tests and benchmarks.

#include "grasping/planning/grasp_planner.hpp"
#include "modeling/geometry/fingertip_contact.hpp"
#include "modeling/geometry/mesh.hpp"
#include "modeling/robots/hand_model.hpp"
#include "modeling/world/collision_world.hpp"

#include <memory>
#include <optional>

namespace srps::grasping::test {

// The hand of data/robots/hand.yaml.
modeling::HandModel shippedHand();

// The mesh scaled about its bounding-box centre so that its longest side is `size` metres.
modeling::Mesh scaledTo(modeling::Mesh mesh, double size);

// An object ready for planning: outward mesh, surface, centre of gravity, a world holding the
// object and, when given, the support plane z = support_z.
struct PlanningScene {
  explicit PlanningScene(modeling::Mesh mesh, std::optional<double> support_z = std::nullopt);

  modeling::HandModel hand;
  std::unique_ptr<modeling::ContactSurface> surface;
  Eigen::Vector3d centre_of_gravity = Eigen::Vector3d::Zero();
  modeling::CollisionWorld world;
  std::size_t object_body = 0;
  std::optional<double> support_z;

  GraspPlan plan(const GraspPlanningOptions& options) const;
  GraspPlanningProblem problem() const;
};

}  // namespace srps::grasping::test
