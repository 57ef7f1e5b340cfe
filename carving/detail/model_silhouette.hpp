#pragma once

#include "modeling/geometry/mesh.hpp"
#include "modeling/geometry/primitive_meshes.hpp"
#include "perception/camera.hpp"
#include "perception/silhouette.hpp"

#include <Eigen/Core>

#include <vector>

namespace srps::carving {

// A carved model's silhouette in a view, to compare with the image's (silhouette consistency).
// Both masks have the camera's image size; vertices and corners are placed with 1/256 px.

// The union of the occupied leaf cubes: the convex hull of the 8 projected corners of every leaf
// that has an empty face neighbour, filled. Cubes with a corner behind the camera are left out.
// Leaves whose centre lies inside every silhouette overshoot the outline by up to half a leaf's
// projected diagonal, so at a leaf of several pixels this mask is wider than the object's.
perception::Mask projectOccupancy(const modeling::VoxelGrid& grid,
                                  const perception::Camera& camera);

// projectOccupancy for many views of one grid: the leaves with an empty face neighbour are found
// once, not once a view (a scan of the whole lattice each time). It refers to the grid, which
// must outlive it and not change meanwhile.
class OccupancySilhouette {
 public:
  explicit OccupancySilhouette(const modeling::VoxelGrid& grid);
  perception::Mask inView(const perception::Camera& camera) const;

 private:
  const modeling::VoxelGrid* grid_;
  std::vector<Eigen::Vector3i> surface_;  // in k, j, i order
};

// The B-Rep model's: every triangle of the (closed) mesh filled. Triangles with a corner behind
// the camera are left out.
perception::Mask projectMesh(const modeling::Mesh& mesh, const perception::Camera& camera);

// Intersection over union of two masks of the same size (1 when both are empty). Throws
// CarvingError for masks of different sizes.
double maskIoU(const perception::Mask& a, const perception::Mask& b);

}  // namespace srps::carving
