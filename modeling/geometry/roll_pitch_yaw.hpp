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

// (roll, pitch, yaw) of a rotation, pitch in [−π/2, π/2]; at pitch = ±π/2 only roll ∓ yaw is
// determined and yaw is reported for the whole turn.
inline Eigen::Vector3d rpyFromRotation(const Eigen::Matrix3d& r) {
  const double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  return {std::atan2(r(2, 1), r(2, 2)), pitch, std::atan2(r(1, 0), r(0, 0))};
}

}  // namespace srps::modeling
