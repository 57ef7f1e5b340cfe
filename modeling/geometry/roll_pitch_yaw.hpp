#pragma once

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace srps::modeling {

// The one orientation convention of srps text formats (robot YAML, SRPS poses, the command
// line): fixed-axis roll–pitch–yaw as in URDF, R = Rz(yaw) Ry(pitch) Rx(roll), radians.
inline Eigen::Matrix3d rotationFromRpy(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

// The pose a command line gives as X Y Z (m) ROLL PITCH YAW (degrees).
inline Eigen::Isometry3d poseFromXyzRpyDegrees(double x, double y, double z, double roll,
                                               double pitch, double yaw) {
  constexpr double degree = 0.017453292519943295;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = rotationFromRpy(roll * degree, pitch * degree, yaw * degree);
  pose.translation() = Eigen::Vector3d(x, y, z);
  return pose;
}

// (roll, pitch, yaw) of a rotation, pitch in [−π/2, π/2], with rotationFromRpy of them giving the
// rotation back (to rounding) everywhere, pitch = ±π/2 included. There only roll ∓ yaw is
// determined: yaw is read from the first column as far as it says anything (0 when it is exactly
// (0, 0, ∓1)) and roll, read from the rotation with that yaw taken off, carries the rest. Reading
// roll from the third row instead, as the textbook formula does, loses the turn at the lock:
// both of its entries vanish there.
inline Eigen::Vector3d rpyFromRotation(const Eigen::Matrix3d& r) {
  const double yaw = std::atan2(r(1, 0), r(0, 0));
  const double c = std::cos(yaw), s = std::sin(yaw);
  const double pitch = std::atan2(-r(2, 0), c * r(0, 0) + s * r(1, 0));
  const double roll = std::atan2(s * r(0, 2) - c * r(1, 2), c * r(1, 1) - s * r(0, 1));
  return {roll, pitch, yaw};
}

}  // namespace srps::modeling
