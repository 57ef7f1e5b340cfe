#pragma once

#include "modeling/error.hpp"

#include <Eigen/Geometry>

#include <optional>
#include <stdexcept>

namespace srps::perception {

// A camera that contradicts itself (R not a rotation, skewed or negative focal lengths, NaN, a
// singular projection). The message says which entry is wrong and by how much.
class CameraError : public Error {
 public:
  using Error::Error;
};

// OpenCV's five-parameter Brown–Conrady model, in OpenCV's order: k1 k2 p1 p2 k3.
using Distortion = Eigen::Matrix<double, 5, 1>;
using ProjectionMatrix = Eigen::Matrix<double, 3, 4>;

// A pinhole camera in OpenCV's convention: the camera looks along its +z axis, x points right and
// y down in the image; pixel (0, 0) is the centre of the top-left pixel.
struct Camera {
  Eigen::Matrix3d K = Eigen::Matrix3d::Identity();
  Distortion distortion = Distortion::Zero();
  Eigen::Isometry3d world_T_camera = Eigen::Isometry3d::Identity();
  int width = 0;
  int height = 0;

  Eigen::Isometry3d cameraTWorld() const;

  // P = K [R t] with R, t of camera_T_world; distortion is not part of P.
  ProjectionMatrix projectionMatrix() const;

  // Pixel of a world point with lens distortion applied; nullopt when the point is not in front
  // of the camera (z <= 0 in the camera frame) or not finite. The pixel may lie outside the image.
  std::optional<Eigen::Vector2d> project(const Eigen::Vector3d& world_point) const;

  // The same through the ideal pinhole, ignoring `distortion`.
  std::optional<Eigen::Vector2d> projectUndistorted(const Eigen::Vector3d& world_point) const;

  // Whether a pixel lies on the image: [-0.5, width - 0.5) × [-0.5, height - 0.5).
  bool inImage(const Eigen::Vector2d& pixel) const;
};

// Camera::project and projectUndistorted for many points through one camera: the world-to-camera
// transform is computed once, when the projector is made, instead of once a point (the same
// numbers). It refers to the camera, which must outlive it and not change meanwhile.
class CameraProjector {
 public:
  explicit CameraProjector(const Camera& camera);
  std::optional<Eigen::Vector2d> project(const Eigen::Vector3d& world_point) const;
  std::optional<Eigen::Vector2d> projectUndistorted(const Eigen::Vector3d& world_point) const;

 private:
  const Camera* camera_;
  Eigen::Isometry3d camera_T_world_;
};

struct CameraCheck {
  // Skew is legitimate for a camera recovered from a general 3×4 projection matrix (11 degrees of
  // freedom include it); for formats that state K explicitly it almost always means a typo.
  bool allow_skew = false;
  // An unknown image size (0 × 0) is accepted when the caller fills it in later.
  bool require_size = true;
};

// Throws CameraError naming the first problem: NaN or infinite entries, K not upper triangular
// with K(2,2) = 1, a non-positive focal length, skew (|K01| > 1e-9 fx) unless allowed, a rotation
// part with ‖RᵀR − I‖ > 1e-5 or |det R − 1| > 1e-5, a non-positive image size.
void validateCamera(const Camera& camera, const CameraCheck& check = {});

// Builds a camera from K and the world-to-camera motion x_cam = R x_world + t (Middlebury's and
// OpenCV's R, t) and validates it. R within the tolerance is replaced by its nearest rotation.
Camera cameraFromKRt(const Eigen::Matrix3d& K, const Eigen::Matrix3d& R, const Eigen::Vector3d& t,
                     int width, int height, const CameraCheck& check = {});

struct ProjectionDecomposition {
  Eigen::Matrix3d K;  // upper triangular, positive diagonal, K(2,2) = 1
  Eigen::Matrix3d R;  // rotation (det = +1) of camera_T_world
  Eigen::Vector3d t;  // translation of camera_T_world
  double scale = 1;   // P = scale · K [R t]; may be negative
};

// RQ decomposition of a finite projective camera. Throws CameraError when P is not finite or its
// left 3×3 block is singular (a camera at infinity).
ProjectionDecomposition decomposeProjection(const ProjectionMatrix& P);

// Camera of a projection matrix (skew kept, no distortion), validated with skew allowed.
Camera cameraFromProjection(const ProjectionMatrix& P, int width, int height);

}  // namespace srps::perception
