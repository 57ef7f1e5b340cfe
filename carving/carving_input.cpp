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
    auto silhouette = perception::datasetSilhouette(dataset, v, contours, options.silhouette);
    if (!silhouette) continue;  // a view without a contour has no silhouette to carve with
    input.silhouette_source.push_back(silhouette->source);
    input.backdrop_cleared_px.push_back(silhouette->backdrop_cleared_px);
    CarvingView carving{view.camera, std::move(silhouette->silhouette.mask)};
    if (options.load_colour) input.colours.push_back(perception::loadColorImage(view.image));
    input.views.push_back(std::move(carving));
    input.dataset_index.push_back(v);
  }
  if (input.views.empty())
    throw perception::DatasetError(dataset.folder.string() + ": no view with a usable silhouette");
  return input;
}

}  // namespace srps::carving
