#include "carving/photo_hull.hpp"

#include "carving/visual_hull.hpp"
#include "modeling/geometry/primitive_meshes.hpp"
#include "modeling/geometry/ray_caster.hpp"
#include "tests/carving/synthetic_views.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace srps::carving {
namespace {

// A 0.6 m block with a 0.24 m square pit 0.18 m deep in its top: a concavity no silhouette shows.
modeling::Mesh pittedBlock() {
  modeling::VoxelGrid grid(10, 10, 6, 0.06, Eigen::Vector3d(-0.3, -0.3, -0.18));
  for (int k = 0; k < 6; ++k)
    for (int j = 0; j < 10; ++j)
      for (int i = 0; i < 10; ++i)
        grid.set(i, j, k, !(k >= 3 && i >= 3 && i <= 6 && j >= 3 && j <= 6));
  return modeling::makeVoxelSurface(grid);
}

bool inPit(const Eigen::Vector3d& p) {
  return std::abs(p.x()) < 0.12 && std::abs(p.y()) < 0.12 && p.z() > 0.0;
}

// A smooth albedo that differs from place to place (view-independent: a Lambertian object lit
// evenly).
Eigen::Vector3d albedo(const Eigen::Vector3d& p) {
  const double k = 2 * std::numbers::pi / 1.0;
  return {128 + 100 * std::sin(k * (p.x() + 0.3 * p.z())),
          128 + 100 * std::sin(k * (p.y() - 0.5 * p.z()) + 1.0),
          128 + 100 * std::sin(k * (0.7 * p.x() + 0.7 * p.y() + p.z()) + 2.0)};
}

// Ray-cast colour image; pixels of the (grown) mask that no ray hits take a hit neighbour's colour,
// the way a real lens mixes the rim with the object.
perception::ColorImage renderColour(const modeling::RayCaster& caster,
                                    const perception::Camera& camera,
                                    const perception::Mask& mask) {
  perception::ColorImage image(camera.width, camera.height, 0);
  std::vector<bool> hit(static_cast<std::size_t>(camera.width) * camera.height, false);
  const Eigen::Matrix3d world_R_camera = camera.world_T_camera.linear();
  const Eigen::Vector3d eye = camera.world_T_camera.translation();
  const Eigen::Matrix3d K_inv = camera.K.inverse();
  for (int y = 0; y < camera.height; ++y)
    for (int x = 0; x < camera.width; ++x) {
      const auto h = caster.firstHit(eye, world_R_camera * (K_inv * Eigen::Vector3d(x, y, 1)));
      if (!h) continue;
      const Eigen::Vector3d c = albedo(h->point);
      const std::size_t p = static_cast<std::size_t>(y) * camera.width + x;
      image.bgr[3 * p] = static_cast<std::uint8_t>(std::lround(c.z()));
      image.bgr[3 * p + 1] = static_cast<std::uint8_t>(std::lround(c.y()));
      image.bgr[3 * p + 2] = static_cast<std::uint8_t>(std::lround(c.x()));
      hit[p] = true;
    }
  const auto copy = image.bgr;
  for (int y = 1; y + 1 < camera.height; ++y)
    for (int x = 1; x + 1 < camera.width; ++x) {
      const std::size_t p = static_cast<std::size_t>(y) * camera.width + x;
      if (hit[p] || !mask.at(x, y)) continue;
      for (int d = 0; d < 9; ++d) {
        const std::size_t q =
            p + static_cast<std::size_t>((d / 3 - 1) * camera.width + (d % 3 - 1));
        if (!hit[q]) continue;
        for (int c = 0; c < 3; ++c) image.bgr[3 * p + c] = copy[3 * q + c];
        break;
      }
    }
  return image;
}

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
