#pragma once

#include "carving/carving_view.hpp"
#include "carving/leaf_lattice.hpp"
#include "modeling/geometry/primitive_meshes.hpp"
#include "perception/image.hpp"

#include <cstddef>
#include <vector>

namespace srps::carving {

struct DepthMapOptions {
  int neighbours = 4;  // views matched against each reference view, nearest in direction first
  // A neighbour's viewing direction lies within these angles (radians) of the reference's: nearly
  // parallel views measure no depth, far ones see the surface too differently to match.
  double min_neighbour_angle = 0.05;
  double max_neighbour_angle = 0.9;
  int window_radius_px = 3;  // normalised cross-correlation over (2r + 1)² windows
  // A depth is kept when the mean correlation of the two best neighbours at it reaches this.
  double min_correlation = 0.8;
  // Windows whose grey levels vary less than this (standard deviation, 0..255) carry no depth.
  double min_texture = 4.0;
  // A depth is dropped where the surface it measures (by the depth map's gradient) is seen at more
  // than this angle (radians) from its normal.
  double max_surface_angle = 1.22;  // 70°
  // Depth planes are spaced so that the image of a reference pixel moves at most this far in any
  // neighbour from one plane to the next.
  double plane_step_px = 2.0;
  int max_planes = 1024;
  int threads = 0;  // 0: one per core
};

// Depth of each pixel of one view, z in its camera frame (m), seen through the ideal pinhole of
// its camera (images with lens distortion are undistorted first); 0 where no depth was found.
struct DepthMap {
  int width = 0;
  int height = 0;
  std::vector<float> depth;
  std::vector<float> correlation;  // of the depth kept, else 0
  double plane_spacing = 0.0;      // mean distance between the depth planes swept (m)
  int planes = 0;                  // depth planes swept
  std::vector<int> neighbours;     // the views matched against this one
  std::size_t depths = 0;          // pixels with a depth

  float at(int x, int y) const {
    return x >= 0 && y >= 0 && x < width && y < height
               ? depth[static_cast<std::size_t>(y) * width + x]
               : 0.0f;
  }
};

// Plane-sweep stereo (Collins 1996) with normalised cross-correlation: for each view, planes
// parallel to its image plane are swept through `hull` (the visual hull on `lattice`; at each
// pixel only the depths between the hull's nearest and farthest surface leaves there are tried);
// each neighbour's grey image is warped onto the view through the plane's homography, and the
// correlation of the (2r + 1)² windows of the two best neighbours is averaged. A pixel inside the
// view's silhouette (its whole window inside) takes the depth of the best plane when that mean
// reaches `min_correlation` and its window is textured. `colours` is parallel to `views`. Throws
// CarvingError when the sizes disagree or fewer than two views are given.
std::vector<DepthMap> planeSweepDepthMaps(const std::vector<CarvingView>& views,
                                          const std::vector<perception::ColorImage>& colours,
                                          const modeling::VoxelGrid& hull,
                                          const LeafLattice& lattice,
                                          const DepthMapOptions& options = {});

}  // namespace srps::carving
