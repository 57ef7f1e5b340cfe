#pragma once

#include "carving/leaf_lattice.hpp"
#include "modeling/geometry/mesh.hpp"
#include "modeling/geometry/primitive_meshes.hpp"

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace srps::carving {

// One connected region (6-connected leaves) of the reference's concavity: inside the reference's
// convex hull, outside the reference.
struct ConcavityRegion {
  std::size_t leaves = 0;
  double volume_m3 = 0.0;
  double carved_share = 0.0;  // of its leaves, the share the model leaves free
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
};

// How a carved model compares with the true surface, as the Middlebury multi-view stereo
// evaluation measures it (Seitz, Curless, Diebel, Scharstein, Szeliski, CVPR 2006): accuracy is
// the distance d such that `accuracy_share` of the model's surface lies within d of the
// reference; completeness is the share of the reference's surface within `completeness_distance`
// of the model. Both are found on points spread uniformly over the surfaces. The volumes and the
// leaf counts are the model's leaves against the leaf centres that lie inside the reference (by
// the winding number along a vertical ray through each column of centres) and inside its convex
// hull.
struct ModelAccuracy {
  double accuracy_share = 0.9;
  double accuracy_m = 0.0;
  double completeness_distance_m = 0.0;  // 1.25 leaves
  double completeness = 0.0;
  std::size_t model_samples = 0, reference_samples = 0;
  double model_volume_m3 = 0.0;      // of the model's mesh
  double reference_volume_m3 = 0.0;  // of the reference mesh
  double volume_ratio = 0.0;         // model / reference
  // Of the leaves whose centre lies inside the reference, the share the model leaves free.
  double solid_carved_share = 0.0;
  double concavity_volume_m3 = 0.0;          // leaves inside the hull, outside the reference
  double concavity_carved_share = 0.0;       // of them, the share the model leaves free
  std::vector<ConcavityRegion> concavities;  // of at least 27 leaves, largest first
};

// The leaves whose centre lies inside a closed mesh, by the winding number along a vertical ray
// up through each column of centres (a crossing counts +1 where the surface faces down, −1 where
// it faces up; crossings of one sign at the same height, a shared edge or vertex met twice, count
// once).
modeling::VoxelGrid leavesInsideMesh(const modeling::Mesh& mesh, const LeafLattice& lattice);

// Throws CarvingError when `reference` cannot be compared with: not closed, or bounding no volume.
void checkReferenceMesh(const modeling::Mesh& reference);

// Compares the model (its mesh, and its leaves on `lattice`) with a closed reference mesh in the
// same frame. Throws CarvingError as checkReferenceMesh does, and when the model's mesh is empty.
ModelAccuracy compareWithReference(const modeling::Mesh& model_mesh,
                                   const modeling::VoxelGrid& occupancy, const LeafLattice& lattice,
                                   const modeling::Mesh& reference);

}  // namespace srps::carving
