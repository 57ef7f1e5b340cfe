#include "carving/photo_hull.hpp"

#include "carving/visual_hull.hpp"
#include "modeling/geometry/primitive_meshes.hpp"
#include "modeling/geometry/ray_caster.hpp"
#include "tests/carving/synthetic_views.hpp"
#include "tests/carving/textured_views.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace srps::carving {
namespace {

using test::inPit;
using test::pittedBlock;
using test::renderColour;

TEST(PhotoHull, RecoversAConcavityTheVisualHullFillsAndKeepsTheSolid) {
  const modeling::Mesh block = pittedBlock();
  const auto views = test::renderViews(block, test::ringAndSphere(12, 16, 2.5));
  const modeling::RayCaster caster(block);
  std::vector<perception::ColorImage> colours;
  for (const auto& view : views)
    colours.push_back(renderColour(caster, view.camera, view.silhouette));

  const LeafLattice lattice = makeLattice({{-0.33, -0.33, -0.21}, {0.33, 0.33, 0.21}}, 48);
  const VisualHull hull = carveVisualHull(views, lattice);
  const modeling::VoxelGrid solid = test::solidLeaves(block, lattice);
  const PhotoHull photo = carvePhotoHull(hull.occupancy, lattice, views, colours);

  std::size_t hull_pit = 0, photo_pit = 0, solid_lost = 0, outside_hull = 0;
  for (int k = 0; k < lattice.count.z(); ++k)
    for (int j = 0; j < lattice.count.y(); ++j)
      for (int i = 0; i < lattice.count.x(); ++i) {
        const bool in_hull = hull.occupancy.at(i, j, k), in_photo = photo.occupancy.at(i, j, k);
        outside_hull += in_photo && !in_hull;
        solid_lost += solid.at(i, j, k) && !in_photo;
        if (inPit(lattice.leafCentre(i, j, k))) {
          hull_pit += in_hull;
          photo_pit += in_photo;
        }
      }
  EXPECT_EQ(outside_hull, 0u);
  EXPECT_EQ(solid_lost, 0u) << "photo-consistency carved leaves of the solid";
  ASSERT_GT(hull_pit, 500u) << "the silhouettes should not show the pit";
  EXPECT_LT(countOccupied(photo.occupancy), countOccupied(hull.occupancy));
  EXPECT_EQ(photo.stats.removed, countOccupied(hull.occupancy) - countOccupied(photo.occupancy));
  // Part of the pit comes back (about 7 % of its leaves at this resolution and texture; the rest
  // stays, seen by too few views at a non-grazing angle, or within the colour threshold).
  EXPECT_LT(photo_pit + 150, hull_pit) << photo_pit << " of " << hull_pit << " pit leaves left";
  EXPECT_GT(photo.stats.removed, 500u);
  EXPECT_GE(photo.stats.sweeps, 6);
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
