#include "control/path_planner.hpp"

#include "modeling/world/robot_collision.hpp"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>

namespace srps::control {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// A number for messages: 1 mm, 2.5 s (up to three decimals, trailing zeros dropped).
std::string shortNumber(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3f", value);
  std::string text = buffer;
  while (!text.empty() && text.back() == '0') text.pop_back();
  if (!text.empty() && text.back() == '.') text.pop_back();
  return text;
}

// OMPL's generators draw their seeds from one process-wide sequence that can be seeded only
// before the first generator exists; every generator here gets its own seed instead, derived from
// the request's, so that each plan repeats whatever ran before it in the process.
std::uint_fast32_t derivedSeed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z =
      seed * 0x9E3779B97F4A7C15ULL + stream * 0xBF58476D1CE4E5B9ULL + 0x94D049BB133111EBULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  z ^= z >> 31;
  const auto folded = static_cast<std::uint_fast32_t>(z & 0xFFFFFFFFu);
  return folded == 0 ? 1 : folded;  // OMPL refuses a zero seed
}

modeling::PumaJoints jointsOf(const ob::State* state) {
  const auto* values = state->as<ob::RealVectorStateSpace::StateType>()->values;
  modeling::PumaJoints q;
  for (int i = 0; i < 6; ++i) q[i] = values[i];
  return q;
}

void setJoints(ob::State* state, const modeling::PumaJoints& q) {
  auto* values = state->as<ob::RealVectorStateSpace::StateType>()->values;
  for (int i = 0; i < 6; ++i) values[i] = q[i];
}

// The collision checker for one arm world, with the carried object put back where it was.
class ArmChecker {
 public:
  explicit ArmChecker(const ArmWorld& arm)
      : arm_(arm),
        checker_(*arm.robot, *arm.world, arm.support, arm.support_up, arm.support_height) {
    if (arm_.carried) saved_pose_ = arm_.world->pose(arm_.carried->world_body);
  }
  ~ArmChecker() {
    if (arm_.carried) arm_.world->setPose(arm_.carried->world_body, saved_pose_);
  }
  ArmChecker(const ArmChecker&) = delete;
  ArmChecker& operator=(const ArmChecker&) = delete;

  std::optional<std::string> collision(const modeling::PumaJoints& q) {
    modeling::CollisionQuery query;
    query.hand_may_touch = arm_.hand_may_touch;
    if (arm_.carried) {
      query.held = arm_.carried->world_body;
      query.world_T_held = arm_.robot->world_T_palm(q) * arm_.carried->palm_T_object;
      query.held_mesh = arm_.carried_mesh;
    }
    if (const auto pair = checker_.check(q, arm_.hand, query))
      return pair->first + " and " + pair->second;
    if (arm_.tilt) {
      const double tilt = tiltFromUp(*arm_.tilt, arm_.robot->world_T_palm(q).linear());
      if (tilt > arm_.tilt->max_angle)
        return "the carried object tilted " + shortNumber(tilt * 180.0 / 3.14159265358979323846) +
               " deg from up, past its limit of " +
               shortNumber(arm_.tilt->max_angle * 180.0 / 3.14159265358979323846) + " deg";
    }
    return std::nullopt;
  }

 private:
  const ArmWorld& arm_;
  modeling::RobotCollisionChecker checker_;
  Eigen::Isometry3d saved_pose_ = Eigen::Isometry3d::Identity();
};

class Validity : public ob::StateValidityChecker {
 public:
  Validity(const ob::SpaceInformationPtr& si, ArmChecker& checker)
      : ob::StateValidityChecker(si), checker_(checker) {}
  bool isValid(const ob::State* state) const override {
    return si_->satisfiesBounds(state) && !checker_.collision(jointsOf(state));
  }

 private:
  ArmChecker& checker_;
};

