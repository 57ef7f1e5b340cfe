#pragma once

#include "perception/multiview_dataset.hpp"
#include "perception/silhouette.hpp"

#include <Eigen/Core>

#include <cstddef>

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace srps::perception {

// Polygon silhouettes given as text (the EPVH data sets' *contour.txt): for each view a header
// line "VIEW COUNT" (0-based view index, number of vertices), then one line of COUNT x y pairs in
// pixels. A view may have several polygons (several headers with its index); their union is the
// silhouette, holes are not represented.
struct ContourPolygons {
  int view = 0;
  std::vector<std::vector<Eigen::Vector2d>> polygons;
};

// Throws DatasetError naming the file and line for a malformed header, a count that disagrees
// with the coordinates, or a non-finite coordinate.
std::vector<ContourPolygons> loadContours(const std::filesystem::path& file);

// The *contour.txt file of a data set folder, when it has exactly one.
std::optional<std::filesystem::path> findContourFile(const std::filesystem::path& folder);

// Polygons of the view with each index.
using ContoursByView = std::map<int, std::vector<std::vector<Eigen::Vector2d>>>;

// The data set's contours by view (nullopt when its folder has no contour file). Throws
// DatasetError for a contour of a view the data set does not have.
std::optional<ContoursByView> datasetContours(const MultiViewDataset& dataset);

// The silhouette a data set gives for view `v` itself: the view's mask, else its polygon contour
// (when the set has `contours`), else a threshold of its image; `options` for the mask and the
// threshold. nullopt when the set has contours but none for this view. `source` is "mask",
// "contour" or "threshold". A contour is cleared where its photograph shows the backdrop
// (options.clear_contour_backdrop, when the view's image exists; an unreadable one throws).
struct DatasetSilhouette {
  Silhouette silhouette;
  std::string source;
  std::size_t backdrop_cleared_px = 0;  // contour pixels the photograph shows to be backdrop
};
std::optional<DatasetSilhouette> datasetSilhouette(const MultiViewDataset& dataset, std::size_t v,
                                                   const std::optional<ContoursByView>& contours,
                                                   const SilhouetteOptions& options = {});

// Filled polygons as a mask of the given size (pixel centres at integer coordinates).
Mask rasterizePolygons(const std::vector<std::vector<Eigen::Vector2d>>& polygons, int width,
                       int height);

}  // namespace srps::perception
