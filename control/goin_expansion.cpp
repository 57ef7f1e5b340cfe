#include "control/goin_expansion.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace srps::control {
namespace {

std::string millimetres(const Eigen::Vector3d& p) {
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, "(%.1f, %.1f, %.1f) mm", p.x() * 1e3, p.y() * 1e3, p.z() * 1e3);
  return buffer;
}

double weightedDistance(const modeling::PumaJoints& a, const modeling::PumaJoints& b) {
  return (modeling::Puma560::defaultWeights().array() * (a - b).array().square()).sum();
}

}  // namespace

std::vector<modeling::PumaJoints> palmPoseConfigurations(const modeling::Puma560& arm, const Eigen::Isometry3d& world_T_palm,
                                                         const modeling::PumaJoints& reference) {
  const modeling::IkResult ik = arm.inverseKinematics(arm.flangePoseFor(world_T_palm), reference);
  std::vector<modeling::PumaJoints> out;
  for (const modeling::IkSolution& solution : ik.solutions) {
    if (!solution.within_limits) continue;
    modeling::PumaJoints q = solution.q;
    for (int i = 0; i < 6; ++i) {
      const modeling::DhJoint& joint = arm.chain().joint(static_cast<std::size_t>(i));
      double best = q[i];
      for (int k = -2; k <= 2; ++k) {
        const double candidate = q[i] + 2.0 * std::numbers::pi * k;
        if (candidate < joint.q_min || candidate > joint.q_max) continue;
        if (std::abs(candidate - reference[i]) < std::abs(best - reference[i])) best = candidate;
      }
      q[i] = best;
    }
    // Solutions that coincide at a singularity are one.
    if (std::none_of(out.begin(), out.end(), [&](const modeling::PumaJoints& o) { return (o - q).norm() < 1e-9; }))
      out.push_back(q);
  }
  std::stable_sort(out.begin(), out.end(), [&](const modeling::PumaJoints& a, const modeling::PumaJoints& b) {
    return weightedDistance(a, reference) < weightedDistance(b, reference);
  });
  return out;
}

std::vector<Statement> goLines(const std::vector<modeling::PumaJoints>& waypoints, const SourceLocation& location,
                               std::vector<modeling::PumaJoints>* as_written) {
  std::vector<Statement> lines;
  if (as_written) as_written->clear();
  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    const JointPosition joints = JointPosition::fromRadians(waypoints[i]);
    if (as_written) as_written->push_back(joints.radians());
    if (i == 0) continue;
    GoCommand go;
    go.location = location;
    go.target.value = joints;
    lines.push_back(go);
  }
  return lines;
}

Expansion expandGoin(const std::vector<ResolvedTarget>& legs, Simulator& simulator, const PathPlanningOptions& options,
                     std::vector<PathStatistics>* statistics) {
  Expansion expansion;
  const ArmWorld arm = simulator.armWorld();
  const modeling::Puma560& puma = simulator.robot().arm();
  modeling::PumaJoints from = simulator.arm();
  SourceLocation location;  // the interpreter runs the lines at the GOIN's own location
  std::vector<modeling::PumaJoints> path{from};
  for (const ResolvedTarget& leg : legs) {
    std::vector<modeling::PumaJoints> goals;
    if (leg.joints) {
      if (!puma.chain().withinLimits(*leg.joints, 1e-12)) {
        expansion.error = leg.described + " is outside the joint limits";
        expansion.column = leg.column;
        return expansion;
      }
      goals.push_back(*leg.joints);
    } else {
      goals = palmPoseConfigurations(puma, *leg.world_T_palm, from);
      if (goals.empty()) {
        const modeling::NearestIkResult nearest = puma.nearestSolution(puma.flangePoseFor(*leg.world_T_palm), from);
        expansion.error = leg.described + " is unreachable: palm at " + millimetres(leg.world_T_palm->translation()) +
                          " in the world (IK: " + std::string(modeling::describe(nearest.status)) + ")";
        expansion.column = leg.column;
        return expansion;
      }
    }
    PathPlanningOptions leg_options = options;
    leg_options.seed = options.seed + 7919 * path.size();  // a leg's plan does not depend on the legs' count before it
    const PathPlanResult planned = planArmPath(arm, from, goals, leg_options);
    if (statistics) statistics->push_back(planned.statistics);
    switch (planned.status) {
      case PathStatus::found:
        break;
      case PathStatus::start_in_collision:
        expansion.error = "the arm cannot start: " + planned.message + " (" + simulator.describeArm() + ")";
        return expansion;
      case PathStatus::goal_in_collision:
        expansion.error = leg.described + " is in collision: " + planned.message;
        expansion.column = leg.column;
        return expansion;
      case PathStatus::no_path:
        expansion.error = "no collision-free path to " + leg.described + ": " + planned.message;
        expansion.column = leg.column;
        return expansion;
    }
    path.insert(path.end(), planned.waypoints.begin() + 1, planned.waypoints.end());
    from = planned.waypoints.back();
  }
  // The lines hold the joint values as the text writes them, a rounding away from the planned
  // ones at most: the path is proven again as it will run.
  std::vector<modeling::PumaJoints> written;
  expansion.statements = goLines(path, location, &written);
  written.front() = simulator.arm();
  const MotionCertificate proof = certifyArmMotion(arm, written, options.certificate);
  if (!proof.proven()) {
    expansion.statements.clear();
    expansion.error = "the planned path, rounded to the program's numbers, could not be proven free: " +
                      std::string(describe(proof.status)) + " (" + proof.what + ")";
  }
  return expansion;
}

}  // namespace srps::control
