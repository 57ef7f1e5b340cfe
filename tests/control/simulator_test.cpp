// The simulator and interpreter on a table and a block: grasp, hold, carry, release, and
// collisions that stop the program at their line, a 5 mm plate included.
#include "tests/control/simulation_support.hpp"

#include "modeling/geometry/mesh_topology.hpp"
#include "modeling/world/robot_collision.hpp"
#include "modeling/world/scene_description.hpp"
#include "tests/support/test_data.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <numbers>
#include <sstream>

namespace srps::control {
namespace {

using test::kApproach;
using test::runText;
using ::testing::HasSubstr;

// The palm of `GO P 600 -150 0 180 0 0`: at (0.6, −0.15, 0) m, facing down.
Eigen::Isometry3d palmDown() {
  Eigen::Isometry3d world_T_palm = Eigen::Isometry3d::Identity();
  world_T_palm.translation() = Eigen::Vector3d(0.6, -0.15, 0.0);
  world_T_palm.linear() = modeling::rotationFromRpy(std::numbers::pi, 0.0, 0.0);
  return world_T_palm;
}

TEST(Simulator, MotionsReportHowTheyEndedWithTheBodiesAndWhereTheArmStopped) {
  Simulator sim(test::tableAndBlock(), test::shippedRobot());
  const MotionResult start = sim.checkStart();
  ASSERT_TRUE(start.ok()) << start.message;
  EXPECT_EQ(start.configuration, sim.arm());

  // The palm 50 mm below the table top, beside the block: the joint motion there meets the table.
  Eigen::Isometry3d under = palmDown();
  under.translation() = Eigen::Vector3d(0.6, 0.1, -0.35);
  const modeling::Puma560& arm = sim.robot().arm();
  const auto ik = arm.nearestSolution(arm.flangePoseFor(under), sim.arm());
  ASSERT_TRUE(ik.solution);
  const MotionResult into = sim.moveJoints(ik.solution->q);
  ASSERT_EQ(into.status, MotionStatus::collision) << into.message;
  ASSERT_TRUE(into.bodies);
  EXPECT_EQ(into.bodies->second, "table");
  EXPECT_THAT(into.message, HasSubstr("collision between " + into.bodies->first + " and table"));
  EXPECT_EQ(into.configuration, sim.arm());  // the last free step, short of the target
  EXPECT_GT((into.configuration - ik.solution->q).norm(), 1e-3);

  // Three metres away: the line leaves the arm's reach part of the way, where the arm stops.
  const modeling::PumaJoints before = sim.arm();
  Eigen::Isometry3d far = palmDown();
  far.translation() = Eigen::Vector3d(3.0, 0.0, 0.0);
  const MotionResult reach = sim.moveStraight(far);
  EXPECT_EQ(reach.status, MotionStatus::unreachable) << reach.message;
  EXPECT_FALSE(reach.bodies);
  EXPECT_EQ(reach.configuration, sim.arm());
  EXPECT_GT((reach.configuration - before).norm(), 1e-3);
  EXPECT_LT((sim.robot().world_T_palm(sim.arm()).translation() - far.translation()).norm(), 2.9);
  EXPECT_EQ(statusName(reach.status), "unreachable");

  // A posture of a two-fingered hand does not fit this one.
  GraspRequest two;
  two.target.fingers.resize(2);
  std::vector<std::string> warnings;
  const MotionResult wrong = sim.grasp(two, warnings);
  EXPECT_EQ(wrong.status, MotionStatus::invalid_request);
  EXPECT_THAT(wrong.message, HasSubstr("the posture has 2 fingers, the hand 3"));

  // Back to where the program started: completed, at the target.
  const MotionResult back = sim.moveJoints(start.configuration);
  EXPECT_TRUE(back.ok()) << back.message;
  EXPECT_EQ(back.configuration, start.configuration);
}

TEST(Simulator, GraspOnABoxClosesUntilContactAndHoldsThenOpenReleases) {
  Simulator sim(test::tableAndBlock(), test::shippedRobot());
  const RunResult approach =
      runText(std::string(kApproach) + "GRASP tripod FORCE 8 TOUCH F1.3 F2.3 F3.3\n", sim);
  ASSERT_TRUE(approach.ok()) << formatRunError(*approach.error);
  EXPECT_TRUE(approach.warnings.empty());
  const std::vector<TraceContact> contacts = sim.contacts();
  ASSERT_EQ(contacts.size(), 3u);
  const Eigen::Isometry3d world_T_block = sim.objectPose(0);
  for (const TraceContact& c : contacts) {
    SCOPED_TRACE(c.segment);
    EXPECT_TRUE(c.fingertip);
    EXPECT_EQ(c.object, "block");
    // Each finger stopped where eq. (2) reached FORCE: Kc √depth = 8 N → depth = 16 µm.
    EXPECT_NEAR(c.force.norm(), 8.0, 0.08);
    EXPECT_NEAR(c.depth, 16e-6, 0.4e-6);
    EXPECT_NEAR(2000.0 * std::sqrt(c.depth), c.force.norm(), 1e-9);
    // On a side face of the block: the normal horizontal, the point on the face.
    EXPECT_NEAR(c.normal.z(), 0.0, 1e-9);
    const Eigen::Vector3d local = world_T_block.inverse() * c.point;
    EXPECT_NEAR(std::max(std::abs(local.x()), std::abs(local.y())), 0.025, 1e-9);
    EXPECT_NEAR(c.force.normalized().dot(-c.normal), 1.0, 1e-9);  // along −s, into the block
  }
  EXPECT_TRUE(sim.holding().holds) << sim.holding().reason;
  ASSERT_TRUE(sim.heldObject());

  // Carried: 100 mm straight up, the block moves with the palm.
  const Eigen::Vector3d before = sim.objectPose(0).translation();
  const RunResult lift = runText("FRAME block = OBJECT block\nGOS P 0 0 297 180 0 0\n", sim);
  ASSERT_TRUE(lift.ok()) << formatRunError(*lift.error);
  EXPECT_NEAR((sim.objectPose(0).translation() - before).z(), 0.1, 1e-6);
  EXPECT_NEAR((sim.objectPose(0).translation() - before).head<2>().norm(), 0.0, 1e-6);

  // Lifted, set down 2 mm above the table and opened: no longer held, and it lies on the table.
  Simulator sim2(test::tableAndBlock(), test::shippedRobot());
  ASSERT_TRUE(
      runText(std::string(kApproach) +
                  "GRASP tripod FORCE 8\nGOS P 0 0 247 180 0 0\nGOS P 0 0 199 180 0 0\nOPEN\n",
              sim2)
          .ok());
  EXPECT_FALSE(sim2.holding().holds);
  EXPECT_FALSE(sim2.heldObject());
  EXPECT_TRUE(sim2.contacts().empty());
  // Open above the table with nothing beside the fingers: turned out all the way, clear of the
  // block, so the arm's next motion needs no leave to touch it.
  const modeling::HandConfiguration wide = sim2.robot().hand().releaseConfiguration();
  for (std::size_t f = 0; f < 3; ++f)
    EXPECT_EQ(sim2.hand().fingers[f], wide.fingers[f]) << "finger " << f;
  EXPECT_FALSE(sim2.releasedObject());
  double lowest = 1e9;
  for (const auto& v : sim2.scene().objects[0].mesh.vertices)
    lowest = std::min(lowest, (sim2.objectPose(0) * v).z());
  EXPECT_NEAR(lowest, -0.3, 1e-9);  // dropped the 2 mm back onto the table
}

TEST(Simulator, ACarriedObjectThatHitsAnObstacleStopsTheProgram) {
  // A 25 mm kerb on the table 60 mm beside the block: lifted 10 mm and carried sideways, the
  // block's foot meets it while the fingertips (48 mm up and higher) pass over it.
  modeling::Scene scene = test::tableAndBlock();
  modeling::Obstacle kerb;
  kerb.name = "kerb";
  modeling::OrientedBox box;
  box.world_T_box.translation() = Eigen::Vector3d(0.6, -0.06, -0.3 + 0.0125);
  box.half_extents = Eigen::Vector3d(0.1, 0.005, 0.0125);
  kerb.shape = box;
  scene.obstacles.push_back(kerb);
  Simulator sim(scene, test::shippedRobot());
  const RunResult result =
      runText(std::string(kApproach) +
                  "GRASP tripod FORCE 8\nGOS P 0 0 207 180 0 0\nGOS P 100 0 207 180 0 0\n",
              sim);
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.error->location.line, 10);
  EXPECT_THAT(formatRunError(*result.error),
              HasSubstr("test.srps:10:1: GOS: collision between block and kerb at J "));
  // Stopped short: the block's +y face (−y in the block frame) is still before the kerb.
  EXPECT_LT(sim.objectPose(0).translation().y() + 0.025, -0.065 + 1e-9);
  EXPECT_TRUE(sim.heldObject());
}

TEST(Simulator, AFingertipOnAnUntouchableFaceIsAnError) {
  modeling::Scene scene = test::tableAndBlock();
  // Only the top and bottom faces may be touched.
  std::vector<bool>& touchable = scene.objects[0].touchable;
  for (std::size_t t = 0; t < touchable.size(); ++t) {
    const Eigen::Vector3d n = scene.objects[0].mesh.areaNormal(t).normalized();
    touchable[t] = std::abs(n.z()) > 0.5;
  }
  Simulator sim(scene, test::shippedRobot());
  const RunResult result = runText(std::string(kApproach) + "GRASP tripod FORCE 8\n", sim);
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.error->location.line, 8);
  EXPECT_THAT(result.error->message, HasSubstr(" (fingertip) touches 'block' on triangle "));
  EXPECT_THAT(result.error->message, HasSubstr("which the scene marks untouchable"));
}

