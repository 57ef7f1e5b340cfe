// Arm capsules from the DH geometry, the displacement bound that sets the motion step, and the
// robot-against-world checker, against geometry worked out by hand.
#include "modeling/world/robot_collision.hpp"
#include "modeling/geometry/primitive_meshes.hpp"
#include "modeling/robots/hand_description.hpp"
#include "modeling/robots/robot_description.hpp"
#include "modeling/robots/robot_model.hpp"
#include "modeling/world/shape_distance.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>
#include <random>

namespace srps::modeling {
namespace {

namespace fs = std::filesystem;
RobotModel shippedPuma() {
  const RobotDescription d =
      loadRobotDescription(fs::path(SRPS_SOURCE_DIR) / "data/robots/puma560.yaml");
  return RobotModel(d.chain, d.link_radii,
                    loadHandModel(fs::path(SRPS_SOURCE_DIR) / "data/robots/hand.yaml"));
}

TEST(RobotModel, BuiltInRadiiMatchTheShippedFile) {
  EXPECT_EQ(loadRobotDescription(fs::path(SRPS_SOURCE_DIR) / "data/robots/puma560.yaml").link_radii,
            puma560LinkRadii());
}

TEST(RobotModel, ArmCapsulesFollowTheDhOffsetsAtZero) {
  const RobotModel robot = shippedPuma();
  const std::vector<RobotBody> bodies =
      robot.bodies(PumaJoints::Zero(), robot.hand().openConfiguration());
  // At q = 0: the upper arm from the shoulder along x (a2), the elbow offset d3 along −y (z2 is
  // −y0 there) then a3 along x, the forearm d4 up along z to the wrist centre.
  ASSERT_GE(bodies.size(), 4u);
  const auto capsule = [&](std::size_t i) { return std::get<Capsule>(bodies[i].shape); };
  EXPECT_EQ(bodies[0].name, "shoulder");
  EXPECT_TRUE(capsule(0).a.isApprox(Eigen::Vector3d(0, 0, 0), 1e-12));
  EXPECT_TRUE(capsule(0).b.isApprox(Eigen::Vector3d(0.4318, 0, 0), 1e-12));
  EXPECT_DOUBLE_EQ(capsule(0).radius, 0.075);
  EXPECT_EQ(bodies[1].name, "elbow.d");
  EXPECT_TRUE(capsule(1).b.isApprox(Eigen::Vector3d(0.4318, -0.15005, 0), 1e-12));
  EXPECT_EQ(bodies[2].name, "elbow.a");
  EXPECT_TRUE(capsule(2).b.isApprox(Eigen::Vector3d(0.4521, -0.15005, 0), 1e-12));
  EXPECT_EQ(bodies[3].name, "wrist_roll");
  EXPECT_TRUE(capsule(3).b.isApprox(Eigen::Vector3d(0.4521, -0.15005, 0.4318), 1e-12));
  EXPECT_EQ(bodies[4].name, "PALM");
  // 12 phalanx capsules (a knuckle link and three phalanges per finger) and 3 fingertips.
  EXPECT_EQ(bodies.size(), 4u + 1u + 12u + 3u);
  EXPECT_EQ(
      std::count_if(bodies.begin(), bodies.end(), [](const RobotBody& b) { return b.fingertip; }),
      3);
  // The palm frame is the chain's tool: 30 mm above the flange.
  EXPECT_TRUE(robot.world_T_palm(PumaJoints::Zero())
                  .translation()
                  .isApprox(Eigen::Vector3d(0.4521, -0.15005, 0.4618), 1e-12));
}

TEST(RobotModel, DisplacementBoundHoldsForEveryBodyPoint) {
  const RobotModel robot = shippedPuma();
  const HandConfiguration open = robot.hand().openConfiguration();
  std::mt19937 random(5);
  std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi),
      small(-0.05, 0.05);
  for (int trial = 0; trial < 200; ++trial) {
    PumaJoints q, dq;
    for (int i = 0; i < 6; ++i) {
      q[i] = angle(random);
      dq[i] = small(random);
    }
    const auto a = robot.bodies(q, open), b = robot.bodies(q + dq, open);
    double moved = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (const auto* ca = std::get_if<Capsule>(&a[i].shape)) {
        const auto& cb = std::get<Capsule>(b[i].shape);
        moved = std::max({moved, (ca->a - cb.a).norm(), (ca->b - cb.b).norm()});
      } else if (const auto* sa = std::get_if<Sphere>(&a[i].shape)) {
        moved = std::max(moved, (sa->centre - std::get<Sphere>(b[i].shape).centre).norm());
      }
    }
    // Surface points move at most the axis points' motion plus the radius turned: still inside
    // the bound, which counts the radius in.
    EXPECT_LE(moved, robot.displacementBound(q, q + dq)) << "trial " << trial;
  }
}

