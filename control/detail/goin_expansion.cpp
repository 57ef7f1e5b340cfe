#include "control/detail/goin_expansion.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace srps::control {
namespace {

std::string millimetres(const Eigen::Vector3d& p) {
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, "(%.1f, %.1f, %.1f) mm", p.x() * 1e3, p.y() * 1e3,
                p.z() * 1e3);
  return buffer;
}

double weightedDistance(const modeling::PumaJoints& a, const modeling::PumaJoints& b) {
  return (modeling::Puma560::defaultWeights().array() * (a - b).array().square()).sum();
}

}  // namespace

std::vector<modeling::PumaJoints> palmPoseConfigurations(const modeling::Puma560& arm,
                                                         const Eigen::Isometry3d& world_T_palm,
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
    if (std::none_of(out.begin(), out.end(),
                     [&](const modeling::PumaJoints& o) { return (o - q).norm() < 1e-9; }))
      out.push_back(q);
  }
  std::stable_sort(out.begin(), out.end(),
                   [&](const modeling::PumaJoints& a, const modeling::PumaJoints& b) {
                     return weightedDistance(a, reference) < weightedDistance(b, reference);
                   });
  return out;
}

std::vector<Statement> goLines(const std::vector<modeling::PumaJoints>& waypoints,
                               const SourceLocation& location,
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

namespace {

// How far the hand backs out along its approach to leave what it let go of, tried in turn (m).
constexpr double kRetreatDistances[] = {0.02, 0.035, 0.05, 0.1};

// A Cartesian leg as one straight line of the palm (GOS J q, q the configuration the line ends
// in, as the text writes it): run on the simulator, which it leaves at the line's end, and proven
// free; or nullopt, with the simulator as it was.
std::optional<Statement> straightLeg(Simulator& simulator, const Eigen::Isometry3d& world_T_palm,
                                     const MotionCertificateOptions& certificate) {
  const Simulator::Snapshot before = simulator.snapshot();
  if (!simulator.moveStraight(world_T_palm).ok()) {
    simulator.restore(before);
    return std::nullopt;
  }
  // The line to the pose of the end configuration as written, which is what GOS J runs.
  const JointPosition end = JointPosition::fromRadians(simulator.arm());
  simulator.restore(before);
  const ArmWorld arm = simulator.armWorld();
  if (!simulator.moveStraight(simulator.robot().world_T_palm(end.radians())).ok() ||
      !certifyArmMotion(arm, simulator.lastMotion(), certificate).proven()) {
    simulator.restore(before);
    return std::nullopt;
  }
  GosCommand gos;
  gos.target.value = end;
  return gos;
}

}  // namespace

Expansion expandGoin(const std::vector<ResolvedTarget>& legs, Simulator& simulator,
                     const PathPlanningOptions& options, std::vector<PathStatistics>* statistics) {
  Expansion expansion;
  const modeling::Puma560& puma = simulator.robot().arm();
  // Each leg runs on the simulator as it is planned, so that the next starts where it ends (a held
  // object moves along); the simulator is put back at the end and the interpreter runs the lines.
  const Simulator::Snapshot start = simulator.snapshot();
  const auto fail = [&](std::string message, int column) {
    simulator.restore(start);
    expansion.statements.clear();
    expansion.error = std::move(message);
    expansion.column = column;
    return expansion;
  };
  // A finger still touching what OPEN let go of: the hand first backs out along its approach
  // (the palm's −z), the way it came in, or else straight up, until it is clear and a motion
  // from there can be proven free; the path is planned from there.
  if (const auto released = simulator.releasedObject()) {
    const Eigen::Isometry3d world_T_palm = simulator.robot().world_T_palm(simulator.arm());
    const Eigen::Vector3d ways[] = {-world_T_palm.linear().col(2), Eigen::Vector3d::UnitZ()};
    bool clear = false;
    for (const Eigen::Vector3d& way : ways) {
      for (const double distance : kRetreatDistances) {
        const Eigen::Isometry3d backed_off = Eigen::Translation3d(distance * way) * world_T_palm;
        const Simulator::Snapshot before = simulator.snapshot();
        std::optional<Statement> retreat = straightLeg(simulator, backed_off, options.certificate);
        const std::vector<modeling::PumaJoints> here{simulator.arm(), simulator.arm()};
        if (retreat && !simulator.releasedObject() &&
            certifyArmMotion(simulator.armWorld(), here, options.certificate).proven()) {
          expansion.statements.push_back(std::move(*retreat));
          clear = true;
          break;
        }
        simulator.restore(before);
      }
      if (clear) break;
    }
    if (!clear)
      return fail("the hand still touches '" + simulator.scene().objects[*released].name +
                      "', which it let go of, and backing out along its approach or up by up to " +
                      std::to_string(static_cast<int>(
                          1000.0 * kRetreatDistances[std::size(kRetreatDistances) - 1])) +
                      " mm does not free it",
                  0);
  }
  for (const ResolvedTarget& leg : legs) {
    const modeling::PumaJoints from = simulator.arm();
    const ArmWorld arm = simulator.armWorld();
    std::vector<modeling::PumaJoints> goals;
    if (leg.joints) {
      if (!puma.chain().withinLimits(*leg.joints, 1e-12))
        return fail(leg.described + " is outside the joint limits", leg.column);
      goals.push_back(*leg.joints);
    } else {
      goals = palmPoseConfigurations(puma, *leg.world_T_palm, from);
      if (goals.empty()) {
        const modeling::NearestIkResult nearest =
            puma.nearestSolution(puma.flangePoseFor(*leg.world_T_palm), from);
        return fail(leg.described + " is unreachable: palm at " +
                        millimetres(leg.world_T_palm->translation()) + " in the world (IK: " +
                        std::string(modeling::describe(nearest.status)) + ")",
                    leg.column);
      }
      // Carrying an object that must stay upright, the straight line of the palm keeps its
      // orientation best: tried before planning in joint space.
      if (arm.tilt)
        if (auto gos = straightLeg(simulator, *leg.world_T_palm, options.certificate)) {
          expansion.statements.push_back(std::move(*gos));
          if (statistics) {
            PathStatistics straight;
            straight.direct = true;
            statistics->push_back(straight);
          }
          continue;
        }
    }
    PathPlanningOptions leg_options = options;
    leg_options.seed = options.seed + 7919 * (expansion.statements.size() + 1);
    const PathPlanResult planned = planArmPath(arm, from, goals, leg_options);
    if (statistics) statistics->push_back(planned.statistics);
    switch (planned.status) {
      case PathStatus::found:
        break;
      case PathStatus::start_in_collision:
        return fail(
            "the arm cannot start: " + planned.message + " (" + simulator.describeArm() + ")", 0);
      case PathStatus::goal_in_collision:
        return fail(leg.described + " is in collision: " + planned.message, leg.column);
      case PathStatus::no_path:
        return fail("no collision-free path to " + leg.described + ": " + planned.message,
                    leg.column);
    }
    // The lines hold the joint values as the text writes them, a rounding away from the planned
    // ones at most: the path is proven again as it will run.
    std::vector<modeling::PumaJoints> written;
    std::vector<Statement> lines = goLines(planned.waypoints, SourceLocation{}, &written);
    written.front() = simulator.arm();
    const MotionCertificate proof =
        certifyArmMotion(simulator.armWorld(), written, options.certificate);
    if (!proof.proven())
      return fail("the planned path, rounded to the program's numbers, could not be proven free: " +
                      std::string(describe(proof.status)) + " (" + proof.what + ")",
                  leg.column);
    for (std::size_t i = 1; i < written.size(); ++i)
      if (const MotionResult moved = simulator.moveJoints(written[i]); !moved.ok())
        return fail("the planned path collides when run: " + moved.message, leg.column);
    expansion.statements.insert(expansion.statements.end(), lines.begin(), lines.end());
  }
  simulator.restore(start);
  return expansion;
}

}  // namespace srps::control