// Checks a motion at configurations no more than `step` of robot motion apart (planning), or
// proves it free (the certified pass).
class ArmMotionValidator : public ob::MotionValidator {
 public:
  ArmMotionValidator(const ob::SpaceInformationPtr& si, const modeling::RobotModel& robot,
                     ArmChecker& checker, double step, const MotionCertifier* certifier)
      : ob::MotionValidator(si),
        robot_(robot),
        checker_(checker),
        step_(step),
        certifier_(certifier) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    if (certifier_) {
      const bool proven = certifier_->certify(jointsOf(s1), jointsOf(s2)).proven();
      (proven ? valid_ : invalid_)++;
      return proven;
    }
    std::pair<ob::State*, double> unused{nullptr, 0.0};
    return checkMotion(s1, s2, unused);
  }

  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& last_valid) const override {
    const modeling::PumaJoints a = jointsOf(s1), b = jointsOf(s2);
    const int steps =
        std::max(1, static_cast<int>(std::ceil(robot_.displacementBound(a, b) / step_)));
    for (int k = 1; k <= steps; ++k) {
      const double t = static_cast<double>(k) / steps;
      // Between two states within the joint limits, the whole segment is.
      if (checker_.collision(a + t * (b - a))) {
        const double t_last = static_cast<double>(k - 1) / steps;
        if (last_valid.first) setJoints(last_valid.first, a + t_last * (b - a));
        last_valid.second = t_last;
        invalid_++;
        return false;
      }
    }
    valid_++;
    return true;
  }

 private:
  const modeling::RobotModel& robot_;
  ArmChecker& checker_;
  double step_;
  const MotionCertifier* certifier_;
};

// Uniform joint samples from a seeded generator.
class SeededJointSampler : public ob::RealVectorStateSampler {
 public:
  SeededJointSampler(const ob::StateSpace* space, std::uint_fast32_t seed)
      : ob::RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

// Samples that keep a carried object's axis as upright as at the start: a palm position in the
// arm's reach and a turn about up, the palm's start orientation turned by it, solved by the
// PUMA's closed-form IK (one of the solutions within the limits at random). Uniform joint
// samples would meet a 15° limit about one time in sixty.
class UprightSampler : public SeededJointSampler {
 public:
  UprightSampler(const ob::StateSpace* space, std::uint_fast32_t seed,
                 const modeling::RobotModel& robot, const Eigen::Matrix3d& world_R_palm,
                 const Eigen::Vector3d& up)
      : SeededJointSampler(space, seed), robot_(robot), world_R_palm_(world_R_palm), up_(up) {
    const Eigen::Isometry3d& base = robot_.arm().chain().world_T_base();
    centre_ = base.translation();
    reach_ = robot_.reachFromJoint(1);
  }

  void sampleUniform(ob::State* state) override {
    const modeling::Puma560& arm = robot_.arm();
    for (int attempt = 0; attempt < 32; ++attempt) {
      Eigen::Isometry3d world_T_palm = Eigen::Isometry3d::Identity();
      world_T_palm.translation() =
          centre_ + reach_ * Eigen::Vector3d(rng_.uniformReal(-1, 1), rng_.uniformReal(-1, 1),
                                             rng_.uniformReal(-1, 1));
      world_T_palm.linear() =
          Eigen::AngleAxisd(rng_.uniformReal(-M_PI, M_PI), up_).toRotationMatrix() * world_R_palm_;
      const modeling::IkResult ik = arm.inverseKinematics(arm.flangePoseFor(world_T_palm));
      std::vector<const modeling::IkSolution*> within;
      for (const auto& s : ik.solutions)
        if (s.within_limits) within.push_back(&s);
      if (within.empty()) continue;
      setJoints(
          state,
          within[static_cast<std::size_t>(rng_.uniformInt(0, static_cast<int>(within.size()) - 1))]
              ->q);
      return;
    }
    ob::RealVectorStateSampler::sampleUniform(state);
  }