TEST(RobotCollision, ArmAgainstABoxAndItself) {
  const RobotModel robot = shippedPuma();
  CollisionWorld world;
  OrientedBox box;
  box.world_T_box.translation() = Eigen::Vector3d(0.2, 0.0, 0.0);
  box.half_extents = Eigen::Vector3d(0.05, 0.3, 0.3);
  world.addBox("crate", box);
  RobotCollisionChecker checker(robot, world);
  const HandConfiguration open = robot.hand().openConfiguration();
  // At q = 0 the upper arm lies along x through the crate.
  const auto hit = checker.check(PumaJoints::Zero(), open, {});
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->first, "shoulder");
  EXPECT_EQ(hit->second, "crate");
  // Straight up ("ready") the arm is clear of it.
  const PumaJoints ready =
      (PumaJoints() << 0, std::numbers::pi / 2, -std::numbers::pi / 2, 0, 0, 0).finished();
  EXPECT_FALSE(checker.check(ready, open, {}));
  // The hand may touch a body on the allowed list, the arm never.
  Eigen::Vector3d tip = Eigen::Vector3d::Zero();
  for (const RobotBody& b : robot.bodies(ready, open))
    if (b.fingertip) tip = std::get<Sphere>(b.shape).centre;
  CollisionWorld near;
  const std::size_t cube = near.addMesh("cube", makeBox(tip - Eigen::Vector3d::Constant(0.005),
                                                        tip + Eigen::Vector3d::Constant(0.005)));
  RobotCollisionChecker hand_checker(robot, near);
  const auto touching = hand_checker.check(ready, open, {});
  ASSERT_TRUE(touching);
  EXPECT_EQ(touching->second, "cube");
  CollisionQuery allowed;
  allowed.hand_may_touch = {cube};
  EXPECT_FALSE(hand_checker.check(ready, open, allowed));
}

// In an empty world every collision is the robot with itself. The PUMA's elbow limit (45 deg,
// 135 deg short of folded) and its shoulder offset keep the hand off the upper arm, so the elbow
// limit is opened to 170 deg here: over random folded configurations some collide, each reported
// pair is one the rules allow (links two apart, or the hand against links 1–3), and each really
// overlaps by an independent distance computation.
TEST(RobotCollision, FingersCurledIntoEachOtherCollide) {
  const RobotModel robot = shippedPuma();
  CollisionWorld empty;
  RobotCollisionChecker checker(robot, empty);
  const PumaJoints ready =
      (PumaJoints() << 0.0, std::numbers::pi / 2, -std::numbers::pi / 2, 0.0, 0.0, 0.0).finished();
  EXPECT_FALSE(checker.check(ready, robot.hand().openConfiguration(), {}));
  // Every finger fully flexed: the fingertips meet over the palm centre.
  HandConfiguration fist = robot.hand().openConfiguration();
  for (auto& finger : fist.fingers) finger = FingerJoints(0.0, 1.7, 1.7, 1.7);
  const auto pair = checker.check(ready, fist, {});
  ASSERT_TRUE(pair);
  EXPECT_NE(pair->first.substr(0, 2), pair->second.substr(0, 2))
      << pair->first << " / " << pair->second;
}

