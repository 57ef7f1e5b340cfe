#include "perception/silhouette.hpp"

#include "tests/perception/opencv_images.hpp"
#include "tests/support/test_data.hpp"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <numbers>
#include <random>

namespace srps::perception {
namespace {

namespace fs = std::filesystem;

using test::fromMat;
using test::iou;

TEST(Silhouette, ThresholdKeepsGreyValuesStrictlyAboveTheLevel) {
  // 0.19 × 255 = 48.45: grey 48 is background, 49 object (Matlab im2bw semantics).
  cv::Mat image(4, 4, CV_8UC3, cv::Scalar(48, 48, 48));
  image(cv::Rect(2, 0, 2, 4)).setTo(cv::Scalar(49, 49, 49));
  SilhouetteOptions plain;
  plain.dilate_px = plain.erode_px = 0;
  const Mask mask = thresholdSilhouette(fromMat(image), plain);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) EXPECT_EQ(mask.at(x, y), x >= 2) << x << "," << y;
  EXPECT_DOUBLE_EQ(mask.fraction(), 0.5);
}

TEST(Silhouette, MiddleburyRecipeClosesShadowsAndGrowsTheDiscByThreePixels) {
  const int radius = 60;
  cv::Mat image(240, 320, CV_8UC3, cv::Scalar(0, 0, 0));
  cv::circle(image, {160, 120}, radius, cv::Scalar(230, 230, 230), cv::FILLED);
  cv::circle(image, {150, 110}, 6, cv::Scalar(20, 20, 20), cv::FILLED);  // a dark shadow inside
  const Mask mask = thresholdSilhouette(fromMat(image));
  EXPECT_TRUE(mask.at(150, 110)) << "shadow not closed";
  // Dilating by 10 then eroding by 7 moves a convex boundary out by 3 px (±1 for the discrete
  // discs).
  const double area = mask.fraction() * 320 * 240;
  EXPECT_GT(area, std::numbers::pi * (radius + 2) * (radius + 2));
  EXPECT_LT(area, std::numbers::pi * (radius + 4) * (radius + 4));
  EXPECT_TRUE(assessSilhouette(mask).ok());
}

TEST(Silhouette, BackgroundSubtractionFindsAnObjectOnATexturedBackground) {
  std::mt19937 rng(1);
  cv::Mat background(200, 260, CV_8UC3);
  cv::randu(background, cv::Scalar(0, 0, 0), cv::Scalar(255, 255, 255));
  cv::GaussianBlur(background, background, cv::Size(9, 9), 3);
  cv::Mat image = background.clone();
  cv::Mat truth(image.size(), CV_8U, cv::Scalar(0));
  const std::vector<cv::Point> polygon{{60, 40}, {200, 60}, {180, 160}, {80, 150}};
  cv::fillConvexPoly(image, polygon, cv::Scalar(20, 200, 240));
  cv::fillConvexPoly(truth, polygon, cv::Scalar(255));
  SilhouetteOptions options;
  options.method = SilhouetteMethod::background_subtraction;
  options.threshold = 0.25;
  options.dilate_px = 3;
  options.erode_px = 3;
  const Mask mask = backgroundSilhouette(fromMat(image), fromMat(background), options);
  EXPECT_GT(iou(mask, truth), 0.97);

  cv::Mat small(10, 10, CV_8UC3, cv::Scalar(0, 0, 0));
  EXPECT_THROW(backgroundSilhouette(fromMat(image), fromMat(small), options), SilhouetteError);
}

TEST(Silhouette, GrabCutTightensTheGrownThresholdMask) {
  cv::Mat image(200, 260, CV_8UC3, cv::Scalar(10, 10, 10));
  cv::Mat truth(image.size(), CV_8U, cv::Scalar(0));
  cv::ellipse(image, {130, 100}, {70, 50}, 20, 0, 360, cv::Scalar(60, 180, 220), cv::FILLED);
  cv::ellipse(truth, {130, 100}, {70, 50}, 20, 0, 360, cv::Scalar(255), cv::FILLED);
  cv::Mat noise(image.size(), CV_8UC3);
  cv::randn(noise, cv::Scalar(0, 0, 0), cv::Scalar(4, 4, 4));
  image += noise;
  SilhouetteOptions options;
  options.dilate_px = 12;  // a deliberately loose seed
  options.erode_px = 4;
  const Mask seed = thresholdSilhouette(fromMat(image), options);
  const Mask refined = grabCutSilhouette(fromMat(image), options);
  EXPECT_GT(iou(refined, truth), 0.97);
  EXPECT_GT(iou(refined, truth), iou(seed, truth));

  // No object, or nothing but object: the seed is returned, no exception.
  const cv::Mat black(50, 50, CV_8UC3, cv::Scalar(0, 0, 0));
  EXPECT_EQ(grabCutSilhouette(fromMat(black)).fraction(), 0);
  const cv::Mat white(50, 50, CV_8UC3, cv::Scalar(255, 255, 255));
  EXPECT_EQ(grabCutSilhouette(fromMat(white)).fraction(), 1);
}

TEST(Silhouette, QualityFlagsEmptyBorderAndNearlyFull) {
  Mask mask{10, 10, std::vector<std::uint8_t>(100, 0)};
  EXPECT_EQ(assessSilhouette(mask).flags(), std::vector<std::string>{"empty"});
  mask.pixels[5 * 10 + 5] = 255;
  EXPECT_TRUE(assessSilhouette(mask).ok());
  mask.pixels[9 * 10 + 3] = 255;  // bottom row
  EXPECT_EQ(assessSilhouette(mask).flags(), std::vector<std::string>{"touches_border"});
  std::fill(mask.pixels.begin(), mask.pixels.end(), 255);
  EXPECT_EQ(assessSilhouette(mask).flags(),
            (std::vector<std::string>{"touches_border", "nearly_full"}));
}

TEST(Silhouette, GivenMasksAreReadAndCheckedAgainstTheCamera) {
  const fs::path dir = test::scratchDir("silhouette-given");
  cv::Mat m(6, 8, CV_8U, cv::Scalar(0));
  m(cv::Rect(2, 2, 3, 2)).setTo(200);
  cv::imwrite((dir / "a.png").string(), m);
  View view;
  view.image = dir / "image.png";
  view.mask = dir / "a.png";
  view.camera.width = 8;
  view.camera.height = 6;
  SilhouetteOptions options;
  options.method = SilhouetteMethod::given;
  const Silhouette s = extractSilhouette(view, options);
  EXPECT_DOUBLE_EQ(s.silhouette_fraction, 6.0 / 48.0);
  EXPECT_TRUE(s.mask.at(2, 2));
  EXPECT_FALSE(s.mask.at(1, 2));
  view.camera.width = 9;
  EXPECT_THROW(extractSilhouette(view, options), SilhouetteError);
  view.mask.reset();
  EXPECT_THROW(extractSilhouette(view, options), SilhouetteError);
  view.mask = dir / "missing.png";
  EXPECT_THROW(extractSilhouette(view, options), SilhouetteError);
  options.method = SilhouetteMethod::threshold;
  EXPECT_THROW(extractSilhouette(view, options), SilhouetteError);  // image.png does not exist
  fs::remove_all(dir);
}

// Real data: the dino's tight box (its README.txt) against the Middlebury recipe's silhouettes.
TEST(Silhouette, DinoRingBoxCentreIsInsideEveryGoodSilhouetteAndTheSilhouetteInsideTheBox) {
  const auto data = test::sharedDataDir();
  SRPS_REQUIRE_DATA(data, "shared data folder");
  const fs::path folder = *data / "middlebury_dinoRing";
  SRPS_REQUIRE_DATA(fs::is_directory(folder) ? std::optional<fs::path>(folder) : std::nullopt,
                    folder.string());
  const MultiViewDataset dataset = loadDataset(folder);
  const Eigen::Vector3d lo(-0.021897, 0.021126, -0.017845), hi(0.050897, 0.108227, 0.055495);
  int good = 0;
  for (const View& view : dataset.views) {
    if (!view.good_silhouette) continue;
    ++good;
    const Silhouette s = extractSilhouette(view);
    EXPECT_FALSE(s.quality.empty) << view.image;
    EXPECT_FALSE(s.quality.nearly_full) << view.image;
    const auto centre = view.camera.project((lo + hi) / 2);
    ASSERT_TRUE(centre);
    EXPECT_TRUE(s.mask.at(static_cast<int>(std::lround(centre->x())),
                          static_cast<int>(std::lround(centre->y()))))
        << view.image << ": box centre " << centre->transpose() << " outside the silhouette";
    // The box is tight, so object pixels lie inside the convex hull of its projected corners
    // (grown by the recipe's 3 px and a little calibration slack).
    std::vector<cv::Point2f> corners, hull;
    for (int i = 0; i < 8; ++i) {
      const auto p = view.camera.project(Eigen::Vector3d(
          i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z()));
      ASSERT_TRUE(p);
      corners.emplace_back(static_cast<float>(p->x()), static_cast<float>(p->y()));
    }
    cv::convexHull(corners, hull);
    long outside = 0, total = 0;
    for (int y = 0; y < s.mask.height; ++y)
      for (int x = 0; x < s.mask.width; ++x) {
        if (!s.mask.at(x, y)) continue;
        ++total;
        outside += cv::pointPolygonTest(
                       hull, cv::Point2f(static_cast<float>(x), static_cast<float>(y)), true) < -6;
      }
    EXPECT_LT(static_cast<double>(outside), 0.001 * static_cast<double>(total))
        << view.image << ": " << outside << " of " << total
        << " silhouette pixels outside the projected box";
  }
  EXPECT_EQ(good, 43);
}

}  // namespace
}  // namespace srps::perception
