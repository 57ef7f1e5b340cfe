#include "perception/camera_yaml.hpp"

#include "modeling/atomic_file.hpp"

#include <yaml-cpp/yaml.h>
#include <opencv2/core.hpp>

#include <fstream>
#include <limits>
#include <optional>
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

// Where a node sits in the file, for messages: "line L, column C: ".
std::string at(const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  if (mark.is_null()) return "";
  return "line " + std::to_string(mark.line + 1) + ", column " + std::to_string(mark.column + 1) +
         ": ";
}

std::optional<long long> asInteger(const YAML::Node& node) {
  if (!node.IsScalar()) return std::nullopt;
  long long value = 0;
  if (!YAML::convert<long long>::decode(node, value)) return std::nullopt;
  return value;
}

std::optional<double> asNumber(const YAML::Node& node) {
  if (!node.IsScalar()) return std::nullopt;
  double value = 0;
  if (!YAML::convert<double>::decode(node, value)) return std::nullopt;
  return value;
}

// An opencv-matrix node (rows, cols, dt, data), its size checked before anything is allocated.
Eigen::MatrixXd readMatrix(const YAML::Node& root, const fs::path& path, const char* key,
                           bool required) {
  const YAML::Node node = root[key];
  const std::string name = std::string("'") + key + "'";
  if (!node.IsDefined() || node.IsNull()) {
    if (required) fail(path, "missing " + name);
    return {};
  }
  if (!node.IsMap())
    fail(path, at(node) + name + " is not a matrix (expected an opencv-matrix node)");
  const YAML::Node data = node["data"];
  const std::optional<long long> rows = asInteger(node["rows"]), cols = asInteger(node["cols"]);
  if (!rows || !cols) fail(path, at(node) + name + ": 'rows' and 'cols' must be integers");
  const long long r = *rows, c = *cols;
  if (r < 1 || c < 1 || r > kMaxMatrixEntries || c > kMaxMatrixEntries || r * c > kMaxMatrixEntries)
    fail(path, at(node) + name + " is " + std::to_string(r) + "x" + std::to_string(c) +
                   ", not a camera's matrix (at most " + std::to_string(kMaxMatrixEntries) +
                   " entries)");
  if (!data.IsSequence()) fail(path, at(node) + name + ": 'data' must be a list of numbers");
  if (data.size() != static_cast<std::size_t>(r * c))
    fail(path, at(data) + name + " has " + std::to_string(data.size()) +
                   " entries in 'data', but rows x cols = " + std::to_string(r * c));
  Eigen::MatrixXd m(r, c);
  for (long long k = 0; k < r * c; ++k) {
    const YAML::Node entry = data[static_cast<std::size_t>(k)];
    const std::optional<double> value = asNumber(entry);
    if (!value)
      fail(path, at(entry) + name + ": 'data' entry " + std::to_string(k) + " is not a number");
    m(k / c, k % c) = *value;
  }
  return m;
}

int readSize(const YAML::Node& root, const fs::path& path, const char* key) {
  const YAML::Node node = root[key];
  if (!node.IsDefined() || node.IsNull()) fail(path, std::string("missing '") + key + "'");
  const std::optional<long long> value = asInteger(node);
  if (!value) fail(path, at(node) + "'" + key + "' is not an integer");
  if (*value < std::numeric_limits<int>::min() || *value > std::numeric_limits<int>::max())
    fail(path, at(node) + "'" + key + "' is " + std::to_string(*value) + ", out of range");
  return static_cast<int>(*value);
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

  // The file is read with yaml-cpp, not OpenCV's FileStorage: OpenCV 4.6's YAML reader never
  // returns on some malformed files (fuzzing found "%YAML:1.\n -N\n:\n-" and
  // "%YAML:1.\n---h:0\nim--\n "), and sizes its buffers from `rows` and `cols` before it looks at
  // `data`. OpenCV's header "%YAML:1.0" is not a YAML 1.2 directive: that line is blanked, keeping
  // the line numbers of every message.
  std::string document = text;
  if (document.rfind("%YAML", 0) == 0) document.replace(0, document.find('\n'), "");
  YAML::Node root;
  try {
    root = YAML::Load(document);
  } catch (const YAML::Exception& e) {
    fail(path, "cannot parse: line " + std::to_string(e.mark.line + 1) + ", column " +
                   std::to_string(e.mark.column + 1) + ": " + e.msg);
  }
  if (!root.IsMap()) fail(path, "not an OpenCV YAML file (the document is not a map of keys)");

  Camera camera;
  try {
    camera.width = readSize(root, path, "image_width");
    camera.height = readSize(root, path, "image_height");

    const Eigen::MatrixXd K = readMatrix(root, path, "camera_matrix", true);
    if (K.rows() != 3 || K.cols() != 3)
      fail(path, "'camera_matrix' is " + std::to_string(K.rows()) + "x" + std::to_string(K.cols()) +
                     ", expected 3x3");
    camera.K = K;

    const Eigen::MatrixXd dist = readMatrix(root, path, "distortion_coefficients", false);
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

    const Eigen::MatrixXd pose = readMatrix(root, path, "world_T_camera", false);
    if (pose.size() > 0) {
      if (pose.rows() != 4 || pose.cols() != 4)
        fail(path, "'world_T_camera' is " + std::to_string(pose.rows()) + "x" +
                       std::to_string(pose.cols()) + ", expected 4x4");
      camera.world_T_camera.matrix() = pose;
      file.has_pose = true;
    }
  } catch (const YAML::Exception& e) {
    // A key looked up in a node that is not a map, for example.
    fail(path, "cannot read: line " + std::to_string(e.mark.line + 1) + ", column " +
                   std::to_string(e.mark.column + 1) + ": " + e.msg);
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
