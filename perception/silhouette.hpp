#pragma once

#include "modeling/error.hpp"

#include "perception/image.hpp"
#include "perception/multiview_dataset.hpp"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace srps::perception {

// A binary image, row-major, one byte per pixel: 0 background, 255 object.
struct Mask {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;

  bool empty() const { return width == 0 || height == 0; }
  // Whether pixel (x, y) is object; false outside the image.
  bool at(int x, int y) const {
    return x >= 0 && y >= 0 && x < width && y < height &&
           pixels[static_cast<std::size_t>(y) * width + x] != 0;
  }
  double fraction() const;  // share of object pixels, 0 for an empty mask
};

// Unreadable images or masks, or inputs of different sizes; the message names the file.
class SilhouetteError : public Error {
 public:
  using Error::Error;
};

enum class SilhouetteMethod {
  threshold,               // grey value above a threshold, then morphology (Middlebury's recipe)
  background_subtraction,  // colour distance to a background image above a threshold, then
                           // morphology
  grabcut,                 // cv::grabCut started from the threshold mask
  given,                   // the view's mask file
};

struct SilhouetteOptions {
  SilhouetteMethod method = SilhouetteMethod::threshold;
  // Middlebury dino README: "thresholded at 0.19 (where color values range from 0 to 1), dilated by
  // 10 pixels, eroded by 7 pixels". The dilation first closes the dark shadows inside the object;
  // the net 3 px growth keeps the visual hull conservative.
  double threshold =
      0.19;  // grey value (0..1) for threshold, colour distance (0..1) for background
  int dilate_px = 10;
  int erode_px = 7;
  std::optional<std::filesystem::path> background;  // required for background_subtraction
  int grabcut_iterations = 3;
  int grabcut_band_px = 15;  // pixels this far outside the threshold mask are certainly background
  // Polygon contours (a data set's *contour.txt) are cleared where the view's photograph shows the
  // backdrop inside them (perception/detail/backdrop_clearing.hpp): the holes and loose edges the
  // polygon format cannot express.
  bool clear_contour_backdrop = true;
  // Quality flags: a mask covering more than this share of the image is suspicious.
  double nearly_full_fraction = 0.9;
};

struct SilhouetteQuality {
  bool empty = false;           // no object pixel
  bool touches_border = false;  // object pixels on the image's outermost rows or columns
  bool nearly_full = false;     // more than nearly_full_fraction of the image
  bool not_good = false;        // the data set's good-silhouette list leaves this view out

  bool ok() const { return !empty && !touches_border && !nearly_full && !not_good; }
  std::vector<std::string> flags() const;  // "empty", "touches_border", "nearly_full", "not_good"
};

struct Silhouette {
  Mask mask;
  double silhouette_fraction = 0;
  SilhouetteQuality quality;
};

// Reads the view's image (or mask, for `given`) and computes its silhouette. Throws
// SilhouetteError when a file cannot be read, sizes disagree or a needed input is missing.
Silhouette extractSilhouette(const View& view, const SilhouetteOptions& options = {});

// The individual steps, for callers that already hold the pixels (see perception/image.hpp).
ColorImage loadColorImage(const std::filesystem::path& file);
Mask loadMask(const std::filesystem::path& file);  // any non-zero pixel is object
Mask thresholdSilhouette(const ColorImage& image, const SilhouetteOptions& options = {});
Mask backgroundSilhouette(const ColorImage& image, const ColorImage& background,
                          const SilhouetteOptions& options = {});
Mask grabCutSilhouette(const ColorImage& image, const SilhouetteOptions& options = {});
SilhouetteQuality assessSilhouette(const Mask& mask, const SilhouetteOptions& options = {});

}  // namespace srps::perception