TEST(Simulator, AGraspWhoseFingersCannotReachIsReportedAndDoesNotHold) {
  Simulator sim(test::tableAndBlock(), test::shippedRobot());
  // The palm 300 mm above the block's base: the fingertips end 40 mm above its top.
  const RunResult result = runText(
      "FRAME block = OBJECT block\nLOAD high = P 0 0 300 180 0 0\nGO high\nGRASP tripod FORCE 8\n",
      sim);
  ASSERT_TRUE(result.ok()) << formatRunError(*result.error);
  ASSERT_EQ(result.warnings.size(), 3u);
  EXPECT_EQ(result.warnings[0].location.line, 4);
  EXPECT_THAT(formatRunWarning(result.warnings[0]),
              HasSubstr("test.srps:4:1: warning: GRASP: finger F1 closed to its posture without "
                        "touching anything"));
  EXPECT_TRUE(sim.contacts().empty());
  EXPECT_FALSE(sim.holding().holds);
}

TEST(Simulator, ASegmentOutsideTouchIsAnError) {
  // A 20 mm cube held in the air against the inner side of F1's proximal phalanx (palm frame:
  // F1's base at x = 50 mm, the fingers along z, the cube 20-40 mm out): closing, that phalanx
  // meets it long before any fingertip could, and only F2.3 may touch.
  modeling::RobotModel robot = test::shippedRobot();
  const Eigen::Isometry3d world_T_palm = palmDown();
  modeling::Scene scene;
  modeling::SceneObject cube;
  cube.name = "cube";
  cube.mesh = modeling::makeBox(Eigen::Vector3d::Constant(-0.01), Eigen::Vector3d::Constant(0.01));
  cube.world_T_object = world_T_palm * Eigen::Translation3d(0.03, 0.0, 0.04);
  cube.touchable.assign(cube.mesh.triangleCount(), true);
  scene.objects.push_back(cube);
  Simulator sim(scene, std::move(robot));
  const RunResult result = runText("GO P 600 -150 0 180 0 0\nGRASP tripod TOUCH F2.3\n", sim);
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.error->location.line, 2);
  EXPECT_THAT(
      formatRunError(*result.error),
      HasSubstr("test.srps:2:1: GRASP: F1.1 touches 'cube' (TOUCH does not allow it) at J "));
  // Allowed, the same phalanx stops there while the joints beyond it go on.
  Simulator allowed(scene, test::shippedRobot());
  const RunResult ok = runText("GO P 600 -150 0 180 0 0\nGRASP tripod TOUCH F1.1 F2.3\n", allowed);
  ASSERT_TRUE(ok.ok()) << formatRunError(*ok.error);
  const modeling::FingerJoints f1 = allowed.hand().fingers[0];
  EXPECT_LT(f1[1], 40.0 * std::numbers::pi / 180.0 - 1e-3);  // stopped short of the posture
  // The joints beyond went on past where the phalanx's stop found them (all joints move in
  // proportion, 30/40 of the proximal one), until the fingertips met below the palm.
  EXPECT_GT(f1[2], 30.0 / 40.0 * f1[1] + 0.1);
  EXPECT_EQ(f1[2], f1[3]);
  EXPECT_LE(f1[2], 30.0 * std::numbers::pi / 180.0 + 1e-9);
  ASSERT_FALSE(allowed.contacts().empty());
  EXPECT_EQ(allowed.contacts().front().segment, "F1.1");
}