TEST(RobotCollision, SelfCollisionsAreFoundAndReal) {
  const RobotDescription d =
      loadRobotDescription(fs::path(SRPS_SOURCE_DIR) / "data/robots/puma560.yaml");
  std::vector<DhJoint> joints = d.chain.joints();
  joints[2].q_min = 45.0 * std::numbers::pi / 180.0;
  joints[2].q_max = 170.0 * std::numbers::pi / 180.0;
  const RobotModel robot(DhChain(joints), d.link_radii,
                         loadHandModel(fs::path(SRPS_SOURCE_DIR) / "data/robots/hand.yaml"));
  CollisionWorld empty;
  RobotCollisionChecker checker(robot, empty);
  const HandConfiguration open = robot.hand().openConfiguration();
  std::mt19937 random(11);
  int found = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    PumaJoints q;
    for (int i = 0; i < 6; ++i) {
      const DhJoint& j = robot.arm().chain().joint(static_cast<std::size_t>(i));
      q[i] = std::uniform_real_distribution<double>(j.q_min, j.q_max)(random);
    }
    const auto pair = checker.check(q, open, {});
    if (!pair) continue;
    ++found;
    // Names are segments: F1.1 is a knuckle and a proximal capsule, F1.3 a capsule and a tip.
    // The closest pair of bodies with the reported names must overlap.
    const std::vector<RobotBody>& bodies = checker.bodies();
    double best = 1e9;
    for (const RobotBody& a : bodies)
      for (const RobotBody& b : bodies) {
        if (a.name != pair->first || b.name != pair->second) continue;
        const int la = a.link, lb = b.link;
        EXPECT_GE(std::abs(la - lb), 2);
        if (la == RobotModel::kHandLink || lb == RobotModel::kHandLink) {
          EXPECT_LE(std::min(la, lb), 3);
        }
        const Capsule& arm = std::get<Capsule>((la < lb ? a : b).shape);
        const ProbeShape& other = (la < lb ? b : a).shape;
        double gap = 1e9;
        if (const auto* c = std::get_if<Capsule>(&other)) {
          gap = clearance(arm, *c);
        } else if (const auto* sphere = std::get_if<Sphere>(&other)) {
          gap = segmentDistance(arm.a, arm.b, sphere->centre, sphere->centre) - arm.radius -
                sphere->radius;
        } else {
          // Some point of a 21³ grid over the box within the radius of the axis (the grid is at
          // most 13 mm coarse).
          const auto& box = std::get<OrientedBox>(other);
          for (int ix = -10; ix <= 10; ++ix)
            for (int iy = -10; iy <= 10; ++iy)
              for (int iz = -10; iz <= 10; ++iz) {
                const Eigen::Vector3d p =
                    box.world_T_box * Eigen::Vector3d(box.half_extents.x() * ix / 10.0,
                                                      box.half_extents.y() * iy / 10.0,
                                                      box.half_extents.z() * iz / 10.0);
                gap = std::min(gap, segmentDistance(arm.a, arm.b, p, p) - arm.radius - 0.01);
              }
        }
        best = std::min(best, gap);
      }
    EXPECT_LE(best, 1e-9) << pair->first << " / " << pair->second;
  }
  EXPECT_GT(found, 0);
}

TEST(RobotCollision, ShapesOverlapMatchesTheDistances) {
  const Capsule c{Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0), 0.1};
  EXPECT_TRUE(shapesOverlap(c, Sphere{Eigen::Vector3d(0.5, 0.19, 0), 0.1}));
  EXPECT_FALSE(shapesOverlap(c, Sphere{Eigen::Vector3d(0.5, 0.21, 0), 0.1}));
  OrientedBox box;
  box.world_T_box.translation() = Eigen::Vector3d(0.5, 0.0, 0.35);
  box.half_extents = Eigen::Vector3d(0.1, 0.1, 0.1);
  EXPECT_TRUE(shapesOverlap(c, box) == false);  // 0.25 − 0.1 = 0.15 above the axis
  box.world_T_box.translation().z() = 0.19;     // 0.09 above: inside the radius
  EXPECT_TRUE(shapesOverlap(box, c));
  OrientedBox other = box;
  other.world_T_box.translation().x() += 0.19;
  EXPECT_TRUE(shapesOverlap(box, other));
  other.world_T_box.linear() =
      Eigen::AngleAxisd(std::numbers::pi / 4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  other.world_T_box.translation().x() = 0.5 + 0.1 + 0.1 * std::sqrt(2.0) + 0.001;
  EXPECT_FALSE(shapesOverlap(box, other));
}

}  // namespace
}  // namespace srps::modeling
