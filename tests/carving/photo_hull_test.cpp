#include "carving/photo_hull.hpp"

#include "carving/model_accuracy.hpp"
#include "carving/visual_hull.hpp"
#include "modeling/geometry/primitive_meshes.hpp"
#include "modeling/geometry/ray_caster.hpp"
#include "tests/carving/synthetic_views.hpp"
#include "tests/carving/textured_views.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace srps::carving {
namespace {

using test::pittedBlock;
using test::renderColour;

// The pitted block, its faces speckled (value noise of 3 cm cells over a smooth albedo), seen by 12
// ring and 16 sphere cameras; measured against the true block (carving::compareWithReference).
TEST(PhotoHull, CarvesPartOfAConcavityTheVisualHullFillsAndNoneOfTheSolid) {
  const modeling::Mesh block = pittedBlock();
  const auto views = test::renderViews(block, test::ringAndSphere(12, 16, 2.5));
  const modeling::RayCaster caster(block);
  std::vector<perception::ColorImage> colours;
  for (const auto& view : views)
    colours.push_back(renderColour(caster, view.camera, view.silhouette, test::speckledAlbedo));

  const LeafLattice lattice = makeLattice({{-0.33, -0.33, -0.21}, {0.33, 0.33, 0.21}}, 48);
  const VisualHull hull = carveVisualHull(views, lattice);
  PhotoHullOptions options;
  options.max_std_dev = 15;
  const PhotoHull photo = carvePhotoHull(hull.occupancy, lattice, views, colours, options);

  std::size_t outside_hull = 0;
  for (std::size_t p = 0; p < photo.occupancy.occupied.size(); ++p)
    outside_hull += photo.occupancy.occupied[p] && !hull.occupancy.occupied[p];
  EXPECT_EQ(outside_hull, 0u);
  EXPECT_EQ(photo.stats.removed, countOccupied(hull.occupancy) - countOccupied(photo.occupancy));
  EXPECT_GE(photo.stats.sweeps, 6);

  const ModelAccuracy before = compareWithReference(modeling::makeVoxelSurface(hull.occupancy),
                                                    hull.occupancy, lattice, block);
  const ModelAccuracy after = compareWithReference(modeling::makeVoxelSurface(photo.occupancy),
                                                   photo.occupancy, lattice, block);
  ASSERT_EQ(before.concavities.size(), 1u);
  EXPECT_LT(before.concavity_carved_share, 0.01) << "the silhouettes should not show the pit";
  // Measured 0.03 % of the solid and 14 % of the pit carved (of 4,536 leaves), volume ratio 1.29
  // → 1.22. The space-carving goal, 70 % of a visible concavity, is not met: the few views that
  // see a lid leaf over the pit at less than 60° from its face (two or three) often agree within
  // the threshold, and a lower threshold starts to carve the solid.
  EXPECT_LT(after.solid_carved_share, 0.001);
  EXPECT_GT(after.concavity_carved_share, 0.08);
  EXPECT_LT(after.volume_ratio, before.volume_ratio - 0.03);
  EXPECT_LT(after.accuracy_m, before.accuracy_m);
}

TEST(PhotoHull, MismatchedColourImagesAreAnError) {
  const modeling::Mesh box = modeling::makeBox({-0.2, -0.2, -0.2}, {0.2, 0.2, 0.2});
  const auto views = test::renderViews(box, test::ringAndSphere(4, 0, 2.5));
  const LeafLattice lattice = makeLattice({{-0.3, -0.3, -0.3}, {0.3, 0.3, 0.3}}, 8);
  const VisualHull hull = carveVisualHull(views, lattice);
  EXPECT_THROW(carvePhotoHull(hull.occupancy, lattice, views, {}), CarvingError);
}

}  // namespace
}  // namespace srps::carving
