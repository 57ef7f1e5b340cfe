#pragma once

#include <Eigen/Core>

namespace srps::modeling::detail {

// A triangle whose doubled area is below this fraction of its squared longest edge is treated as
// a segment (or point) by the closest-point search, where the region test would divide by ~0.
inline constexpr double kDegenerateTriangleRatio = 1e-10;

// Barycentric weights of the point of triangle abc nearest x, in double precision; a degenerate
// triangle is searched along its edges.
Eigen::Vector3d closestTriangleWeights(const Eigen::Vector3d& x, const Eigen::Vector3d& a,
                                       const Eigen::Vector3d& b, const Eigen::Vector3d& c);

}  // namespace srps::modeling::detail
