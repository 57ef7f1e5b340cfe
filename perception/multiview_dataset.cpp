#include "perception/multiview_dataset.hpp"

#include "modeling/ascii_case.hpp"
#include "perception/detail/colmap_dataset.hpp"
#include "perception/detail/pmvs_dataset.hpp"

#include "perception/camera_yaml.hpp"
#include "perception/image.hpp"

#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <system_error>

namespace srps::perception {

namespace fs = std::filesystem;

namespace {

// A non-empty line of a text file with its 1-based number, split at white space.
struct Line {
  int number = 0;
  std::vector<std::string> tokens;
};

[[noreturn]] void fail(const fs::path& file, int line, const std::string& why) {
  throw DatasetError(file.string() + ":" + std::to_string(line) + ": " + why);
}

[[noreturn]] void fail(const fs::path& file, const std::string& why) {
  throw DatasetError(file.string() + ": " + why);
}

std::vector<Line> readLines(const fs::path& file, std::vector<int>* blank_lines = nullptr) {
  std::ifstream in(file, std::ios::binary);
  if (!in) fail(file, "cannot open");
  std::vector<Line> lines;
  std::string text;
  int number = 0;
  while (std::getline(in, text)) {
    ++number;
    Line line;
    line.number = number;
    std::istringstream words(text);
    std::string word;
    while (words >> word) line.tokens.push_back(word);
    if (!line.tokens.empty()) {
      lines.push_back(std::move(line));
    } else if (blank_lines) {
      blank_lines->push_back(number);
    }
  }
  if (in.bad()) fail(file, "read error");
  return lines;
}

double parseNumber(const fs::path& file, const Line& line, std::size_t index, const char* what) {
  const std::string& token = line.tokens[index];
  double value = 0;
  const char* begin = token.data();
  const char* end = begin + token.size();
  if (begin != end && *begin == '+') ++begin;  // from_chars refuses a leading '+'
  const auto result = std::from_chars(begin, end, value);
  if (result.ec != std::errc() || result.ptr != end || !std::isfinite(value))
    fail(file, line.number,
         "field " + std::to_string(index + 1) + " (" + what + ") '" + token +
             "' is not a finite number");
  return value;
}

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::vector<fs::path> listFiles(const fs::path& folder) {
  std::vector<fs::path> files;
  std::error_code ec;
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    std::error_code type_ec;
    if (it->is_regular_file(type_ec)) files.push_back(it->path());
  }
  if (ec) fail(folder, "cannot list folder: " + ec.message());
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<fs::path> listImages(const fs::path& folder) {
  std::vector<fs::path> images;
  for (const auto& file : listFiles(folder))
    if (hasImageExtension(file)) images.push_back(file);
  return images;
}

bool isFile(const fs::path& file) {
  std::error_code ec;
  return fs::is_regular_file(file, ec);
}

bool isFolder(const fs::path& folder) {
  std::error_code ec;
  return fs::is_directory(folder, ec);
}

std::uint32_t bigEndian(const unsigned char* p, int bytes) {
  std::uint32_t value = 0;
  for (int i = 0; i < bytes; ++i) value = (value << 8) | p[i];
  return value;
}

std::optional<std::pair<int, int>> pngSize(std::ifstream& in) {
  std::array<unsigned char, 24> head{};
  in.seekg(0);
  if (!in.read(reinterpret_cast<char*>(head.data()), head.size())) return std::nullopt;
  if (std::string(reinterpret_cast<const char*>(head.data()) + 12, 4) != "IHDR")
    return std::nullopt;
  const auto w = bigEndian(head.data() + 16, 4), h = bigEndian(head.data() + 20, 4);
  if (w == 0 || h == 0 || w > 1u << 30 || h > 1u << 30) return std::nullopt;
  return std::pair<int, int>(static_cast<int>(w), static_cast<int>(h));
}

std::optional<std::pair<int, int>> jpegSize(std::ifstream& in) {
  in.seekg(2);
  // Walk the marker segments up to the first start-of-frame, which holds the size.
  for (int segments = 0; segments < 10000; ++segments) {
    int c = in.get();
    if (c != 0xFF) return std::nullopt;
    while (c == 0xFF) c = in.get();
    if (c == EOF) return std::nullopt;
    const int marker = c;
    if (marker == 0xD8 || (marker >= 0xD0 && marker <= 0xD7) || marker == 0x01) continue;
    std::array<unsigned char, 2> length_bytes{};
    if (!in.read(reinterpret_cast<char*>(length_bytes.data()), 2)) return std::nullopt;
    const auto length = bigEndian(length_bytes.data(), 2);
    if (length < 2) return std::nullopt;
    const bool start_of_frame =
        marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
    if (start_of_frame) {
      std::array<unsigned char, 5> sof{};
      if (length < 7 || !in.read(reinterpret_cast<char*>(sof.data()), sof.size()))
        return std::nullopt;
      const auto h = bigEndian(sof.data() + 1, 2), w = bigEndian(sof.data() + 3, 2);
      if (w == 0 || h == 0) return std::nullopt;
      return std::pair<int, int>(static_cast<int>(w), static_cast<int>(h));
    }
    in.seekg(length - 2, std::ios::cur);
    if (!in) return std::nullopt;
  }
  return std::nullopt;
}

std::pair<int, int> imageSizeOrFail(const fs::path& image, const fs::path& file, int line) {
  if (!isFile(image)) fail(file, line, "image file '" + image.string() + "' not found");
  const auto size = readImageSize(image);
  if (!size) fail(file, line, "image file '" + image.string() + "' is not a readable image");
  return *size;
}

std::optional<fs::path> findMask(const fs::path& folder, const fs::path& image) {
  const fs::path masks = folder / "masks";
  if (!isFolder(masks)) return std::nullopt;
  // COLMAP's convention first: the image's whole name with .png appended.
  if (isFile(masks / (image.filename().string() + ".png")))
    return masks / (image.filename().string() + ".png");
  const std::string stem = image.stem().string();
  for (const char* ext : {".png", ".pbm", ".pgm", ".bmp", ".tif", ".tiff", ".jpg"}) {
    const fs::path candidate = masks / (stem + ext);
    if (isFile(candidate)) return candidate;
  }
  return std::nullopt;
}

void attachMasks(MultiViewDataset& dataset) {
  for (auto& view : dataset.views) {
    if (!view.mask) view.mask = findMask(dataset.folder, view.image);
    if (!view.mask) continue;
    const auto size = readImageSize(*view.mask);
    if (!size) fail(*view.mask, "mask is not a readable image");
    if (size->first != view.camera.width || size->second != view.camera.height)
      fail(*view.mask,
           "mask is " + std::to_string(size->first) + "x" + std::to_string(size->second) +
               " but image '" + view.image.filename().string() + "' is " +
               std::to_string(view.camera.width) + "x" + std::to_string(view.camera.height));
  }
}

Camera checkedCamera(const fs::path& file, int line, const std::function<Camera()>& make) {
  try {
    return make();
  } catch (const CameraError& e) {
    fail(file, line, e.what());
  }
}

MultiViewDataset loadMiddlebury(const fs::path& folder, const fs::path& par_file) {
  MultiViewDataset dataset;
  dataset.folder = folder;
  dataset.format = CameraFormat::middlebury;
  dataset.camera_file = par_file;
  const std::vector<Line> lines = readLines(par_file);
  if (lines.empty())
    fail(par_file, 1, "empty file; expected the number of views on the first line");
  const Line& header = lines.front();
  if (header.tokens.size() != 1)
    fail(par_file, header.number,
         "expected the number of views alone on the first line, found " +
             std::to_string(header.tokens.size()) + " fields");
  long count = -1;
  {
    const std::string& token = header.tokens[0];
    const auto result = std::from_chars(token.data(), token.data() + token.size(), count);
    if (result.ec != std::errc() || result.ptr != token.data() + token.size() || count < 0)
      fail(par_file, header.number, "view count '" + token + "' is not a non-negative integer");
  }
  const long found = static_cast<long>(lines.size()) - 1;
  if (found != count)
    fail(par_file, header.number,
         "header says " + std::to_string(count) + " views but " + std::to_string(found) +
             " camera lines follow");

  static const char* const kFields[] = {"image", "k11", "k12", "k13", "k21", "k22", "k23", "k31",
                                        "k32",   "k33", "r11", "r12", "r13", "r21", "r22", "r23",
                                        "r31",   "r32", "r33", "t1",  "t2",  "t3"};
  std::set<std::string> names;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const Line& line = lines[i];
    if (line.tokens.size() != 22)
      fail(par_file, line.number,
           "expected 22 fields (image k11..k33 r11..r33 t1 t2 t3), found " +
               std::to_string(line.tokens.size()));
    const std::string& name = line.tokens[0];
    if (!names.insert(name).second)
      fail(par_file, line.number, "image '" + name + "' is listed twice");
    Eigen::Matrix3d K, R;
    Eigen::Vector3d t;
    for (int k = 0; k < 9; ++k)
      K(k / 3, k % 3) = parseNumber(par_file, line, 1 + k, kFields[1 + k]);
    for (int k = 0; k < 9; ++k)
      R(k / 3, k % 3) = parseNumber(par_file, line, 10 + k, kFields[10 + k]);
    for (int k = 0; k < 3; ++k) t(k) = parseNumber(par_file, line, 19 + k, kFields[19 + k]);
    const fs::path image = folder / name;
    const std::pair<int, int> size = imageSizeOrFail(image, par_file, line.number);
    View view;
    view.image = image;
    view.camera = checkedCamera(par_file, line.number,
                                [&] { return cameraFromKRt(K, R, t, size.first, size.second); });
    dataset.views.push_back(std::move(view));
  }
  return dataset;
}

void applyGoodList(MultiViewDataset& dataset, const fs::path& list) {
  std::map<std::string, View*> by_name;
  for (auto& view : dataset.views) by_name[view.image.filename().string()] = &view;
  std::set<std::string> good;
  for (const Line& line : readLines(list)) {
    if (line.tokens.size() != 1)
      fail(list, line.number,
           "expected one image name per line, found " + std::to_string(line.tokens.size()) +
               " fields");
    if (!by_name.count(line.tokens[0]))
      fail(list, line.number,
           "image '" + line.tokens[0] + "' is not in " + dataset.camera_file.filename().string());
    good.insert(line.tokens[0]);
  }
  for (auto& [name, view] : by_name) view->good_silhouette = good.count(name) > 0;
  dataset.good_list = list;
}

MultiViewDataset loadProjectionMatrices(const fs::path& folder, const fs::path& camera_file) {
  MultiViewDataset dataset;
  dataset.folder = folder;
  dataset.format = CameraFormat::projection_matrices;
  dataset.camera_file = camera_file;
  const fs::path image_folder = isFolder(folder / "images") ? folder / "images" : folder;
  const std::vector<fs::path> images = listImages(image_folder);

  std::vector<int> blanks;
  const std::vector<Line> lines = readLines(camera_file, &blanks);
  if (lines.empty()) fail(camera_file, 1, "no projection matrices");
  // A matrix is three consecutive rows; a blank line inside one means a row is missing.
  std::vector<std::pair<int, ProjectionMatrix>> matrices;
  for (std::size_t i = 0; i < lines.size(); i += 3) {
    const int first = lines[i].number;
    if (i + 3 > lines.size())
      fail(camera_file, first,
           "projection matrix " + std::to_string(matrices.size() + 1) + " has only " +
               std::to_string(lines.size() - i) + " of 3 rows");
    ProjectionMatrix P;
    for (int r = 0; r < 3; ++r) {
      const Line& line = lines[i + r];
      if (line.tokens.size() != 4)
        fail(camera_file, line.number,
             "expected 4 numbers in row " + std::to_string(r + 1) + " of projection matrix " +
                 std::to_string(matrices.size() + 1) + ", found " +
                 std::to_string(line.tokens.size()));
      if (r > 0 && line.number != lines[i + r - 1].number + 1)
        fail(camera_file, line.number,
             "row " + std::to_string(r + 1) + " of projection matrix " +
                 std::to_string(matrices.size() + 1) + " is separated from its row " +
                 std::to_string(r) + " by a blank line");
      static const char* const kNames[3][4] = {
          {"p11", "p12", "p13", "p14"}, {"p21", "p22", "p23", "p24"}, {"p31", "p32", "p33", "p34"}};
      for (int c = 0; c < 4; ++c)
        P(r, c) = parseNumber(camera_file, line, static_cast<std::size_t>(c), kNames[r][c]);
    }
    matrices.emplace_back(first, P);
  }
  if (matrices.size() != images.size()) {
    const int line =
        matrices.size() > images.size() ? matrices[images.size()].first : lines.back().number;
    fail(camera_file, line,
         std::to_string(matrices.size()) + " projection matrices but " +
             std::to_string(images.size()) + " images in '" + image_folder.string() +
             "' (views are matched to images in name order)");
  }
  for (std::size_t v = 0; v < matrices.size(); ++v) {
    const auto& [line, P] = matrices[v];
    const std::pair<int, int> size = imageSizeOrFail(images[v], camera_file, line);
    View view;
    view.image = images[v];
    view.camera = checkedCamera(camera_file, line, [&, &P = P] {
      return cameraFromProjection(P, size.first, size.second);
    });
    dataset.views.push_back(std::move(view));
  }
  return dataset;
}

MultiViewDataset loadYamlCameras(const fs::path& folder, const std::vector<fs::path>& yaml_files) {
  MultiViewDataset dataset;
  dataset.folder = folder;
  dataset.format = CameraFormat::opencv_yaml;
  const fs::path image_folder = isFolder(folder / "images") ? folder / "images" : folder;
  std::map<std::string, fs::path> images;
  for (const auto& image : listImages(image_folder)) {
    const std::string stem = image.stem().string();
    if (images.count(stem))
      fail(image,
           "two images share the stem '" + stem + "' ('" + images[stem].filename().string() + "')");
    images[stem] = image;
  }
  for (const auto& yaml : yaml_files) {
    const auto image = images.find(yaml.stem().string());
    if (image == images.end())
      fail(yaml, "no image '" + yaml.stem().string() + ".<png|jpg|...>' in '" +
                     image_folder.string() + "'");
    View view;
    view.image = image->second;
    try {
      view.camera = loadCameraYaml(yaml);
    } catch (const CameraFileError& e) {
      throw DatasetError(e.what());
    }
    const auto size = readImageSize(view.image);
    if (!size) fail(view.image, "not a readable image");
    if (size->first != view.camera.width || size->second != view.camera.height)
      fail(yaml, "image_width x image_height = " + std::to_string(view.camera.width) + "x" +
                     std::to_string(view.camera.height) + " but '" +
                     view.image.filename().string() + "' is " + std::to_string(size->first) + "x" +
                     std::to_string(size->second));
    dataset.views.push_back(std::move(view));
  }
  return dataset;
}

bool isParFile(const fs::path& file) {
  return endsWith(modeling::asciiLower(file.filename().string()), "_par.txt");
}

bool isProjectionFile(const fs::path& file) {
  const std::string name = modeling::asciiLower(file.filename().string());
  return endsWith(name, "camera.txt") || endsWith(name, "cameras.txt");
}

bool isYaml(const fs::path& file) {
  const std::string ext = modeling::asciiLower(file.extension().string());
  return ext == ".yaml" || ext == ".yml";
}

std::optional<fs::path> pickOne(const std::vector<fs::path>& files, const fs::path& folder,
                                const char* what) {
  if (files.empty()) return std::nullopt;
  if (files.size() > 1) {
    std::string names;
    for (const auto& f : files) names += (names.empty() ? "" : ", ") + f.filename().string();
    fail(folder, std::string("several ") + what + " files (" + names + "); pass the one to use");
  }
  return files.front();
}

MultiViewDataset loadWithCameraFile(const fs::path& folder, const fs::path& camera_file) {
  if (isParFile(camera_file)) {
    MultiViewDataset dataset = loadMiddlebury(folder, camera_file);
    std::string prefix = camera_file.filename().string();
    prefix.resize(prefix.size() - std::string("_par.txt").size());
    const fs::path good = folder / (prefix + "_good_silhouette_images.txt");
    if (isFile(good)) applyGoodList(dataset, good);
    return dataset;
  }
  return loadProjectionMatrices(folder, camera_file);
}

}  // namespace

