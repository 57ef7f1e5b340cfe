#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>

namespace srps::grasping {

// Angle between two non-zero vectors (rad), accurate near 0 and π where acos of a dot is not.
inline double angleBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

// Some unit vector perpendicular to a unit `axis` (crossed with the world axis least along it).
inline Eigen::Vector3d anyPerpendicular(const Eigen::Vector3d& axis) {
  const Eigen::Vector3d other =
      std::abs(axis.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  return axis.cross(other).normalized();
}

}  // namespace srps::grasping
