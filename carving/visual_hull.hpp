#pragma once

#include "carving/carving_view.hpp"
#include "carving/leaf_lattice.hpp"
#include "modeling/geometry/primitive_meshes.hpp"

#include <Eigen/Core>

#include <cstddef>
#include <functional>
#include <optional>
#include <stdexcept>
#include <vector>

namespace srps::carving {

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