 private:
  const modeling::RobotModel& robot_;
  Eigen::Matrix3d world_R_palm_;
  Eigen::Vector3d up_;
  Eigen::Vector3d centre_;
  double reach_ = 1.0;
};

class SeededRrtConnect : public og::RRTConnect {
 public:
  SeededRrtConnect(const ob::SpaceInformationPtr& si, std::uint_fast32_t seed)
      : og::RRTConnect(si) {
    rng_.setLocalSeed(seed);
  }
};

class SeededSimplifier : public og::PathSimplifier {
 public:
  SeededSimplifier(const ob::SpaceInformationPtr& si, std::uint_fast32_t seed)
      : og::PathSimplifier(si) {
    rng_.setLocalSeed(seed);
  }
};

ob::PlannerPtr makePlanner(PathPlanner which, const ob::SpaceInformationPtr& si,
                           std::uint_fast32_t seed) {
  switch (which) {
    case PathPlanner::bitrrt:
      return std::make_shared<og::BiTRRT>(si);
    case PathPlanner::lazy_prm_star:
      return std::make_shared<og::LazyPRMstar>(si);
    case PathPlanner::rrt_connect:
      break;
  }
  return std::make_shared<SeededRrtConnect>(si, seed);
}

struct OmplOutcome {
  bool solved = false;
  std::vector<modeling::PumaJoints> waypoints;
  double planning_seconds = 0.0;
  double simplification_seconds = 0.0;
};

// One OMPL run: plan, simplify. `certifier` set: every motion is proven rather than sampled.
OmplOutcome runOmpl(const ArmWorld& arm, ArmChecker& checker, const modeling::PumaJoints& start,
                    const std::vector<modeling::PumaJoints>& goals,
                    const PathPlanningOptions& options, const MotionCertifier* certifier,
                    std::uint64_t pass, double time_left) {
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  const modeling::DhChain& chain = arm.robot->arm().chain();
  auto space = std::make_shared<ob::RealVectorStateSpace>(6);
  ob::RealVectorBounds bounds(6);
  for (std::size_t i = 0; i < 6; ++i) {
    bounds.setLow(static_cast<unsigned>(i), chain.joint(i).q_min);
    bounds.setHigh(static_cast<unsigned>(i), chain.joint(i).q_max);
  }
  space->setBounds(bounds);
  auto sampler_count = std::make_shared<std::uint64_t>(0);
  const std::uint64_t seed = options.seed;
  const modeling::RobotModel& robot = *arm.robot;
  const std::optional<TiltLimit> tilt = arm.tilt;
  const Eigen::Matrix3d world_R_palm = robot.world_T_palm(start).linear();
  space->setStateSamplerAllocator([=, &robot](const ob::StateSpace* s) -> ob::StateSamplerPtr {
    const std::uint_fast32_t sampler_seed = derivedSeed(seed, 100 * pass + 10 + (*sampler_count)++);
    if (tilt)
      return std::make_shared<UprightSampler>(s, sampler_seed, robot, world_R_palm, tilt->up);
    return std::make_shared<SeededJointSampler>(s, sampler_seed);
  });
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<Validity>(si, checker));
  si->setMotionValidator(
      std::make_shared<ArmMotionValidator>(si, robot, checker, options.planning_step, certifier));
  si->setup();

  auto problem = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<> start_state(space);
  setJoints(start_state.get(), start);
  problem->addStartState(start_state);
  auto goal = std::make_shared<ob::GoalStates>(si);
  for (const auto& q : goals) {
    ob::ScopedState<> g(space);
    setJoints(g.get(), q);
    goal->addState(g);
  }
  problem->setGoal(goal);

