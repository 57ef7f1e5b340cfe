#include "carving/depth_maps.hpp"

#include "carving/depth_fusion.hpp"
#include "carving/visual_hull.hpp"

#include "modeling/geometry/primitive_meshes.hpp"
#include "modeling/geometry/ray_caster.hpp"
#include "tests/carving/synthetic_views.hpp"
#include "tests/carving/textured_views.hpp"
#include "tests/support/degrees.hpp"

#include <gtest/gtest.h>

namespace srps::carving {
namespace {

// A small textured scene: the pitted block speckled, six views 45° above it.
struct SmallScene {
  modeling::Mesh block = test::pittedBlock();
  std::vector<CarvingView> views =
      test::renderViews(block, test::ring(6, 45 * srps::test::kDeg, 2.5));
  std::vector<perception::ColorImage> colours;
  LeafLattice lattice = makeLattice({{-0.33, -0.33, -0.21}, {0.33, 0.33, 0.21}}, 32);
  VisualHull hull = carveVisualHull(views, lattice);

  SmallScene() {
    const modeling::RayCaster caster(block);
    for (const auto& view : views)
      colours.push_back(
          test::renderColour(caster, view.camera, view.silhouette, test::speckledAlbedo));
  }
};

// Views are swept, and leaves fused, in parallel, each from the same inputs: the maps and the
// model may not depend on how many threads share the work.
TEST(DepthMaps, SameMapsAndModelWhateverTheThreads) {
  const SmallScene scene;
  DepthMapOptions options;
  options.threads = 1;
  const auto one =
      planeSweepDepthMaps(scene.views, scene.colours, scene.hull.occupancy, scene.lattice, options);
  options.threads = 3;
  const auto three =
      planeSweepDepthMaps(scene.views, scene.colours, scene.hull.occupancy, scene.lattice, options);
  ASSERT_EQ(one.size(), scene.views.size());
  ASSERT_EQ(three.size(), scene.views.size());
  for (std::size_t v = 0; v < scene.views.size(); ++v) {
    EXPECT_GT(one[v].depths, 0u) << "view " << v;
    EXPECT_EQ(one[v].depth, three[v].depth) << "view " << v;
  }
  DepthFusionOptions fusion;
  fusion.threads = 1;
  const DepthFusion fused_one =
      fuseDepthMaps(scene.hull.occupancy, scene.lattice, scene.views, one, fusion);
  fusion.threads = 3;
  const DepthFusion fused_three =
      fuseDepthMaps(scene.hull.occupancy, scene.lattice, scene.views, one, fusion);
  EXPECT_EQ(fused_one.occupancy.occupied, fused_three.occupancy.occupied);
  EXPECT_EQ(fused_one.stats.consistent_depths, fused_three.stats.consistent_depths);
  EXPECT_LE(countOccupied(fused_one.occupancy), countOccupied(scene.hull.occupancy));
}

TEST(DepthMaps, MismatchedInputIsAnError) {
  const SmallScene scene;
  EXPECT_THROW(planeSweepDepthMaps(scene.views, {}, scene.hull.occupancy, scene.lattice),
               CarvingError);
  EXPECT_THROW(planeSweepDepthMaps({scene.views[0]}, {scene.colours[0]}, scene.hull.occupancy,
                                   scene.lattice),
               CarvingError);
  EXPECT_THROW(fuseDepthMaps(scene.hull.occupancy, scene.lattice, scene.views, {}), CarvingError);
  std::vector<perception::ColorImage> small = scene.colours;
  small[2] = perception::ColorImage(16, 16);
  EXPECT_THROW(planeSweepDepthMaps(scene.views, small, scene.hull.occupancy, scene.lattice),
               CarvingError);
}

}  // namespace
}  // namespace srps::carving
