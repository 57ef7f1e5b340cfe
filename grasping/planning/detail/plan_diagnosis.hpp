#pragma once

#include "grasping/planning/grasp_planner.hpp"

#include <optional>
#include <string>

namespace srps::grasping {

// The share of the object's surface area a contact may lie on: touchable faces, each clipped at
// `support_exclusion` above the support when there is one.
double touchableAreaFraction(const modeling::Mesh& mesh, const StarSearchOptions& star_options);

// How far the object reaches below the support plane z = support_z (m); 0 when it rests on the
// plane or above it, or when there is no support.
double depthBelowSupport(const modeling::Mesh& mesh, const std::optional<double>& support_z);

// Why `plan` holds no grasp, for the user: the stage where the candidates ran out and what limited
// them there. Empty when the plan has grasps.
std::string emptyPlanReason(const GraspPlanningProblem& problem,
                            const GraspPlanningOptions& options, const GraspPlan& plan);

}  // namespace srps::grasping