  OmplOutcome outcome;
  const Clock::time_point began = Clock::now();
  const ob::PlannerPtr planner =
      makePlanner(options.planner, si, derivedSeed(seed, 100 * pass + 1));
  planner->setProblemDefinition(problem);
  planner->setup();
  std::size_t iterations = 0;
  const ob::PlannerTerminationCondition stop(
      [&] { return ++iterations > options.max_iterations || secondsSince(began) > time_left; });
  const ob::PlannerStatus status = planner->solve(stop);
  outcome.planning_seconds = secondsSince(began);
  if (status != ob::PlannerStatus::EXACT_SOLUTION) return outcome;
  og::PathGeometric path = *problem->getSolutionPath()->as<og::PathGeometric>();
  const Clock::time_point simplifying = Clock::now();
  if (options.simplify) {
    SeededSimplifier simplifier(si, derivedSeed(seed, 100 * pass + 2));
    // Two shortcut passes: on path_planning_bench the planned paths came out 13.7 % longer than
    // the baseline's fully simplified ones after one, 8.5 % after two, 4.7 % with B-spline
    // smoothing as well, which however hugs obstacles: 21 of 100 proofs then failed, not 12, and
    // the median time rose from 1.6 to 2.6 ms.
    simplifier.reduceVertices(path);
    simplifier.collapseCloseVertices(path);
    simplifier.shortcutPath(path);
    simplifier.shortcutPath(path);
    simplifier.reduceVertices(path);
  }
  outcome.simplification_seconds = secondsSince(simplifying);
  for (std::size_t i = 0; i < path.getStateCount(); ++i)
    outcome.waypoints.push_back(jointsOf(path.getState(i)));
  outcome.solved = true;
  return outcome;
}

modeling::RobotClearance clearanceOf(const ArmWorld& arm) {
  return modeling::RobotClearance(*arm.robot, *arm.world, arm.hand, arm.carried, arm.hand_may_touch,
                                  arm.support);
}

MotionCertificateOptions withTilt(const ArmWorld& arm, MotionCertificateOptions options) {
  options.tilt = arm.tilt;
  return options;
}

}  // namespace

const char* toString(PathPlanner planner) {
  switch (planner) {
    case PathPlanner::rrt_connect:
      return "RRTConnect";
    case PathPlanner::bitrrt:
      return "BiTRRT";
    case PathPlanner::lazy_prm_star:
      return "LazyPRMstar";
  }
  return "unknown";
}

std::optional<std::string> armCollision(const ArmWorld& world, const modeling::PumaJoints& q) {
  ArmChecker checker(world);
  return checker.collision(q);
}

MotionCertificate certifyArmMotion(const ArmWorld& world,
                                   const std::vector<modeling::PumaJoints>& waypoints,
                                   const MotionCertificateOptions& options) {
  const modeling::RobotClearance clearance = clearanceOf(world);
  return MotionCertifier(clearance, withTilt(world, options)).certify(waypoints);
}

