#pragma once

#include "perception/silhouette.hpp"

#include <cstddef>

namespace srps::carving {

// How much of a view's silhouette the model's projected silhouette (projectOccupancy) leaves
// uncovered. A view never carves inside its own silhouette, so whatever the visual hull lacks there
// the other views carved away: it is the part of this view's silhouette they contradict.
struct SilhouetteCoverage {
  std::size_t silhouette_pixels = 0;
  // Silhouette pixels with a 4-neighbour on the image that is background: the outline's length.
  std::size_t outline_pixels = 0;
  std::size_t uncovered_pixels = 0;  // silhouette pixels outside the model's silhouette

  // Mean width in pixels of the uncovered band along the outline (0 for an empty outline).
  // Cameras or contours that disagree by a pixel or two leave a band about that wide all along the
  // outline; a region the view claims and the others carve away (a hole its contour leaves
  // filled) makes it many times wider, whatever the object's size.
  double uncoveredBandPx() const;
};

// Throws CarvingError for masks of different sizes.
SilhouetteCoverage silhouetteCoverage(const perception::Mask& silhouette,
                                      const perception::Mask& model);

}  // namespace srps::carving
