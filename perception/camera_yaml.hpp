#pragma once

#include "perception/camera.hpp"

#include <filesystem>
#include <stdexcept>

namespace srps::perception {

// An unreadable or inconsistent camera file; the message starts with the file's path.
class CameraFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// OpenCV FileStorage YAML with the keys OpenCV's calibration samples use (camera_matrix,
// distortion_coefficients, image_width, image_height) plus world_T_camera as a 4×4 matrix (metres),
// so the file opens with cv::FileStorage in any OpenCV program. Written atomically.
void saveCameraYaml(const Camera& camera, const std::filesystem::path& path);

// Reads what saveCameraYaml writes. distortion_coefficients may hold 4, 5 or more entries (extra
// ones must be zero: this camera model has five); a missing world_T_camera means identity, a
// missing distortion zero. The camera is validated with `check`; skew is refused by default
// because OpenCV's own consumers (projectPoints, undistort) ignore K(0,1).
Camera loadCameraYaml(const std::filesystem::path& path, const CameraCheck& check = {});

}  // namespace srps::perception
