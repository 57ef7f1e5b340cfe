#pragma once

#include "carving/visual_hull.hpp"
#include "modeling/geometry/primitive_meshes.hpp"

#include <Eigen/Core>

#include <vector>

namespace srps::carving {

// Silhouette coherence: cameras calibrated a few pixels off each other carve away, in every view,
// a band of what its silhouette shows (a view never carves inside its own silhouette, but the
// others do). Each view is corrected by the image motion (a shift, and a rotation about the
// silhouette's centroid) that best lays its silhouette onto the projection of the hull the other
// views carve, and the camera becomes P' = H⁻¹ P: the camera under which the object projects onto
// the silhouette as seen. Views are corrected all at once from the previous round's cameras, so
// the result does not depend on their order. A small image rotation is a roll of the camera and a
// shift nearly a pan or tilt; the camera centre and the focal length stay.
struct CameraRefinementOptions {
  int resolution = 192;  // leaves of the others' hull along the working volume's longest side
  int rounds = 2;
  int threads = 0;  // views corrected in parallel; 0: std::thread::hardware_concurrency()
  int max_fit_evaluations =
      100;  // of the coarse simplex search per view and round (a third more for the fine one)
};

struct ViewCorrection {
  Eigen::Vector2d shift_px = Eigen::Vector2d::Zero();  // of the silhouette's centroid
  double rotation_rad = 0.0;
  double largest_motion_px = 0.0;  // of a corner of the silhouette's bounding box
  // IoU of the silhouette with the projected hull of the other views, before the first round
  // and after the last.
  double iou_before = 0.0;
  double iou_after = 0.0;
};

struct CameraRefinement {
  std::vector<CarvingView> views;  // the silhouettes with corrected cameras
  std::vector<ViewCorrection> corrections;
};

// Throws CarvingError for fewer than three views (the others' hull of a pair does not constrain a
// view), or when the hull of the other views is empty for some view.
CameraRefinement refineCameras(const std::vector<CarvingView>& views,
                               const modeling::AlignedBox& volume,
                               const CameraRefinementOptions& options = {});

}  // namespace srps::carving
