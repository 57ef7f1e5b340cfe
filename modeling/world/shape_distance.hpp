#pragma once

#include "modeling/geometry/shapes.hpp"

namespace srps::modeling {

// Closest distance between two segments (the axes of two capsules).
double segmentDistance(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1,
                       const Eigen::Vector3d& b0, const Eigen::Vector3d& b1);

// Clearance between two capsules: the axis distance less both radii (negative when they overlap).
double clearance(const Capsule& first, const Capsule& second);

}  // namespace srps::modeling
