// Stereo on real photographs: the Middlebury dino (dinoSparseRing, its 15 good views), carved with
// and without --photo at the pipeline's mesh settings.
#include "carving/carve_model.hpp"

#include "modeling/geometry/mesh_from_occupancy.hpp"
#include "perception/multiview_dataset.hpp"
#include "tests/support/test_data.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <vector>

namespace srps::carving {
namespace {

double medianMeshIou(const CarvedModel& model) {
  std::vector<double> ious;
  for (const ViewAgreement& view : model.views) ious.push_back(view.mesh_iou);
  std::sort(ious.begin(), ious.end());
  return ious[ious.size() / 2];
}

// The photo-consistent model lies inside the visual hull, keeps its silhouettes (IoU within 0.01
// in the worst view and the median one) and removes volume. Measured at 192: volume 1.197e-4 →
// 1.086e-4 m³ (−9.3 %), mesh IoU min 0.9762 → 0.9745, median 0.9806 → 0.9783 (without putting back
// the leaves a silhouette needs, the min fell to 0.9633).
TEST(StereoOnRealData, TheDinoStaysInsideItsHullKeepsItsSilhouettesAndLosesVolume) {
  const auto data = srps::test::sharedDataDir();
  SRPS_REQUIRE_DATA(data, "the shared real data folder");
  if (!std::filesystem::exists(*data / "middlebury_dinoSparseRing"))
    GTEST_SKIP() << "middlebury_dinoSparseRing not in " << *data;
  const perception::MultiViewDataset dataset =
      perception::loadDataset(*data / "middlebury_dinoSparseRing");
  CarveModelOptions options;
  options.resolution = 192;
  options.mesh.smoothing_iterations = 40;
  options.mesh.target_triangles = 4000;
  options.mesh.largest_component_only = true;
  const CarvedModel hull = carveModel(dataset, options);
  options.photo = true;
  const CarvedModel stereo = carveModel(dataset, options);

  ASSERT_TRUE(stereo.stereo.has_value());
  EXPECT_EQ(stereo.stereo->views_with_depth, 15u);
  std::size_t outside_hull = 0;
  for (std::size_t p = 0; p < stereo.occupancy.occupied.size(); ++p)
    outside_hull += stereo.occupancy.occupied[p] && !hull.occupancy.occupied[p];
  EXPECT_EQ(outside_hull, 0u);
  const double median_hull = medianMeshIou(hull), median_stereo = medianMeshIou(stereo);
  std::printf(
      "[ measured ] volume %.4g -> %.4g m3, mesh IoU min %.4f -> %.4f, median %.4f -> %.4f, "
      "self-intersections %zu -> %zu\n",
      hull.volumeM3(), stereo.volumeM3(), hull.min_mesh_iou, stereo.min_mesh_iou, median_hull,
      median_stereo, hull.mesh_report.self_intersections, stereo.mesh_report.self_intersections);
  EXPECT_GE(stereo.min_mesh_iou, hull.min_mesh_iou - 0.01);
  EXPECT_GE(median_stereo, median_hull - 0.01);
  EXPECT_LT(stereo.volumeM3(), 0.95 * hull.volumeM3());
  EXPECT_TRUE(stereo.mesh_report.closed);
  EXPECT_TRUE(stereo.mesh_report.manifold);
  EXPECT_EQ(stereo.mesh_report.pieces, 1u);
}

}  // namespace
}  // namespace srps::carving
