#pragma once

#include "modeling/geometry/mesh.hpp"

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace srps::modeling {

// Closed, outward-oriented meshes of simple solids, built exactly; the embedded demo object and
// synthetic tests use them where an analytic answer is known.

// Axis-aligned box, 8 vertices and 12 triangles.
Mesh makeBox(const Eigen::Vector3d& min, const Eigen::Vector3d& max);

// Sphere by subdividing an icosahedron `subdivisions` times (20·4^s triangles), every vertex on
// the sphere.
Mesh makeIcosphere(const Eigen::Vector3d& centre, double radius, int subdivisions);

// The boundary of a union of unit voxels of edge `voxel_size`, with vertices shared across
// faces. `occupied(i, j, k)` for 0 ≤ i < nx etc. Every boundary square becomes two triangles.
// Voxels that touch only along an edge or a corner give a non-manifold surface; callers that
// need a manifold pass shapes without such contacts.
struct VoxelGrid {
  int nx = 0, ny = 0, nz = 0;
  double voxel_size = 1.0;
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  std::vector<bool> occupied;  // index i + nx * (j + ny * k)

  VoxelGrid(int nx_, int ny_, int nz_, double size, const Eigen::Vector3d& origin_);
  // False outside the grid. Inline: the mesh extraction asks it for every neighbour of every leaf.
  bool at(int i, int j, int k) const {
    if (i < 0 || j < 0 || k < 0 || i >= nx || j >= ny || k >= nz) return false;
    return occupied[static_cast<std::size_t>(i) +
                    static_cast<std::size_t>(nx) *
                        (static_cast<std::size_t>(j) +
                         static_cast<std::size_t>(ny) * static_cast<std::size_t>(k))];
  }
  // Occupied with an empty voxel (or the grid's outside) across one of its six faces: a voxel of
  // the solid's boundary, the one a ray from outside meets first.
  bool onSurface(int i, int j, int k) const {
    return at(i, j, k) && (!at(i - 1, j, k) || !at(i + 1, j, k) || !at(i, j - 1, k) ||
                           !at(i, j + 1, k) || !at(i, j, k - 1) || !at(i, j, k + 1));
  }
  void set(int i, int j, int k, bool value);
};
Mesh makeVoxelSurface(const VoxelGrid& grid);
// The triangle count of makeVoxelSurface(grid) without building it (two per face between an
// occupied voxel and an empty one or the outside), for a caller to bound the surface's memory
// before it is allocated.
std::size_t voxelSurfaceTriangleCount(const VoxelGrid& grid);

}  // namespace srps::modeling