TEST(Simulator, MovingThroughAnObstacleStopsAtItsLineWithTheCollision) {
  modeling::Scene scene = test::tableAndBlock();
  modeling::Obstacle wall;
  wall.name = "wall";
  modeling::OrientedBox box;
  box.world_T_box.translation() = Eigen::Vector3d(0.3, 0.3, 0.0);
  box.half_extents = Eigen::Vector3d(0.2, 0.01, 0.3);
  wall.shape = box;
  scene.obstacles.push_back(wall);
  Simulator sim(scene, test::shippedRobot());
  // Turning the waist from 0 to 90 deg swings the straight-up arm's hand (offset by d3 along
  // −y) round into the wall.
  const RunResult result =
      runText("LOAD a = J 0 30 -90 0 0 0\nGO a\n\n  GO J 90 30 -90 0 0 0\n", sim);
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.error->location.line, 4);
  EXPECT_EQ(result.error->location.column, 3);
  EXPECT_THAT(formatRunError(*result.error), HasSubstr("test.srps:4:3: GO: collision between "));
  EXPECT_THAT(result.error->message, HasSubstr(" and wall at J "));
  // The arm stopped short of the wall.
  EXPECT_GT(sim.arm()[0], 0.0);
  EXPECT_LT(sim.arm()[0], 0.5 * std::numbers::pi);
}

