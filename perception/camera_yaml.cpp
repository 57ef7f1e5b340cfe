#include "perception/camera_yaml.hpp"

#include "modeling/atomic_file.hpp"

#include <yaml-cpp/yaml.h>
#include <opencv2/core.hpp>

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace srps::perception {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail(const fs::path& path, const std::string& why) {
  throw CameraFileError(path.string() + ": " + why);
}

cv::Mat toMat(const Eigen::MatrixXd& m) {
  cv::Mat out(static_cast<int>(m.rows()), static_cast<int>(m.cols()), CV_64F);
  for (int r = 0; r < out.rows; ++r)
    for (int c = 0; c < out.cols; ++c) out.at<double>(r, c) = m(r, c);
  return out;
}

// The largest matrix a camera file holds: OpenCV's 14 distortion coefficients.
constexpr int kMaxMatrixEntries = 16;

// An opencv-matrix node read entry by entry: OpenCV's own reader sizes its buffer from `rows` and
// `cols` before it looks at `data`, so a corrupt size would allocate gigabytes.
Eigen::MatrixXd readMatrix(const cv::FileStorage& fs, const fs::path& path, const char* key,
                           bool required) {
  const cv::FileNode node = fs[key];
  const std::string name = std::string("'") + key + "'";
  if (node.empty() || node.isNone()) {
    if (required) fail(path, "missing " + name);
    return {};
  }
  if (!node.isMap()) fail(path, name + " is not a matrix (expected an opencv-matrix node)");
  const cv::FileNode rows = node["rows"], cols = node["cols"], data = node["data"];
  if (!rows.isInt() || !cols.isInt()) fail(path, name + ": 'rows' and 'cols' must be integers");
  const int r = static_cast<int>(rows), c = static_cast<int>(cols);
  if (r < 1 || c < 1 || r > kMaxMatrixEntries || c > kMaxMatrixEntries || r * c > kMaxMatrixEntries)
    fail(path, name + " is " + std::to_string(r) + "x" + std::to_string(c) +
                   ", not a camera's matrix (at most " + std::to_string(kMaxMatrixEntries) +
                   " entries)");
  if (!data.isSeq()) fail(path, name + ": 'data' must be a list of numbers");
  if (data.size() != static_cast<std::size_t>(r * c))
    fail(path, name + " has " + std::to_string(data.size()) +
                   " entries in 'data', but rows x cols = " + std::to_string(r * c));
  Eigen::MatrixXd m(r, c);
  for (int k = 0; k < r * c; ++k) {
    const cv::FileNode entry = data[k];
    if (!entry.isReal() && !entry.isInt())
      fail(path, name + ": 'data' entry " + std::to_string(k) + " is not a number");
    m(k / c, k % c) = static_cast<double>(entry);
  }
  return m;
}

int readSize(const cv::FileStorage& fs, const fs::path& path, const char* key) {
  const cv::FileNode node = fs[key];
  if (node.empty() || node.isNone()) fail(path, std::string("missing '") + key + "'");
  if (!node.isInt()) fail(path, std::string("'") + key + "' is not an integer");
  return static_cast<int>(node);
}

}  // namespace

void saveCameraYaml(const Camera& camera, const fs::path& path, SavedPose pose) {
  std::string text;
  try {
    cv::FileStorage fs(".yaml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
    fs << "image_width" << camera.width;
    fs << "image_height" << camera.height;
    fs << "camera_matrix" << toMat(camera.K);
    fs << "distortion_coefficients" << toMat(camera.distortion.transpose());
    if (pose == SavedPose::included)
      fs << "world_T_camera" << toMat(camera.world_T_camera.matrix());
    text = fs.releaseAndGetString();
  } catch (const cv::Exception& e) {
    throw modeling::FileWriteError(path.string() + ": cannot write: " + e.msg);
  }
  modeling::writeFileAtomically(path, text);
}

Camera loadCameraYaml(const fs::path& path, const CameraCheck& check) {
  CameraFile file = readCameraYaml(path, check);
  if (!file.has_pose)
    fail(path,
         "no 'world_T_camera': the camera's pose in the world is needed (srps calibrate solves it "
         "with --pose-image and --board-pose)");
  return file.camera;
}

CameraFile readCameraYaml(const fs::path& path, const CameraCheck& check) {
  CameraFile file;
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "cannot open");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  if (text.empty()) fail(path, "empty file");

  // OpenCV 4.6's YAML reader never returns on some malformed files (fuzzing found
  // "%YAML:1.0\n -N\n:\n-"), so yaml-cpp reads the document's structure first and a file that
  // is not YAML is refused with its line and column. OpenCV's header "%YAML:1.0" is not a YAML
  // directive: that line is blanked for yaml-cpp, keeping the line numbers.
  {
    std::string document = text;
    if (document.rfind("%YAML", 0) == 0) document.replace(0, document.find('\n'), "");
    try {
      (void)YAML::Load(document);
    } catch (const YAML::Exception& e) {
      fail(path, "cannot parse: line " + std::to_string(e.mark.line + 1) + ", column " +
                     std::to_string(e.mark.column + 1) + ": " + e.msg);
    }
  }

  Camera camera;
  try {
    cv::FileStorage fs(
        text, cv::FileStorage::READ | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_YAML);
    if (!fs.isOpened()) fail(path, "not an OpenCV YAML file");
    camera.width = readSize(fs, path, "image_width");
    camera.height = readSize(fs, path, "image_height");

    const Eigen::MatrixXd K = readMatrix(fs, path, "camera_matrix", true);
    if (K.rows() != 3 || K.cols() != 3)
      fail(path, "'camera_matrix' is " + std::to_string(K.rows()) + "x" + std::to_string(K.cols()) +
                     ", expected 3x3");
    camera.K = K;

    const Eigen::MatrixXd dist = readMatrix(fs, path, "distortion_coefficients", false);
    if (dist.size() > 0) {
      if (dist.rows() != 1 && dist.cols() != 1)
        fail(path, "'distortion_coefficients' is not a vector");
      const int n = static_cast<int>(dist.size());
      if (n < 4)
        fail(path,
             "'distortion_coefficients' has " + std::to_string(n) + " entries, expected 4 or 5");
      for (int i = 0; i < n; ++i) {
        const double value = dist.reshaped()(i);
        if (i < 5) {
          camera.distortion[i] = value;
        } else if (value != 0) {
          fail(path, "'distortion_coefficients' entry " + std::to_string(i) +
                         " is non-zero; only k1 k2 p1 p2 k3 are supported");
        }
      }
    }

    const Eigen::MatrixXd pose = readMatrix(fs, path, "world_T_camera", false);
    if (pose.size() > 0) {
      if (pose.rows() != 4 || pose.cols() != 4)
        fail(path, "'world_T_camera' is " + std::to_string(pose.rows()) + "x" +
                       std::to_string(pose.cols()) + ", expected 4x4");
      camera.world_T_camera.matrix() = pose;
      file.has_pose = true;
    }
  } catch (const cv::Exception& e) {
    // FileStorage's parser reports the line of a syntax error in its message.
    fail(path, "cannot parse: " + e.msg);
  } catch (const std::length_error& e) {
    // FileStorage's parser lets a few corrupt inputs through to std::string (found by fuzzing).
    fail(path, std::string("cannot parse: OpenCV's YAML reader failed (") + e.what() + ")");
  }

  try {
    validateCamera(camera, check);
  } catch (const CameraError& e) {
    fail(path, e.what());
  }
  file.camera = camera;
  return file;
}

}  // namespace srps::perception
