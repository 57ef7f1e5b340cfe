#pragma once

#include "modeling/geometry/concave_corners.hpp"
#include "modeling/geometry/mesh.hpp"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace srps::modeling {

// What a user needs to know about a mesh before grasping it: size, whether it bounds a solid,
// its measures, its concave corners and every defect found, each naming the element.
struct MeshReport {
  std::size_t vertices = 0;
  std::size_t triangles = 0;
  bool closed = false;
  bool manifold = false;
  bool orientable = true;
  std::size_t components =
      0;  // pieces of surface connected through shared edges (a cavity's is one)
  std::size_t boundary_edges = 0;
  std::size_t nonmanifold_edges = 0;
  std::size_t flipped_triangles = 0;  // re-wound to make the orientation consistent and outward
  std::vector<int> degenerate_triangles;
  std::size_t self_intersections = 0;  // pairs of triangles that cross (findSelfIntersections)
  std::optional<double> volume;        // only for a closed, orientable mesh
  double area = 0.0;
  AlignedBox bbox;
  std::vector<ConcaveCorner> concave_corners;
  std::vector<std::string> defects;  // one line per kind of defect, with the first elements
};

// Orients `mesh` outward (in place) and reports on it.
MeshReport inspectMesh(Mesh& mesh, const ConcaveCornerOptions& corner_options = {});

}  // namespace srps::modeling
