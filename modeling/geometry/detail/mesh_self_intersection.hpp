#pragma once

#include "modeling/geometry/mesh.hpp"

#include <cstddef>
#include <utility>
#include <vector>

namespace srps::modeling {

// Triangles of one mesh that cross each other. A self-intersecting surface bounds no well-defined
// solid: its signed volume, its inside/outside tests and the planner's grasp stars all assume
// that the triangles meet only along shared edges and at shared vertices.
struct SelfIntersections {
  std::size_t count = 0;  // pairs of triangles that intersect
  std::vector<std::pair<int, int>>
      first_pairs;  // the smallest pairs (a < b), ascending, at most the limit asked
};

// Two triangles intersect when they share a point other than through a common edge or vertex:
// triangles with a common edge intersect only when coplanar and overlapping, triangles with a
// common vertex only when one's opposite side meets the other (CGAL Polygon Mesh Processing's
// definition, exact predicates). Works on any mesh: closed or open, edge- or vertex-non-manifold,
// inconsistently wound. Triangles with collinear corners (a repeated vertex, zero area) are left
// out: they have no interior to cross, and analyzeTopology reports them as degenerate.
SelfIntersections findSelfIntersections(const Mesh& mesh, std::size_t pairs_kept = 10);

}  // namespace srps::modeling
