#pragma once

// The independent checks every planned grasp must pass.

#include "grasping/grasp_planner.hpp"
#include "tests/grasping/planning_scene.hpp"

#include <string>

namespace srps::grasping::test {

// Every property a returned grasp must have, checked without the planner's own code paths
// where an independent one exists; failures are reported as test failures naming `label`.
void expectValidGrasp(const PlanningScene& scene, const PlannedGrasp& planned, const GraspPlanningOptions& options,
                      const std::string& label);

}  // namespace srps::grasping::test
