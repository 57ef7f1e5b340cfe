#include "perception/contour_masks.hpp"

#include "perception/detail/backdrop_clearing.hpp"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>

namespace srps::perception {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail(const fs::path& file, int line, const std::string& why) {
  throw DatasetError(file.string() + ":" + std::to_string(line) + ": " + why);
}

bool parse(const std::string& token, double& value) {
  const char* begin = token.data();
  const char* end = begin + token.size();
  if (begin != end && *begin == '+') ++begin;
  const auto result = std::from_chars(begin, end, value);
  return result.ec == std::errc() && result.ptr == end && std::isfinite(value);
}

}  // namespace

std::vector<ContourPolygons> loadContours(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw DatasetError(file.string() + ": cannot open");
  std::vector<ContourPolygons> out;
  std::string text;
  int number = 0;
  auto nextLine = [&](std::vector<std::string>& tokens) {
    tokens.clear();
    while (std::getline(in, text)) {
      ++number;
      std::istringstream words(text);
      std::string word;
      while (words >> word) tokens.push_back(word);
      if (!tokens.empty()) return true;
    }
    return false;
  };
  std::vector<std::string> header, coordinates;
  while (nextLine(header)) {
    double view = 0, count = 0;
    if (header.size() != 2 || !parse(header[0], view) || !parse(header[1], count) || view < 0 ||
        count < 3 || view != std::floor(view) || count != std::floor(count))
      fail(file, number,
           "expected a header 'VIEW COUNT' (view index, at least 3 vertices), got '" + text + "'");
    const int header_line = number;
    if (!nextLine(coordinates)) fail(file, header_line, "the polygon's coordinates are missing");
    if (coordinates.size() != 2 * static_cast<std::size_t>(count))
      fail(file, number,
           "expected " + std::to_string(2 * static_cast<long>(count)) + " coordinates for " +
               std::to_string(static_cast<long>(count)) + " vertices, got " +
               std::to_string(coordinates.size()));
    std::vector<Eigen::Vector2d> polygon(static_cast<std::size_t>(count));
    for (std::size_t p = 0; p < polygon.size(); ++p)
      for (int c = 0; c < 2; ++c)
        if (!parse(coordinates[2 * p + c], polygon[p][c]))
          fail(file, number,
               "field " + std::to_string(2 * p + c + 1) + " '" + coordinates[2 * p + c] +
                   "' is not a finite number");
    const int index = static_cast<int>(view);
    auto it = std::find_if(out.begin(), out.end(),
                           [&](const ContourPolygons& c) { return c.view == index; });
    if (it == out.end()) {
      out.push_back({index, {}});
      it = out.end() - 1;
    }
    it->polygons.push_back(std::move(polygon));
  }
  if (in.bad()) throw DatasetError(file.string() + ": read error");
  return out;
}

std::optional<ContoursByView> datasetContours(const MultiViewDataset& dataset) {
  const auto file = findContourFile(dataset.folder);
  if (!file) return std::nullopt;
  ContoursByView contours;
  for (auto& c : loadContours(*file)) {
    if (c.view >= static_cast<int>(dataset.views.size()))
      throw DatasetError(file->string() + ": view " + std::to_string(c.view) +
                         " has a contour but the data set has " +
                         std::to_string(dataset.views.size()) + " views");
    contours[c.view] = std::move(c.polygons);
  }
  return contours;
}

std::optional<DatasetSilhouette> datasetSilhouette(const MultiViewDataset& dataset, std::size_t v,
                                                   const std::optional<ContoursByView>& contours,
                                                   const SilhouetteOptions& options) {
  const View& view = dataset.views.at(v);
  SilhouetteOptions chosen = options;
  if (view.mask) {
    chosen.method = SilhouetteMethod::given;
    return DatasetSilhouette{extractSilhouette(view, chosen), "mask", 0};
  }
  if (contours) {
    const auto it = contours->find(static_cast<int>(v));
    if (it == contours->end()) return std::nullopt;
    DatasetSilhouette result{{}, "contour", 0};
    result.silhouette.mask = rasterizePolygons(it->second, view.camera.width, view.camera.height);
    std::error_code ec;
    if (options.clear_contour_backdrop && fs::is_regular_file(view.image, ec)) {
      BackdropClearing cleared = clearBackdrop(result.silhouette.mask, loadColorImage(view.image));
      result.silhouette.mask = std::move(cleared.mask);
      result.backdrop_cleared_px = cleared.cleared_pixels;
    }
    result.silhouette.silhouette_fraction = result.silhouette.mask.fraction();
    result.silhouette.quality = assessSilhouette(result.silhouette.mask, options);
    return result;
  }
  chosen.method = SilhouetteMethod::threshold;
  return DatasetSilhouette{extractSilhouette(view, chosen), "threshold", 0};
}

std::optional<fs::path> findContourFile(const fs::path& folder) {
  std::optional<fs::path> found;
  std::error_code ec;
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.size() >= 11 && name.compare(name.size() - 11, 11, "contour.txt") == 0) {
      if (found) return std::nullopt;  // ambiguous
      found = it->path();
    }
  }
  return found;
}

Mask rasterizePolygons(const std::vector<std::vector<Eigen::Vector2d>>& polygons, int width,
                       int height) {
  cv::Mat image(height, width, CV_8U, cv::Scalar(0));
  constexpr int kShift = 8;  // fixed point: sub-pixel vertices
  std::vector<std::vector<cv::Point>> fixed;
  for (const auto& polygon : polygons) {
    std::vector<cv::Point> points;
    points.reserve(polygon.size());
    for (const auto& p : polygon)
      points.emplace_back(cvRound(p.x() * (1 << kShift)), cvRound(p.y() * (1 << kShift)));
    fixed.push_back(std::move(points));
  }
  // One at a time: fillPoly of several contours at once leaves their overlaps empty (even-odd).
  for (const auto& points : fixed)
    cv::fillPoly(image, std::vector<std::vector<cv::Point>>{points}, cv::Scalar(255), cv::LINE_8,
                 kShift);
  Mask mask;
  mask.width = width;
  mask.height = height;
  mask.pixels.assign(image.datastart, image.dataend);
  return mask;
}

}  // namespace srps::perception