// A thin plate that a fixed joint-space resolution steps over. The waist turns 30 deg with the
// palm facing down over the table; the plate, 5 mm thick, stands in the radial plane at an
// angle halfway between two samples of the coarse check (1 % of the waist's 320 deg range,
// 3.2 deg: about 40 mm of fingertip travel) and reaches up only to just above the lowest
// fingertip's centre, in a band around that fingertip's radius.
TEST(Simulator, AFiveMillimetrePlateBetweenCoarseJointStepsIsStillCaught) {
  modeling::RobotModel robot = test::shippedRobot();
  modeling::Scene scene;  // no table: the plate alone
  const modeling::Puma560& arm = robot.arm();
  Eigen::Isometry3d world_T_palm = Eigen::Isometry3d::Identity();
  world_T_palm.translation() = Eigen::Vector3d(0.7, -0.15, -0.05);
  world_T_palm.linear() = modeling::rotationFromRpy(std::numbers::pi, 0.0, 0.0);
  const auto start =
      arm.nearestSolution(arm.flangePoseFor(world_T_palm), SimulationOptions{}.start);
  ASSERT_TRUE(start.solution);
  const modeling::PumaJoints qa = start.solution->q;
  modeling::PumaJoints qb = qa;
  qb[0] += 30.0 * std::numbers::pi / 180.0;
  const modeling::HandConfiguration open = robot.hand().openConfiguration();

  // Fingertip positions at qa: the lowest one and its radius from the waist axis.
  const std::vector<modeling::RobotBody> bodies = robot.bodies(qa, open);
  Eigen::Vector3d tip = Eigen::Vector3d::Constant(1e9);
  for (const auto& b : bodies)
    if (b.fingertip) {
      const Eigen::Vector3d c = std::get<modeling::Sphere>(b.shape).centre;
      if (c.z() < tip.z() - 1e-9 ||
          (std::abs(c.z() - tip.z()) < 1e-9 && c.head<2>().norm() > tip.head<2>().norm()))
        tip = c;
    }
  const double radius = tip.head<2>().norm();
  const double tip_angle = std::atan2(tip.y(), tip.x());

  // The coarse check: joint steps of at most 1 % of each joint's range.
  int coarse_steps = 1;
  for (int i = 0; i < 6; ++i) {
    const auto& j = arm.chain().joint(static_cast<std::size_t>(i));
    coarse_steps = std::max(
        coarse_steps,
        static_cast<int>(std::ceil(std::abs(qb[i] - qa[i]) / (0.01 * (j.q_max - j.q_min)))));
  }
  const double coarse = (qb[0] - qa[0]) / coarse_steps;
  ASSERT_GT(coarse * radius, 0.035);  // the fingertip moves more than its 24 mm + 5 mm per step

  modeling::Obstacle plate;
  plate.name = "plate";
  modeling::OrientedBox box;
  const double plate_angle = tip_angle + 4.5 * coarse;  // halfway between samples 4 and 5
  box.world_T_box.linear() =
      Eigen::AngleAxisd(plate_angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  box.world_T_box.translation() = Eigen::Vector3d(radius * std::cos(plate_angle),
                                                  radius * std::sin(plate_angle), tip.z() - 0.045);
  box.half_extents = Eigen::Vector3d(
      0.02, 0.0025, 0.05);  // radial ±20 mm, 5 mm thick, top 5 mm above the tip centre
  plate.shape = box;
  scene.obstacles.push_back(plate);

  // The coarse check sees nothing at any of its samples ...
  modeling::CollisionWorld world;
  const modeling::SceneBodies scene_bodies = modeling::addToCollisionWorld(scene, world);
  (void)scene_bodies;
  modeling::RobotCollisionChecker checker(robot, world);
  for (int k = 0; k <= coarse_steps; ++k) {
    const modeling::PumaJoints q = qa + (qb - qa) * (static_cast<double>(k) / coarse_steps);
    EXPECT_FALSE(checker.check(q, open, {})) << "coarse sample " << k;
  }
  // ... but the plate is in the way: the fingertip passes through it in between.
  bool hit = false;
  for (int k = 0; k <= 1000 && !hit; ++k)
    hit = checker.check(qa + (qb - qa) * (k / 1000.0), open, {}).has_value();
  ASSERT_TRUE(hit);

  // The simulator's steps (≤ 2 mm of any point) catch it, at the GO's line.
  Simulator sim(scene, std::move(robot));
  char program[512];
  std::snprintf(program, sizeof program,
                "GO J %.9f %.9f %.9f %.9f %.9f %.9f\nGO J %.9f %.9f %.9f %.9f %.9f %.9f\n",
                qa[0] * 180 / std::numbers::pi, qa[1] * 180 / std::numbers::pi,
                qa[2] * 180 / std::numbers::pi, qa[3] * 180 / std::numbers::pi,
                qa[4] * 180 / std::numbers::pi, qa[5] * 180 / std::numbers::pi,
                qb[0] * 180 / std::numbers::pi, qb[1] * 180 / std::numbers::pi,
                qb[2] * 180 / std::numbers::pi, qb[3] * 180 / std::numbers::pi,
                qb[4] * 180 / std::numbers::pi, qb[5] * 180 / std::numbers::pi);
  const RunResult result = runText(program, sim);
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.error->location.line, 2);
  EXPECT_THAT(result.error->message, HasSubstr(".3 and plate at J "));
}

