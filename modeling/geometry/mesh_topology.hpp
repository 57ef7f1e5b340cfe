#pragma once

#include "modeling/geometry/mesh.hpp"

#include <array>
#include <cstddef>
#include <vector>

namespace srps::modeling {

// Edge-based structure of a triangle mesh: which triangles share which edge, and what that says
// about the surface (closed, manifold, consistently wound, degenerate elements).
struct MeshTopology {
  // Undirected edges (a < b) with the triangles that use them, sorted by (a, b).
  struct Edge {
    int a = 0, b = 0;
    std::vector<int> triangles;
  };
  std::vector<Edge> edges;

  std::vector<int> degenerate_triangles;   // a repeated vertex or (near) zero area
  std::vector<int> boundary_edges;         // indices into `edges` with one triangle
  std::vector<int> nonmanifold_edges;      // indices into `edges` with three or more triangles
  std::vector<int> misoriented_edges;      // two triangles that run the edge the same way
  std::vector<int> component_of_triangle;  // connected through shared edges
  int components = 0;

  bool closed() const { return boundary_edges.empty() && nonmanifold_edges.empty(); }
  bool manifold() const { return nonmanifold_edges.empty(); }
  bool consistentlyOriented() const { return misoriented_edges.empty(); }
};

MeshTopology analyzeTopology(const Mesh& mesh);

// Result of making a mesh's winding consistent and outward.
struct OrientationReport {
  std::size_t flipped_triangles = 0;
  bool orientable = true;  // false: some component is non-orientable (a Möbius-like band)
};

// Makes the winding consistent across every manifold edge and, for closed components, outward:
// a closed component nested inside an odd number of others bounds a cavity and faces inward.
// Open components (scans with holes) face the side that most of their triangles see out of the
// solid: a normal that crosses the surface an odd number of times looks inward.
OrientationReport orientOutward(Mesh& mesh);

}  // namespace srps::modeling
