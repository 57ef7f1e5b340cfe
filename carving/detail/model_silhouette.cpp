#include "carving/detail/model_silhouette.hpp"

#include "carving/visual_hull.hpp"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace srps::carving {

namespace {

perception::Mask toMask(const cv::Mat& image) {
  perception::Mask mask;
  mask.width = image.cols;
  mask.height = image.rows;
  mask.pixels.assign(image.datastart, image.dataend);
  return mask;
}

// Fixed point with 8 fractional bits, pixel centres at integers as in Camera.
constexpr int kShift = 8;
cv::Point fixedPoint(const Eigen::Vector2d& pixel) {
  return {cvRound(pixel.x() * (1 << kShift)), cvRound(pixel.y() * (1 << kShift))};
}

}  // namespace

OccupancySilhouette::OccupancySilhouette(const modeling::VoxelGrid& grid) : grid_(&grid) {
  for (int k = 0; k < grid.nz; ++k)
    for (int j = 0; j < grid.ny; ++j)
      for (int i = 0; i < grid.nx; ++i)
        if (grid.onSurface(i, j, k)) surface_.emplace_back(i, j, k);
}

perception::Mask OccupancySilhouette::inView(const perception::Camera& camera) const {
  const modeling::VoxelGrid& grid = *grid_;
  cv::Mat image(camera.height, camera.width, CV_8U, cv::Scalar(0));
  const perception::CameraProjector projector(camera);
  // A lattice corner is shared by up to eight leaves: it is projected once, when a surface leaf
  // first needs it. The corners of the planes z = k and z = k + 1 are kept for the leaves of
  // plane k (the surface leaves come in k, j, i order), plane z in the buffers of parity z & 1;
  // an entry holds plane z's corner when its stamp is z, so moving on to the next plane clears
  // nothing.
  const std::size_t plane = static_cast<std::size_t>(grid.nx + 1) * (grid.ny + 1);
  std::array<std::vector<std::optional<cv::Point2f>>, 2> pixels{
      std::vector<std::optional<cv::Point2f>>(plane),
      std::vector<std::optional<cv::Point2f>>(plane)};
  std::array<std::vector<int>, 2> stamp{std::vector<int>(plane, -1), std::vector<int>(plane, -1)};
  const auto cornerPixel = [&](int i, int j, int z) -> const std::optional<cv::Point2f>& {
    const std::size_t at = static_cast<std::size_t>(j) * (grid.nx + 1) + i;
    std::optional<cv::Point2f>& pixel = pixels[z & 1][at];
    if (stamp[z & 1][at] != z) {
      const Eigen::Vector3d p = grid.origin + grid.voxel_size * Eigen::Vector3d(i, j, z);
      const auto projected = projector.project(p);
      pixel = projected
                  ? std::optional<cv::Point2f>(cv::Point2f(static_cast<float>(projected->x()),
                                                           static_cast<float>(projected->y())))
                  : std::nullopt;
      stamp[z & 1][at] = z;
    }
    return pixel;
  };
  // Reused from leaf to leaf: a model has hundreds of thousands of surface leaves.
  std::vector<cv::Point2f> corners;
  std::vector<cv::Point2f> hull;
  std::vector<cv::Point> fixed;
  for (const Eigen::Vector3i& leaf : surface_) {
    corners.clear();
    bool behind = false;
    for (int c = 0; c < 8 && !behind; ++c) {
      const auto& pixel =
          cornerPixel(leaf.x() + (c & 1), leaf.y() + ((c >> 1) & 1), leaf.z() + ((c >> 2) & 1));
      if (!pixel)
        behind = true;
      else
        corners.push_back(*pixel);
    }
    if (behind) continue;
    cv::convexHull(corners, hull);
    fixed.clear();
    for (const auto& q : hull) fixed.push_back(fixedPoint({q.x, q.y}));
    cv::fillConvexPoly(image, fixed, cv::Scalar(255), cv::LINE_8, kShift);
  }
  return toMask(image);
}

perception::Mask projectOccupancy(const modeling::VoxelGrid& grid,
                                  const perception::Camera& camera) {
  return OccupancySilhouette(grid).inView(camera);
}

perception::Mask projectMesh(const modeling::Mesh& mesh, const perception::Camera& camera) {
  cv::Mat image(camera.height, camera.width, CV_8U, cv::Scalar(0));
  const perception::CameraProjector projector(camera);
  std::vector<std::optional<cv::Point>> corners(mesh.vertexCount());
  for (std::size_t v = 0; v < mesh.vertexCount(); ++v)
    if (const auto pixel = projector.project(mesh.vertices[v])) corners[v] = fixedPoint(*pixel);
  for (const Eigen::Vector3i& t : mesh.triangles) {
    const auto& a = corners[static_cast<std::size_t>(t[0])];
    const auto& b = corners[static_cast<std::size_t>(t[1])];
    const auto& c = corners[static_cast<std::size_t>(t[2])];
    if (!a || !b || !c) continue;
    const cv::Point triangle[3] = {*a, *b, *c};
    cv::fillConvexPoly(image, triangle, 3, cv::Scalar(255), cv::LINE_8, kShift);
  }
  return toMask(image);
}

double maskIoU(const perception::Mask& a, const perception::Mask& b) {
  if (a.width != b.width || a.height != b.height)
    throw CarvingError("maskIoU: masks of different sizes " + std::to_string(a.width) + "x" +
                       std::to_string(a.height) + " and " + std::to_string(b.width) + "x" +
                       std::to_string(b.height));
  std::size_t both = 0, either = 0;
  for (std::size_t p = 0; p < a.pixels.size(); ++p) {
    const bool x = a.pixels[p] != 0, y = b.pixels[p] != 0;
    both += x && y;
    either += x || y;
  }
  return either ? static_cast<double>(both) / static_cast<double>(either) : 1.0;
}

}  // namespace srps::carving
