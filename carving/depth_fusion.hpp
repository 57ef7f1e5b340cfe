#pragma once

#include "carving/carving_view.hpp"
#include "carving/depth_maps.hpp"
#include "carving/leaf_lattice.hpp"
#include "modeling/geometry/primitive_meshes.hpp"

#include <cstddef>
#include <vector>

namespace srps::carving {

struct DepthFusionOptions {
  // A depth is used only where at least this many other views' depth maps agree with it: the
  // point it puts in space lies, seen from the other view, within `consistency_leaves` of that
  // view's own depth (Goesele et al. 2006's filter; a lone wrong match carves nothing).
  int min_consistent_views = 2;
  double consistency_leaves = 1.0;
  // A leaf is in front of a measured surface, free along that ray, when its centre is nearer than
  // every consistent depth within its projected footprint by more than this many leaves plus one
  // plane spacing (the sweep's step in depth).
  // A leaf within that margin of a consistent depth counts as a hit.
  double free_margin_leaves = 1.0;
  // Evidence fused by OctoMap's sensor model (its default probabilities): every ray that passes a
  // leaf in front of the surface is a miss, every ray that ends within the margin a hit; a leaf of
  // the visual hull starts unknown (probability one half: a silhouette does not see inside). A
  // leaf is carved when its occupancy probability drops below one half and at least
  // `min_free_views` views saw through it.
  double probability_hit = 0.7;
  double probability_miss = 0.4;
  int min_free_views = 2;
  // The carved model is closed morphologically by a cube of 2 r + 1 leaves (0: not).
  int closing_leaves = 2;
  // Carved leaves whose projection reaches a pixel of a view's silhouette that the carving would
  // leave uncovered (and the hull covered) go back: the object lies along every silhouette ray.
  bool keep_silhouettes = true;
  int threads = 0;  // 0: one per core
};

struct DepthFusionStats {
  std::size_t depths = 0;             // pixels with a depth, all views
  std::size_t consistent_depths = 0;  // of them, confirmed by another view
  std::size_t removed = 0;            // leaves carved by the evidence
  std::size_t closed_back = 0;        // carved leaves the closing put back
  std::size_t fragments_removed = 0;  // leaves of the pieces the carving cut off the object
  std::size_t silhouette_kept = 0;    // carved leaves put back to cover a silhouette
  std::size_t views_with_depth = 0;
};

struct DepthFusion {
  modeling::VoxelGrid occupancy;
  DepthFusionStats stats;
};

// Carves from `occupancy` (the visual hull) the leaves that the depth maps see through: multi-view
// stereo's free space fused along the rays, kept where it joins the space outside the hull (what
// a camera saw through is connected to it); of the pieces that leaves of one hull component then
// form, only the largest stays; carved leaves a silhouette needs go back. Only removes leaves.
// `depth_maps` is parallel to `views`; throws CarvingError when the sizes disagree.
DepthFusion fuseDepthMaps(const modeling::VoxelGrid& occupancy, const LeafLattice& lattice,
                          const std::vector<CarvingView>& views,
                          const std::vector<DepthMap>& depth_maps,
                          const DepthFusionOptions& options = {});

}  // namespace srps::carving