std::string_view formatName(CameraFormat format) {
  switch (format) {
    case CameraFormat::middlebury:
      return "middlebury";
    case CameraFormat::projection_matrices:
      return "projection_matrices";
    case CameraFormat::opencv_yaml:
      return "opencv_yaml";
    case CameraFormat::colmap_text:
      return "colmap_text";
    case CameraFormat::pmvs:
      return "pmvs";
  }
  return "unknown";
}

std::optional<std::pair<int, int>> readImageSize(const fs::path& image) {
  std::ifstream in(image, std::ios::binary);
  if (!in) return std::nullopt;
  std::array<unsigned char, 8> magic{};
  in.read(reinterpret_cast<char*>(magic.data()), magic.size());
  if (in.gcount() >= 8 && magic[0] == 0x89 && magic[1] == 'P' && magic[2] == 'N' &&
      magic[3] == 'G') {
    if (auto size = pngSize(in)) return size;
    return std::nullopt;
  }
  if (in.gcount() >= 3 && magic[0] == 0xFF && magic[1] == 0xD8 && magic[2] == 0xFF) {
    in.clear();
    if (auto size = jpegSize(in)) return size;
    return std::nullopt;
  }
  try {
    const cv::Mat decoded =
        cv::imread(image.string(), cv::IMREAD_UNCHANGED | cv::IMREAD_IGNORE_ORIENTATION);
    if (decoded.empty()) return std::nullopt;
    return std::pair<int, int>(decoded.cols, decoded.rows);
  } catch (const cv::Exception&) {
    return std::nullopt;
  }
}

