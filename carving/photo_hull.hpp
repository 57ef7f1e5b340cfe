#pragma once

#include "carving/visual_hull.hpp"
#include "modeling/geometry/primitive_meshes.hpp"
#include "perception/silhouette.hpp"

#include <cstddef>
#include <vector>

namespace srps::carving {

struct PhotoHullOptions {
  // A surface leaf is photo-consistent when the colours the views see at it have a standard
  // deviation (RMS over R, G, B, grey levels 0..255) of at most this.
  double max_std_dev = 35.0;
  int min_views = 2;         // fewer visible views: no evidence, the leaf is kept
  int max_passes = 4;        // passes of the six sweeps; stops early when a pass removes nothing
  int sample_radius_px = 1;  // colours are averaged over a (2r+1)² window at the centre's pixel
  // A view takes part only within this angle (radians) of the outward normal of the leaf's exposed
  // faces: a grazing view sees, at the centre's pixel, surface points far from the leaf.
  double max_view_angle = 1.05;  // 60°
};

struct PhotoHullStats {
  std::size_t removed = 0;  // leaves carved away
  std::size_t checked = 0;  // consistency checks made
  int sweeps = 0;           // plane sweeps run
  int passes = 0;
};

struct PhotoHull {
  modeling::VoxelGrid occupancy;
  PhotoHullStats stats;
};

// Space carving (Kutulakos & Seitz 2000) with multi-sweep visibility: starting from `occupancy`
// (the visual hull), planes of leaves are swept along ±x, ±y, ±z. In a sweep only the cameras
// that lie behind the current plane take part, so that the leaves not yet swept cannot hide a leaf
// of the plane from them. Each view keeps an item buffer of the pixels covered by the leaves kept
// in earlier planes of the sweep; a surface leaf (one with an empty face neighbour) is seen by a
// view when its centre projects onto an uncovered silhouette pixel and the view does not graze its
// exposed faces. A leaf seen by at least
// min_views views whose colours disagree by more than max_std_dev is removed, which exposes the
// leaves behind it to later planes and sweeps; a kept leaf covers its projected rectangle. The
// passes repeat until one removes nothing. Only removes leaves: the result lies inside the input.
// `colours` is parallel to `views`; throws CarvingError when sizes disagree.
PhotoHull carvePhotoHull(const modeling::VoxelGrid& occupancy, const LeafLattice& lattice,
                         const std::vector<CarvingView>& views,
                         const std::vector<perception::ColorImage>& colours,
                         const PhotoHullOptions& options = {});

}  // namespace srps::carving
