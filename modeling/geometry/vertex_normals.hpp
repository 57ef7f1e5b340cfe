#pragma once

#include "modeling/geometry/mesh.hpp"

#include <Eigen/Core>

#include <array>
#include <vector>

namespace srps::modeling {

// Paper §2: a vertex normal is the sum of the unit normals of the triangles around the vertex,
// each weighted by the triangle's area — deliberately not normalised, so that large faces
// dominate the interpolation of eq. (1).
std::vector<Eigen::Vector3d> areaWeightedVertexNormals(const Mesh& mesh);

// Eq. (1): the unit surface normal at a point of `triangle` given by its barycentric weights.
// The paper's weights a2/(a1+a2), b2/(b1+b2), c2/(c1+c2) (distances along the line from each
// vertex through the point to the opposite edge) are exactly the point's barycentric
// coordinates, so the interpolation is linear in them. Falls back to the face normal when the
// interpolated vector vanishes (vertex normals that cancel on a knife edge).
Eigen::Vector3d interpolatedNormal(const Mesh& mesh,
                                   const std::vector<Eigen::Vector3d>& vertex_normals, int triangle,
                                   const Eigen::Vector3d& barycentric);

// The three corner normals of every triangle, for eq. (1) on objects that are curved in places
// and flat-faced in others. The paper smooths normals "for curved objects"; across a sharp edge
// (a box's) smoothing would tilt the normal of a flat face, so each corner sums, area-weighted,
// only the triangles around its vertex whose normals lie within `crease_angle` of its own
// triangle's. With crease_angle = π every corner gets the paper's vertex normal.
using CornerNormals = std::vector<std::array<Eigen::Vector3d, 3>>;
CornerNormals creasedCornerNormals(const Mesh& mesh, double crease_angle);

// Eq. (1) with per-corner normals of `triangle`.
Eigen::Vector3d interpolatedNormal(const Mesh& mesh, const CornerNormals& corner_normals,
                                   int triangle, const Eigen::Vector3d& barycentric);

}  // namespace srps::modeling
