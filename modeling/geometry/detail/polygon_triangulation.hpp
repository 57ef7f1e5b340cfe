#pragma once

#include <Eigen/Core>

#include <span>
#include <vector>

namespace srps::modeling {

// Appends corners.size() - 2 triangles covering the polygon `corners` (indices into `vertices`,
// at least three) to `out`, each wound the same way as the polygon, so that an outward-facing
// polygon gives outward-facing triangles. Convex polygons become a fan from their first corner;
// the others are ear-clipped in the plane of their Newell normal. Degenerate or self-intersecting
// polygons still give corners.size() - 2 triangles, which may then overlap.
void triangulatePolygon(std::span<const Eigen::Vector3d> vertices, std::span<const int> corners,
                        std::vector<Eigen::Vector3i>& out);

}  // namespace srps::modeling
