#pragma once

#include "modeling/geometry/mesh.hpp"
#include "modeling/geometry/primitive_meshes.hpp"

#include <Eigen/Core>

#include <cstddef>

namespace srps::carving {

// The leaf voxels of the carving: cubes of edge `leaf_size` on the grid of multiples of
// `leaf_size` (the grid an octomap::OcTree of that resolution uses, so that every leaf is exactly
// one octree leaf). Leaf with world index w covers [w, w + 1) · leaf_size on each axis; the lattice
// holds the leaves first .. first + count - 1. Top-level blocks (the subtrees carved in parallel)
// are cubes of 2^block_level leaves aligned on multiples of that size, hence octree nodes too.
struct LeafLattice {
  double leaf_size = 1.0;
  Eigen::Vector3i first = Eigen::Vector3i::Zero();
  Eigen::Vector3i count = Eigen::Vector3i::Zero();
  int block_level = 0;

  std::size_t leafCount() const {
    return static_cast<std::size_t>(count.x()) * static_cast<std::size_t>(count.y()) *
           static_cast<std::size_t>(count.z());
  }
  // Centre of the leaf with lattice index (i, j, k), 0 ≤ i < count.x() etc.
  Eigen::Vector3d leafCentre(int i, int j, int k) const {
    return leaf_size *
           Eigen::Vector3d(first.x() + i + 0.5, first.y() + j + 0.5, first.z() + k + 0.5);
  }
  modeling::AlignedBox box() const;
  // An all-empty occupancy grid over the lattice (VoxelGrid index i + nx (j + ny k)).
  modeling::VoxelGrid emptyGrid() const;
};

// Lattice over `volume` with `resolution` leaves along its longest side (leaf size = longest side
// / resolution). The volume is snapped outwards to the leaf grid, so the lattice spans resolution
// or resolution + 1 leaves along that side. Throws CarvingError for an empty or non-finite volume,
// resolution < 1, or a lattice beyond the octree's ±32768-leaf key range.
LeafLattice makeLattice(const modeling::AlignedBox& volume, int resolution);

}  // namespace srps::carving