namespace {

// Views with the same intrinsics are one camera, or cameras of one make, and take images of one
// size: an image of another size among them is a resized or foreign photograph, and its camera
// would carve with a principal point and focal length for the wrong pixels.
void checkImageSizesAgree(const MultiViewDataset& dataset, const fs::path& path) {
  for (std::size_t v = 1; v < dataset.views.size(); ++v) {
    const Camera& camera = dataset.views[v].camera;
    for (std::size_t u = 0; u < v; ++u) {
      const Camera& other = dataset.views[u].camera;
      if (camera.K != other.K || camera.distortion != other.distortion) continue;
      if (camera.width == other.width && camera.height == other.height) break;
      fail(dataset.camera_file.empty() ? path : dataset.camera_file,
           "'" + dataset.views[v].image.filename().string() + "' is " +
               std::to_string(camera.width) + "x" + std::to_string(camera.height) + " but '" +
               dataset.views[u].image.filename().string() +
               "', taken with the same intrinsics, is " + std::to_string(other.width) + "x" +
               std::to_string(other.height) + " (a resized or foreign image?)");
    }
  }
}

}  // namespace

MultiViewDataset loadDataset(const fs::path& path) {
  MultiViewDataset dataset;
  if (isFile(path)) {
    const fs::path folder = path.has_parent_path() ? path.parent_path() : fs::path(".");
    if (isYaml(path)) {
      dataset = loadYamlCameras(folder, {path});
    } else {
      dataset = loadWithCameraFile(folder, path);
    }
  } else if (const auto colmap = isFolder(path) ? findColmapModel(path) : std::nullopt) {
    dataset = loadColmapDataset(path, *colmap);
  } else if (const auto pmvs = isFolder(path) ? findPmvsCameras(path) : std::nullopt) {
    dataset = loadPmvsDataset(path, *pmvs);
  } else if (isFolder(path)) {
    std::vector<fs::path> par, projection, yaml;
    for (const auto& file : listFiles(path)) {
      if (isParFile(file)) {
        par.push_back(file);
      } else if (isProjectionFile(file)) {
        projection.push_back(file);
      } else if (isYaml(file)) {
        yaml.push_back(file);
      }
    }
    if (auto file = pickOne(par, path, "*_par.txt")) {
      dataset = loadWithCameraFile(path, *file);
    } else if (auto file2 = pickOne(projection, path, "*camera.txt")) {
      dataset = loadWithCameraFile(path, *file2);
    } else if (!yaml.empty()) {
      dataset = loadYamlCameras(path, yaml);
    } else {
      fail(path,
           "no cameras found: expected a *_par.txt file, a *camera.txt file of 3x4 projection "
           "matrices, "
           "or one *.yaml camera per image");
    }
  } else {
    fail(path, "no such file or folder");
  }
  if (dataset.views.empty())
    fail(dataset.camera_file.empty() ? path : dataset.camera_file, "the data set has no views");
  checkImageSizesAgree(dataset, path);
  attachMasks(dataset);
  return dataset;
}

}  // namespace srps::perception
