#pragma once

#include "modeling/geometry/mesh.hpp"

#include <cstddef>

namespace srps::modeling {

double surfaceArea(const Mesh& mesh);

// Volume enclosed by a closed, consistently wound mesh (divergence theorem); positive when the
// winding is outward. Meaningless for an open mesh: callers check MeshTopology::closed() first.
double signedVolume(const Mesh& mesh);

// One triangle's term of signedVolume: the signed volume of the tetrahedron it spans with
// `apex`. Summed over a closed surface the apex cancels out; a nearby apex keeps it accurate.
double signedVolumeTerm(const Mesh& mesh, std::size_t triangle, const Eigen::Vector3d& apex);

// Bounding box of the vertices that triangles use (unreferenced vertices are ignored).
AlignedBox boundingBox(const Mesh& mesh);

}  // namespace srps::modeling
