// The hand: the shipped description, forward kinematics against hand-worked poses, the
// collision bodies, and a named error per way a description can be wrong.
#include "modeling/robots/hand_model.hpp"
#include "modeling/robots/hand_description.hpp"
#include "tests/support/test_data.hpp"
#include "tests/support/thrown_message.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>

namespace srps::modeling {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
fs::path shippedHandFile() { return fs::path(SRPS_SOURCE_DIR) / "data/robots/hand.yaml"; }

TEST(HandModel, ShippedDescriptionHasThreeAnthropomorphicFingers) {
  const HandModel hand = loadHandModel(shippedHandFile());
  ASSERT_EQ(hand.fingerCount(), 3u);
  EXPECT_DOUBLE_EQ(hand.tipRadius(), 0.012);
  for (std::size_t i = 0; i < 3; ++i) {
    const FingerDescription& f = hand.finger(i);
    EXPECT_DOUBLE_EQ(f.lengths[0], 0.0164);
    EXPECT_DOUBLE_EQ(f.lengths[1], 0.054);
    EXPECT_DOUBLE_EQ(f.lengths[2], 0.0384);
    EXPECT_DOUBLE_EQ(f.lengths[3], 0.0387);
    EXPECT_NEAR(f.q_min[0], -0.5707, 1e-3);
    EXPECT_NEAR(f.q_max[1], 1.7000, 1e-3);
    // Bases on a circle of 50 mm, 120° apart, each curling towards the palm centre.
    const Eigen::Vector3d base = f.palm_T_base.translation();
    EXPECT_NEAR(base.norm(), 0.05, 1e-6);
    EXPECT_NEAR(std::atan2(base.y(), base.x()),
                std::remainder(2.0 * std::numbers::pi * static_cast<double>(i) / 3.0,
                               2.0 * std::numbers::pi),
                1e-5);
    const Eigen::Vector3d curl = f.palm_T_base.linear().col(0);
    EXPECT_NEAR(curl.dot(-base.normalized()), 1.0, 1e-6);
    EXPECT_NEAR(f.palm_T_base.linear().col(2).z(), 1.0, 1e-12);
  }
}

TEST(HandModel, ForwardKinematicsMatchesHandWorkedPoses) {
  const HandModel hand = loadHandModel(shippedHandFile());
  const FingerDescription& f = hand.finger(0);
  const double l0 = f.lengths[0], l1 = f.lengths[1], l2 = f.lengths[2], l3 = f.lengths[3];
  const auto inPalm = [&](const Eigen::Vector3d& base_point) -> Eigen::Vector3d {
    return f.palm_T_base * base_point;
  };

  // Straight finger: along the base z.
  EXPECT_LT((hand.tipCentre(0, FingerJoints::Zero()) - inPalm({0, 0, l0 + l1 + l2 + l3})).norm(),
            1e-15);
  // Proximal flexion of 90°: the rest of the finger lies along the curl direction x.
  EXPECT_LT((hand.tipCentre(0, FingerJoints(0, std::numbers::pi / 2, 0, 0)) -
             inPalm({l1 + l2 + l3, 0, l0}))
                .norm(),
            1e-15);
  // 90° at the middle joint only: proximal up, middle and distal along x.
  EXPECT_LT((hand.tipCentre(0, FingerJoints(0, 0, std::numbers::pi / 2, 0)) -
             inPalm({l2 + l3, 0, l0 + l1}))
                .norm(),
            1e-15);
  // Abduction turns the straight finger about x, towards −y for positive values.
  const double a = 0.3;
  EXPECT_LT((hand.tipCentre(0, FingerJoints(a, 0, 0, 0)) -
             inPalm({0, -std::sin(a) * (l0 + l1 + l2 + l3), std::cos(a) * (l0 + l1 + l2 + l3)}))
                .norm(),
            1e-15);
  // The fingertip frame's z is the distal axis.
  const FingerFrames frames = hand.fingerFrames(0, FingerJoints(0, 0.4, 0.5, 0.6));
  const Eigen::Vector3d axis = frames.link_end[3].translation() - frames.link_end[2].translation();
  EXPECT_LT((axis / l3 - frames.link_end[3].linear().col(2)).norm(), 1e-12);
  EXPECT_NEAR(std::acos(frames.link_end[3].linear().col(2).dot(f.palm_T_base.linear().col(2))), 1.5,
              1e-12);
}

TEST(HandModel, BodiesCoverPalmPhalangesAndTips) {
  const HandModel hand = loadHandModel(shippedHandFile());
  Eigen::Isometry3d world_T_palm = Eigen::Isometry3d::Identity();
  world_T_palm.translation() = Eigen::Vector3d(0.1, 0.2, 0.3);
  HandConfiguration configuration = hand.openConfiguration();
  configuration.fingers[1] = FingerJoints(0.1, 0.5, 0.5, 0.5);
  const HandBodies bodies = hand.bodies(world_T_palm, configuration);
  ASSERT_EQ(bodies.phalanges.size(), 12u);
  ASSERT_EQ(bodies.fingertips.size(), 3u);
  EXPECT_EQ(bodies.phalanges[4].segment, "F2.1");
  EXPECT_EQ(bodies.fingertips[2].segment, "F3.3");
  // The palm box lies behind its grasping face.
  EXPECT_LT((bodies.palm.world_T_box.translation() - Eigen::Vector3d(0.1, 0.2, 0.3 - 0.015)).norm(),
            1e-15);
  for (std::size_t i = 0; i < 3; ++i) {
    const Eigen::Vector3d tip = world_T_palm * hand.tipCentre(i, configuration.fingers[i]);
    EXPECT_LT((bodies.fingertips[i].sphere.centre - tip).norm(), 1e-15);
    // The distal capsule stops one tip radius short of the tip centre.
    EXPECT_NEAR((bodies.phalanges[4 * i + 3].capsule.b - tip).norm(), hand.tipRadius(), 1e-15);
  }
}

TEST(HandModel, ReleaseTurnsTheStraightFingersOutPastThePalmEdge) {
  // data/robots/hand.yaml: bases on a circle of 50 mm, links 16.4 (before the first flexion),
  // 54, 38.4 and 38.7 mm, flexion limits -17.2 deg .. 97.4 deg, palm 130 mm square.
  const HandModel hand = loadHandModel(shippedHandFile());
  const HandConfiguration release = hand.releaseConfiguration();
  const double turned_out = 17.2 * std::numbers::pi / 180.0;
  const double beyond_knuckle = 0.054 + 0.0384 + 0.0387;
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_TRUE(hand.withinLimits(i, release.fingers[i]));
    EXPECT_NEAR(release.fingers[i][1], -turned_out, 1e-12);
    const Eigen::Vector3d tip = hand.tipCentre(i, release.fingers[i]);
    // Straight from the knuckle, out from the palm's axis by the turned-out angle (the YAML
    // writes the bases' coordinates to 0.1 µm).
    EXPECT_NEAR(tip.head<2>().norm(), 0.05 + beyond_knuckle * std::sin(turned_out), 1e-7)
        << "finger " << i;
    EXPECT_NEAR(tip.z(), 0.0164 + beyond_knuckle * std::cos(turned_out), 1e-9) << "finger " << i;
    EXPECT_GT(tip.head<2>().norm() - hand.tipRadius(), 0.065);  // clear of the palm's edge
  }
}

class HandDescriptionFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::scratchDir("hand-description");
    std::ifstream in(shippedHandFile());
    shipped_.assign(std::istreambuf_iterator<char>(in), {});
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string errorOf(const std::string& text) {
    const fs::path file = dir_ / "hand.yaml";
    std::ofstream(file) << text;
    return srps::test::thrownMessage<RobotDescriptionError>([&] { loadHandModel(file); });
  }

  std::string replaced(const std::string& from, const std::string& to) const {
    std::string text = shipped_;
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return text.replace(at, from.size(), to);
  }

  fs::path dir_;
  std::string shipped_;
};

TEST_F(HandDescriptionFiles, ShippedTextLoads) {
  std::ofstream(dir_ / "hand.yaml") << shipped_;
  EXPECT_NO_THROW(loadHandModel(dir_ / "hand.yaml"));
}

TEST_F(HandDescriptionFiles, EachProblemIsNamed) {
  EXPECT_THAT(errorOf(replaced("tip_radius: 0.012", "tip_radius: abc")),
              HasSubstr("tip_radius: expected a number, got 'abc' (line"));
  EXPECT_THAT(errorOf(replaced("tip_radius: 0.012", "tip_radius: 0.005")),
              HasSubstr("phalanx radius exceeds"));
  EXPECT_THAT(errorOf(replaced("phalanx_radius: 0.009", "phalanx_radius: 0.009\ncolour: red")),
              HasSubstr("colour: unknown field"));
  EXPECT_THAT(errorOf(replaced("[[-32.7, 32.7], [-17.2, 97.4],", "[[32.7, -32.7], [-17.2, 97.4],")),
              HasSubstr("fingers[0].limits[0]: minimum 32.7 deg exceeds maximum -32.7 deg"));
  EXPECT_THAT(
      errorOf(replaced("lengths: [0.0164, 0.054, 0.0384, 0.0387]", "lengths: [0.0164, 0.054]")),
      HasSubstr("fingers[0].lengths: expected a sequence of 4 numbers, got 2 entries"));
  EXPECT_THAT(errorOf(replaced("lengths: [0.0164, 0.054, 0.0384, 0.0387]",
                               "lengths: [0.0164, -0.054, 0.0384, 0.0387]")),
              HasSubstr("finger F1 link 1 must be a positive length"));
  EXPECT_THAT(errorOf("fingers: [\n"), HasSubstr("invalid YAML"));
  EXPECT_THAT(errorOf(replaced("  - name: F1\n", "  - nom: F1\n")),
              HasSubstr("fingers[0].nom: unknown field"));
}

TEST(HandDescription, MissingFileIsNamed) {
  EXPECT_THAT(
      srps::test::thrownMessage<RobotDescriptionError>([] { loadHandModel("no/such/hand.yaml"); }),
      HasSubstr("no/such/hand.yaml: cannot open"));
}

}  // namespace
}  // namespace srps::modeling
