#pragma once

#include "modeling/geometry/mesh.hpp"
#include "modeling/geometry/primitive_meshes.hpp"

#include <cstddef>
#include <stdexcept>
#include <vector>

namespace srps::modeling {

// The B-Rep of an occupancy grid (a carved model): a closed, outward-wound, edge-manifold
// triangle mesh, smoothed and decimated, ready for the grasp planner.

// Fills voxels until the set is well-composed (Latecki): no 2×2 square of voxels around an edge
// holds exactly two diagonal voxels, and no 2×2×2 block holds exactly two opposite voxels or all
// but two opposite ones. The boundary of a well-composed union of voxels is a 2-manifold, so
// makeVoxelSurface of the result is closed with exactly two triangles on every edge. Only adds
// voxels (a carved model stays conservative), each inside the bounding box of the occupied ones.
// Returns the number of voxels added.
std::size_t makeWellComposed(VoxelGrid& grid);

// The sets of occupied voxels connected through faces, edges or corners (26-connected): each
// voxel's component (-1 where empty; index i + nx (j + ny k)) and each component's voxel count,
// numbered in the order of their first voxel in index order.
struct VoxelComponents {
  std::vector<int> label;
  std::vector<std::size_t> sizes;
};
VoxelComponents labelVoxelComponents(const VoxelGrid& grid);

// Keeps only the largest set of voxels connected through faces, edges or corners (26-connected)
// and empties the rest; returns how many voxels it removed. A visual hull from few views has
// "ghost" components where silhouette cones meet away from the object; for a single object they
// are noise, for a scene of several objects they are not (hence an option below, off by default).
std::size_t keepLargestComponent(VoxelGrid& grid);

// Which voxels a path through faces, from outside the grid and over `passable` voxels only
// (parallel to grid.occupied), reaches.
std::vector<bool> reachableFromBorder(const VoxelGrid& grid, const std::vector<bool>& passable);

// Fills the empty voxels that no path of empty voxels through faces joins to the grid's border:
// cavities enclosed by the occupied ones. Returns how many it filled. Nothing outside can see
// into such a cavity, so for a model carved from images it is an artefact (a pixel hole in one
// silhouette, a tunnel mouth the well-composed fill closed) and its surface a piece of its own.
std::size_t fillEnclosedVoids(VoxelGrid& grid);

// Taubin's λ|μ smoothing (a low-pass filter that does not shrink the way plain Laplacian
// smoothing does): each iteration moves every vertex by λ then by μ times the mean offset to its
// edge neighbours. Connectivity is unchanged.
void taubinSmooth(Mesh& mesh, int iterations, double lambda = 0.5, double mu = -0.53);

struct OccupancyMeshOptions {
  int smoothing_iterations = 10;  // Taubin iterations; 0 keeps the voxel staircase
  double taubin_lambda = 0.5;
  double taubin_mu = -0.53;
  std::size_t target_triangles = 0;     // 0: no decimation
  bool largest_component_only = false;  // keepLargestComponent first
  bool fill_enclosed_voids = true;      // fillEnclosedVoids after the well-composed fill
  // The most triangles the voxel surface may have (0: no bound). Its smoothing and decimation
  // take memory in proportion to it, so a caller that knows what it may allocate bounds it; a
  // larger surface throws VoxelSurfaceTooLarge before any of it is built.
  std::size_t max_voxel_triangles = 0;
};

// Thrown by meshFromOccupancy when the voxel surface would pass max_voxel_triangles.
class VoxelSurfaceTooLarge : public std::length_error {
 public:
  VoxelSurfaceTooLarge(std::size_t triangles, std::size_t limit);
  std::size_t triangles;  // of the voxel surface after the well-composed fill
  std::size_t limit;      // max_voxel_triangles
};

struct OccupancyMeshReport {
  std::size_t removed_voxels = 0;   // of smaller components, by keepLargestComponent
  std::size_t filled_voxels = 0;    // added by makeWellComposed
  std::size_t void_voxels = 0;      // enclosed cavities filled by fillEnclosedVoids
  std::size_t voxel_triangles = 0;  // of the voxel surface, before decimation
  std::size_t triangles = 0;        // of the result
  std::size_t flipped_triangles = 0;
  bool closed = false;
  bool manifold = false;
  std::size_t pieces = 0;              // connected through shared edges
  std::size_t self_intersections = 0;  // pairs of crossing triangles (findSelfIntersections)
};

// Well-composed fill, enclosed voids filled (fill_enclosed_voids), the bound on the voxel surface,
// voxel surface, Taubin smoothing, decimation, orientOutward, and a check by analyzeTopology and
// findSelfIntersections reported in `report` (smoothing and decimation move vertices, so a closed
// manifold result can still cross itself where the model is thin). An empty grid gives an empty
// mesh.
Mesh meshFromOccupancy(const VoxelGrid& grid, const OccupancyMeshOptions& options = {},
                       OccupancyMeshReport* report = nullptr);

}  // namespace srps::modeling
