#include "modeling/geometry/roll_pitch_yaw.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <random>

namespace {

using srps::modeling::rotationFromRpy;
using srps::modeling::rpyFromRotation;

double rebuildError(const Eigen::Matrix3d& r) {
  const Eigen::Vector3d rpy = rpyFromRotation(r);
  return (rotationFromRpy(rpy.x(), rpy.y(), rpy.z()) - r).norm();
}

TEST(RollPitchYaw, RandomAnglesComeBackAsTheyWent) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> turn(-std::numbers::pi, std::numbers::pi);
  std::uniform_real_distribution<double> tilt(-0.49 * std::numbers::pi, 0.49 * std::numbers::pi);
  for (int i = 0; i < 1000; ++i) {
    const double roll = turn(rng), pitch = tilt(rng), yaw = turn(rng);
    const Eigen::Vector3d back = rpyFromRotation(rotationFromRpy(roll, pitch, yaw));
    EXPECT_NEAR(back.x(), roll, 1e-12);
    EXPECT_NEAR(back.y(), pitch, 1e-12);
    EXPECT_NEAR(back.z(), yaw, 1e-12);
  }
}

// At pitch ±90° only roll ∓ yaw is defined; the angles must still rebuild the rotation. The
// exact matrices are what a 4×4 pose on a command line or an axis-to-axis turn gives.
TEST(RollPitchYaw, AtTheLockTheTurnIsKept) {
  // Rz(90°) Ry(90°), written out: r(0,0) and r(1,0) are exactly 0.
  Eigen::Matrix3d lock;
  lock << 0, -1, 0, 0, 0, 1, -1, 0, 0;
  EXPECT_LT(rebuildError(lock), 1e-15);
  EXPECT_NEAR(rpyFromRotation(lock).y(), std::numbers::pi / 2, 1e-15);
  // Rz(90°) Ry(−90°).
  Eigen::Matrix3d down;
  down << 0, -1, 0, 0, 0, -1, 1, 0, 0;
  EXPECT_LT(rebuildError(down), 1e-15);
  EXPECT_NEAR(rpyFromRotation(down).y(), -std::numbers::pi / 2, 1e-15);
  // Near the lock, on both sides, with roll and yaw apart.
  for (const double off : {1e-3, 1e-7, 1e-10, 1e-13, 0.0}) {
    for (const double sign : {1.0, -1.0}) {
      const Eigen::Matrix3d r = rotationFromRpy(0.7, sign * (std::numbers::pi / 2 - off), -2.1);
      EXPECT_LT(rebuildError(r), 1e-13) << "pitch " << sign << " (pi/2 - " << off << ")";
    }
  }
}

}  // namespace
