#include "tests/grasping/planning_scene.hpp"

#include "modeling/geometry/mesh_measures.hpp"
#include "modeling/geometry/mesh_topology.hpp"
#include "modeling/robots/hand_description.hpp"

#include <string>

namespace srps::grasping::test {

modeling::HandModel shippedHand() {
  return modeling::loadHandModel(std::string(SRPS_SOURCE_DIR) + "/data/robots/hand.yaml");
}

modeling::Mesh scaledTo(modeling::Mesh mesh, double size) {
  const modeling::AlignedBox box = modeling::boundingBox(mesh);
  const Eigen::Vector3d centre = 0.5 * (box.min + box.max);
  const double scale = size / (box.max - box.min).maxCoeff();
  for (auto& v : mesh.vertices) v = (v - centre) * scale;
  return mesh;
}

PlanningScene::PlanningScene(modeling::Mesh mesh, std::optional<double> support)
    : hand(shippedHand()), support_z(support) {
  modeling::orientOutward(mesh);
  centre_of_gravity = modeling::volumeCentroid(mesh).value();
  object_body = world.addMesh("object", mesh);
  if (support_z)
    world.addHalfSpace("support", modeling::HalfSpace{Eigen::Vector3d::UnitZ(), *support_z});
  surface = std::make_unique<modeling::ContactSurface>(std::move(mesh));
}

GraspPlanningProblem PlanningScene::problem() const {
  return GraspPlanningProblem{*surface, centre_of_gravity, hand, world, object_body};
}

GraspPlan PlanningScene::plan(const GraspPlanningOptions& options) const {
  GraspPlanningOptions with_support = options;
  with_support.support_z = support_z;
  return planGrasps(problem(), with_support);
}

}  // namespace srps::grasping::test
