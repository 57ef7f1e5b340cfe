#pragma once

#include "modeling/error.hpp"

#include "modeling/geometry/mesh.hpp"
#include "modeling/geometry/primitive_meshes.hpp"
#include "perception/camera.hpp"
#include "perception/silhouette.hpp"

#include <Eigen/Core>

#include <cstddef>
#include <functional>
#include <optional>
#include <stdexcept>
#include <vector>

namespace srps::carving {

// Inconsistent carving input: no views, a mask that does not match its camera, a working volume
// that is empty or too large for the octree's key range.
class CarvingError : public Error {
 public:
  using Error::Error;
};

// A camera with its silhouette (same size as the camera's image).
struct CarvingView {
  perception::Camera camera;
  perception::Mask silhouette;
};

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

// The working volume found from the views themselves: the bounding box of the intersection of the
// viewing cones of the silhouettes' bounding rectangles, over the views whose silhouette does not
// touch the image border (only those cones certainly contain the whole object). Computed by a few
// rounds of a coarse conservative test, each in the previous round's box: a cell is dropped when it
// lies wholly outside one of a cone's half-spaces (in front of the camera, inside each edge of the
// rectangle grown by a pixel). The result is enlarged by one coarse cell. Throws CarvingError when
// fewer than two views qualify.
modeling::AlignedBox workingVolumeFromViews(const std::vector<CarvingView>& views);

// The leaf rule shared by both algorithms: a leaf is kept unless some view sees its centre (in
// front of the camera, projecting onto the image) on a background pixel (the pixel the centre
// rounds to). A view that cannot see the centre never carves it. Projection through the ideal
// pinhole P = K [R t]; lens distortion is applied when the camera has it.
bool leafInsideHull(const std::vector<CarvingView>& views, const Eigen::Vector3d& centre);

struct VisualHullStats {
  std::size_t node_tests = 0;    // (node, view) rectangle tests
  std::size_t leaf_tests = 0;    // (leaf, view) centre tests
  std::size_t inside_nodes = 0;  // maximal inside cubes, leaves and leaf octets included
  std::size_t outside_nodes = 0;
  std::size_t partial_nodes = 0;  // nodes split
  std::size_t occupied_leaves = 0;
};

struct VisualHull {
  LeafLattice lattice;
  modeling::VoxelGrid occupancy;  // the hull's leaves
  VisualHullStats stats;
};

struct VisualHullOptions {
  int threads = 0;  // 0: std::thread::hardware_concurrency()
  // Called from the carving threads with the share of top-level blocks done (0..1); may be empty.
  std::function<void(double)> progress;
};

// Hierarchical visual hull: each octree node's cube of leaf centres is projected into every view
// (the 8 corners bound the image region for a pinhole camera) and its bounding rectangle tested
// against the silhouette's distance map (SilhouetteDistanceMap): all object or off the image →
// inside for that view, all background on the image → outside (carved), anything else → partial.
// Only partial nodes are split; a view in which a node is inside is not tested again below it; at
// the leaf level the centre rule of leafInsideHull decides, so the leaves are identical to
// denseVisualHull's for pinhole cameras. A node with a corner behind a camera is partial for that
// view. Views with lens distortion widen each node's rectangle by kDistortionMarginPx pixels, which
// keeps the result conservative but is not proven identical to the dense loop. Top-level blocks are
// carved on `threads` std::threads.
VisualHull carveVisualHull(const std::vector<CarvingView>& views, const LeafLattice& lattice,
                           const VisualHullOptions& options = {});
inline constexpr double kDistortionMarginPx = 2.0;

// The naive baseline: every leaf centre tested with leafInsideHull, views in order, stopping at
// the first that rejects it. Single-threaded; the reference for carveVisualHull.
modeling::VoxelGrid denseVisualHull(const std::vector<CarvingView>& views,
                                    const LeafLattice& lattice);

// Occupied leaves whose centre no view sees (behind every camera or off every image): the leaf
// rule keeps them, so a working volume reaching beyond the cameras' fields of view fills up there.
std::size_t countUnseenLeaves(const modeling::VoxelGrid& occupancy, const LeafLattice& lattice,
                              const std::vector<CarvingView>& views);

// Leaves set in the grid.
std::size_t countOccupied(const modeling::VoxelGrid& grid);

}  // namespace srps::carving
