#include "perception/detail/backdrop_clearing.hpp"

#include "tests/perception/opencv_images.hpp"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <random>

namespace srps::perception {
namespace {

// A scene drawn by OpenCV: a light, textured backdrop (marble-like noise and darker veins) and a
// dark, noisy object drawn where `object` is set.
ColorImage scene(const cv::Mat& object, std::uint64_t seed) {
  cv::Mat image(object.size(), CV_8UC3);
  std::mt19937_64 random(seed);
  std::normal_distribution<double> noise(0.0, 6.0);
  for (int y = 0; y < image.rows; ++y)
    for (int x = 0; x < image.cols; ++x) {
      const bool is_object = object.at<std::uint8_t>(y, x) != 0;
      const double base = is_object ? 45 : 205;
      cv::Vec3b& p = image.at<cv::Vec3b>(y, x);
      for (int c = 0; c < 3; ++c)
        p[c] = cv::saturate_cast<std::uint8_t>(base + (is_object ? 8 * (c == 1) : -4 * c) +
                                               noise(random));
    }
  cv::Mat veins(object.size(), CV_8U, cv::Scalar(0));
  cv::line(veins, {0, 40}, {object.cols, 260}, cv::Scalar(255), 2);
  cv::line(veins, {120, 0}, {300, object.rows}, cv::Scalar(255), 1);
  image.setTo(cv::Scalar(170, 168, 172), veins & (object == 0));
  return test::fromMat(image);
}

using test::iou;
const auto toMask = test::maskFromMat;

// A ring seen from above: the polygon contour (no holes, drawn 6 px loose) covers the backdrop in
// the middle and along the outline; clearing recovers the ring. (A band narrower than the opening's
// disc, 5 px, would stay: it cannot be told from a highlight by its size.)
TEST(BackdropClearing, ClearsTheHoleAndTheLooseEdgeOfARing) {
  cv::Mat ring(400, 400, CV_8U, cv::Scalar(0));
  cv::circle(ring, {200, 200}, 90, cv::Scalar(255), cv::FILLED);
  cv::circle(ring, {200, 200}, 35, cv::Scalar(0), cv::FILLED);
  cv::Mat contour(400, 400, CV_8U, cv::Scalar(0));
  cv::circle(contour, {200, 200}, 96, cv::Scalar(255), cv::FILLED);
  const ColorImage photo = scene(ring, 7);

  const BackdropClearing cleared = clearBackdrop(toMask(contour), photo);
  EXPECT_LT(iou(toMask(contour), ring), 0.85);
  EXPECT_GT(iou(cleared.mask, ring), 0.975);
  EXPECT_FALSE(cleared.mask.at(200, 200));       // the hole
  EXPECT_FALSE(cleared.mask.at(200, 200 + 94));  // the loose edge
  EXPECT_TRUE(cleared.mask.at(200, 200 + 60));   // the ring itself
  // Only pixels of the contour are cleared, and about the hole and the band's area.
  const double hole_and_band = CV_PI * (35 * 35 + 96 * 96 - 90 * 90);
  EXPECT_NEAR(static_cast<double>(cleared.cleared_pixels), hole_and_band, 0.08 * hole_and_band);
  for (std::size_t p = 0; p < cleared.mask.pixels.size(); ++p) {
    if (cleared.mask.pixels[p]) {
      ASSERT_NE(contour.data[p], 0);
    }
  }
}

// Specular highlights on a dark object have the backdrop's colour but are small: the opening keeps
// them, so the silhouette loses no object.
TEST(BackdropClearing, KeepsSmallHighlightsOnTheObject) {
  cv::Mat disc(300, 300, CV_8U, cv::Scalar(0));
  cv::circle(disc, {150, 150}, 100, cv::Scalar(255), cv::FILLED);
  ColorImage photo = scene(disc, 11);
  const std::vector<cv::Point> highlights = {{120, 130}, {170, 160}, {150, 100}, {110, 190}};
  for (const cv::Point& h : highlights)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        std::uint8_t* p = photo.pixel(h.x + dx, h.y + dy);
        p[0] = 205, p[1] = 201, p[2] = 197;
      }
  const BackdropClearing cleared = clearBackdrop(toMask(disc), photo);
  for (const cv::Point& h : highlights) EXPECT_TRUE(cleared.mask.at(h.x, h.y)) << h;
  EXPECT_LT(cleared.cleared_pixels, 20u);
}

TEST(BackdropClearing, AnImageOfAnotherSizeIsAnError) {
  cv::Mat disc(100, 100, CV_8U, cv::Scalar(0));
  cv::circle(disc, {50, 50}, 30, cv::Scalar(255), cv::FILLED);
  EXPECT_THROW(clearBackdrop(toMask(disc), ColorImage(120, 100)), SilhouetteError);
}

}  // namespace
}  // namespace srps::perception
