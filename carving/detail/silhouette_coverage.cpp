#include "carving/detail/silhouette_coverage.hpp"

#include "carving/visual_hull.hpp"

#include <string>

namespace srps::carving {

double SilhouetteCoverage::uncoveredBandPx() const {
  return outline_pixels
             ? static_cast<double>(uncovered_pixels) / static_cast<double>(outline_pixels)
             : 0.0;
}

SilhouetteCoverage silhouetteCoverage(const perception::Mask& silhouette,
                                      const perception::Mask& model) {
  if (silhouette.width != model.width || silhouette.height != model.height)
    throw CarvingError("silhouetteCoverage: silhouette " + std::to_string(silhouette.width) + "x" +
                       std::to_string(silhouette.height) + " but model silhouette " +
                       std::to_string(model.width) + "x" + std::to_string(model.height));
  SilhouetteCoverage coverage;
  for (int y = 0; y < silhouette.height; ++y)
    for (int x = 0; x < silhouette.width; ++x) {
      if (!silhouette.at(x, y)) continue;
      ++coverage.silhouette_pixels;
      if (!model.at(x, y)) ++coverage.uncovered_pixels;
      // The image border is where the picture ends, not where the object does.
      const auto background = [&](int u, int v) {
        return u >= 0 && v >= 0 && u < silhouette.width && v < silhouette.height &&
               !silhouette.at(u, v);
      };
      if (background(x - 1, y) || background(x + 1, y) || background(x, y - 1) ||
          background(x, y + 1))
        ++coverage.outline_pixels;
    }
  return coverage;
}

}  // namespace srps::carving