TEST(Simulator, GosFollowsAStraightLine) {
  Simulator sim(test::tableAndBlock(), test::shippedRobot());
  ASSERT_TRUE(runText("FRAME block = OBJECT block\nGO P 0 0 350 180 0 0\n", sim).ok());
  const Eigen::Vector3d a = sim.robot().world_T_palm(sim.arm()).translation();
  const std::size_t first = sim.trace().size();
  ASSERT_TRUE(runText("FRAME block = OBJECT block\nGOS P 100 50 250 180 0 0\n", sim).ok());
  const Eigen::Vector3d b = sim.robot().world_T_palm(sim.arm()).translation();
  ASSERT_GT(sim.trace().size(), first + 5);
  for (std::size_t i = first; i < sim.trace().size(); ++i) {
    const Eigen::Vector3d p = sim.robot().world_T_palm(sim.trace()[i].arm).translation();
    const Eigen::Vector3d d = (b - a).normalized();
    EXPECT_LT(((p - a) - (p - a).dot(d) * d).norm(), 1e-6);
  }
}

TEST(Simulator, TheExampleProgramRunsOnTheExampleSceneAndTheTraceIsDeterministic) {
  const auto once = [] {
    const modeling::Scene scene =
        modeling::loadScene(test::sourceDir() / "data/scenes/table_block.yaml");
    auto sim = std::make_unique<Simulator>(scene, test::shippedRobot());
    const ParseResult parsed =
        parseProgram(srps::test::slurp(test::sourceDir() / "data/programs/pick.srps"), "pick.srps");
    EXPECT_TRUE(parsed.ok());
    const RunResult result = runProgram(parsed.program, *sim);
    EXPECT_TRUE(result.ok()) << formatRunError(*result.error);
    EXPECT_EQ(result.statements_run, static_cast<int>(parsed.program.statements.size()));
    return sim;
  };
  const auto first = once();
  const auto second = once();
  // The block was carried 200 mm to the left and set down on the table.
  EXPECT_NEAR(first->objectPose(0).translation().y(), 0.05, 1e-4);
  EXPECT_NEAR(first->objectPose(0).translation().z(), -0.3, 1e-9);
  bool held = false;
  for (const TraceStep& s : first->trace()) held = held || s.held;
  EXPECT_TRUE(held);
  ASSERT_EQ(first->trace().size(), second->trace().size());
  for (std::size_t i = 0; i < first->trace().size(); ++i) {
    const TraceStep& a = first->trace()[i];
    const TraceStep& b = second->trace()[i];
    ASSERT_EQ(a.time, b.time);
    ASSERT_EQ(a.arm, b.arm);
    ASSERT_EQ(a.hand, b.hand);
    ASSERT_EQ(a.contacts.size(), b.contacts.size());
    for (std::size_t c = 0; c < a.contacts.size(); ++c)
      ASSERT_EQ(a.contacts[c].force, b.contacts[c].force);
    ASSERT_EQ(a.held, b.held);
    ASSERT_EQ(a.line, b.line);
  }
}

