#include "perception/detail/pmvs_dataset.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

namespace srps::perception {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const fs::path& file, int line, const std::string& message) {
  throw DatasetError(file.string() + ":" + std::to_string(line) + ": " + message);
}

bool startsWithContour(const fs::path& file) {
  std::ifstream in(file);
  std::string word;
  return static_cast<bool>(in >> word) && word == "CONTOUR";
}

std::vector<fs::path> cameraFiles(const fs::path& folder) {
  std::vector<fs::path> files;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(folder, ec))
    if (entry.is_regular_file() && entry.path().extension() == ".txt")
      files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

std::optional<fs::path> withStem(const fs::path& folder, const std::string& stem,
                                 std::initializer_list<const char*> extensions) {
  for (const char* ext : extensions) {
    const fs::path candidate = folder / (stem + ext);
    std::error_code ec;
    if (fs::is_regular_file(candidate, ec)) return candidate;
  }
  return std::nullopt;
}

// CONTOUR, then the twelve numbers of P row by row; the line of each row is reported.
ProjectionMatrix readContourFile(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw DatasetError(file.string() + ": cannot open the file");
  std::vector<std::pair<int, std::string>> words;
  std::string text;
  for (int number = 1; std::getline(in, text); ++number) {
    std::size_t start = 0;
    while (start < text.size()) {
      const auto begin = text.find_first_not_of(" \t\r", start);
      if (begin == std::string::npos) break;
      const auto end = text.find_first_of(" \t\r", begin);
      words.emplace_back(
          number, text.substr(begin, end == std::string::npos ? std::string::npos : end - begin));
      start = end == std::string::npos ? text.size() : end;
    }
  }
  if (words.empty() || words.front().second != "CONTOUR")
    fail(file, 1, "expected CONTOUR and a 3x4 projection matrix");
  if (words.size() != 13)
    fail(file, words.back().first,
         "expected 12 numbers of a 3x4 projection matrix after CONTOUR, found " +
             std::to_string(words.size() - 1));
  ProjectionMatrix P;
  for (int k = 0; k < 12; ++k) {
    const auto& [line, word] = words[static_cast<std::size_t>(k + 1)];
    std::size_t used = 0;
    double value = 0.0;
    try {
      value = std::stod(word, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != word.size() || !std::isfinite(value))
      fail(file, line,
           "p" + std::to_string(k / 4 + 1) + std::to_string(k % 4 + 1) +
               " is not a finite number: '" + word + "'");
    P(k / 4, k % 4) = value;
  }
  return P;
}

}  // namespace

std::optional<fs::path> findPmvsCameras(const fs::path& folder) {
  for (const char* name : {"txt", "calib"}) {
    const fs::path candidate = folder / name;
    std::error_code ec;
    if (!fs::is_directory(candidate, ec)) continue;
    const std::vector<fs::path> files = cameraFiles(candidate);
    if (!files.empty() && startsWithContour(files.front())) return candidate;
  }
  return std::nullopt;
}

MultiViewDataset loadPmvsDataset(const fs::path& folder, const fs::path& cameras) {
  MultiViewDataset dataset;
  dataset.folder = folder;
  dataset.format = CameraFormat::pmvs;
  dataset.camera_file = cameras;
  std::error_code ec;
  const fs::path images =
      fs::is_directory(folder / "visualize", ec) ? folder / "visualize" : folder / "images";
  for (const fs::path& file : cameraFiles(cameras)) {
    const ProjectionMatrix P = readContourFile(file);
    const std::string stem = file.stem().string();
    const auto image = withStem(images, stem, {".jpg", ".JPG", ".png", ".PNG", ".ppm", ".jpeg"});
    if (!image) fail(file, 1, "no image '" + stem + ".<jpg|png|ppm>' in '" + images.string() + "'");
    const auto size = readImageSize(*image);
    if (!size) fail(file, 1, "image file '" + image->string() + "' is not a readable image");
    View view;
    view.image = *image;
    try {
      view.camera = cameraFromProjection(P, size->first, size->second);
    } catch (const CameraError& e) {
      fail(file, 1, e.what());
    }
    if (const auto silhouette = withStem(folder / "silhouettes", stem, {".pgm", ".png", ".pbm"})) {
      view.mask = *silhouette;
      view.mask_object_dark = true;
    }
    dataset.views.push_back(std::move(view));
  }
  return dataset;
}

}  // namespace srps::perception
