#pragma once

#include "modeling/geometry/mesh.hpp"

#include <Eigen/Core>

#include <vector>

namespace srps::modeling::detail {

// The mesh's triangles in the order of the Morton codes of their centroids in the box
// [lower, upper] (ties by mesh number, so the order is a function of the mesh alone): the order
// the ray caster hands them to Embree in, which keeps neighbours near in memory.
std::vector<unsigned> mortonOrder(const Mesh& mesh, const Eigen::Vector3d& lower,
                                  const Eigen::Vector3d& upper);

}  // namespace srps::modeling::detail
