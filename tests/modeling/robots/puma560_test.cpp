// The PUMA 560 against references from outside the solver: poses derived by hand from the DH
// table and the values Corke's Robotics Toolbox prints for them, and a property battery in
// which forward kinematics (DhChain) judges every inverse-kinematics answer.
#include "modeling/robots/puma560.hpp"

#include <gmock/gmock.h>
#include "tests/support/thrown_message.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace srps::modeling {
namespace {

using ::testing::HasSubstr;
constexpr double kA2 = 0.4318, kA3 = 0.0203, kD3 = 0.15005, kD4 = 0.4318;

PumaJoints joints(double q1, double q2, double q3, double q4, double q5, double q6) {
  return (PumaJoints() << q1, q2, q3, q4, q5, q6).finished();
}

double rotationError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
}

double translationError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.translation() - b.translation()).norm();
}

// Largest |a_i − b_i| with each difference taken modulo 2π.
double wrappedDistance(const PumaJoints& a, const PumaJoints& b) {
  double worst = 0.0;
  for (int i = 0; i < 6; ++i)
    worst = std::max(worst, std::abs(std::remainder(a[i] - b[i], 2 * std::numbers::pi)));
  return worst;
}

// The solution that is `q` modulo 2π in its first `count` joints, or nullptr.
const IkSolution* findMatch(const IkResult& ik, const PumaJoints& q, int count = 6) {
  for (const IkSolution& solution : ik.solutions) {
    bool same = true;
    for (int i = 0; i < count; ++i)
      same = same && std::abs(std::remainder(solution.q[i] - q[i], 2 * std::numbers::pi)) < 1e-9;
    if (same) return &solution;
  }
  return nullptr;
}
const IkSolution* findMatch(IkResult&&, const PumaJoints&, int = 6) = delete;  // would dangle

void expectPose(const Eigen::Isometry3d& pose, const Eigen::Matrix3d& rotation,
                const Eigen::Vector3d& position, double tolerance) {
  EXPECT_LT((pose.linear() - rotation).cwiseAbs().maxCoeff(), tolerance) << pose.matrix();
  EXPECT_LT((pose.translation() - position).cwiseAbs().maxCoeff(), tolerance) << pose.matrix();
}

// ---------------------------------------------------------------------------------------------
// Reference poses. By hand from the DH table: A1 A2 A3 Tz(d4) put the wrist centre at
// Rz(q1)(X, −d3, 0) + (0, 0, Y) with X = a2 c2 + a3 c23 − d4 s23, Y = a2 s2 + a3 s23 + d4 c23,
// and the rotation is Rz(q1) Ry(−q23) Rz(q4) Ry(−q5) Rz(q6) (Rx(π/2) Rz(φ) Rx(−π/2) = Ry(−φ)).
// The toolbox values (p560.fkine, printed to 4 decimals) are the published cross-check.

TEST(Puma560Kinematics, ZeroPoseQz) {
  // X = a2 + a3, Y = d4, R = I. Toolbox: [1 0 0 0.4521; 0 1 0 -0.1500; 0 0 1 0.4318].
  const Eigen::Isometry3d pose = Puma560().base_T_flange(PumaJoints::Zero());
  expectPose(pose, Eigen::Matrix3d::Identity(), {kA2 + kA3, -kD3, kD4}, 1e-15);
  expectPose(pose, Eigen::Matrix3d::Identity(), {0.4521, -0.1500, 0.4318}, 6e-5);
}

TEST(Puma560Kinematics, ReadyPoseQr) {
  // q = (0, π/2, −π/2, 0, 0, 0), the arm straight up: q23 = 0, so X = a3, Y = a2 + d4, R = I.
  // Toolbox: [1 0 0 0.0203; 0 1 0 -0.1500; 0 0 1 0.8636].
  const Eigen::Isometry3d pose =
      Puma560().base_T_flange(joints(0, std::numbers::pi / 2, -std::numbers::pi / 2, 0, 0, 0));
  expectPose(pose, Eigen::Matrix3d::Identity(), {kA3, -kD3, kA2 + kD4}, 1e-15);
  expectPose(pose, Eigen::Matrix3d::Identity(), {0.0203, -0.1500, 0.8636}, 6e-5);
}

