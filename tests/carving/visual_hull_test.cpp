#include "carving/visual_hull.hpp"
#include "carving/working_volume.hpp"

#include "modeling/geometry/mesh_io.hpp"
#include "modeling/geometry/mesh_measures.hpp"
#include "modeling/geometry/primitive_meshes.hpp"
#include "tests/carving/synthetic_views.hpp"
#include "tests/support/test_data.hpp"
#include "tests/support/thrown_message.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <numbers>

namespace srps::carving {
namespace {

using test::normalised;
using test::referenceHull;
using test::renderViews;
using test::ringAndSphere;
using test::solidLeaves;
using test::volumeIoU;

modeling::AlignedBox boxAround(const modeling::Mesh& mesh, double margin) {
  modeling::AlignedBox box = modeling::boundingBox(mesh);
  box.min.array() -= margin;
  box.max.array() += margin;
  return box;
}

std::size_t leavesDiffering(const modeling::VoxelGrid& a, const modeling::VoxelGrid& b) {
  std::size_t n = 0;
  for (std::size_t p = 0; p < a.occupied.size(); ++p) n += a.occupied[p] != b.occupied[p];
  return n;
}

// Every solid leaf in the hull; the hull's IoU with the solid within 0.01 of the reference hull's.
void expectConservativeAndClose(const modeling::Mesh& mesh, const std::vector<CarvingView>& views,
                                int resolution) {
  const LeafLattice lattice = makeLattice(boxAround(mesh, 0.02), resolution);
  const VisualHull hull = carveVisualHull(views, lattice, {.threads = 2, .progress = {}});
  const modeling::VoxelGrid solid = solidLeaves(mesh, lattice);
  const modeling::VoxelGrid reference = referenceHull(views, lattice);
  std::size_t solid_count = 0, missing = 0;
  for (std::size_t p = 0; p < solid.occupied.size(); ++p) {
    solid_count += solid.occupied[p];
    missing += solid.occupied[p] && !hull.occupancy.occupied[p];
  }
  ASSERT_GT(solid_count, 1000u);
  EXPECT_EQ(missing, 0u) << "the visual hull carved leaves of the solid";
  const double iou = volumeIoU(hull.occupancy, solid), reference_iou = volumeIoU(reference, solid);
  EXPECT_NEAR(iou, reference_iou, 0.01);
  EXPECT_GT(iou, 0.5);
  EXPECT_LT(iou, 1.0);
  EXPECT_EQ(leavesDiffering(hull.occupancy, reference), 0u);
}

TEST(VisualHull, SphereHullContainsTheSolidAndMatchesTheReference) {
  const modeling::Mesh sphere = modeling::makeIcosphere(Eigen::Vector3d::Zero(), 0.4, 4);
  expectConservativeAndClose(sphere, renderViews(sphere, ringAndSphere(8, 12, 2.5)), 64);
}

TEST(VisualHull, ElephantHullContainsTheSolidAndMatchesTheReference) {
  const auto file = srps::test::cgalMesh("elephant.off");
  SRPS_REQUIRE_DATA(file, "libcgal-demo's elephant.off");
  const modeling::Mesh elephant = normalised(modeling::loadMesh(*file), 1.0);
  expectConservativeAndClose(elephant, renderViews(elephant, ringAndSphere(12, 16, 3.0)), 72);
}

TEST(VisualHull, HierarchicalLeavesAreIdenticalToTheDenseLoop) {
  const auto file = srps::test::cgalMesh("elephant.off");
  SRPS_REQUIRE_DATA(file, "libcgal-demo's elephant.off");
  const modeling::Mesh elephant = normalised(modeling::loadMesh(*file), 1.0);
  const auto views = renderViews(elephant, ringAndSphere(10, 10, 3.0));
  for (const int resolution : {17, 64, 100}) {
    const LeafLattice lattice = makeLattice(boxAround(elephant, 0.05), resolution);
    const modeling::VoxelGrid dense = denseVisualHull(views, lattice);
    for (const int threads : {1, 2}) {
      const VisualHull hull = carveVisualHull(views, lattice, {.threads = threads, .progress = {}});
      EXPECT_EQ(leavesDiffering(hull.occupancy, dense), 0u)
          << "resolution " << resolution << ", threads " << threads;
      EXPECT_EQ(hull.stats.occupied_leaves, countOccupied(dense));
      if (resolution >= 64) {
        EXPECT_LT(hull.stats.leaf_tests + hull.stats.node_tests, lattice.leafCount());
      }
    }
  }
}

TEST(VisualHull, ViewsThatSeeOnlyPartOfTheObjectNeverCarveWhatTheyCannotSee) {
  const modeling::Mesh sphere = modeling::makeIcosphere(Eigen::Vector3d::Zero(), 0.4, 4);
  auto cameras = ringAndSphere(6, 6, 2.5);
  // Close enough that the sphere overflows the image on every side.
  cameras.push_back(
      test::lookAt(Eigen::Vector3d(0, -0.9, 0.1), Eigen::Vector3d::Zero(), 420, 320, 240));
  const auto views = renderViews(sphere, cameras);
  ASSERT_TRUE(perception::assessSilhouette(views.back().silhouette).touches_border);
  expectConservativeAndClose(sphere, views, 48);
  const LeafLattice lattice = makeLattice(boxAround(sphere, 0.02), 48);
  EXPECT_EQ(
      leavesDiffering(carveVisualHull(views, lattice).occupancy, denseVisualHull(views, lattice)),
      0u);
}

TEST(VisualHull, WorkingVolumeFromTheViewsContainsTheObjectAndIsTight) {
  const modeling::Mesh box = modeling::makeBox({-0.3, -0.2, -0.1}, {0.3, 0.25, 0.2});
  const auto views = renderViews(box, ringAndSphere(8, 8, 2.5));
  const modeling::AlignedBox found = workingVolumeFromViews(views);
  const modeling::AlignedBox truth = modeling::boundingBox(box);
  EXPECT_TRUE((found.min.array() <= truth.min.array()).all()) << found.min.transpose();
  EXPECT_TRUE((found.max.array() >= truth.max.array()).all()) << found.max.transpose();
  EXPECT_LT((found.max - found.min - (truth.max - truth.min)).maxCoeff(), 0.25);
}

// Cameras on a ring above a table, all looking down (a turntable or a cell's cameras): the space
// above and behind them lies outside every viewing cone's front, and must not be kept.
TEST(VisualHull, WorkingVolumeFromViewsAboveTheObjectStaysNearIt) {
  const modeling::Mesh box = modeling::makeBox({-0.05, -0.04, 0.0}, {0.05, 0.04, 0.06});
  std::vector<perception::Camera> cameras;
  for (int i = 0; i < 10; ++i) {
    const double a = 2 * std::numbers::pi * i / 10;
    cameras.push_back(test::lookAt(Eigen::Vector3d(0.5 * std::cos(a), 0.5 * std::sin(a), 0.45),
                                   {0, 0, 0.03}, 420, 320, 240));
  }
  const auto views = renderViews(box, cameras);
  const modeling::AlignedBox found = workingVolumeFromViews(views);
  const modeling::AlignedBox truth = modeling::boundingBox(box);
  EXPECT_TRUE((found.min.array() <= truth.min.array()).all()) << found.min.transpose();
  EXPECT_TRUE((found.max.array() >= truth.max.array()).all()) << found.max.transpose();
  // The cameras are 0.45 m up; a volume that reached them would be ten times the object's height.
  EXPECT_LT(found.max.z(), truth.max.z() + 0.05) << found.max.transpose();
  EXPECT_LT((found.max - found.min - (truth.max - truth.min)).head<2>().maxCoeff(), 0.05);
}

TEST(VisualHull, LeavesNoViewSeesAreKeptAndCounted) {
  const modeling::Mesh sphere = modeling::makeIcosphere(Eigen::Vector3d::Zero(), 0.4, 3);
  const auto views = renderViews(sphere, ringAndSphere(6, 0, 2.5));
  // The ring's images hold |z| < about 0.65 at the sphere; a volume up to z = 3 goes beyond.
  const LeafLattice lattice = makeLattice({{-0.5, -0.5, -0.5}, {0.5, 0.5, 3.0}}, 40);
  const VisualHull hull = carveVisualHull(views, lattice);
  std::size_t above = 0, unseen_by_test = 0;
  for (int k = 0; k < lattice.count.z(); ++k)
    for (int j = 0; j < lattice.count.y(); ++j)
      for (int i = 0; i < lattice.count.x(); ++i) {
        if (!hull.occupancy.at(i, j, k)) continue;
        const Eigen::Vector3d c = lattice.leafCentre(i, j, k);
        above += c.z() > 1.5;
        bool seen = false;
        for (const auto& view : views) {
          const Eigen::Vector3d h = test::projectHomogeneous(view.camera, c);
          const double x = std::floor(h.x() / h.z() + 0.5), y = std::floor(h.y() / h.z() + 0.5);
          seen = seen ||
                 (h.z() > 0 && x >= 0 && y >= 0 && x < view.camera.width && y < view.camera.height);
        }
        unseen_by_test += !seen;
      }
  EXPECT_GT(above, 0u);
  EXPECT_GT(unseen_by_test, 0u);
  EXPECT_EQ(countUnseenLeaves(hull.occupancy, lattice, views), unseen_by_test);
}

TEST(VisualHull, LatticeHasCubicLeavesAlignedToTheOctreeGrid) {
  const LeafLattice lattice =
      makeLattice({{-0.061897, -0.018874, -0.057845}, {0.010897, 0.068227, 0.015495}}, 128);
  EXPECT_NEAR(lattice.leaf_size, (0.068227 + 0.018874) / 128, 1e-15);
  EXPECT_GE(lattice.count.y(), 128);
  EXPECT_LE(lattice.count.y(), 129);
  const modeling::AlignedBox box = lattice.box();
  EXPECT_LE(box.min.x(), -0.061897);
  EXPECT_GE(box.max.z(), 0.015495);
  EXPECT_NEAR(box.min.x() / lattice.leaf_size, std::round(box.min.x() / lattice.leaf_size), 1e-9);
}

TEST(VisualHull, BadInputIsAClearError) {
  EXPECT_THROW(makeLattice({{0, 0, 0}, {0, 1, 1}}, 10), CarvingError);
  EXPECT_THROW(makeLattice({{0, 0, 0}, {1, 1, 1}}, 0), CarvingError);
  EXPECT_THROW(makeLattice({{1000, 0, 0}, {1001, 1, 1}}, 100), CarvingError);  // 10^5 leaves from 0
  const LeafLattice lattice = makeLattice({{0, 0, 0}, {1, 1, 1}}, 8);
  EXPECT_THROW(carveVisualHull({}, lattice), CarvingError);
  CarvingView view{test::lookAt({3, 0, 0}, {0, 0, 0}, 300, 64, 48), {}};
  view.silhouette.width = 32;
  view.silhouette.height = 48;
  view.silhouette.pixels.assign(32 * 48, 255);
  EXPECT_THAT(srps::test::thrownMessage<CarvingError>([&] { carveVisualHull({view}, lattice); }),
              ::testing::HasSubstr("view 0"));
}

}  // namespace
}  // namespace srps::carving
