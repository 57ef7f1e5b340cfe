#pragma once

#include "perception/camera.hpp"

#include <Eigen/Core>

namespace srps::carving {

// A view's camera without its lens distortion, for the stereo's images (undistorted before they
// are matched) and the depth maps made from them: projecting world points into the image and
// casting pixels back at a camera-frame depth.
struct Pinhole {
  Eigen::Matrix3d K, K_inv, camera_R_world, world_R_camera;
  Eigen::Vector3d eye;
  int width = 0, height = 0;

  explicit Pinhole(const perception::Camera& camera);

  // The camera-frame depth and image position (pixel centres at integers) of a world point;
  // false behind the camera.
  bool toImage(const Eigen::Vector3d& world, double& depth, double& u, double& v) const;
  // The depth and nearest pixel of a world point; false behind the camera or off the image.
  bool project(const Eigen::Vector3d& world, double& depth, int& x, int& y) const;
  // The world point at camera-frame `depth` on the ray through image position (u, v).
  Eigen::Vector3d point(double u, double v, double depth) const;
  // The same point in the camera's frame.
  Eigen::Vector3d cameraPoint(double u, double v, double depth) const;

 private:
  // K · camera_R_world and -K · camera_R_world · eye: a world point's homogeneous pixel in one
  // product (the fusion projects every leaf into every view).
  Eigen::Matrix3d world_to_image_;
  Eigen::Vector3d image_offset_;
};

}  // namespace srps::carving
