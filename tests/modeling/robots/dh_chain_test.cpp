// DhChain against references built outside it: the standard DH definition composed from
// elementary rotations and translations, and the closed form of a planar two-link arm.
#include "modeling/robots/dh_chain.hpp"

#include <gmock/gmock.h>
#include "tests/support/thrown_message.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace srps::modeling {
namespace {

using ::testing::HasSubstr;
// The definition itself, A_i = Rz(θ) Tz(d) Tx(a) Rx(α), as a product of elementary motions.
Eigen::Isometry3d dhByDefinition(double theta, double d, double a, double alpha) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.rotate(Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()));
  pose.translate(Eigen::Vector3d(0, 0, d));
  pose.translate(Eigen::Vector3d(a, 0, 0));
  pose.rotate(Eigen::AngleAxisd(alpha, Eigen::Vector3d::UnitX()));
  return pose;
}

DhJoint revolute(double a, double alpha, double d, double offset = 0.0) {
  return DhJoint{"", a, alpha, d, offset, -std::numbers::pi, std::numbers::pi};
}

TEST(DhChain, PlanarTwoLinkArmMatchesItsClosedForm) {
  const DhChain chain({revolute(1.0, 0.0, 0.0), revolute(0.5, 0.0, 0.0)});
  for (double q1 : {0.0, 0.3, -1.2, 2.9})
    for (double q2 : {0.0, 0.7, -2.5}) {
      const ChainFrames frames = chain.forwardKinematics(Eigen::Vector2d(q1, q2));
      ASSERT_EQ(frames.base_T_link.size(), 2u);
      EXPECT_NEAR(frames.base_T_link[0].translation().x(), std::cos(q1), 1e-15);
      EXPECT_NEAR(frames.base_T_link[0].translation().y(), std::sin(q1), 1e-15);
      const Eigen::Vector3d tip(std::cos(q1) + 0.5 * std::cos(q1 + q2),
                                std::sin(q1) + 0.5 * std::sin(q1 + q2), 0.0);
      EXPECT_LT((frames.base_T_flange.translation() - tip).norm(), 1e-15);
      EXPECT_NEAR(
          std::atan2(frames.base_T_flange.linear()(1, 0), frames.base_T_flange.linear()(0, 0)),
          std::remainder(q1 + q2, 2 * std::numbers::pi), 1e-14);
    }
}

TEST(DhChain, EveryLinkFrameIsTheProductOfDefinitionTransforms) {
  std::mt19937_64 rng(20240611);
  std::uniform_real_distribution<double> length(-0.5, 0.5),
      angle(-std::numbers::pi, std::numbers::pi);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<DhJoint> joints;
    const int n = 1 + trial % 7;
    for (int i = 0; i < n; ++i)
      joints.push_back(revolute(length(rng), angle(rng), length(rng), angle(rng)));
    Eigen::Isometry3d world_T_base =
        dhByDefinition(angle(rng), length(rng), length(rng), angle(rng));
    Eigen::Isometry3d flange_T_tool =
        dhByDefinition(angle(rng), length(rng), length(rng), angle(rng));
    const DhChain chain(joints, world_T_base, flange_T_tool);
    Eigen::VectorXd q(n);
    for (int i = 0; i < n; ++i) q[i] = angle(rng);

    const ChainFrames frames = chain.forwardKinematics(q);
    ASSERT_EQ(frames.base_T_link.size(), static_cast<std::size_t>(n));
    Eigen::Isometry3d expected = Eigen::Isometry3d::Identity();
    for (int i = 0; i < n; ++i) {
      const DhJoint& j = joints[i];
      expected = expected * dhByDefinition(q[i] + j.theta_offset, j.d, j.a, j.alpha);
      EXPECT_LT((frames.base_T_link[i].matrix() - expected.matrix()).cwiseAbs().maxCoeff(), 1e-14)
          << "trial " << trial << " link " << i + 1;
    }
    EXPECT_LT((frames.base_T_flange.matrix() - expected.matrix()).cwiseAbs().maxCoeff(), 1e-14);
    const Eigen::Matrix4d tool = (world_T_base * expected * flange_T_tool).matrix();
    EXPECT_LT((frames.world_T_tool.matrix() - tool).cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_LT((chain.world_T_tool(q).matrix() - tool).cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_LT((chain.base_T_flange(q).matrix() - expected.matrix()).cwiseAbs().maxCoeff(), 1e-14);
  }
}

TEST(DhChain, OffsetShiftsTheJointAngle) {
  const DhChain plain({revolute(0.3, 0.4, 0.2)});
  const DhChain offset({revolute(0.3, 0.4, 0.2, 0.25)});
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(1, 0.5);
  const Eigen::VectorXd q_shifted = Eigen::VectorXd::Constant(1, 0.75);
  EXPECT_TRUE(offset.base_T_flange(q).isApprox(plain.base_T_flange(q_shifted), 1e-15));
}

TEST(DhChain, LimitsAreInclusiveWithOptionalTolerance) {
  DhJoint joint = revolute(0.1, 0.0, 0.0);
  joint.q_min = -1.0;
  joint.q_max = 2.0;
  const DhChain chain({joint});
  auto one = [](double v) { return Eigen::VectorXd::Constant(1, v); };
  EXPECT_TRUE(chain.withinLimits(one(-1.0)));
  EXPECT_TRUE(chain.withinLimits(one(2.0)));
  EXPECT_FALSE(chain.withinLimits(one(2.001)));
  EXPECT_TRUE(chain.withinLimits(one(2.001), 0.01));
  EXPECT_FALSE(chain.withinLimits(one(-1.5)));
}

TEST(DhChain, MisuseIsRejectedWithPreciseMessages) {
  EXPECT_THROW(DhChain(std::vector<DhJoint>{}), std::invalid_argument);

  DhJoint bad_limits = revolute(0.1, 0.0, 0.0);
  bad_limits.name = "elbow";
  bad_limits.q_min = 1.0;
  bad_limits.q_max = 0.0;
  const std::string empty_limits = srps::test::thrownMessage<std::invalid_argument>([&] {
    DhChain chain({revolute(0.1, 0, 0), bad_limits});
  });
  EXPECT_THAT(empty_limits, HasSubstr("joint 2 'elbow'"));
  EXPECT_THAT(empty_limits, HasSubstr("not an interval"));

  DhJoint nan_a = revolute(std::nan(""), 0.0, 0.0);
  EXPECT_THROW(DhChain({nan_a}), std::invalid_argument);

  Eigen::Isometry3d skewed = Eigen::Isometry3d::Identity();
  skewed.linear()(0, 1) = 0.1;
  EXPECT_THROW(DhChain({revolute(0.1, 0, 0)}, skewed), std::invalid_argument);
  Eigen::Isometry3d mirrored = Eigen::Isometry3d::Identity();
  mirrored.linear()(2, 2) = -1.0;
  EXPECT_THROW(DhChain({revolute(0.1, 0, 0)}, Eigen::Isometry3d::Identity(), mirrored),
               std::invalid_argument);

  const DhChain chain({revolute(0.1, 0, 0), revolute(0.2, 0, 0)});
  EXPECT_THAT(srps::test::thrownMessage<std::invalid_argument>(
                  [&] { chain.forwardKinematics(Eigen::Vector3d::Zero()); }),
              HasSubstr("expected 2 joint values, got 3"));
  EXPECT_THROW(chain.base_T_flange(Eigen::Vector2d(0.0, std::nan(""))), std::invalid_argument);
  EXPECT_THROW(chain.joint(2), std::out_of_range);
}

}  // namespace
}  // namespace srps::modeling
