#pragma once

// Independent checks of arm motions for the planner tests: every segment of a joint-space path
// re-checked at configurations no more than 0.5 mm of robot motion apart, by the collision checker
// alone (no clearance bounds, no certificate).
#include "control/path_planner.hpp"
#include "modeling/world/robot_collision.hpp"

#include <cmath>
#include <optional>
#include <string>
#include <vector>

namespace srps::control::test {

// The first collision along the polyline, checked every `step` of robot motion (m).
inline std::optional<std::string> fineCollision(const ArmWorld& arm,
                                                const std::vector<modeling::PumaJoints>& path,
                                                double step = 0.0005) {
  modeling::RobotCollisionChecker checker(*arm.robot, *arm.world, arm.support, arm.support_up,
                                          arm.support_height);
  modeling::CollisionQuery query;
  query.hand_may_touch = arm.hand_may_touch;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const int n = std::max(
        1, static_cast<int>(std::ceil(arm.robot->displacementBound(path[i], path[i + 1]) / step)));
    for (int k = 0; k <= n; ++k) {
      const modeling::PumaJoints q =
          path[i] + (path[i + 1] - path[i]) * (static_cast<double>(k) / n);
      if (arm.carried) {
        query.held = arm.carried->world_body;
        query.world_T_held = arm.robot->world_T_palm(q) * arm.carried->palm_T_object;
        query.held_mesh = arm.carried_mesh;
      }
      if (const auto pair = checker.check(q, arm.hand, query))
        return pair->first + " and " + pair->second + " on segment " + std::to_string(i + 1);
    }
  }
  return std::nullopt;
}

}  // namespace srps::control::test
