#include "carving/face_observation.hpp"

#include "carving/detail/octree_export.hpp"
#include "carving/leaf_states.hpp"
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
struct BoxSeenFromAbove {
  std::vector<perception::Camera> cameras;
  std::vector<CarvingView> views;
  LeafLattice lattice;
  modeling::VoxelGrid hull{1, 1, 1, 1.0, Eigen::Vector3d::Zero()};
  std::vector<LeafColour> seen;
  std::vector<Eigen::Vector3d> centres;

  BoxSeenFromAbove() {
    const modeling::Mesh box = modeling::makeBox({-0.2, -0.15, -0.1}, {0.2, 0.15, 0.1});
    const double elevation = 35.0 * std::numbers::pi / 180.0;
    for (int i = 0; i < 12; ++i) {
      const double a = 2 * std::numbers::pi * i / 12;
      cameras.push_back(test::lookAt(
          2.0 * Eigen::Vector3d(std::cos(a) * std::cos(elevation),
                                std::sin(a) * std::cos(elevation), std::sin(elevation)),
          Eigen::Vector3d::Zero(), 420, 320, 240));
    }
    views = test::renderViews(box, cameras);
    const modeling::RayCaster caster(box);
    std::vector<perception::ColorImage> colours;
    for (const auto& view : views)
      colours.push_back(test::renderColour(caster, view.camera, view.silhouette));
    lattice = makeLattice({{-0.25, -0.2, -0.15}, {0.25, 0.2, 0.15}}, 40);
    hull = carveVisualHull(views, lattice).occupancy;
    seen = surfaceColours(hull, lattice, views, colours);
    for (const auto& camera : cameras) centres.push_back(camera.world_T_camera.translation());
  }
};

TEST(FaceObservation, TheUndersideOfAnObjectPhotographedFromAboveIsUnobserved) {
  const BoxSeenFromAbove scene;
  const modeling::VoxelGrid& hull = scene.hull;
  const LeafLattice& lattice = scene.lattice;
  const std::vector<LeafColour>& seen = scene.seen;
  const std::vector<Eigen::Vector3d>& centres = scene.centres;
  const modeling::Mesh mesh = modeling::makeVoxelSurface(hull);
  const std::vector<bool> observed = observedFaces(mesh, hull, lattice, seen, centres);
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
  const std::vector<bool> none = observedFaces(mesh, hull, lattice, seen, centres, 13);
  EXPECT_EQ(std::count(none.begin(), none.end(), true), 0);
}

// The same box's leaves in OctoMap's three states: no view saw below the box, so the hull's skirt
// and the box's bottom layer are unknown, as is its inside; its top is occupied, where the rays
// of the views ended; everything the silhouettes carved is free. model.bt keeps the three apart:
// the unknown leaves have no node.
TEST(LeafStates, TheRegionBelowAnObjectPhotographedFromAboveIsUnknown) {
  const BoxSeenFromAbove scene;
  const modeling::VoxelGrid& hull = scene.hull;
  const LeafStates states = decideLeafStates(hull, scene.seen);
  ASSERT_EQ(states.state.size(), hull.occupied.size());
  EXPECT_EQ(states.free + states.occupied + states.unknown, hull.occupied.size());
  EXPECT_EQ(states.free, hull.occupied.size() - countOccupied(hull));

  std::size_t below = 0, below_unknown = 0, top = 0, top_occupied = 0, inside = 0,
              inside_unknown = 0, outside_not_free = 0;
  const double leaf = scene.lattice.leaf_size;
  for (int k = 0; k < hull.nz; ++k)
    for (int j = 0; j < hull.ny; ++j)
      for (int i = 0; i < hull.nx; ++i) {
        const std::size_t p = static_cast<std::size_t>(i + hull.nx * (j + hull.ny * k));
        const LeafState state = states.at(p);
        if (!hull.at(i, j, k)) {
          outside_not_free += state != LeafState::free;
          continue;
        }
        const Eigen::Vector3d c = scene.lattice.leafCentre(i, j, k);
        const bool within_top =
            std::abs(c.x()) < 0.2 - 2 * leaf && std::abs(c.y()) < 0.15 - 2 * leaf;
        // The skirt below the box, and its bottom layer off the sides the views see.
        if (c.z() < -0.1 || (c.z() < -0.1 + leaf && within_top)) {
          ++below;
          below_unknown += state == LeafState::unknown;
        } else if (!hull.at(i, j, k + 1) && within_top) {  // the top face, off its rim
          ++top;
          top_occupied += state == LeafState::occupied;
        } else if (hull.at(i - 1, j, k) && hull.at(i + 1, j, k) && hull.at(i, j - 1, k) &&
                   hull.at(i, j + 1, k) && hull.at(i, j, k - 1) && hull.at(i, j, k + 1)) {
          ++inside;
          inside_unknown += state == LeafState::unknown;
        }
      }
  ASSERT_GT(below, 500u);
  EXPECT_EQ(below_unknown, below);
  ASSERT_GT(top, 200u);
  EXPECT_GT(static_cast<double>(top_occupied), 0.95 * static_cast<double>(top))
      << top_occupied << " of " << top;
  EXPECT_EQ(inside_unknown, inside);
  EXPECT_EQ(outside_not_free, 0u);

  const LeafStates back = readOctreeBinary(octreeBinary(states, scene.lattice), scene.lattice);
  EXPECT_EQ(back.state, states.state);
  EXPECT_EQ(back.unknown, states.unknown);
}

// Beside a block of 4³ leaves: a corner leaf touching it diagonally (26-connected: the object's)
// and a 2³ pocket two leaves away, which is what the views did not clear beside the object.
TEST(LeafStates, TheSpaceBesideTheObjectIsTheModelOutsideItsLargestPart) {
  modeling::VoxelGrid grid(12, 10, 8, 0.01, Eigen::Vector3d::Zero());
  for (int k = 1; k < 5; ++k)
    for (int j = 1; j < 5; ++j)
      for (int i = 1; i < 5; ++i) grid.set(i, j, k, true);
  grid.set(5, 5, 5, true);
  for (int k = 1; k < 3; ++k)
    for (int j = 1; j < 3; ++j)
      for (int i = 7; i < 9; ++i) grid.set(i, j, k, true);
  const modeling::VoxelGrid beside = unclearedSpaceBesideTheObject(grid);
  EXPECT_EQ(countOccupied(beside), 8u);
  EXPECT_TRUE(beside.at(7, 1, 1));
  EXPECT_TRUE(beside.at(8, 2, 2));
  EXPECT_FALSE(beside.at(5, 5, 5));
  EXPECT_FALSE(beside.at(2, 2, 2));
  // A model of one part has nothing beside it, nor has an empty one.
  grid.set(6, 2, 2, true);  // joins the pocket to the block
  grid.set(5, 2, 2, true);
  EXPECT_EQ(countOccupied(unclearedSpaceBesideTheObject(grid)), 0u);
  EXPECT_EQ(countOccupied(unclearedSpaceBesideTheObject(
                modeling::VoxelGrid(3, 3, 3, 0.01, Eigen::Vector3d::Zero()))),
            0u);
}

}  // namespace
}  // namespace srps::carving