TEST(Puma560Kinematics, StretchedPoseQs) {
  // q = (0, 0, −π/2, 0, 0, 0), the forearm horizontal: q23 = −π/2, X = a2 + d4, Y = −a3,
  // R = Ry(π/2). Toolbox: [0 0 1 0.8636; 0 1 0 -0.1500; -1 0 0 -0.0203].
  Eigen::Matrix3d ry90;
  ry90 << 0, 0, 1, 0, 1, 0, -1, 0, 0;
  const Eigen::Isometry3d pose =
      Puma560().base_T_flange(joints(0, 0, -std::numbers::pi / 2, 0, 0, 0));
  expectPose(pose, ry90, {kA2 + kD4, -kD3, -kA3}, 1e-15);
  expectPose(pose, ry90, {0.8636, -0.1500, -0.0203}, 6e-5);
}

TEST(Puma560Kinematics, NominalPoseQnAndItsInverse) {
  // q = (0, π/4, π, 0, π/4, 0): q23 = 5π/4, X = (a2 − a3 + d4)/√2, Y = (a2 − a3 − d4)/√2,
  // R = Ry(−5π/4) Ry(−π/4) = Ry(π/2). Toolbox: [0 0 1 0.5963; 0 1 0 -0.1501; -1 0 0 -0.0144].
  Eigen::Matrix3d ry90;
  ry90 << 0, 0, 1, 0, 1, 0, -1, 0, 0;
  const Puma560 robot;
  const PumaJoints qn =
      joints(0, std::numbers::pi / 4, std::numbers::pi, 0, std::numbers::pi / 4, 0);
  const Eigen::Isometry3d pose = robot.base_T_flange(qn);
  const double r2 = std::sqrt(2.0);
  expectPose(pose, ry90, {(kA2 - kA3 + kD4) / r2, -kD3, (kA2 - kA3 - kD4) / r2}, 1e-15);
  expectPose(pose, ry90, {0.5963, -0.1501, -0.0144}, 6e-5);

  // qn is the toolbox's default ikine6s configuration: left arm, elbow up, wrist not flipped.
  const IkResult ik = robot.inverseKinematics(pose);
  ASSERT_TRUE(ik.reachable());
  ASSERT_EQ(ik.solutions.size(), 8u);
  const IkSolution& lun = ik.solutions[0];
  EXPECT_EQ(lun.configuration,
            (ArmConfiguration{ShoulderConfig::Left, ElbowConfig::Up, WristConfig::NoFlip}));
  EXPECT_LT(wrappedDistance(lun.q, qn), 1e-12) << lun.q.transpose();
  EXPECT_TRUE(lun.within_limits);
}

TEST(Puma560Kinematics, SolutionsAreIndexedByTheirConfiguration) {
  const Puma560 robot;
  const IkResult ik =
      robot.inverseKinematics(robot.base_T_flange(joints(0.3, 0.6, 2.5, 0.4, 0.7, 0.2)));
  ASSERT_EQ(ik.solutions.size(), 8u);
  for (int i = 0; i < 8; ++i) {
    const ArmConfiguration& c = ik.solutions[i].configuration;
    EXPECT_EQ(static_cast<int>(c.shoulder) * 4 + static_cast<int>(c.elbow) * 2 +
                  static_cast<int>(c.wrist),
              i);
  }
}

// ---------------------------------------------------------------------------------------------
// Property battery.

struct Geometry {
  bool left = false, up = false, no_flip = false;
  double shoulder_distance = 0.0, elbow_distance = 0.0, wrist_measure = 0.0;
};

