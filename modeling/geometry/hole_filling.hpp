#pragma once

#include "modeling/geometry/mesh.hpp"

#include <cstddef>
#include <vector>

namespace srps::modeling {

// Closing the small holes of a scanned surface so that it bounds a solid (grasp stars, volume and
// centre of gravity need an inside).
//
// The bound on what counts as small: a hole is filled when its perimeter is at most half of the
// mesh's bounding-box diagonal D. A filled patch is invented surface: it is a fair guess where a
// scanner could not see (a crevice, the sole a statue stands on, the end of a leg), a round hole of
// perimeter D/2 being about D/(2π) ≈ 16 % of the object's size across and its patch about 1 % of a
// cube's surface; a hole across more of the object (a box without its lid, a missing side) is a
// missing part of the object, and its patch would decide the volume, the centre of gravity and
// where the hand may go.
struct HoleFillingOptions {
  double max_perimeter_fraction = 0.5;  // of the bounding-box diagonal
};

struct FilledHole {
  int first_vertex = 0;            // the smallest vertex index on its border, to name it
  std::size_t boundary_edges = 0;  // of its border before filling
  double perimeter = 0.0;          // of its border, in the mesh's units (m)
  std::size_t new_vertices = 0;
  std::size_t new_triangles = 0;
  bool faired = true;  // false: the patch is refined but kept flat (the fairing solve failed)
};

struct HoleFilling {
  // The input's vertices and triangles, unchanged and in their order, then the patches' new
  // vertices and triangles; closed and edge-manifold.
  Mesh mesh;
  std::size_t original_triangles = 0;  // triangles [0, original_triangles) are the input's
  std::vector<FilledHole> holes;       // ordered by first_vertex
};

// Fills every hole of `mesh` (a cycle of boundary edges) with CGAL's
// triangulate_refine_and_fair_hole: a minimal-area triangulation of the border, refined to the
// density of the triangles around it and faired to continue their tangent planes. The mesh must
// be consistently wound (orientOutward) and its triangles meet only along edges with two
// triangles or one. A closed mesh comes back as it is, with no holes. Throws
// std::invalid_argument naming the hole (its first vertex, boundary edges and perimeter) or the
// element when it cannot close the mesh: a non-manifold edge, a border that passes twice through
// a vertex, a hole above the bound with the bound, a filling that fails or leaves the mesh open.
HoleFilling fillHoles(const Mesh& mesh, const HoleFillingOptions& options = {});

}  // namespace srps::modeling
