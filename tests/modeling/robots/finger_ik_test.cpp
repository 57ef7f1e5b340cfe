// Finger inverse kinematics: every reachable fingertip pose is found again and reproduced by
// forward kinematics; points out of reach or past the limits are reported as such.
#include "modeling/robots/finger_ik.hpp"
#include "modeling/robots/hand_description.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace srps::modeling {
namespace {

HandModel shippedHandModel() {
  return loadHandModel(std::string(SRPS_SOURCE_DIR) + "/data/robots/hand.yaml");
}

TEST(FingerIk, RecoversRandomConfigurationsWithinTheLimits) {
  const HandModel hand = shippedHandModel();
  std::mt19937 random(20261213);
  int solved = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const std::size_t finger = static_cast<std::size_t>(trial % 3);
    const FingerDescription& f = hand.finger(finger);
    FingerJoints q;
    for (int k = 0; k < 4; ++k) {
      const auto j = static_cast<std::size_t>(k);
      q[k] = std::uniform_real_distribution<double>(f.q_min[j], f.q_max[j])(random);
    }
    const FingerFrames frames = hand.fingerFrames(finger, q);
    const Eigen::Vector3d tip = frames.link_end[3].translation();
    const Eigen::Vector3d approach = frames.link_end[3].linear().col(2);
    const FingerIkResult result = solveFingerIk(hand, finger, tip, approach);
    // The distal direction of a feasible configuration is itself feasible: the exact pose
    // comes back with no approach error.
    ASSERT_EQ(result.status, FingerIkStatus::reached) << "trial " << trial;
    EXPECT_TRUE(hand.withinLimits(finger, result.q, 1e-12));
    EXPECT_LT((hand.tipCentre(finger, result.q) - tip).norm(), 1e-9) << "trial " << trial;
    EXPECT_LT(result.approach_angle, 1e-6) << "trial " << trial;
    ++solved;
  }
  EXPECT_EQ(solved, 2000);
}

TEST(FingerIk, RecoversConfigurationsOnTheirJointLimits) {
  // Every joint 1e-9 rad inside its lower limit, inside its upper limit, or between (3⁴ poses):
  // the scan's screen rules distal angles out only with a margin of 1e-6 rad, so poses on the
  // limits' edges come back exactly. (Exactly on them, with all three flexions at a limit, the
  // pose is the only one left and rounding may put it outside.)
  const HandModel hand = shippedHandModel();
  for (std::size_t finger = 0; finger < hand.fingerCount(); ++finger) {
    const FingerDescription& f = hand.finger(finger);
    for (int code = 0; code < 81; ++code) {
      FingerJoints q;
      for (int k = 0, rest = code; k < 4; ++k, rest /= 3) {
        const auto j = static_cast<std::size_t>(k);
        const double choices[3] = {f.q_min[j] + 1e-9, 0.5 * (f.q_min[j] + f.q_max[j]),
                                   f.q_max[j] - 1e-9};
        q[k] = choices[rest % 3];
      }
      const FingerFrames frames = hand.fingerFrames(finger, q);
      const Eigen::Vector3d tip = frames.link_end[3].translation();
      const FingerIkResult result =
          solveFingerIk(hand, finger, tip, frames.link_end[3].linear().col(2));
      ASSERT_EQ(result.status, FingerIkStatus::reached)
          << "finger " << finger << " joints " << q.transpose();
      EXPECT_TRUE(hand.withinLimits(finger, result.q, 1e-12));
      EXPECT_LT((hand.tipCentre(finger, result.q) - tip).norm(), 1e-9)
          << "finger " << finger << " joints " << q.transpose();
    }
  }
}

TEST(FingerIk, ApproachOutOfTheFlexionPlaneIsMatchedAsCloselyAsPossible) {
  const HandModel hand = shippedHandModel();
  const FingerJoints q(0.0, 0.6, 0.5, 0.4);
  const FingerFrames frames = hand.fingerFrames(0, q);
  const Eigen::Vector3d axis = frames.link_end[3].linear().col(2);
  const Eigen::Vector3d side = frames.link_end[3].linear().col(1);  // normal of the flexion plane
  const double tilt = 0.3;
  const FingerIkResult result = solveFingerIk(hand, 0, frames.link_end[3].translation(),
                                              std::cos(tilt) * axis + std::sin(tilt) * side);
  ASSERT_EQ(result.status, FingerIkStatus::reached);
  EXPECT_NEAR(result.approach_angle, tilt, 1e-9);
  EXPECT_LT((result.q - q).norm(), 1e-9);
}

TEST(FingerIk, ReportsPointsItCannotReach) {
  const HandModel hand = shippedHandModel();
  const FingerDescription& f = hand.finger(0);
  const Eigen::Vector3d z = f.palm_T_base.linear().col(2);
  const Eigen::Vector3d y = f.palm_T_base.linear().col(1);
  const Eigen::Vector3d base = f.palm_T_base.translation();
  // Beyond the straight finger's length.
  EXPECT_EQ(solveFingerIk(hand, 0, base + 0.2 * z, z).status, FingerIkStatus::out_of_reach);
  // Sideways at 60°: the abduction would pass its 32.7° limit.
  EXPECT_EQ(
      solveFingerIk(hand, 0, base + 0.1 * (std::cos(1.05) * z - std::sin(1.05) * y), z).status,
      FingerIkStatus::joint_limits);
  // 1 cm past the knuckle: the wrist can be 2.9-4.9 cm from it, within the two links' reach
  // (1.6-9.2 cm) but nearer than the 6.2 cm the elbow's 1.7 rad limit allows, at every distal
  // angle. The scan's bands rule those out unsolved; the answer must still be "limits".
  const Eigen::Vector3d knuckle = base + f.lengths[0] * z;
  for (const bool classify : {true, false}) {
    FingerIkOptions options;
    options.classify_failures = classify;
    EXPECT_EQ(solveFingerIk(hand, 0, knuckle + 0.01 * z, z, options).status,
              FingerIkStatus::joint_limits);
    EXPECT_EQ(solveFingerIk(hand, 0, knuckle + 0.01 * z, -z, options).status,
              FingerIkStatus::joint_limits);
  }
  // A reachable point with an approach from behind the fingertip.
  const Eigen::Vector3d tip = hand.tipCentre(0, FingerJoints(0, 0.2, 0.2, 0.2));
  EXPECT_EQ(solveFingerIk(hand, 0, tip, -z).status, FingerIkStatus::approach_angle);
}

}  // namespace
}  // namespace srps::modeling
