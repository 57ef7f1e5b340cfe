#pragma once

#include "perception/silhouette.hpp"

#include <cstdint>
#include <memory>

namespace srps::carving {

// A silhouette as a signed chessboard distance map, for classifying image rectangles with one
// memory access: an object pixel holds its distance to the nearest background pixel (≥ 1), a
// background pixel minus its distance to the nearest object pixel (≤ −1), both saturated at
// kMaxDistance. Only the silhouette's bounding rectangle grown by one pixel is stored (every pixel
// around it is background); pixels off the image are neither object nor background, so they never
// shorten a distance. One byte per stored pixel keeps a carve's tables in cache, which an integral
// image (four 32-bit reads per rectangle) does not.
class SilhouetteDistanceMap {
 public:
  static constexpr int kMaxDistance = 127;

  explicit SilhouetteDistanceMap(const perception::Mask& mask);

  enum class Cover { inside, outside, partial };

  // Pixels [x0, x1] × [y0, y1] (inclusive; x0 ≤ x1, y0 ≤ y1): all object or off the image →
  // inside; all background and on the image → outside; otherwise partial. Decided from the
  // distance at the middle pixel, so partial also when the square of the rectangle's half-size
  // around it is mixed, when that half-size reaches kMaxDistance, or when the middle pixel lies
  // beyond the stored frame of a rectangle that meets the silhouette's bounding box. Never wrong;
  // a partial node is only split further.
  Cover classify(int x0, int y0, int x1, int y1) const;

  // Whether pixel (x, y) of the image is object; false off the image.
  bool object(int x, int y) const {
    if (x < tx0_ || y < ty0_ || x > tx1_ || y > ty1_) return false;
    return static_cast<std::int8_t>(distance_[index(x, y)]) > 0;
  }

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(y - ty0_) * static_cast<std::size_t>(tw_) +
           static_cast<std::size_t>(x - tx0_);
  }

  int width_ = 0, height_ = 0;
  int tx0_ = 0, ty0_ = 0, tx1_ = -1, ty1_ = -1, tw_ = 0;  // stored rectangle, inclusive
  int ox0_ = 0, oy0_ = 0, ox1_ = -1, oy1_ = -1;           // the silhouette's bounding rectangle
  std::unique_ptr<std::uint8_t[]> distance_;              // signed distances, two's complement
};

}  // namespace srps::carving
