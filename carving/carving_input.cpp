#include "carving/carving_input.hpp"

#include "perception/contour_masks.hpp"

#include <algorithm>

namespace srps::carving {

CarvingInput prepareCarvingInput(const perception::MultiViewDataset& dataset,
                                 const CarvingInputOptions& options) {
  const std::optional<perception::ContoursByView> contours = perception::datasetContours(dataset);
  CarvingInput input;
  for (std::size_t v = 0; v < dataset.views.size(); ++v) {
    const perception::View& view = dataset.views[v];
    if (options.good_views_only && !view.good_silhouette) continue;
    CarvingView carving{view.camera, {}};
    if (view.mask) {
      perception::SilhouetteOptions given = options.silhouette;
      given.method = perception::SilhouetteMethod::given;
      carving.silhouette = perception::extractSilhouette(view, given).mask;
      input.silhouette_source.emplace_back("mask");
    } else if (contours) {
      const auto it = contours->find(static_cast<int>(v));
      if (it == contours->end())
        continue;  // a view without a contour has no silhouette to carve with
      carving.silhouette =
          perception::rasterizePolygons(it->second, view.camera.width, view.camera.height);
      input.silhouette_source.emplace_back("contour");
    } else {
      perception::SilhouetteOptions threshold = options.silhouette;
      threshold.method = perception::SilhouetteMethod::threshold;
      carving.silhouette = perception::extractSilhouette(view, threshold).mask;
      input.silhouette_source.emplace_back("threshold");
    }
    if (options.load_colour) input.colours.push_back(perception::loadColorImage(view.image));
    input.views.push_back(std::move(carving));
    input.dataset_index.push_back(v);
  }
  if (input.views.empty())
    throw perception::DatasetError(dataset.folder.string() + ": no view with a usable silhouette");
  return input;
}

}  // namespace srps::carving
