#include "perception/detail/colmap_dataset.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace srps::perception {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const fs::path& file, int line, const std::string& message) {
  throw DatasetError(file.string() + ":" + std::to_string(line) + ": " + message);
}

struct TextLine {
  int number = 0;
  std::string text;
};

// Every line but the comments (# …), blank lines kept: images.txt's points line may be empty.
std::vector<TextLine> readModelLines(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw DatasetError(file.string() + ": cannot open the file");
  std::vector<TextLine> lines;
  std::string text;
  for (int number = 1; std::getline(in, text); ++number) {
    if (!text.empty() && text.back() == '\r') text.pop_back();
    const auto first = text.find_first_not_of(" \t");
    if (first != std::string::npos && text[first] == '#') continue;
    lines.push_back({number, text});
  }
  return lines;
}

std::vector<std::string> tokens(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> out;
  for (std::string t; in >> t;) out.push_back(t);
  return out;
}

double number(const fs::path& file, int line, const std::string& token, const std::string& what) {
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(token, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != token.size() || !std::isfinite(value))
    fail(file, line, what + " is not a finite number: '" + token + "'");
  return value;
}

long integer(const fs::path& file, int line, const std::string& token, const std::string& what) {
  const double value = number(file, line, token, what);
  if (value != std::floor(value) || std::abs(value) > 1e15)
    fail(file, line, what + " is not an integer: '" + token + "'");
  return static_cast<long>(value);
}

struct ColmapCamera {
  int line = 0;
  int width = 0;
  int height = 0;
  Eigen::Matrix3d K = Eigen::Matrix3d::Identity();
  Distortion distortion = Distortion::Zero();
};

ColmapCamera parseCamera(const fs::path& file, const TextLine& line,
                         const std::vector<std::string>& t) {
  ColmapCamera camera;
  camera.line = line.number;
  const std::string& model = t[1];
  camera.width = static_cast<int>(integer(file, line.number, t[2], "WIDTH"));
  camera.height = static_cast<int>(integer(file, line.number, t[3], "HEIGHT"));
  std::vector<double> p;
  for (std::size_t i = 4; i < t.size(); ++i)
    p.push_back(number(file, line.number, t[i], "parameter " + std::to_string(i - 3)));
  const std::map<std::string, std::size_t> counts{{"SIMPLE_PINHOLE", 3}, {"PINHOLE", 4},
                                                  {"SIMPLE_RADIAL", 4},  {"RADIAL", 5},
                                                  {"OPENCV", 8},         {"FULL_OPENCV", 12}};
  const auto count = counts.find(model);
  if (count == counts.end())
    fail(file, line.number,
         "camera model '" + model +
             "' is not supported (SIMPLE_PINHOLE, PINHOLE, SIMPLE_RADIAL, RADIAL, OPENCV, "
             "FULL_OPENCV)");
  if (p.size() != count->second)
    fail(file, line.number,
         model + " has " + std::to_string(count->second) + " parameters, the line gives " +
             std::to_string(p.size()));
  double fx = p[0], fy = p[0], cx = 0.0, cy = 0.0;
  if (model == "PINHOLE" || model == "OPENCV" || model == "FULL_OPENCV") {
    fy = p[1];
    cx = p[2];
    cy = p[3];
  } else {
    cx = p[1];
    cy = p[2];
  }
  if (model == "SIMPLE_RADIAL") camera.distortion[0] = p[3];
  if (model == "RADIAL") camera.distortion.head<2>() = Eigen::Vector2d(p[3], p[4]);
  if (model == "OPENCV" || model == "FULL_OPENCV")
    camera.distortion.head<4>() = Eigen::Vector4d(p[4], p[5], p[6], p[7]);
  if (model == "FULL_OPENCV") {
    camera.distortion[4] = p[8];
    if (p[9] != 0.0 || p[10] != 0.0 || p[11] != 0.0)
      fail(file, line.number,
           "FULL_OPENCV's rational terms k4, k5, k6 must be 0 (srps models k1 k2 p1 p2 k3)");
  }
  // COLMAP's pixel centres are at half-integers.
  camera.K << fx, 0.0, cx - 0.5, 0.0, fy, cy - 0.5, 0.0, 0.0, 1.0;
  return camera;
}

}  // namespace

