#pragma once

// CGAL's types for the few files that use it (built with CGAL's compile options, see
// modeling/CMakeLists.txt); nothing outside modeling/geometry includes this header.
#include "modeling/geometry/mesh.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <array>
#include <cstddef>
#include <optional>

namespace srps::modeling::cgal {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using SurfaceMesh = CGAL::Surface_mesh<Point>;

// Adds the mesh's vertices and triangles to an empty `surface`, face i being triangle i. Returns
// the first triangle a halfedge structure cannot take (a non-manifold edge or vertex, a winding
// against its neighbours', a repeated vertex), leaving `surface` incomplete.
std::optional<std::size_t> addToSurfaceMesh(const Mesh& mesh, SurfaceMesh& surface);

// The surface's vertices and faces that are not removed, renumbered in order.
Mesh fromSurfaceMesh(const SurfaceMesh& surface);

// Whether triangles p (vertex indices s) and q (indices t) intersect other than through the
// edge or vertex they share, the test of CGAL Polygon Mesh Processing's self_intersections with
// adjacency read from the indices: across a common edge only a coplanar fold back onto the other
// triangle overlaps, at a common vertex only the side opposite it in one meeting the other. The
// same index three times is the same triangle twice: they overlap.
bool trianglesCross(const std::array<Point, 3>& p, const std::array<int, 3>& s,
                    const std::array<Point, 3>& q, const std::array<int, 3>& t);

}  // namespace srps::modeling::cgal
