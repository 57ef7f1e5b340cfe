#pragma once

#include "control/motion_certificate.hpp"

#include "modeling/robots/robot_model.hpp"
#include "modeling/world/collision_world.hpp"
#include "modeling/world/robot_clearance.hpp"

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace srps::control {

// The world an arm motion happens in: the robot, the collision world with the objects where they
// are now, the hand's posture (fixed while the arm moves), what the hand carries and the
// orientation limit on it, and the bodies the hand may touch. The collision world is not const:
// checking a carried object moves its body; the planner puts it back.
struct ArmWorld {
  const modeling::RobotModel* robot = nullptr;
  modeling::CollisionWorld* world = nullptr;
  std::optional<std::size_t> support;
  Eigen::Vector3d support_up = Eigen::Vector3d::UnitZ();
  double support_height = 0.0;
  modeling::HandConfiguration hand;
  std::optional<modeling::CarriedObject> carried;
  const modeling::Mesh* carried_mesh = nullptr;  // the carried object's own mesh (object frame)
  std::optional<TiltLimit> tilt;
  std::vector<std::size_t> hand_may_touch;
};

enum class PathPlanner { rrt_connect, bitrrt, lazy_prm_star };
const char* toString(PathPlanner planner);

struct PathPlanningOptions {
  PathPlanner planner = PathPlanner::rrt_connect;
  double plan_time = 5.0;  // s of wall time at most
  std::size_t max_iterations =
      20000;  // planner iterations at most: the bound that keeps results seeded
  std::uint64_t seed = 1;
  // While planning, motions are checked at configurations no more than this far apart in
  // robot motion (m, RobotModel::displacementBound); the emitted path is then proven free, so the
  // step trades planning time against paths whose proof fails and are planned again. On 100
  // queries among 12 obstacles (path_planning_bench, one shortcut pass) the median time was 12.3 ms
  // at 0.01, 2.9 ms at 0.06, 2.1 ms at 0.12 and 1.7 ms at 0.2, planning again on 1, 3, 5 and 9 of
  // them.
  double planning_step = 0.2;
  // OMPL's PathSimplifier: vertex reduction and two shortcutting passes (false: the path as
  // planned).
  bool simplify = true;
  MotionCertificateOptions certificate;
};

enum class PathStatus {
  found,
  start_in_collision,
  goal_in_collision,  // every goal configuration
  no_path,            // none found within the time or the iterations
};

struct PathStatistics {
  bool direct = false;  // the straight joint-space motion was proven free: no planning
  bool fallback =
      false;  // the fast plan's proof failed, and planning again with proven motions was needed
  double planning_seconds = 0.0;
  double simplification_seconds = 0.0;
  double certification_seconds = 0.0;
  double seconds = 0.0;
  std::size_t certificate_evaluations = 0;
  double least_clearance = 0.0;  // m, of the emitted path's proof
};

struct PathPlanResult {
  PathStatus status = PathStatus::no_path;
  // From the start to the goal reached, every segment proven free (status found).
  std::vector<modeling::PumaJoints> waypoints;
  std::size_t goal = 0;  // index of the goal configuration reached
  std::string message;   // why not, naming the bodies
  PathStatistics statistics;
};

// A collision-free joint-space path for the arm from `start` to any of `goals` (preferred first)
// within the joint limits: the straight motion when it can be proven free, else OMPL
// (RRTConnect by default) in the 6-D joint space with the collision checker as validity and a
// fine discrete motion check, OMPL's PathSimplifier (vertex reduction and shortcutting), then
// every segment proven free by MotionCertifier; a path whose proof fails is planned again with
// the proof as OMPL's motion validator. Seeded: the same inputs give the same path.
PathPlanResult planArmPath(const ArmWorld& world, const modeling::PumaJoints& start,
                           const std::vector<modeling::PumaJoints>& goals,
                           const PathPlanningOptions& options = {});

// The collision checker's verdict at one configuration of the arm world: nullopt when free, else
// "F1.3 and table" (or the carried object's tilt).
std::optional<std::string> armCollision(const ArmWorld& world, const modeling::PumaJoints& q);

// The certificate of a polyline in the arm world.
MotionCertificate certifyArmMotion(const ArmWorld& world,
                                   const std::vector<modeling::PumaJoints>& waypoints,
                                   const MotionCertificateOptions& options = {});

}  // namespace srps::control