// Configuration labels and singularity distances read off the FK link frames, independently of
// the solver's branch arithmetic: shoulder = origin of frame 1 (on the joint-2 axis), elbow =
// origin of frame 2 (on the joint-3 axis), wrist centre = origin of frame 4; the arm plane is
// spanned by x1 and z0.
Geometry geometryOf(const Puma560& robot, const PumaJoints& q) {
  const ChainFrames frames = robot.chain().forwardKinematics(q);
  const Eigen::Vector3d s = frames.base_T_link[0].translation();
  const Eigen::Vector3d x1 = frames.base_T_link[0].linear().col(0);
  const Eigen::Vector3d z0 = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d e = frames.base_T_link[1].translation() - s;
  const Eigen::Vector3d w = frames.base_T_link[3].translation() - s;
  const Eigen::Vector2d w2(w.dot(x1), w.dot(z0)), e2(e.dot(x1), e.dot(z0));
  const double cross = w2.x() * e2.y() - w2.y() * e2.x();
  Geometry g;
  g.left = w2.x() > 0;
  g.up = (w2.x() > 0 ? cross : -cross) > 0;  // elbow above the shoulder–wrist line
  const double theta5 = q[4] + robot.chain().joint(4).theta_offset;
  g.no_flip = std::sin(theta5) > 0;
  g.shoulder_distance = std::abs(w2.x());
  g.elbow_distance = std::abs(cross) / e2.norm();  // wrist centre to the shoulder–elbow line
  g.wrist_measure = std::abs(std::sin(theta5));
  return g;
}

PumaJoints randomWithinLimits(const DhChain& chain, std::mt19937_64& rng) {
  PumaJoints q;
  for (int i = 0; i < 6; ++i) {
    const DhJoint& j = chain.joint(static_cast<std::size_t>(i));
    q[i] = std::uniform_real_distribution<double>(j.q_min, j.q_max)(rng);
  }
  return q;
}

void runBattery(const Puma560& robot, int samples, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  int near_singular = 0;
  for (int sample = 0; sample < samples; ++sample) {
    const PumaJoints q = randomWithinLimits(robot.chain(), rng);
    const Eigen::Isometry3d pose = robot.base_T_flange(q);
    const IkResult ik = robot.inverseKinematics(pose);
    ASSERT_TRUE(ik.reachable()) << "sample " << sample << " q = " << q.transpose();
    ASSERT_EQ(ik.solutions.size(), 8u);

    const Geometry g = geometryOf(robot, q);
    const SingularityReport measured = robot.singularities(q);
    EXPECT_NEAR(measured.shoulder_distance, g.shoulder_distance, 1e-12);
    EXPECT_NEAR(measured.elbow_distance, g.elbow_distance, 1e-12);
    EXPECT_NEAR(measured.wrist_measure, g.wrist_measure, 1e-12);
    const bool singular =
        g.shoulder_distance < 1e-6 || g.elbow_distance < 1e-6 || g.wrist_measure < 1e-6;
    near_singular += singular;

    int matches = 0;
    for (const IkSolution& solution : ik.solutions) {
      const Eigen::Isometry3d reached = robot.base_T_flange(solution.q);
      ASSERT_LT(translationError(reached, pose), 1e-9)
          << "sample " << sample << " q = " << q.transpose() << " solution "
          << solution.q.transpose();
      ASSERT_LT(rotationError(reached, pose), 1e-9)
          << "sample " << sample << " q = " << q.transpose() << " solution "
          << solution.q.transpose();
      EXPECT_EQ(solution.within_limits, robot.chain().withinLimits(solution.q));
      if (wrappedDistance(solution.q, q) < 1e-8) {
        ++matches;
        if (!singular) {
          EXPECT_EQ(solution.configuration.shoulder == ShoulderConfig::Left, g.left);
          EXPECT_EQ(solution.configuration.elbow == ElbowConfig::Up, g.up);
          EXPECT_EQ(solution.configuration.wrist == WristConfig::NoFlip, g.no_flip);
          EXPECT_TRUE(solution.within_limits);
          EXPECT_NEAR(solution.singularity.elbow_distance, g.elbow_distance, 1e-9);
          EXPECT_NEAR(solution.singularity.shoulder_distance, g.shoulder_distance, 1e-9);
          EXPECT_NEAR(solution.singularity.wrist_measure, g.wrist_measure, 1e-9);
        }
      }
    }
    if (singular) continue;
    EXPECT_EQ(matches, 1) << "sample " << sample << " q = " << q.transpose();

    const NearestIkResult nearest = robot.nearestSolution(pose, q);
    ASSERT_EQ(nearest.status, IkStatus::Solved);
    ASSERT_TRUE(nearest.solution.has_value());
    // Not merely modulo 2π: the representative within the limits nearest q is q itself.
    EXPECT_LT((nearest.solution->q - q).cwiseAbs().maxCoeff(), 1e-8)
        << "sample " << sample << " q = " << q.transpose() << " nearest "
        << nearest.solution->q.transpose();
    EXPECT_LT(nearest.weighted_distance, 1e-15);
  }
  EXPECT_LT(near_singular, samples / 100) << "the battery barely tested anything";
}

