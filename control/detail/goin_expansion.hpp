#pragma once

#include "control/interpreter.hpp"
#include "control/path_planner.hpp"
#include "control/simulator.hpp"

#include <vector>

namespace srps::control {

// GOIN (§3): a proven collision-free joint-space path from where the arm is through each leg
// (the VIA targets, then the target), as GO J lines. A Cartesian leg may be reached by any of
// its IK solutions within the joint limits, nearest first. Errors name the leg: unreachable (no
// IK solution within the limits), in collision (the bodies), no path within the planning budget,
// or a start in collision.
Expansion expandGoin(const std::vector<ResolvedTarget>& legs, Simulator& simulator,
                     const PathPlanningOptions& options,
                     std::vector<PathStatistics>* statistics = nullptr);

// The arm configurations that put the palm at world_T_palm within the joint limits, each joint
// the 2πk representative nearest `reference`, nearest (Puma560::defaultWeights) first.
std::vector<modeling::PumaJoints> palmPoseConfigurations(const modeling::Puma560& arm,
                                                         const Eigen::Isometry3d& world_T_palm,
                                                         const modeling::PumaJoints& reference);

// The GO J lines through `waypoints` after the first, with every joint value as the SRPS text
// will hold it (Quantity::fromSi), and those values themselves.
std::vector<Statement> goLines(const std::vector<modeling::PumaJoints>& waypoints,
                               const SourceLocation& location,
                               std::vector<modeling::PumaJoints>* as_written = nullptr);

}  // namespace srps::control
