#include "carving/depth_maps.hpp"

#include "carving/visual_hull.hpp"

#include "modeling/geometry/primitive_meshes.hpp"
#include "modeling/geometry/ray_caster.hpp"
#include "tests/carving/synthetic_views.hpp"
#include "tests/carving/textured_views.hpp"
#include "tests/support/degrees.hpp"

#include <gtest/gtest.h>

namespace srps::carving {
namespace {

// Views are swept in parallel, each from the same inputs: the maps may not depend on how many
// threads share the work.
TEST(DepthMaps, SameMapsWhateverTheThreads) {
  const modeling::Mesh block = test::pittedBlock();
  const auto views = test::renderViews(block, test::ring(6, 45 * srps::test::kDeg, 2.5));
  const modeling::RayCaster caster(block);
  std::vector<perception::ColorImage> colours;
  for (const auto& view : views)
    colours.push_back(
        test::renderColour(caster, view.camera, view.silhouette, test::speckledAlbedo));
  const LeafLattice lattice = makeLattice({{-0.33, -0.33, -0.21}, {0.33, 0.33, 0.21}}, 32);
  const VisualHull hull = carveVisualHull(views, lattice);
  DepthMapOptions options;
  options.threads = 1;
  const auto one = planeSweepDepthMaps(views, colours, hull.occupancy, lattice, options);
  options.threads = 3;
  const auto three = planeSweepDepthMaps(views, colours, hull.occupancy, lattice, options);
  ASSERT_EQ(one.size(), views.size());
  ASSERT_EQ(three.size(), views.size());
  for (std::size_t v = 0; v < views.size(); ++v) {
    EXPECT_GT(one[v].depths, 0u) << "view " << v;
    EXPECT_EQ(one[v].depth, three[v].depth) << "view " << v;
  }
}

}  // namespace
}  // namespace srps::carving
