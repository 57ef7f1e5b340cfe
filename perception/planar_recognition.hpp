#pragma once

#include "perception/camera.hpp"
#include "perception/image.hpp"

#include <Eigen/Geometry>

#include <array>
#include <optional>

namespace srps::perception {

// 2-D recognition of a textured planar target (a box face, a label, a printed marker) in one
// image: SIFT features (Lowe 2004) matched with Lowe's ratio test, a homography by RANSAC, and,
// with a calibrated camera and the target's physical size, its pose by PnP (IPPE, Collins &
// Bartoli 2014).
struct PlanarMatchOptions {
  double ratio =
      0.75;  // a match is kept when its nearest descriptor is this much nearer than the second
  double ransac_px = 3.0;  // reprojection error of a homography inlier, pixels
  int min_inliers = 12;    // fewer: not found
};

struct PlanarDetection {
  Eigen::Matrix3d scene_H_reference =
      Eigen::Matrix3d::Identity();  // reference pixel to scene pixel
  // The reference image's corners (0, 0), (w, 0), (w, h), (0, h) in the scene, pixels.
  std::array<Eigen::Vector2d, 4> corners;
  std::size_t matches = 0;  // past the ratio test
  std::size_t inliers = 0;  // of the homography
  double inlier_rms_px = 0.0;
  // With a camera: the target frame (origin at the reference's top-left corner, x along its
  // rows, y down its columns, z into the target) in the camera frame, and the reprojection RMS of
  // the inliers through it.
  std::optional<Eigen::Isometry3d> camera_T_target;
  double pose_rms_px = 0.0;
};

// nullopt when the target is not found (too few inliers, or a homography that folds or turns the
// target inside out). `width_m` is the reference image's width on the target in metres; the
// pose is computed when `camera` is given and the width is positive. Throws std::invalid_argument
// for an empty image.
std::optional<PlanarDetection> findPlanarTarget(const ColorImage& reference,
                                                const ColorImage& scene,
                                                const PlanarMatchOptions& options = {},
                                                const Camera* camera = nullptr,
                                                double width_m = 0.0);

}  // namespace srps::perception