PathPlanResult planArmPath(const ArmWorld& arm, const modeling::PumaJoints& start,
                           const std::vector<modeling::PumaJoints>& goals,
                           const PathPlanningOptions& options) {
  const Clock::time_point began = Clock::now();
  PathPlanResult result;
  ArmChecker checker(arm);
  const auto finish = [&](PathStatus status, std::string message) {
    result.status = status;
    result.message = std::move(message);
    result.statistics.seconds = secondsSince(began);
    return result;
  };
  if (!arm.robot->arm().chain().withinLimits(start, 1e-9))
    return finish(PathStatus::start_in_collision, "the start is outside the joint limits");
  if (const auto collision = checker.collision(start))
    return finish(PathStatus::start_in_collision,
                  "collision between " + *collision + " at the start");

  std::vector<modeling::PumaJoints> free_goals;
  std::vector<std::size_t> goal_index;
  std::string first_goal_collision;
  for (std::size_t g = 0; g < goals.size(); ++g) {
    const auto collision = checker.collision(goals[g]);
    if (!collision && arm.robot->arm().chain().withinLimits(goals[g], 1e-9)) {
      free_goals.push_back(goals[g]);
      goal_index.push_back(g);
    } else if (first_goal_collision.empty()) {
      first_goal_collision =
          collision ? "collision between " + *collision : std::string("outside the joint limits");
    }
  }
  if (free_goals.empty())
    return finish(PathStatus::goal_in_collision,
                  (goals.size() == 1 ? "the goal: "
                                     : "every goal configuration (" + std::to_string(goals.size()) +
                                           "), the first: ") +
                      first_goal_collision);

  const modeling::RobotClearance clearance = clearanceOf(arm);
  const MotionCertifier certifier(clearance, withTilt(arm, options.certificate));
  const auto certified = [&](const std::vector<modeling::PumaJoints>& waypoints) {
    const Clock::time_point t = Clock::now();
    const MotionCertificate certificate = certifier.certify(waypoints);
    result.statistics.certification_seconds += secondsSince(t);
    result.statistics.certificate_evaluations += certificate.evaluations;
    return certificate;
  };
  // Which goal a path ended at.
  const auto goalReached = [&](const modeling::PumaJoints& q) {
    std::size_t best = 0;
    for (std::size_t g = 1; g < free_goals.size(); ++g)
      if ((free_goals[g] - q).norm() < (free_goals[best] - q).norm()) best = g;
    return best;
  };

  // The straight motion first: most moves in an open cell need no planning.
  const MotionCertificate start_proof = certified({start});
  if (!start_proof.proven())
    return finish(PathStatus::start_in_collision,
                  "the start keeps less than " +
                      shortNumber(options.certificate.min_clearance * 1e3) + " mm between " +
                      start_proof.what + ", so no motion from it can be proven free");
  // A goal nearer anything than the margin cannot be reached by a proven motion: dropped here, so
  // that planning does not spend its budget on it.
  std::string first_close_goal;
  for (std::size_t g = free_goals.size(); g-- > 0;) {
    const MotionCertificate proof = certified({free_goals[g]});
    if (proof.proven()) continue;
    first_close_goal = proof.what;
    free_goals.erase(free_goals.begin() + static_cast<std::ptrdiff_t>(g));
    goal_index.erase(goal_index.begin() + static_cast<std::ptrdiff_t>(g));
  }
  if (free_goals.empty())
    return finish(PathStatus::goal_in_collision,
                  "the goal keeps less than " +
                      shortNumber(options.certificate.min_clearance * 1e3) + " mm between " +
                      first_close_goal + ", so no motion into it can be proven free");
  for (std::size_t g = 0; g < free_goals.size(); ++g) {
    const MotionCertificate proof = certified({start, free_goals[g]});
    if (proof.proven()) {
      result.waypoints = {start, free_goals[g]};
      result.goal = goal_index[g];
      result.statistics.direct = true;
      result.statistics.least_clearance = proof.least_clearance;
      return finish(PathStatus::found, "");
    }
  }

  // Planning with sampled motions, then with proven ones only when the first path's proof fails:
  // when sampled motions find no path, proven ones (a subset) find none either.
  std::string failure;
  for (std::uint64_t pass = 0; pass < 2; ++pass) {
    const double time_left = options.plan_time - secondsSince(began);
    if (time_left <= 0.0) {
      failure += (failure.empty() ? "" : "; ") +
                 std::string("no time left to plan again with proven motions");
      break;
    }
    const OmplOutcome outcome = runOmpl(arm, checker, start, free_goals, options,
                                        pass == 0 ? nullptr : &certifier, pass, time_left);
    result.statistics.planning_seconds += outcome.planning_seconds;
    result.statistics.simplification_seconds += outcome.simplification_seconds;
    if (!outcome.solved) {
      failure += (failure.empty() ? "" : "; planning again with proven motions: ") +
                 std::string("no path found within ") + shortNumber(options.plan_time) + " s or " +
                 std::to_string(options.max_iterations) + " iterations";
      break;
    }
    const MotionCertificate proof = certified(outcome.waypoints);
    if (proof.proven()) {
      result.waypoints = outcome.waypoints;
      result.goal = goal_index[goalReached(outcome.waypoints.back())];
      result.statistics.fallback = pass > 0;
      result.statistics.least_clearance = proof.least_clearance;
      return finish(PathStatus::found, "");
    }
    failure += (failure.empty() ? "" : "; ") +
               std::string("the path found could not be proven free: segment ") +
               std::to_string(proof.segment + 1) + " " + describe(proof.status) + " (" +
               proof.what + ")";
  }
  return finish(PathStatus::no_path, failure);
}

}  // namespace srps::control
