#include "carving/face_observation.hpp"

#include "carving/surface_colours.hpp"
#include "carving/visual_hull.hpp"
#include "modeling/geometry/primitive_meshes.hpp"
#include "modeling/geometry/ray_caster.hpp"
#include "tests/carving/synthetic_views.hpp"
#include "tests/carving/textured_views.hpp"

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <cmath>
#include <numbers>

namespace srps::carving {
namespace {

// A box on a ring of twelve cameras 35° above it, as objects on a table are photographed: its
// top and sides are seen by several views each, its underside by none, and neither is the skirt
// the visual hull keeps below it (the silhouettes cannot tell it from the box).
TEST(FaceObservation, TheUndersideOfAnObjectPhotographedFromAboveIsUnobserved) {
  const modeling::Mesh box = modeling::makeBox({-0.2, -0.15, -0.1}, {0.2, 0.15, 0.1});
  std::vector<perception::Camera> cameras;
  const double elevation = 35.0 * std::numbers::pi / 180.0;
  for (int i = 0; i < 12; ++i) {
    const double a = 2 * std::numbers::pi * i / 12;
    cameras.push_back(
        test::lookAt(2.0 * Eigen::Vector3d(std::cos(a) * std::cos(elevation),
                                           std::sin(a) * std::cos(elevation), std::sin(elevation)),
                     Eigen::Vector3d::Zero(), 420, 320, 240));
  }
  const auto views = test::renderViews(box, cameras);
  const modeling::RayCaster caster(box);
  std::vector<perception::ColorImage> colours;
  for (const auto& view : views)
    colours.push_back(test::renderColour(caster, view.camera, view.silhouette));
  const LeafLattice lattice = makeLattice({{-0.25, -0.2, -0.15}, {0.25, 0.2, 0.15}}, 40);
  const VisualHull hull = carveVisualHull(views, lattice);
  const std::vector<LeafColour> seen = surfaceColours(hull.occupancy, lattice, views, colours);
  const modeling::Mesh mesh = modeling::makeVoxelSurface(hull.occupancy);
  std::vector<Eigen::Vector3d> centres;
  for (const auto& camera : cameras) centres.push_back(camera.world_T_camera.translation());
  const std::vector<bool> observed = observedFaces(mesh, hull.occupancy, lattice, seen, centres);
  ASSERT_EQ(observed.size(), mesh.triangleCount());

  std::size_t bottom = 0, bottom_observed = 0, other = 0, other_observed = 0;
  for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
    const Eigen::Vector3d normal =
        (mesh.corner(t, 1) - mesh.corner(t, 0)).cross(mesh.corner(t, 2) - mesh.corner(t, 0));
    const double z = (mesh.corner(t, 0) + mesh.corner(t, 1) + mesh.corner(t, 2)).z() / 3;
    if (normal.normalized().z() < -0.9) {
      ++bottom;
      bottom_observed += observed[t];
    } else if (z > -0.09) {  // the box's sides and top; below them the hull's skirt faces down
      ++other;
      other_observed += observed[t];
    }
  }
  ASSERT_GT(bottom, 100u);
  EXPECT_EQ(bottom_observed, 0u);
  EXPECT_GT(static_cast<double>(other_observed), 0.95 * static_cast<double>(other))
      << other_observed << " of " << other;
  // Seen by one view only is not enough: with min_views above the cameras' count, nothing is.
  const std::vector<bool> none = observedFaces(mesh, hull.occupancy, lattice, seen, centres, 13);
  EXPECT_EQ(std::count(none.begin(), none.end(), true), 0);
}

}  // namespace
}  // namespace srps::carving
