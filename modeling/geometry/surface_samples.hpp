#pragma once

#include "modeling/geometry/mesh.hpp"

#include <cstdint>
#include <vector>

namespace srps::modeling {

// A point on a mesh's surface with the unit normal of the triangle it lies on (the triangle's
// winding decides the side).
struct SurfaceSample {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  int triangle = -1;
};

// Points spread uniformly over the surface, on average one per `spacing`² of area: each
// triangle gets its share of the area (fractions carried from one triangle to the next, so that
// small triangles are not lost) at positions drawn uniformly inside it. Degenerate triangles get
// none. The same mesh, spacing and seed give the same samples. Throws std::invalid_argument when
// spacing is not positive or the count would pass `max_samples`.
std::vector<SurfaceSample> sampleSurface(const Mesh& mesh, double spacing, std::uint32_t seed,
                                         std::size_t max_samples = 20'000'000);

}  // namespace srps::modeling
