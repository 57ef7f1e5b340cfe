#include "carving/depth_fusion.hpp"

#include "carving/depth_maps.hpp"
#include "carving/model_accuracy.hpp"
#include "carving/photo_hull.hpp"
#include "carving/visual_hull.hpp"
#include "modeling/geometry/mesh_from_occupancy.hpp"
#include "modeling/geometry/primitive_meshes.hpp"
#include "modeling/geometry/ray_caster.hpp"
#include "tests/carving/synthetic_views.hpp"
#include "tests/carving/textured_views.hpp"
#include "tests/support/degrees.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace srps::carving {
namespace {

// The pitted block, speckled, on a turntable rig: 12 cameras 45° above it, 6 at 70° and 6 at 10°
// (640 × 480), 2.5 m away.
struct TurntableScene {
  modeling::Mesh block = test::pittedBlock();
  std::vector<CarvingView> views;
  std::vector<perception::ColorImage> colours;
  LeafLattice lattice = makeLattice({{-0.33, -0.33, -0.21}, {0.33, 0.33, 0.21}}, 96);
  std::vector<DepthMap> maps;

  TurntableScene() {
    std::vector<perception::Camera> cameras;
    for (const auto& [count, elevation, phase] :
         {std::tuple{12, 45.0, 0.0}, std::tuple{6, 70.0, 11.0}, std::tuple{6, 10.0, 0.0}})
      for (const auto& camera : test::ring(count, elevation * srps::test::kDeg, 2.5,
                                           phase * srps::test::kDeg, 840, 640, 480))
        cameras.push_back(camera);
    views = test::renderViews(block, cameras);
    const modeling::RayCaster caster(block);
    for (const auto& view : views)
      colours.push_back(
          test::renderColour(caster, view.camera, view.silhouette, test::speckledAlbedo));
    maps = planeSweepDepthMaps(views, colours, carveVisualHull(views, lattice).occupancy, lattice);
  }
};

const TurntableScene& turntableScene() {
  static const TurntableScene scene;
  return scene;
}

TEST(DepthMaps, MostDepthsLieWithinALeafOfTheTrueSurface) {
  const TurntableScene& scene = turntableScene();
  const auto& maps = scene.maps;
  const modeling::RayCaster caster(scene.block);
  std::size_t depths = 0, within_leaf = 0, too_deep = 0, object_pixels = 0;
  for (std::size_t v = 0; v < scene.views.size(); ++v) {
    const perception::Camera& camera = scene.views[v].camera;
    const Eigen::Matrix3d R = camera.world_T_camera.linear();
    const Eigen::Vector3d eye = camera.world_T_camera.translation();
    for (int y = 0; y < camera.height; ++y)
      for (int x = 0; x < camera.width; ++x) {
        const auto hit = caster.firstHit(eye, R * (camera.K.inverse() * Eigen::Vector3d(x, y, 1)));
        if (!hit) continue;
        ++object_pixels;
        const float depth = maps[v].at(x, y);
        if (depth <= 0) continue;
        ++depths;
        const double error = depth - (R.transpose() * (hit->point - eye)).z();
        within_leaf += std::abs(error) < scene.lattice.leaf_size;
        too_deep += error > scene.lattice.leaf_size;
      }
  }
  std::printf("[ measured ] %zu depths on %zu object pixels, %.4f within a leaf, %.4f deeper\n",
              depths, object_pixels, double(within_leaf) / depths, double(too_deep) / depths);
  // Measured: depths on 59 % of the object's pixels, 88.1 % of them within a leaf (6.9 mm) of the
  // true surface, 6.7 % deeper (before the fusion's consistency filter: those are the errors that
  // would carve the solid).
  EXPECT_GT(depths, object_pixels / 2);
  EXPECT_GT(within_leaf, 0.85 * depths);
  EXPECT_LT(too_deep, 0.08 * depths);
}

TEST(DepthFusion, CarvesAConcavityTheViewsSeeIntoAndNoneOfTheSolid) {
  const TurntableScene& scene = turntableScene();
  const VisualHull hull = carveVisualHull(scene.views, scene.lattice);
  const DepthFusion fused = fuseDepthMaps(hull.occupancy, scene.lattice, scene.views, scene.maps);

  std::size_t outside_hull = 0;
  for (std::size_t p = 0; p < fused.occupancy.occupied.size(); ++p)
    outside_hull += fused.occupancy.occupied[p] && !hull.occupancy.occupied[p];
  EXPECT_EQ(outside_hull, 0u);
  EXPECT_EQ(fused.stats.removed - fused.stats.closed_back + fused.stats.fragments_removed -
                fused.stats.silhouette_kept,
            countOccupied(hull.occupancy) - countOccupied(fused.occupancy));
  EXPECT_EQ(modeling::labelVoxelComponents(fused.occupancy).sizes.size(), 1u);
  EXPECT_LE(fused.stats.consistent_depths, fused.stats.depths);

  const ModelAccuracy before = compareWithReference(modeling::makeVoxelSurface(hull.occupancy),
                                                    hull.occupancy, scene.lattice, scene.block);
  const ModelAccuracy after = compareWithReference(modeling::makeVoxelSurface(fused.occupancy),
                                                   fused.occupancy, scene.lattice, scene.block);
  std::printf(
      "[ measured ] pit carved %.3f -> %.3f, solid carved %.5f, volume ratio %.3f -> %.3f\n",
      before.concavity_carved_share, after.concavity_carved_share, after.solid_carved_share,
      before.volume_ratio, after.volume_ratio);
  // Measured: 78.8 % of the pit carved, 0.087 % of the solid, volume ratio 1.268 -> 1.181.
  ASSERT_EQ(before.concavities.size(), 1u);
  EXPECT_LT(before.concavity_carved_share, 0.01) << "the silhouettes should not show the pit";
  EXPECT_GE(after.concavity_carved_share, 0.7);
  EXPECT_LE(after.solid_carved_share, 0.01);
  EXPECT_LT(after.volume_ratio, before.volume_ratio - 0.05);
}

// The other method on the same scene: colour variance carves nothing of the pit at its default
// threshold (35 grey levels, set for real photographs: docs/carving.md), 59.8 % at 15 and 79.6 %
// at 10, where it starts to carve the solid (0.014 %); on the Middlebury dino that threshold costs
// the silhouettes about four times the IoU that stereo costs them (docs/carving.md).
TEST(DepthFusion, ColourVarianceOnTheSamePitNeedsALowThreshold) {
  const TurntableScene& scene = turntableScene();
  const VisualHull hull = carveVisualHull(scene.views, scene.lattice);
  std::vector<double> carved;
  for (const double threshold : {35.0, 10.0}) {
    PhotoHullOptions options;
    options.max_std_dev = threshold;
    const PhotoHull photo =
        carvePhotoHull(hull.occupancy, scene.lattice, scene.views, scene.colours, options);
    const ModelAccuracy variance = compareWithReference(
        modeling::makeVoxelSurface(photo.occupancy), photo.occupancy, scene.lattice, scene.block);
    std::printf("[ measured ] threshold %.0f: pit carved %.3f, solid %.5f\n", threshold,
                variance.concavity_carved_share, variance.solid_carved_share);
    carved.push_back(variance.concavity_carved_share);
    EXPECT_LT(variance.solid_carved_share, 0.001) << "threshold " << threshold;
  }
  EXPECT_LT(carved[0], 0.05);
  EXPECT_GT(carved[1], 0.7);
}

}  // namespace
}  // namespace srps::carving
