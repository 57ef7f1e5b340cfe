#pragma once

#include "modeling/geometry/mesh.hpp"

#include <cstddef>
#include <optional>

namespace srps::modeling {

double surfaceArea(const Mesh& mesh);

// Volume enclosed by a closed, consistently wound mesh (divergence theorem); positive when the
// winding is outward. Meaningless for an open mesh: callers check MeshTopology::closed() first.
double signedVolume(const Mesh& mesh);

// One triangle's term of signedVolume: the signed volume of the tetrahedron it spans with
// `apex`. Summed over a closed surface the apex cancels out; a nearby apex keeps it accurate.
double signedVolumeTerm(const Mesh& mesh, std::size_t triangle, const Eigen::Vector3d& apex);

// Centre of volume of the solid a closed, outward mesh bounds (a homogeneous object's centre
// of gravity); nullopt when the volume is not positive.
std::optional<Eigen::Vector3d> volumeCentroid(const Mesh& mesh);

// Bounding box of the vertices that triangles use (unreferenced vertices are ignored).
AlignedBox boundingBox(const Mesh& mesh);

}  // namespace srps::modeling
