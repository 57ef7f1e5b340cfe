#pragma once

#include "modeling/geometry/mesh.hpp"
#include "modeling/geometry/mesh_topology.hpp"

#include <Eigen/Core>

#include <vector>

namespace srps::modeling {

// A concave corner in the sense of §4: every edge at the vertex lies strictly on one side of a
// plane through the vertex, and near the vertex that plane lies inside the object. A fingertip
// pushed into such a corner touches several faces at once, which is how a three-fingered hand
// reaches form closure.
struct ConcaveCorner {
  int vertex = -1;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // area-weighted vertex normal, not normalised
  // Unit normal of the separating plane, pointing to the side of the edges (out of the object);
  // chosen to maximise the smallest angle between an edge and the plane.
  Eigen::Vector3d plane_normal = Eigen::Vector3d::Zero();
  double edge_elevation = 0.0;  // that smallest angle, radians: how sharp the corner is
};

struct ConcaveCornerOptions {
  // Edges closer than this to the plane count as lying in it (radians); the paper's "strictly
  // on one side" up to round-off.
  double min_edge_elevation = 1e-7;
};

// Corners of a consistently outward-wound mesh. Vertices on a boundary or a non-manifold edge
// are never concave: "inside the object near the vertex" is undefined there.
std::vector<ConcaveCorner> findConcaveCorners(const Mesh& mesh, const MeshTopology& topology,
                                              const std::vector<Eigen::Vector3d>& vertex_normals,
                                              const ConcaveCornerOptions& options = {});

}  // namespace srps::modeling
