#include "control/path_planner.hpp"

#include "tests/control/arm_motion_support.hpp"
#include "tests/control/simulation_support.hpp"

#include "control/detail/goin_expansion.hpp"
#include "modeling/geometry/roll_pitch_yaw.hpp"

#include <gtest/gtest.h>

#include <numbers>

namespace srps::control {
namespace {

using test::aboveBlock;
using test::blockedScene;
using test::ready;

TEST(PathPlanner, GoesRoundAnObstacleTheDirectMotionHits) {
  const modeling::RobotModel robot = test::shippedRobot();
  const modeling::Scene scene = blockedScene(robot);
  Simulator simulator(scene, robot);
  const ArmWorld arm = simulator.armWorld();
  const modeling::PumaJoints goal = aboveBlock(simulator.robot());
  ASSERT_FALSE(armCollision(arm, ready()));
  ASSERT_FALSE(armCollision(arm, goal));
  const auto direct = test::fineCollision(arm, {ready(), goal});
  ASSERT_TRUE(direct);
  EXPECT_NE(direct->find("cube"), std::string::npos) << *direct;

  const PathPlanResult planned = planArmPath(arm, ready(), {goal});
  ASSERT_EQ(planned.status, PathStatus::found) << planned.message;
  EXPECT_FALSE(planned.statistics.direct);
  ASSERT_GE(planned.waypoints.size(), 3u);
  EXPECT_EQ(planned.waypoints.front(), ready());
  EXPECT_EQ(planned.waypoints.back(), goal);
  for (const auto& q : planned.waypoints)
    EXPECT_TRUE(simulator.robot().arm().chain().withinLimits(q, 1e-9));
  EXPECT_EQ(test::fineCollision(arm, planned.waypoints), std::nullopt);
  EXPECT_GE(planned.statistics.least_clearance, PathPlanningOptions{}.certificate.min_clearance);
}

TEST(PathPlanner, TheSameSeedGivesTheSamePath) {
  const modeling::RobotModel robot = test::shippedRobot();
  Simulator simulator(blockedScene(robot), robot);
  const modeling::PumaJoints goal = aboveBlock(simulator.robot());
  PathPlanningOptions options;
  options.seed = 42;
  const PathPlanResult first = planArmPath(simulator.armWorld(), ready(), {goal}, options);
  // Another plan in between must not change the next one (OMPL's process-wide seed sequence).
  options.seed = 43;
  (void)planArmPath(simulator.armWorld(), ready(), {goal}, options);
  options.seed = 42;
  const PathPlanResult second = planArmPath(simulator.armWorld(), ready(), {goal}, options);
  ASSERT_EQ(first.status, PathStatus::found);
  ASSERT_EQ(first.waypoints.size(), second.waypoints.size());
  for (std::size_t i = 0; i < first.waypoints.size(); ++i)
    EXPECT_EQ(first.waypoints[i], second.waypoints[i]);
}

TEST(PathPlanner, NamesTheBodiesOfAStartOrGoalInCollision) {
  const modeling::RobotModel robot = test::shippedRobot();
  modeling::Scene scene = test::tableAndBlock();
  scene.obstacles.push_back(
      test::cubeAt("post", robot.arm().chain().world_T_tool(ready()).translation(), 0.03));
  Simulator simulator(scene, robot);
  const PathPlanResult from_inside =
      planArmPath(simulator.armWorld(), ready(), {aboveBlock(simulator.robot())});
  EXPECT_EQ(from_inside.status, PathStatus::start_in_collision);
  EXPECT_NE(from_inside.message.find("post"), std::string::npos) << from_inside.message;

  const modeling::PumaJoints elsewhere = aboveBlock(simulator.robot());
  const PathPlanResult into = planArmPath(simulator.armWorld(), elsewhere, {ready()});
  EXPECT_EQ(into.status, PathStatus::goal_in_collision);
  EXPECT_NE(into.message.find("post"), std::string::npos) << into.message;
}

TEST(PathPlanner, ProvesAnOpenMotionWithoutPlanning) {
  const modeling::RobotModel robot = test::shippedRobot();
  Simulator simulator(test::tableAndBlock(), robot);
  const PathPlanResult planned =
      planArmPath(simulator.armWorld(), ready(), {aboveBlock(simulator.robot())});
  ASSERT_EQ(planned.status, PathStatus::found);
  EXPECT_TRUE(planned.statistics.direct);
  EXPECT_EQ(planned.waypoints.size(), 2u);
}

// The certificate against an analytic case: the arm swings its waist alone past a thin plate.
// Every robot point turns about the joint-1 axis, so the proof must fail exactly when the plate
// lies in the swept volume, and hold with the plate out of reach.
TEST(MotionCertifier, AWaistSwingIsProvenOnlyWhenThePlateIsOutOfReach) {
  const modeling::RobotModel robot = test::shippedRobot();
  const modeling::PumaJoints from = ready();
  modeling::PumaJoints to = from;
  to[0] = std::numbers::pi / 2;
  // The forearm stands upright at the shoulder offset from the joint-1 axis and swings on a
  // circle about it: the plate stands radially across that circle halfway, thin along it, at the
  // forearm's height.
  const modeling::ChainFrames frames = robot.arm().chain().forwardKinematics(from);
  const Eigen::Vector3d elbow = frames.base_T_link[2].translation(),
                        wrist = frames.base_T_link[3].translation();
  const Eigen::Vector3d wrist_to =
      robot.arm().chain().forwardKinematics(to).base_T_link[3].translation();
  const Eigen::Vector3d bisector =
      Eigen::Vector3d(wrist.x() + wrist_to.x(), wrist.y() + wrist_to.y(), 0.0).normalized();
  const double radius = std::hypot(wrist.x(), wrist.y());
  for (const double lift : {0.0, 2.0}) {  // the plate in the swept volume, then far above it
    modeling::Scene scene;
    modeling::Obstacle plate;
    plate.name = "plate";
    modeling::OrientedBox box;
    box.world_T_box.translation() =
        radius * bisector + Eigen::Vector3d(0.0, 0.0, 0.5 * (elbow.z() + wrist.z()) + 0.05 + lift);
    box.world_T_box.linear().col(0) =
        Eigen::Vector3d::UnitZ().cross(bisector);  // thin along the swing
    box.world_T_box.linear().col(1) = bisector;
    box.world_T_box.linear().col(2) = Eigen::Vector3d::UnitZ();
    box.half_extents = Eigen::Vector3d(0.005, 0.07, 0.12);
    plate.shape = box;
    scene.obstacles.push_back(plate);
    Simulator simulator(scene, robot);
    const ArmWorld arm = simulator.armWorld();
    ASSERT_FALSE(armCollision(arm, from));
    ASSERT_FALSE(armCollision(arm, to));
    const MotionCertificate proof = certifyArmMotion(arm, {from, to});
    const auto fine = test::fineCollision(arm, {from, to});
    if (lift == 0.0) {
      ASSERT_TRUE(fine) << "the plate was meant to stand in the swept volume";
      EXPECT_FALSE(proof.proven());
      EXPECT_NE(proof.what.find("plate"), std::string::npos) << proof.what;
    } else {
      EXPECT_FALSE(fine);
      EXPECT_TRUE(proof.proven()) << describe(proof.status) << " " << proof.what;
    }
  }
}

}  // namespace
}  // namespace srps::control
