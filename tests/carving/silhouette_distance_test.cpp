#include "carving/detail/silhouette_distance.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace srps::carving {
namespace {

using Cover = SilhouetteDistanceMap::Cover;

// Random discs and boxes, some cut by the image border, on a background.
perception::Mask randomMask(std::mt19937& random, int width, int height) {
  perception::Mask mask;
  mask.width = width;
  mask.height = height;
  mask.pixels.assign(static_cast<std::size_t>(width) * height, 0);
  std::uniform_int_distribution<int> x(-10, width + 10), y(-10, height + 10), size(1, 40);
  std::uniform_int_distribution<int> kind(0, 1);
  for (int blob = 0; blob < 6; ++blob) {
    const int cx = x(random), cy = y(random), r = size(random);
    const bool disc = kind(random) == 0;
    for (int py = 0; py < height; ++py)
      for (int px = 0; px < width; ++px) {
        const int dx = px - cx, dy = py - cy;
        if (disc ? dx * dx + dy * dy <= r * r : std::abs(dx) <= r && std::abs(dy) <= r / 2)
          mask.pixels[static_cast<std::size_t>(py) * width + px] = 255;
      }
  }
  return mask;
}

struct Counted {
  long object = 0, pixels = 0;
  bool on_image = true;
};

Counted count(const perception::Mask& mask, int x0, int y0, int x1, int y1) {
  Counted c;
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      if (x < 0 || y < 0 || x >= mask.width || y >= mask.height) {
        c.on_image = false;
        continue;
      }
      ++c.pixels;
      c.object += mask.at(x, y);
    }
  return c;
}

TEST(SilhouetteDistanceMap, ObjectPixelsAreTheMasks) {
  std::mt19937 random(7);
  for (int trial = 0; trial < 20; ++trial) {
    const perception::Mask mask = randomMask(random, 97, 61);
    const SilhouetteDistanceMap map(mask);
    for (int y = -2; y < mask.height + 2; ++y)
      for (int x = -2; x < mask.width + 2; ++x) ASSERT_EQ(map.object(x, y), mask.at(x, y));
  }
}

// The silhouette's bounding box grown by one pixel: where the map keeps distances.
struct Frame {
  int x0, y0, x1, y1;
  bool holds(int x, int y) const { return x >= x0 && y >= y0 && x <= x1 && y <= y1; }
};

Frame frameOf(const perception::Mask& mask) {
  Frame f{mask.width, mask.height, -1, -1};
  for (int y = 0; y < mask.height; ++y)
    for (int x = 0; x < mask.width; ++x)
      if (mask.at(x, y))
        f = {std::min(f.x0, x), std::min(f.y0, y), std::max(f.x1, x), std::max(f.y1, y)};
  return {f.x0 - 1, f.y0 - 1, f.x1 + 1, f.y1 + 1};
}

// Never wrong against a pixel count, and decided whenever the square of the rectangle's half-size
// around its middle pixel is all one class and that pixel is in the stored frame (what exact
// chessboard distances allow).
TEST(SilhouetteDistanceMap, ClassifiesRectanglesLikeAPixelCount) {
  std::mt19937 random(11);
  std::size_t decided = 0, tested = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const perception::Mask mask = randomMask(random, 120, 90);
    const SilhouetteDistanceMap map(mask);
    const Frame frame = frameOf(mask);
    std::uniform_int_distribution<int> x(-15, mask.width + 5), y(-15, mask.height + 5),
        extent(0, 30);
    for (int r = 0; r < 2000; ++r) {
      const int x0 = x(random), y0 = y(random);
      const int x1 = x0 + extent(random), y1 = y0 + extent(random);
      const Counted c = count(mask, x0, y0, x1, y1);
      const Cover cover = map.classify(x0, y0, x1, y1);
      ++tested;
      if (cover == Cover::inside) {
        ASSERT_EQ(c.object, c.pixels) << x0 << " " << y0 << " " << x1 << " " << y1;
      } else if (cover == Cover::outside) {
        ASSERT_EQ(c.object, 0) << x0 << " " << y0 << " " << x1 << " " << y1;
        ASSERT_TRUE(c.on_image);
      }
      decided += cover != Cover::partial;
      // The square around the middle pixel of the on-image part.
      const int cx0 = std::max(x0, 0), cy0 = std::max(y0, 0);
      const int cx1 = std::min(x1, mask.width - 1), cy1 = std::min(y1, mask.height - 1);
      if (cx0 > cx1 || cy0 > cy1) {
        EXPECT_EQ(cover, Cover::inside);
        continue;
      }
      const int mx = cx0 + (cx1 - cx0) / 2, my = cy0 + (cy1 - cy0) / 2;
      const int half = std::max(cx1 - mx, cy1 - my);
      const Counted square = count(mask, mx - half, my - half, mx + half, my + half);
      if (!frame.holds(mx, my)) continue;
      if (square.object == square.pixels && square.object > 0) {
        EXPECT_EQ(cover, Cover::inside) << x0 << " " << y0 << " " << x1 << " " << y1;
      }
      if (square.object == 0 && c.on_image && square.on_image) {
        EXPECT_EQ(cover, Cover::outside) << x0 << " " << y0 << " " << x1 << " " << y1;
      }
    }
  }
  EXPECT_GT(decided, tested / 4);  // random rectangles of up to 31 pixels over six blobs
}

TEST(SilhouetteDistanceMap, SinglePixelsAreAlwaysDecided) {
  std::mt19937 random(3);
  const perception::Mask mask = randomMask(random, 64, 48);
  const SilhouetteDistanceMap map(mask);
  for (int y = 0; y < mask.height; ++y)
    for (int x = 0; x < mask.width; ++x)
      ASSERT_EQ(map.classify(x, y, x, y), mask.at(x, y) ? Cover::inside : Cover::outside);
}

TEST(SilhouetteDistanceMap, EmptyAndFullMasks) {
  perception::Mask mask;
  mask.width = 20;
  mask.height = 10;
  mask.pixels.assign(200, 0);
  const SilhouetteDistanceMap empty(mask);
  EXPECT_EQ(empty.classify(0, 0, 19, 9), Cover::outside);
  EXPECT_EQ(empty.classify(-1, 0, 19, 9), Cover::partial);  // part of it off the image
  EXPECT_EQ(empty.classify(30, 0, 40, 9), Cover::inside);   // all off the image: cannot carve
  mask.pixels.assign(200, 1);
  const SilhouetteDistanceMap full(mask);
  EXPECT_EQ(full.classify(-5, -5, 25, 15), Cover::inside);
  EXPECT_TRUE(full.object(19, 9));
  EXPECT_FALSE(full.object(20, 9));
}

}  // namespace
}  // namespace srps::carving
