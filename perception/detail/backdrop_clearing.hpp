#pragma once

#include "perception/image.hpp"
#include "perception/silhouette.hpp"

#include <cstddef>

namespace srps::perception {

// A polygon silhouette cannot hold a hole, and a contour drawn a pixel or two loose takes in the
// backdrop along the outline. The photograph shows both: where the backdrop is seen through a loop
// of the object, or beside a limb, the pixels inside the polygon have the backdrop's colour. Each
// is cleared when its colour is near a model of the backdrop (sampled in a band just outside the
// outline) and nearer to it than to a model of the object (a band just inside). Regions narrower
// than the opening are kept: a specular highlight or a noisy pixel must not punch a hole, because a
// silhouette that is too small carves away real object.
struct BackdropClearingOptions {
  int band_gap_px = 5;     // the bands start this far from the outline, where colours blend
  int band_width_px = 15;  // and are this wide
  // Mahalanobis distance (in CIE Lab) of a pixel to the backdrop's colour model, at most.
  double max_backdrop_distance = 3.0;
  int opening_radius_px = 2;          // cleared regions must hold a disc of this radius
  std::size_t min_band_pixels = 200;  // fewer samples in either band: nothing is cleared
};

struct BackdropClearing {
  Mask mask;
  std::size_t cleared_pixels = 0;
};

// Throws SilhouetteError when the image and the silhouette differ in size.
BackdropClearing clearBackdrop(const Mask& silhouette, const ColorImage& image,
                               const BackdropClearingOptions& options = {});

}  // namespace srps::perception