TEST(Simulator, GosStopsWhereTheLineLeavesTheWorkspaceOrPassesASingularity) {
  Simulator far(test::tableAndBlock(), test::shippedRobot());
  const RunResult out = runText("GO J 0 45 -135 0 45 0\nGOS P 1500 -150 200 180 0 0\n", far);
  ASSERT_FALSE(out.ok());
  EXPECT_EQ(out.error->location.line, 2);
  EXPECT_THAT(out.error->message, HasSubstr("the straight line leaves the reachable workspace"));
  // From θ5 = +20 deg to the pose of θ5 = −20 deg (the rest alike): the line's wrist passes θ5 = 0.
  Simulator wrist(test::tableAndBlock(), test::shippedRobot());
  const modeling::PumaJoints q =
      (modeling::PumaJoints() << 0.3, 0.6, -2.6, 0.4, -20.0 * std::numbers::pi / 180.0, 0.2)
          .finished();
  const Eigen::Isometry3d goal = wrist.robot().world_T_palm(q);
  const Eigen::Vector3d rpy = modeling::rpyFromRotation(goal.linear()) * 180.0 / std::numbers::pi;
  char program[256];
  std::snprintf(program, sizeof program,
                "GO J %.6f 34.3774677 -148.9690267 22.9183118 20 11.4591559\nGOS P %.6f %.6f %.6f "
                "%.9f %.9f %.9f\n",
                0.3 * 180 / std::numbers::pi, goal.translation().x() * 1e3,
                goal.translation().y() * 1e3, goal.translation().z() * 1e3, rpy.x(), rpy.y(),
                rpy.z());
  const RunResult through = runText(program, wrist);
  ASSERT_FALSE(through.ok());
  EXPECT_EQ(through.error->location.line, 2);
  EXPECT_THAT(through.error->message, HasSubstr("wrist singularity"));
}

