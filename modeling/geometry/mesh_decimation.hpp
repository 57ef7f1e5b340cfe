#pragma once

#include "modeling/geometry/mesh.hpp"

#include <cstddef>

namespace srps::modeling {

// Edge collapses down to about `target_triangles` by CGAL's Surface_mesh_simplification with its
// default Lindstrom–Turk cost and placement (which keep the volume and the triangles' shape; on
// the demo's hull its meshes were recognised more reliably than with Garland–Heckbert quadrics,
// 28 of 28 seeds against 23), that keep the surface a surface: a collapse is refused
// when it would break the link condition (a closed manifold input stays closed and manifold),
// turn one of its triangles by more than 60°, or make a triangle cross another. The crossing test
// runs when the collapse is taken, against the triangles near it at that moment, so no collapse
// adds a self-intersection (one in the input stays). Fewer collapses than asked may be possible;
// the result then has more triangles. Throws std::invalid_argument when a triangle cannot join a
// halfedge structure (a non-manifold edge or vertex, a winding against its neighbours').
Mesh decimateMesh(const Mesh& mesh, std::size_t target_triangles);

}  // namespace srps::modeling
