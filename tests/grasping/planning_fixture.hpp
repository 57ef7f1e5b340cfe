#pragma once

// The independent checks every planned grasp must pass.

#include "grasping/grasp_planner.hpp"
#include "tests/grasping/planning_scene.hpp"

#include <string>

namespace srps::grasping::test {

// The distance from `p` to the nearest of the mesh's faces, face by face, with a point-triangle
// distance written for the tests (not the ray caster's).
double meshDistance(const modeling::Mesh& mesh, const Eigen::Vector3d& p);

// Every property a returned grasp must have, checked without the planner's own code paths
// where an independent one exists; failures are reported as test failures naming `label`.
void expectValidGrasp(const PlanningScene& scene, const PlannedGrasp& planned, const GraspPlanningOptions& options,
                      const std::string& label);

}  // namespace srps::grasping::test
