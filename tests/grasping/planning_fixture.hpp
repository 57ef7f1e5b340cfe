#pragma once

// What the grasp-planning tests share: the shipped hand, an object set up as `srps plan` sets it
// up, and the independent checks every planned grasp must pass.

#include "grasping/grasp_planner.hpp"
#include "modeling/geometry/fingertip_contact.hpp"
#include "modeling/geometry/mesh.hpp"
#include "modeling/robots/hand_model.hpp"
#include "modeling/world/collision_world.hpp"

#include <memory>
#include <optional>
#include <string>

namespace srps::grasping::test {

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

// Every property a returned grasp must have, checked without the planner's own code paths
// where an independent one exists; failures are reported as test failures naming `label`.
void expectValidGrasp(const PlanningScene& scene, const PlannedGrasp& planned, const GraspPlanningOptions& options,
                      const std::string& label);

}  // namespace srps::grasping::test