TEST(Simulator, HighLevelCommandsAreNotRun) {
  Simulator sim(test::tableAndBlock(), test::shippedRobot());
  const RunResult result = runText("GRASPIN block\n", sim);
  ASSERT_FALSE(result.ok());
  EXPECT_THAT(formatRunError(*result.error),
              HasSubstr("test.srps:1:1: GRASPIN: GRASPIN is a high-level command"));
}

}  // namespace
}  // namespace srps::control

namespace srps::control {
namespace {

// A closed cylinder along y, centred at the origin, as a 64-sided prism.
modeling::Mesh cylinderAlongY(double radius, double length) {
  modeling::Mesh mesh;
  constexpr int kSides = 64;
  for (const double y : {-0.5 * length, 0.5 * length})
    for (int k = 0; k < kSides; ++k) {
      const double a = 2.0 * std::numbers::pi * k / kSides;
      mesh.vertices.emplace_back(radius * std::cos(a), y, radius * std::sin(a));
    }
  mesh.vertices.emplace_back(0.0, -0.5 * length, 0.0);
  mesh.vertices.emplace_back(0.0, 0.5 * length, 0.0);
  for (int k = 0; k < kSides; ++k) {
    const int n = (k + 1) % kSides;
    mesh.triangles.emplace_back(k, n, kSides + n);
    mesh.triangles.emplace_back(k, kSides + n, kSides + k);
    mesh.triangles.emplace_back(2 * kSides, n, k);
    mesh.triangles.emplace_back(2 * kSides + 1, kSides + k, kSides + n);
  }
  modeling::orientOutward(mesh);
  return mesh;
}

TEST(Simulator, APowerGraspIsHeldByWhatTouchesNotByTheFingertipsAlone) {
  // A 2 kg can (radius 35 mm, 200 mm tall, μ 0.5) standing in the air 20 mm below the palm, on
  // its axis. The fingers first close at the proximal joints with the outer ones bent back, so
  // that the middle phalanges meet the can; GRIP then curls the rest until the fingertips press
  // their 10 N. Every normal force is horizontal: the weight hangs on friction alone.
  const Eigen::Isometry3d world_T_palm = palmDown();
  modeling::Scene scene;
  modeling::SceneObject can;
  can.name = "can";
  can.mesh = cylinderAlongY(0.035, 0.2);
  can.world_T_object = world_T_palm * Eigen::Translation3d(0.0, 0.0, 0.12) *
                       Eigen::AngleAxisd(0.5 * std::numbers::pi, Eigen::Vector3d::UnitX());
  can.touchable.assign(can.mesh.triangleCount(), true);
  can.mass = 2.0;
  can.mu = 0.5;
  can.stiffness = 2000.0;
  can.centre_of_gravity = Eigen::Vector3d::Zero();
  scene.objects.push_back(can);
  Simulator sim(scene, test::shippedRobot());
  const RunResult result = runText(
      "OPEN\nGO P 600 -150 300 180 0 0\nGOS P 600 -150 0 180 0 0\n"
      "GRASP H 0 60 -17 -17  0 60 -17 -17  0 60 -17 -17\nGRIP\n",
      sim);
  ASSERT_TRUE(result.ok()) << formatRunError(*result.error);

  const Eigen::Vector3d weight(0.0, 0.0, -2.0 * 9.81);
  const Eigen::Vector3d axis = sim.objectPose(0).linear().col(1);
  double tip_normal_forces = 0.0;
  std::vector<std::string> phalanges;
  std::vector<HoldingContact> tips_only;
  for (const TraceContact& c : sim.contacts()) {
    SCOPED_TRACE(c.segment);
    EXPECT_EQ(c.object, "can");
    // On the can's side: 35 mm from its axis, the normal radial and level.
    const Eigen::Vector3d local = sim.objectPose(0).inverse() * c.point;
    EXPECT_NEAR(std::hypot(local.x(), local.z()), 0.035, 0.0002);
    EXPECT_NEAR(c.normal.dot(axis), 0.0, 1e-6);
    if (c.fingertip) {
      tip_normal_forces += c.force.norm();
      tips_only.push_back({c.point, c.force, 0.5});
    } else {
      phalanges.push_back(c.segment);
      EXPECT_EQ(c.force.norm(), 0.0);  // a rigid contact's force is not simulated
    }
  }
  EXPECT_EQ(phalanges, (std::vector<std::string>{"F1.2", "F2.2", "F3.2"}));
  // The fingertips alone: their friction carries at most μ·ΣN = 15 N of the 19.62 N.
  EXPECT_NEAR(tip_normal_forces, 30.0, 0.1);
  EXPECT_LT(0.5 * tip_normal_forces, weight.norm());
  EXPECT_FALSE(checkHolding(tips_only, sim.objectPose(0).translation(), 2.0).holds);
  // With the middle phalanges pushing too (at most GRIP's 10 N each) it is held, and carried.
  EXPECT_TRUE(sim.holding().holds) << sim.holding().reason;
  EXPECT_TRUE(sim.holding().needs_rigid_contacts);
  EXPECT_LE(sim.holding().friction_ratio, 1.0 + 1e-9);  // the pyramid's edges lie on the cone
  const Eigen::Vector3d before = sim.objectPose(0).translation();
  const RunResult lift = runText("GOS P 600 -150 100 180 0 0\n", sim);
  ASSERT_TRUE(lift.ok()) << formatRunError(*lift.error);
  EXPECT_NEAR(sim.objectPose(0).translation().z() - before.z(), 0.1, 1e-6);
}

TEST(Simulator, ClosingFingersStopAtEachOther) {
  // Closed on nothing, the long fingers of this hand meet below the palm long before their
  // posture: each stops where it would enter another, and none passes through.
  Simulator sim(test::tableAndBlock(), test::shippedRobot());
  const RunResult result = runText("GO P 600 -150 200 180 0 0\nGRIP\n", sim);
  ASSERT_TRUE(result.ok()) << formatRunError(*result.error);
  for (std::size_t f = 0; f < 3; ++f)
    EXPECT_LT(sim.hand().fingers[f][3], 0.5 * std::numbers::pi - 0.1) << "finger " << f;
  // The hand as it stands passes the arm's own collision check.
  const RunResult next = runText("GO P 600 -150 250 180 0 0\n", sim);
  EXPECT_TRUE(next.ok()) << formatRunError(*next.error);
}

}  // namespace
}  // namespace srps::control