std::optional<fs::path> findColmapModel(const fs::path& folder) {
  for (const fs::path& candidate : {folder, folder / "sparse", folder / "sparse" / "0"}) {
    std::error_code ec;
    if (fs::is_regular_file(candidate / "cameras.txt", ec) &&
        fs::is_regular_file(candidate / "images.txt", ec))
      return candidate;
  }
  return std::nullopt;
}

MultiViewDataset loadColmapDataset(const fs::path& folder, const fs::path& model) {
  const fs::path cameras_file = model / "cameras.txt";
  const fs::path images_file = model / "images.txt";
  std::map<long, ColmapCamera> cameras;
  for (const TextLine& line : readModelLines(cameras_file)) {
    const std::vector<std::string> t = tokens(line.text);
    if (t.empty()) continue;
    if (t.size() < 4)
      fail(cameras_file, line.number, "expected CAMERA_ID MODEL WIDTH HEIGHT PARAMS...");
    const long id = integer(cameras_file, line.number, t[0], "CAMERA_ID");
    if (cameras.count(id))
      fail(cameras_file, line.number, "camera " + std::to_string(id) + " is defined twice");
    cameras[id] = parseCamera(cameras_file, line, t);
  }
  if (cameras.empty()) fail(cameras_file, 1, "no cameras");

  MultiViewDataset dataset;
  dataset.folder = folder;
  dataset.format = CameraFormat::colmap_text;
  dataset.camera_file = images_file;
  const fs::path image_folder = folder / "images";
  std::map<long, View> views;
  const std::vector<TextLine> lines = readModelLines(images_file);
  for (std::size_t i = 0; i < lines.size(); i += 2) {
    const TextLine& line = lines[i];
    const std::vector<std::string> t = tokens(line.text);
    if (t.empty() && i + 1 >= lines.size()) break;  // a blank line at the end
    if (t.size() < 10)
      fail(images_file, line.number,
           "expected IMAGE_ID QW QX QY QZ TX TY TZ CAMERA_ID NAME (each image takes two lines: "
           "this one and its points)");
    const long id = integer(images_file, line.number, t[0], "IMAGE_ID");
    if (views.count(id))
      fail(images_file, line.number, "image " + std::to_string(id) + " is listed twice");
    Eigen::Quaterniond q(
        number(images_file, line.number, t[1], "QW"), number(images_file, line.number, t[2], "QX"),
        number(images_file, line.number, t[3], "QY"), number(images_file, line.number, t[4], "QZ"));
    if (!(q.norm() > 1e-9)) fail(images_file, line.number, "the quaternion is zero");
    q.normalize();
    const Eigen::Vector3d translation(number(images_file, line.number, t[5], "TX"),
                                      number(images_file, line.number, t[6], "TY"),
                                      number(images_file, line.number, t[7], "TZ"));
    const long camera_id = integer(images_file, line.number, t[8], "CAMERA_ID");
    const auto camera = cameras.find(camera_id);
    if (camera == cameras.end())
      fail(images_file, line.number,
           "camera " + std::to_string(camera_id) + " is not in cameras.txt");
    std::string name = t[9];
    for (std::size_t k = 10; k < t.size(); ++k) name += " " + t[k];
    View view;
    view.image = image_folder / name;
    std::error_code ec;
    if (!fs::is_regular_file(view.image, ec))
      fail(images_file, line.number, "image file '" + view.image.string() + "' not found");
    const auto size = readImageSize(view.image);
    if (!size)
      fail(images_file, line.number,
           "image file '" + view.image.string() + "' is not a readable image");
    if (size->first != camera->second.width || size->second != camera->second.height)
      fail(images_file, line.number,
           "camera " + std::to_string(camera_id) + " is " + std::to_string(camera->second.width) +
               "x" + std::to_string(camera->second.height) + " but '" + name + "' is " +
               std::to_string(size->first) + "x" + std::to_string(size->second));
    try {
      view.camera = cameraFromKRt(camera->second.K, q.toRotationMatrix(), translation, size->first,
                                  size->second);
    } catch (const CameraError& e) {
      fail(images_file, line.number, e.what());
    }
    view.camera.distortion = camera->second.distortion;
    views[id] = std::move(view);
  }
  for (auto& [id, view] : views) dataset.views.push_back(std::move(view));
  return dataset;
}

}  // namespace srps::perception
