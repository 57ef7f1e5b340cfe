#include "carving/detail/silhouette_coverage.hpp"

#include "carving/detail/model_silhouette.hpp"
#include "carving/visual_hull.hpp"
#include "modeling/geometry/primitive_meshes.hpp"
#include "tests/carving/synthetic_views.hpp"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>

namespace srps::carving {
namespace {

// Pixels [x0, x1) × [y0, y1) set in an otherwise empty mask.
perception::Mask rectangle(int width, int height, int x0, int y0, int x1, int y1) {
  perception::Mask mask{width, height, std::vector<std::uint8_t>(width * height, 0)};
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) mask.pixels[static_cast<std::size_t>(y) * width + x] = 255;
  return mask;
}

TEST(SilhouetteCoverage, CountsTheOutlineAndWhatTheModelLeavesUncovered) {
  const perception::Mask silhouette = rectangle(100, 60, 10, 10, 50, 30);
  // A 40 × 20 rectangle: 2 · (40 + 20) − 4 pixels touch the background.
  const SilhouetteCoverage full = silhouetteCoverage(silhouette, silhouette);
  EXPECT_EQ(full.silhouette_pixels, 800u);
  EXPECT_EQ(full.outline_pixels, 116u);
  EXPECT_EQ(full.uncovered_pixels, 0u);
  EXPECT_EQ(full.uncoveredBandPx(), 0.0);
  // The model lacks a strip 3 px wide along the right side.
  const SilhouetteCoverage strip =
      silhouetteCoverage(silhouette, rectangle(100, 60, 10, 10, 47, 30));
  EXPECT_EQ(strip.uncovered_pixels, 60u);
  EXPECT_DOUBLE_EQ(strip.uncoveredBandPx(), 60.0 / 116.0);
  // A model larger than the silhouette covers it.
  EXPECT_EQ(silhouetteCoverage(silhouette, rectangle(100, 60, 0, 0, 100, 60)).uncovered_pixels, 0u);
}

TEST(SilhouetteCoverage, TheImageBorderIsNoOutline) {
  // Cut by the left border: its 20 pixels there do not count, the other three sides do.
  const perception::Mask silhouette = rectangle(100, 60, 0, 10, 40, 30);
  EXPECT_EQ(silhouetteCoverage(silhouette, silhouette).outline_pixels, 40u + 40u + 18u);
  const perception::Mask empty = rectangle(100, 60, 0, 0, 0, 0);
  EXPECT_EQ(silhouetteCoverage(empty, silhouette).uncoveredBandPx(), 0.0);
}

TEST(SilhouetteCoverage, MasksOfDifferentSizesAreAnError) {
  EXPECT_THROW(silhouetteCoverage(rectangle(100, 60, 0, 0, 5, 5), rectangle(60, 100, 0, 0, 5, 5)),
               CarvingError);
}

// A sphere seen from 20 views; one view's silhouette also claims a disc beside the sphere that
// every other view sees as background. Carved with all views, the hull covers the clean views'
// silhouettes to within their one-pixel growth, and leaves the disc uncovered in the bad view.
TEST(SilhouetteCoverage, AViewThatClaimsWhatTheOthersCarveStandsOut) {
  const modeling::Mesh sphere = modeling::makeIcosphere(Eigen::Vector3d::Zero(), 0.4, 4);
  std::vector<CarvingView> views = test::renderViews(sphere, test::ringAndSphere(8, 12, 2.5));
  constexpr std::size_t kBad = 3;
  constexpr int kDiscRadius = 15;
  perception::Mask& bad = views[kBad].silhouette;
  cv::Mat image(bad.height, bad.width, CV_8U, bad.pixels.data());
  cv::circle(image, cv::Point(bad.width / 2 + 100, bad.height / 2), kDiscRadius, cv::Scalar(255),
             cv::FILLED);
  const LeafLattice lattice =
      makeLattice({Eigen::Vector3d::Constant(-0.5), Eigen::Vector3d::Constant(0.5)}, 64);
  const VisualHull hull = carveVisualHull(views, lattice, {.threads = 2, .progress = {}});
  std::vector<SilhouetteCoverage> coverage;
  for (const auto& view : views)
    coverage.push_back(
        silhouetteCoverage(view.silhouette, projectOccupancy(hull.occupancy, view.camera)));
  double worst_clean_band = 0;
  for (std::size_t v = 0; v < views.size(); ++v)
    if (v != kBad) {
      EXPECT_LT(coverage[v].uncoveredBandPx(), 0.25) << "view " << v;
      worst_clean_band = std::max(worst_clean_band, coverage[v].uncoveredBandPx());
    }
  const double disc = 3.14159 * kDiscRadius * kDiscRadius;
  EXPECT_GT(static_cast<double>(coverage[kBad].uncovered_pixels), 0.9 * disc);
  EXPECT_GT(coverage[kBad].uncoveredBandPx(), 1.0);
  EXPECT_GT(coverage[kBad].uncoveredBandPx(), 4 * worst_clean_band);
}

}  // namespace
}  // namespace srps::carving
