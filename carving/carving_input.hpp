#pragma once

#include "carving/visual_hull.hpp"
#include "perception/multiview_dataset.hpp"
#include "perception/silhouette.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace srps::carving {

struct CarvingInputOptions {
  // Views the data set marks as bad silhouettes (Middlebury's good list) are left out.
  bool good_views_only = true;
  perception::SilhouetteOptions silhouette;  // threshold recipe when a view has no mask
  bool load_colour = false;                  // also read each view's image for voxel colours
};

struct CarvingInput {
  std::vector<CarvingView> views;
  std::vector<std::size_t> dataset_index;      // view of the data set each carving view comes from
  std::vector<std::string> silhouette_source;  // "mask", "contour", "threshold"
  std::vector<std::size_t> backdrop_cleared_px;  // contour pixels the photograph shows as backdrop
  std::vector<perception::ColorImage> colours;   // parallel to views when load_colour, else empty
};

// The silhouette of each view: its mask file when it has one, else the data set's polygon
// contours (*contour.txt, see perception/contour_masks.hpp) when the folder has them, cleared
// where the photograph shows the backdrop unless options.silhouette says not, else the threshold
// recipe on the image. Throws DatasetError / SilhouetteError naming the file.
CarvingInput prepareCarvingInput(const perception::MultiViewDataset& dataset,
                                 const CarvingInputOptions& options = {});

}  // namespace srps::carving
