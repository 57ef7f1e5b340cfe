#pragma once

#include "modeling/error.hpp"

#include "perception/camera.hpp"

#include <filesystem>
#include <stdexcept>

namespace srps::perception {

// An unreadable or inconsistent camera file; the message starts with the file's path.
class CameraFileError : public Error {
 public:
  using Error::Error;
};

// OpenCV FileStorage YAML with the keys OpenCV's calibration samples use (camera_matrix,
// distortion_coefficients, image_width, image_height) plus world_T_camera as a 4×4 matrix (metres),
// so the file opens with cv::FileStorage in any OpenCV program. Written atomically. A camera whose
// pose nobody measured (intrinsics calibrated without a board at a known pose) is written without
// world_T_camera rather than with an identity that would read as a measured pose.
enum class SavedPose { included, left_out };
void saveCameraYaml(const Camera& camera, const std::filesystem::path& path,
                    SavedPose pose = SavedPose::included);

// What a camera file holds: the camera (world_T_camera identity when the file has none) and
// whether it had a pose.
struct CameraFile {
  Camera camera;
  bool has_pose = false;
};

// Reads what saveCameraYaml writes. distortion_coefficients may hold 4, 5 or more entries (extra
// ones must be zero: this camera model has five); a missing distortion is zero. The camera is
// validated with `check`; skew is refused by default because OpenCV's own consumers
// (projectPoints, undistort) ignore K(0,1). For intrinsics alone (a camera whose results stay in
// its own frame).
CameraFile readCameraYaml(const std::filesystem::path& path, const CameraCheck& check = {});

// The same for a camera placed in the world (a view of a data set): a file without
// world_T_camera is a CameraFileError naming it, never an identity pose taken for granted.
Camera loadCameraYaml(const std::filesystem::path& path, const CameraCheck& check = {});

}  // namespace srps::perception
