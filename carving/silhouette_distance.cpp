#include "carving/silhouette_distance.hpp"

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

// In place, for two tables at once: every pixel's chessboard distance to the nearest pixel of its
// table holding 0, saturated at SilhouetteDistanceMap::kMaxDistance. The two raster passes of the
// 3 × 3 chamfer (exact for this metric), each split into the neighbour row's three pixels, which
// vectorise, and the running scan along the row, whose dependency chain the second table shares.
// Pixels beyond the table are no sources: they are off the image, or beyond the frame of
// background pixels kept around the silhouette.
void chessboardDistance(std::uint8_t* a, std::uint8_t* b, int w, int h) {
  static constexpr int kMax = SilhouetteDistanceMap::kMaxDistance;
  const auto step = [](std::uint8_t v) { return static_cast<std::uint8_t>(std::min(v + 1, kMax)); };
  const auto fromRow = [&](std::uint8_t* d, int y, int neighbour_row) {
    std::uint8_t* row = &d[static_cast<std::size_t>(y) * w];
    const std::uint8_t* near = &d[static_cast<std::size_t>(neighbour_row) * w];
    row[0] = std::min(row[0], step(w > 1 ? std::min(near[0], near[1]) : near[0]));
    for (int x = 1; x + 1 < w; ++x)
      row[x] = std::min(row[x], step(std::min({near[x - 1], near[x], near[x + 1]})));
    if (w > 1) row[w - 1] = std::min(row[w - 1], step(std::min(near[w - 2], near[w - 1])));
  };
  for (int y = 0; y < h; ++y) {
    if (y > 0) {
      fromRow(a, y, y - 1);
      fromRow(b, y, y - 1);
    }
    std::uint8_t* ra = &a[static_cast<std::size_t>(y) * w];
    std::uint8_t* rb = &b[static_cast<std::size_t>(y) * w];
    for (int x = 1; x < w; ++x) {
      ra[x] = std::min(ra[x], step(ra[x - 1]));
      rb[x] = std::min(rb[x], step(rb[x - 1]));
    }
  }
  for (int y = h - 1; y >= 0; --y) {
    if (y + 1 < h) {
      fromRow(a, y, y + 1);
      fromRow(b, y, y + 1);
    }
    std::uint8_t* ra = &a[static_cast<std::size_t>(y) * w];
    std::uint8_t* rb = &b[static_cast<std::size_t>(y) * w];
    for (int x = w - 2; x >= 0; --x) {
      ra[x] = std::min(ra[x], step(ra[x + 1]));
      rb[x] = std::min(rb[x], step(rb[x + 1]));
    }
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

  // Neither table is zeroed first: every entry is written before it is read, and at carving
  // sizes the zeroing and its page faults cost as much as the distances.
  const std::size_t size = static_cast<std::size_t>(tw_) * th;
  distance_.reset(new std::uint8_t[size]);
  const std::unique_ptr<std::uint8_t[]> to_object(new std::uint8_t[size]);
  std::uint8_t* to_background = distance_.get();
  for (int y = 0; y < th; ++y) {
    const std::uint8_t* row = &mask.pixels[static_cast<std::size_t>(y + ty0_) * width_ + tx0_];
    std::uint8_t* b = &to_background[static_cast<std::size_t>(y) * tw_];
    std::uint8_t* o = &to_object[static_cast<std::size_t>(y) * tw_];
    for (int x = 0; x < tw_; ++x) {
      b[x] = row[x] != 0 ? kMaxDistance : 0;
      o[x] = row[x] != 0 ? 0 : kMaxDistance;
    }
  }
  chessboardDistance(to_background, to_object.get(), tw_, th);
  // Signed, in place: object pixels keep their distance to the background.
  for (std::size_t p = 0; p < size; ++p)
    if (to_background[p] == 0) to_background[p] = static_cast<std::uint8_t>(-to_object[p]);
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