TEST(Puma560Battery, TenThousandRandomConfigurations) { runBattery(Puma560(), 10000, 560); }

// The solver reads the structure's lengths from the chain: a pedestal d1, a flange offset d6
// and joint offsets must not break it.
TEST(Puma560Battery, PedestalFlangeOffsetAndJointOffsets) {
  std::vector<DhJoint> joints = puma560Chain().joints();
  joints[0].d = 0.6718;
  joints[5].d = 0.0562;
  const double offsets[6] = {0.1, -0.4, 0.3, 1.0, -0.2, 0.5};
  for (int i = 0; i < 6; ++i) joints[i].theta_offset = offsets[i];
  runBattery(Puma560(DhChain(joints)), 1000, 7);
}

// ---------------------------------------------------------------------------------------------
// Workspace boundaries and singularities.

Eigen::Isometry3d at(double x, double y, double z) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(x, y, z);
  return pose;
}

TEST(Puma560Workspace, TwoMetresAwayIsUnreachable) {
  const Puma560 robot;
  for (const Eigen::Isometry3d& pose :
       {at(2, 0, 0), at(0, 2, 0.4), at(-1.2, 1.2, -1), at(0, 0.2, 2)}) {
    const IkResult ik = robot.inverseKinematics(pose);
    EXPECT_FALSE(ik.reachable());
    EXPECT_EQ(ik.status, IkStatus::WristCentreTooFar);
    EXPECT_TRUE(ik.solutions.empty());
    EXPECT_GT(ik.workspace_violation, 1.0);
    const NearestIkResult nearest = robot.nearestSolution(pose, PumaJoints::Zero());
    EXPECT_EQ(nearest.status, IkStatus::WristCentreTooFar);
    EXPECT_FALSE(nearest.solution.has_value());
  }
  EXPECT_EQ(describe(IkStatus::WristCentreTooFar), "wrist centre out of reach");
}

TEST(Puma560Workspace, WristCentreOnTheJointOneAxisIsUnreachable) {
  // The shoulder offset keeps the wrist centre at least d3 from z0 (ρ² = X² + d3²).
  const IkResult ik = Puma560().inverseKinematics(at(0, 0, 0.5));
  EXPECT_EQ(ik.status, IkStatus::WristCentreInsideOffset);
  EXPECT_NEAR(ik.workspace_violation, kD3, 1e-15);
}

TEST(Puma560Workspace, WristCentreInsideTheFoldedArmIsUnreachable) {
  // Folded, the wrist centre is |a2 − √(a3² + d4²)| ≈ 0.48 mm from the joint-2 axis.
  const IkResult ik = Puma560().inverseKinematics(at(0.0002, -kD3, 0.0));
  EXPECT_EQ(ik.status, IkStatus::WristCentreTooNear);
  EXPECT_NEAR(ik.workspace_violation, std::hypot(kA3, kD4) - kA2 - 0.0002, 1e-12);
}

