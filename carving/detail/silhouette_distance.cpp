#include "carving/detail/silhouette_distance.hpp"

#include <algorithm>
#include <cstring>
#include <memory>

namespace srps::carving {

namespace {

std::uint64_t wordAt(const std::uint8_t* p) {
  std::uint64_t w;
  std::memcpy(&w, p, sizeof w);
  return w;
}

// Mask rows are mostly background: skip them eight pixels at a time.
const std::uint8_t* firstNonZero(const std::uint8_t* p, const std::uint8_t* end) {
  while (end - p >= 8 && wordAt(p) == 0) p += 8;
  while (p != end && *p == 0) ++p;
  return p;
}

const std::uint8_t* lastNonZero(const std::uint8_t* first, const std::uint8_t* end) {
  const std::uint8_t* last = end - 1;
  while (last - 8 >= first && wordAt(last - 7) == 0) last -= 8;
  while (*last == 0) --last;
  return last;
}

// The neighbour row's three pixels above or below each pixel of `row`, + 1: a loop that
// vectorises. Values never exceed where they started (at most kMaxDistance − 1) without clamping:
// a step adds one to a neighbour's value, and the minimum with the pixel's own keeps the smaller.
void fromNeighbourRow(std::uint8_t* __restrict row, const std::uint8_t* __restrict near, int w) {
  row[0] = std::min<std::uint8_t>(row[0], (w > 1 ? std::min(near[0], near[1]) : near[0]) + 1);
  for (int x = 1; x + 1 < w; ++x) {
    const std::uint8_t m = std::min(std::min(near[x - 1], near[x]), near[x + 1]);
    row[x] = std::min<std::uint8_t>(row[x], static_cast<std::uint8_t>(m + 1));
  }
  if (w > 1)
    row[w - 1] = std::min<std::uint8_t>(row[w - 1], std::min(near[w - 2], near[w - 1]) + 1);
}

// The running scan along a row, left to right or right to left.
void alongRow(std::uint8_t* d, int w, bool rightwards) {
  if (rightwards) {
    std::uint8_t previous = d[0];
    for (int x = 1; x < w; ++x)
      previous = d[x] = std::min<std::uint8_t>(d[x], static_cast<std::uint8_t>(previous + 1));
  } else {
    std::uint8_t previous = d[w - 1];
    for (int x = w - 2; x >= 0; --x)
      previous = d[x] = std::min<std::uint8_t>(d[x], static_cast<std::uint8_t>(previous + 1));
  }
}

// In place: every pixel's chessboard distance to the nearest pixel holding 0, saturated where it
// started: the two raster passes of the 3 × 3 chamfer (exact for this metric), each split into
// the neighbour row's three pixels and the running scan along the row. Pixels beyond the table are
// no sources.
void chessboardDistance(std::uint8_t* d, int w, int h) {
  const auto row = [d, w](int y) { return d + static_cast<std::size_t>(y) * w; };
  for (int y = 0; y < h; ++y) {
    if (y > 0) fromNeighbourRow(row(y), row(y - 1), w);
    alongRow(row(y), w, true);
  }
  for (int y = h - 1; y >= 0; --y) {
    if (y + 1 < h) fromNeighbourRow(row(y), row(y + 1), w);
    alongRow(row(y), w, false);
  }
}

// One row of the table from the mask rows above, at and below it (the same row where the table
// ends; any non-zero pixel is object): 0 where the pixel has an 8-neighbour of the other class,
// `far` elsewhere. Neighbours beyond the table do not count (off the image, or background beyond
// the frame, where the frame pixel itself is background).
void markBoundary(const std::uint8_t* up, const std::uint8_t* r, const std::uint8_t* down, int w,
                  std::uint8_t far, std::uint8_t* __restrict out, std::uint8_t* __restrict any3,
                  std::uint8_t* __restrict all3) {
  // Column x at any3[x + 1]; the columns beyond either end are neutral (no object for "any",
  // object for "all"), so that the loop below has no edge cases.
  any3[0] = any3[w + 1] = 0;
  all3[0] = all3[w + 1] = 1;
  for (int x = 0; x < w; ++x) {
    const std::uint8_t u = up[x] != 0, c = r[x] != 0, d = down[x] != 0;
    any3[x + 1] = static_cast<std::uint8_t>(u | c | d);
    all3[x + 1] = static_cast<std::uint8_t>(u & c & d);
  }
  for (int x = 0; x < w; ++x) {
    const std::uint8_t any = static_cast<std::uint8_t>(any3[x] | any3[x + 1] | any3[x + 2]);
    const std::uint8_t all = static_cast<std::uint8_t>(all3[x] & all3[x + 1] & all3[x + 2]);
    // Mixed: an object pixel with a background neighbour, or a background pixel with an object one.
    const std::uint8_t mixed = static_cast<std::uint8_t>(r[x] != 0 ? all ^ 1 : any);
    out[x] = static_cast<std::uint8_t>(mixed ? 0 : far);
  }
}

}  // namespace

SilhouetteDistanceMap::SilhouetteDistanceMap(const perception::Mask& mask)
    : width_(mask.width), height_(mask.height) {
  ox0_ = width_;
  oy0_ = height_;
  for (int y = 0; y < height_; ++y) {
    const std::uint8_t* row = &mask.pixels[static_cast<std::size_t>(y) * width_];
    const std::uint8_t* end = row + width_;
    const std::uint8_t* first = firstNonZero(row, end);
    if (first == end) continue;
    ox0_ = std::min(ox0_, static_cast<int>(first - row));
    ox1_ = std::max(ox1_, static_cast<int>(lastNonZero(first, end) - row));
    oy0_ = std::min(oy0_, y);
    oy1_ = y;
  }
  if (ox1_ < 0) return;  // no object pixel: nothing stored
  // One pixel of background around the silhouette, where the image has it, so that every object
  // pixel's nearest background pixel is inside the table.
  tx0_ = std::max(ox0_ - 1, 0);
  ty0_ = std::max(oy0_ - 1, 0);
  tx1_ = std::min(ox1_ + 1, width_ - 1);
  ty1_ = std::min(oy1_ + 1, height_ - 1);
  tw_ = tx1_ - tx0_ + 1;
  const int th = ty1_ - ty0_ + 1;

  // A pixel's distance to the other class is one more than its distance to the nearest pixel
  // that has an 8-neighbour of the other class: the pixel before the nearest other-class pixel on a
  // shortest path is such a pixel, and no pixel of that kind is nearer than one less. So one
  // distance transform from those boundary pixels serves both classes. The table is not zeroed
  // first: every entry is written before it is read, and at carving sizes zeroing and its page
  // faults cost as much as the distances.
  const std::size_t size = static_cast<std::size_t>(tw_) * th;
  const auto maskRow = [&](int y) {
    return &mask.pixels[static_cast<std::size_t>(y + ty0_) * width_ +
                        static_cast<std::size_t>(tx0_)];
  };
  distance_.reset(new std::uint8_t[size]);
  std::uint8_t* d = distance_.get();
  std::vector<std::uint8_t> any3(static_cast<std::size_t>(tw_) + 2), all3(any3.size());
  for (int y = 0; y < th; ++y)
    markBoundary(maskRow(y > 0 ? y - 1 : y), maskRow(y), maskRow(y + 1 < th ? y + 1 : y), tw_,
                 kMaxDistance - 1, d + static_cast<std::size_t>(y) * tw_, any3.data(), all3.data());
  chessboardDistance(d, tw_, th);
  for (int y = 0; y < th; ++y) {
    const std::uint8_t* object = maskRow(y);
    std::uint8_t* row = d + static_cast<std::size_t>(y) * tw_;
    for (int x = 0; x < tw_; ++x) {
      const int to_other = row[x] + 1;
      row[x] = static_cast<std::uint8_t>(object[x] != 0 ? to_other : -to_other);
    }
  }
}

SilhouetteDistanceMap::Cover SilhouetteDistanceMap::classify(int x0, int y0, int x1, int y1) const {
  const int cx0 = std::max(x0, 0), cy0 = std::max(y0, 0);
  const int cx1 = std::min(x1, width_ - 1), cy1 = std::min(y1, height_ - 1);
  if (cx0 > cx1 || cy0 > cy1) return Cover::inside;  // entirely off the image: cannot carve
  const bool on_image = cx0 == x0 && cy0 == y0 && cx1 == x1 && cy1 == y1;
  const bool misses_object = ox1_ < 0 || cx1 < ox0_ || cx0 > ox1_ || cy1 < oy0_ || cy0 > oy1_;
  if (misses_object) return on_image ? Cover::outside : Cover::partial;
  // The square of half-size r around the middle pixel holds the (clipped) rectangle.
  const int mx = cx0 + (cx1 - cx0) / 2, my = cy0 + (cy1 - cy0) / 2;
  const int r = std::max(cx1 - mx, cy1 - my);
  if (mx < tx0_ || my < ty0_ || mx > tx1_ || my > ty1_) return Cover::partial;
  const int v = static_cast<std::int8_t>(distance_[index(mx, my)]);
  if (v > 0 && r < v) return Cover::inside;
  if (v < 0 && r < -v && on_image) return Cover::outside;
  return Cover::partial;
}

}  // namespace srps::carving
