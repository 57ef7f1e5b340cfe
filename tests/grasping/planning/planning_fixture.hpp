#pragma once

// The independent checks every planned grasp must pass.

#include "grasping/planning/grasp_planner.hpp"
#include "tests/grasping/planning_scene.hpp"

#include <string>

namespace srps::grasping::test {

// The distance from `p` to the nearest of the mesh's faces, face by face, with a point-triangle
// distance written for the tests (not the ray caster's).
double meshDistance(const modeling::Mesh& mesh, const Eigen::Vector3d& p);

// The least distance between the hand's parts at `bodies` and the scene's object and support
// (the fingertips to the support only), computed feature pair by feature pair with test-only
// point-triangle and the shapes' segment distances, not with FCL; valid for parts that do not
// meet the object.
double independentClearance(const PlanningScene& scene, const modeling::HandBodies& bodies);

// Every property a returned grasp must have, checked without the planner's own code paths
// where an independent one exists; failures are reported as test failures naming `label`.
void expectValidGrasp(const PlanningScene& scene, const PlannedGrasp& planned,
                      const GraspPlanningOptions& options, const std::string& label);

}  // namespace srps::grasping::test