TEST(Puma560Singularities, WristSingularityQ5Zero) {
  const Puma560 robot;
  const PumaJoints q = joints(0.4, 0.3, -1.0, 0.6, 0.0, -0.2);
  const SingularityReport report = robot.singularities(q);
  EXPECT_TRUE(report.wrist);
  EXPECT_FALSE(report.shoulder);
  EXPECT_FALSE(report.elbow);
  EXPECT_EQ(report.wrist_measure, 0.0);
  EXPECT_FALSE(robot.singularities(joints(0.4, 0.3, -1.0, 0.6, 1e-3, -0.2)).wrist);
  EXPECT_NEAR(robot.singularities(joints(0.4, 0.3, -1.0, 0.6, 1e-3, -0.2)).wrist_measure,
              std::sin(1e-3), 1e-15);

  const Eigen::Isometry3d pose = robot.base_T_flange(q);
  const IkResult ik = robot.inverseKinematics(pose);
  ASSERT_EQ(ik.solutions.size(), 8u);
  for (const IkSolution& solution : ik.solutions) {
    EXPECT_LT(translationError(robot.base_T_flange(solution.q), pose), 1e-12);
    EXPECT_LT(rotationError(robot.base_T_flange(solution.q), pose), 1e-12);
  }
  const IkSolution* same_arm = findMatch(ik, q, 3);
  ASSERT_NE(same_arm, nullptr);
  EXPECT_TRUE(same_arm->singularity.wrist);
  // Only q4 + q6 is determined; the reference decides the split.
  const PumaJoints reference = joints(0.4, 0.3, -1.0, 0.1, 0.0, 0.0);
  const NearestIkResult nearest = robot.nearestSolution(pose, reference);
  ASSERT_TRUE(nearest.solution.has_value());
  EXPECT_TRUE(nearest.solution->singularity.wrist);
  EXPECT_NEAR(nearest.solution->q[3], 0.1, 1e-12);
  EXPECT_NEAR(nearest.solution->q[5], 0.6 - 0.2 - 0.1, 1e-12);
  EXPECT_LT((nearest.solution->q.head<3>() - q.head<3>()).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(Puma560Singularities, ShoulderSingularityWristCentreOverTheShoulder) {
  // q2 = π/2 and q23 = atan2(a3, d4) make X = a3 c23 − d4 s23 = 0: the wrist centre is in the
  // plane of the joint-1 and joint-2 axes, at distance d3 from z0 (as near as it gets).
  const Puma560 robot;
  const double q23 = std::atan2(kA3, kD4);
  const PumaJoints q = joints(0.2, std::numbers::pi / 2, q23 - std::numbers::pi / 2, 0.3, 0.8, 0.1);
  const SingularityReport report = robot.singularities(q);
  EXPECT_TRUE(report.shoulder);
  EXPECT_LT(report.shoulder_distance, 1e-15);
  EXPECT_FALSE(report.wrist);
  const ChainFrames frames = robot.chain().forwardKinematics(q);
  const Eigen::Vector3d wrist = frames.base_T_link[3].translation();
  EXPECT_NEAR(std::hypot(wrist.x(), wrist.y()), kD3, 1e-15);

  const IkResult ik = robot.inverseKinematics(frames.base_T_flange);
  ASSERT_EQ(ik.solutions.size(), 8u);
  for (const IkSolution& solution : ik.solutions) {
    EXPECT_TRUE(solution.singularity.shoulder);
    EXPECT_LT(translationError(robot.base_T_flange(solution.q), frames.base_T_flange), 1e-12);
    EXPECT_LT(rotationError(robot.base_T_flange(solution.q), frames.base_T_flange), 1e-12);
  }
  // Left and right merge: the same joint-1 angle.
  EXPECT_NEAR(std::remainder(ik.solutions[0].q[0] - ik.solutions[4].q[0], 2 * std::numbers::pi),
              0.0, 1e-7);
  const NearestIkResult nearest = robot.nearestSolution(frames.base_T_flange, q);
  ASSERT_TRUE(nearest.solution.has_value());
  EXPECT_LT(wrappedDistance(nearest.solution->q, q), 1e-7);
}

TEST(Puma560Singularities, ElbowSingularityArmStretched) {
  // q3 = −atan2(d4, a3) lines the forearm up with the upper arm: the wrist centre is at the
  // full reach a2 + √(a3² + d4²) and the pose is still reachable (on the boundary).
  const Puma560 robot;
  const PumaJoints q = joints(-0.5, 0.4, -std::atan2(kD4, kA3), 0.2, -0.9, 1.0);
  const SingularityReport report = robot.singularities(q);
  EXPECT_TRUE(report.elbow);
  EXPECT_FALSE(report.shoulder);
  EXPECT_FALSE(report.wrist);
  EXPECT_GT(robot.singularities(joints(-0.5, 0.4, -1.0, 0.2, -0.9, 1.0)).elbow_distance, 0.1);

  const Eigen::Isometry3d pose = robot.base_T_flange(q);
  const IkResult ik = robot.inverseKinematics(pose);
  ASSERT_TRUE(ik.reachable());
  for (const IkSolution& solution : ik.solutions) {
    EXPECT_TRUE(solution.singularity.elbow);
    EXPECT_LT(translationError(robot.base_T_flange(solution.q), pose), 1e-9);
    EXPECT_LT(rotationError(robot.base_T_flange(solution.q), pose), 1e-9);
  }
  const NearestIkResult nearest = robot.nearestSolution(pose, q);
  ASSERT_TRUE(nearest.solution.has_value());
  EXPECT_LT(wrappedDistance(nearest.solution->q, q), 1e-6);

  // A hair beyond the stretched arm is out of reach.
  Eigen::Isometry3d beyond = pose;
  beyond.translation() *= 1.0 + 1e-6;
  EXPECT_EQ(robot.inverseKinematics(beyond).status, IkStatus::WristCentreTooFar);
}

// ---------------------------------------------------------------------------------------------
// Limits, references, base and tool.

TEST(Puma560Limits, JointSixTakesTheRepresentativeNearestTheReference) {
  const Puma560 robot;
  const double q6 = 250.0 * std::numbers::pi / 180.0;  // within ±266°, and so is q6 − 2π
  const PumaJoints q = joints(0.1, 0.5, -1.0, 0.2, 0.6, q6);
  const Eigen::Isometry3d pose = robot.base_T_flange(q);
  const IkResult ik = robot.inverseKinematics(pose);
  const IkSolution* match = findMatch(ik, q);
  ASSERT_NE(match, nullptr);
  EXPECT_NEAR(match->q[5], q6 - 2 * std::numbers::pi, 1e-12);  // the smaller magnitude unless told
  EXPECT_TRUE(match->within_limits);
  const NearestIkResult nearest = robot.nearestSolution(pose, q);
  ASSERT_TRUE(nearest.solution.has_value());
  EXPECT_NEAR(nearest.solution->q[5], q6, 1e-12);
}

TEST(Puma560Limits, OutOfLimitSolutionsAreFlaggedNotDropped) {
  const Puma560 robot;
  // q5 = 150° is beyond ±100°; the pose is reachable, so every solution is still returned.
  const PumaJoints q = joints(0.0, std::numbers::pi / 4, std::numbers::pi, 0.0,
                              150.0 * std::numbers::pi / 180.0, 0.0);
  const IkResult ik = robot.inverseKinematics(robot.base_T_flange(q));
  ASSERT_EQ(ik.solutions.size(), 8u);
  EXPECT_LT(wrappedDistance(ik.solutions[0].q, q), 1e-12);
  EXPECT_FALSE(ik.solutions[0].within_limits);
  EXPECT_FALSE(ik.solutions[0].joint_within_limits[4]);
  EXPECT_TRUE(ik.solutions[0].joint_within_limits[0]);
}

TEST(Puma560Limits, NoSolutionWithinLimitsIsAStatus) {
  // The toolbox arm with narrow joints 1, 3 and 5: joint 1 rules out the right arm, joint 3
  // the elbow-down one, and the remaining arm needs q5 = ±60°, which joint 5 does not allow.
  std::vector<DhJoint> narrow = puma560Chain().joints();
  narrow[0].q_min = -0.2;
  narrow[0].q_max = 0.2;
  narrow[2].q_max = -std::numbers::pi / 2;
  narrow[4].q_min = -0.2;
  narrow[4].q_max = 0.2;
  const Puma560 robot{DhChain(narrow)};
  const Eigen::Isometry3d pose = robot.base_T_flange(
      joints(0.0, std::numbers::pi / 4, std::numbers::pi, 0.0, std::numbers::pi / 3, 0.0));
  const IkResult ik = robot.inverseKinematics(pose);
  ASSERT_TRUE(ik.reachable());
  for (const IkSolution& solution : ik.solutions) EXPECT_FALSE(solution.within_limits);
  const NearestIkResult nearest = robot.nearestSolution(pose, PumaJoints::Zero());
  EXPECT_EQ(nearest.status, IkStatus::OutsideJointLimits);
  EXPECT_FALSE(nearest.solution.has_value());
}

TEST(Puma560Limits, WeightedDistanceFromTheReference) {
  // A reference with q's arm (nudged) and the flipped solution's wrist picks the flipped one;
  // without wrist weights only the arm's nudge counts.
  const Puma560 robot;
  const PumaJoints q = joints(0.0, std::numbers::pi / 4, -std::numbers::pi, -0.3, 0.5,
                              0.2);  // q3 = +π is beyond 45°
  const Eigen::Isometry3d pose = robot.base_T_flange(q);
  const IkResult ik = robot.inverseKinematics(pose);
  const PumaJoints flipped = ik.solutions[1].q;  // left, up, flip
  ASSERT_TRUE(ik.solutions[1].within_limits);
  const NearestIkResult plain = robot.nearestSolution(pose, q);
  EXPECT_EQ(plain.solution->configuration.wrist, WristConfig::NoFlip);
  PumaJoints reference = q;
  reference.tail<3>() = flipped.tail<3>();
  reference[1] += 0.05;
  const NearestIkResult wrist_first = robot.nearestSolution(pose, reference);
  EXPECT_EQ(wrist_first.solution->configuration.wrist, WristConfig::Flip);
  const NearestIkResult arm_only = robot.nearestSolution(pose, reference, joints(1, 1, 1, 0, 0, 0));
  EXPECT_NEAR(arm_only.weighted_distance, 0.05 * 0.05, 1e-12);
}

TEST(Puma560Frames, BaseAndToolAreAccountedFor) {
  DhChain chain = puma560Chain();
  Eigen::Isometry3d world_T_base = Eigen::Isometry3d::Identity();
  world_T_base.translate(Eigen::Vector3d(1.0, -0.5, 0.8));
  world_T_base.rotate(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
  Eigen::Isometry3d flange_T_tool = Eigen::Isometry3d::Identity();
  flange_T_tool.translate(Eigen::Vector3d(0.0, 0.02, 0.12));
  flange_T_tool.rotate(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()));
  chain.setWorldTBase(world_T_base);
  chain.setFlangeTTool(flange_T_tool);
  const Puma560 robot(chain);
  const PumaJoints q = joints(0.3, 0.2, -0.8, 0.5, 0.9, -1.1);
  const Eigen::Isometry3d world_T_tool = robot.chain().world_T_tool(q);
  const Eigen::Isometry3d base_T_flange = robot.flangePoseFor(world_T_tool);
  EXPECT_TRUE(base_T_flange.isApprox(robot.base_T_flange(q), 1e-12));
  const NearestIkResult nearest = robot.nearestSolution(base_T_flange, q);
  ASSERT_TRUE(nearest.solution.has_value());
  EXPECT_LT((nearest.solution->q - q).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(Puma560Misuse, NonPumaChainsAndNonRigidPosesThrow) {
  std::vector<DhJoint> bent = puma560Chain().joints();
  bent[2].alpha = std::numbers::pi / 2;
  EXPECT_THAT(
      srps::test::thrownMessage<std::invalid_argument>([&] { Puma560 robot{DhChain(bent)}; }),
      HasSubstr("joint 3 alpha"));
  std::vector<DhJoint> offset_wrist = puma560Chain().joints();
  offset_wrist[4].a = 0.01;
  EXPECT_THROW(Puma560{DhChain(offset_wrist)}, std::invalid_argument);
  std::vector<DhJoint> five = puma560Chain().joints();
  five.pop_back();
  EXPECT_THROW(Puma560{DhChain(five)}, std::invalid_argument);

  const Puma560 robot;
  Eigen::Isometry3d sheared = at(0.4, 0.1, 0.3);
  sheared.linear()(0, 1) = 0.2;
  const std::string non_rigid =
      srps::test::thrownMessage<std::invalid_argument>([&] { robot.inverseKinematics(sheared); });
  EXPECT_THAT(non_rigid, HasSubstr("base_T_flange"));
  EXPECT_THAT(non_rigid, HasSubstr("not orthonormal"));
  EXPECT_THROW(robot.inverseKinematics(at(std::nan(""), 0, 0)), std::invalid_argument);
  EXPECT_THROW(robot.nearestSolution(at(0.4, 0, 0.3), joints(0, 0, std::nan(""), 0, 0, 0)),
               std::invalid_argument);
  EXPECT_THROW(robot.nearestSolution(at(0.4, 0, 0.3), PumaJoints::Zero(), -PumaJoints::Ones()),
               std::invalid_argument);
}

}  // namespace
}  // namespace srps::modeling
