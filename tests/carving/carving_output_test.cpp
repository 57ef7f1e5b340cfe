#include "carving/cross_sections.hpp"
#include "carving/detail/octree_export.hpp"
#include "carving/visual_hull.hpp"
#include "modeling/geometry/mesh_from_occupancy.hpp"
#include "modeling/geometry/mesh_io.hpp"
#include "modeling/geometry/mesh_measures.hpp"
#include "modeling/geometry/mesh_topology.hpp"
#include "perception/contour_masks.hpp"
#include "tests/carving/synthetic_views.hpp"
#include "tests/support/test_data.hpp"
#include "tests/support/thrown_message.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <octomap/ColorOcTree.h>
#include <octomap/OcTree.h>

#include <memory>
#include <sstream>

#include <algorithm>
#include <fstream>
#include <random>

namespace srps::carving {
namespace {

modeling::VoxelGrid randomBlob(unsigned seed) {
  const LeafLattice lattice = makeLattice({{-0.31, 0.2, 1.0}, {0.1, 0.5, 1.3}}, 24);
  modeling::VoxelGrid grid = lattice.emptyGrid();
  std::mt19937 rng(seed);
  std::bernoulli_distribution on(0.4);
  for (auto&& v : grid.occupied) v = on(rng);
  return grid;
}

std::vector<bool> occupiedIn(const LeafStates& states) {
  std::vector<bool> out;
  for (const LeafState s : states.state) out.push_back(s == LeafState::occupied);
  return out;
}

TEST(OctreeExport, BinaryTreeHoldsExactlyTheOccupiedLeaves) {
  const LeafLattice lattice = makeLattice({{-0.31, 0.2, 1.0}, {0.1, 0.5, 1.3}}, 24);
  const modeling::VoxelGrid grid = randomBlob(7);
  ASSERT_EQ(grid.occupied.size(), lattice.leafCount());
  const std::string bytes = octreeBinary(statesOfOccupancy(grid), lattice);
  EXPECT_EQ(bytes.rfind("# Octomap OcTree binary file", 0), 0u);
  const LeafStates back = readOctreeBinary(bytes, lattice);
  EXPECT_EQ(occupiedIn(back), grid.occupied);
  EXPECT_EQ(back.unknown, 0u);
  EXPECT_EQ(back.occupied, countOccupied(grid));
  // A lattice shifted by one leaf reads different leaves: the keys are the world grid's.
  LeafLattice shifted = lattice;
  shifted.first.x() += 1;
  EXPECT_NE(occupiedIn(readOctreeBinary(bytes, shifted)), grid.occupied);
  // States that are not the lattice's are refused.
  LeafStates short_states = statesOfOccupancy(grid);
  short_states.state.pop_back();
  EXPECT_THROW(octreeBinary(short_states, lattice), CarvingError);
  const auto first_on = static_cast<std::size_t>(
      std::find(grid.occupied.begin(), grid.occupied.end(), true) - grid.occupied.begin());
  ASSERT_LT(first_on, grid.occupied.size());
  const std::string colour = colorOctree(grid, lattice, {{first_on, {10, 20, 30}, {}}});
  EXPECT_EQ(colour.rfind("# Octomap OcTree file", 0), 0u);
  EXPECT_NE(colour.find("ColorOcTree"), std::string::npos);
  // OctoMap itself reads the coloured tree back, with the leaf colour where it was put.
  std::istringstream in(colour);
  std::unique_ptr<octomap::AbstractOcTree> tree(octomap::AbstractOcTree::read(in));
  auto* colour_tree = dynamic_cast<octomap::ColorOcTree*>(tree.get());
  ASSERT_NE(colour_tree, nullptr);
  const int nx = grid.nx, ny = grid.ny, f = static_cast<int>(first_on);
  const Eigen::Vector3d first = lattice.leafCentre(f % nx, (f / nx) % ny, f / (nx * ny));
  const octomap::ColorOcTreeNode* node = colour_tree->search(first.x(), first.y(), first.z());
  ASSERT_NE(node, nullptr);
  EXPECT_TRUE(colour_tree->isNodeOccupied(node));
  EXPECT_EQ(node->getColor(), octomap::ColorOcTreeNode::Color(10, 20, 30));
  std::size_t leaves = 0;
  for (auto it = colour_tree->begin_leafs(); it != colour_tree->end_leafs(); ++it)
    if (colour_tree->isNodeOccupied(*it))
      leaves += std::size_t{1} << (3 * (colour_tree->getTreeDepth() - it.getDepth()));
  EXPECT_EQ(leaves, countOccupied(grid));
}

// A ball of leaves in its lattice: model.bt holds every leaf of the lattice, occupied or free
// (carved), nothing outside it (unknown), and is as pruned as OctoMap's own insertion and prune()
// make it; model.ot holds the occupied leaves with their colours, blocks of uncoloured leaves
// merged.
TEST(OctreeExport, TreesHoldFreeSpaceAndArePrunedAsOctoMapPrunesThem) {
  const LeafLattice lattice = makeLattice({{-0.3, -0.25, 0.1}, {0.3, 0.35, 0.62}}, 40);
  modeling::VoxelGrid ball = lattice.emptyGrid();
  const Eigen::Vector3d middle(0.0, 0.05, 0.36);
  std::vector<LeafColour> colours;
  for (int k = 0; k < ball.nz; ++k)
    for (int j = 0; j < ball.ny; ++j)
      for (int i = 0; i < ball.nx; ++i)
        if ((lattice.leafCentre(i, j, k) - middle).norm() < 0.2) ball.set(i, j, k, true);
  for (int k = 0; k < ball.nz; ++k)
    for (int j = 0; j < ball.ny; ++j)
      for (int i = 0; i < ball.nx; ++i)
        if (ball.at(i, j, k) && !ball.at(i + 1, j, k))  // the +x side of the ball's surface
          colours.push_back({static_cast<std::size_t>(i + ball.nx * (j + ball.ny * k)),
                             {static_cast<std::uint8_t>(i), static_cast<std::uint8_t>(j),
                              static_cast<std::uint8_t>(k)},
                             {}});

  std::istringstream bt(octreeBinary(statesOfOccupancy(ball), lattice), std::ios::binary);
  octomap::OcTree tree(lattice.leaf_size);
  ASSERT_TRUE(tree.readBinary(bt));
  octomap::OcTree reference(lattice.leaf_size);
  std::size_t free_leaves = 0, wrong = 0;
  for (int k = 0; k < ball.nz; ++k)
    for (int j = 0; j < ball.ny; ++j)
      for (int i = 0; i < ball.nx; ++i) {
        const Eigen::Vector3d c = lattice.leafCentre(i, j, k);
        reference.updateNode(c.x(), c.y(), c.z(), ball.at(i, j, k));
        const octomap::OcTreeNode* node = tree.search(c.x(), c.y(), c.z());
        wrong += !node || tree.isNodeOccupied(node) != ball.at(i, j, k);
        free_leaves += node && !tree.isNodeOccupied(node);
      }
  EXPECT_EQ(wrong, 0u);
  EXPECT_EQ(free_leaves, lattice.leafCount() - countOccupied(ball));
  const Eigen::Vector3d outside = lattice.box().max + Eigen::Vector3d::Constant(lattice.leaf_size);
  EXPECT_EQ(tree.search(outside.x(), outside.y(), outside.z()), nullptr);
  reference.prune();
  EXPECT_EQ(tree.getNumLeafNodes(), reference.getNumLeafNodes());
  EXPECT_LT(tree.getNumLeafNodes(), lattice.leafCount() / 4);

  std::istringstream ot(colorOctree(ball, lattice, colours));
  std::unique_ptr<octomap::AbstractOcTree> read(octomap::AbstractOcTree::read(ot));
  auto* colour_tree = dynamic_cast<octomap::ColorOcTree*>(read.get());
  ASSERT_NE(colour_tree, nullptr);
  octomap::ColorOcTree colour_reference(lattice.leaf_size);
  for (int k = 0; k < ball.nz; ++k)
    for (int j = 0; j < ball.ny; ++j)
      for (int i = 0; i < ball.nx; ++i)
        if (ball.at(i, j, k)) {
          const Eigen::Vector3d c = lattice.leafCentre(i, j, k);
          colour_reference.updateNode(c.x(), c.y(), c.z(), true);
        }
  for (const LeafColour& colour : colours) {
    const int f = static_cast<int>(colour.leaf);
    const Eigen::Vector3d c =
        lattice.leafCentre(f % ball.nx, (f / ball.nx) % ball.ny, f / (ball.nx * ball.ny));
    colour_reference.setNodeColor(c.x(), c.y(), c.z(), colour.rgb[0], colour.rgb[1], colour.rgb[2]);
    const octomap::ColorOcTreeNode* node = colour_tree->search(c.x(), c.y(), c.z());
    ASSERT_NE(node, nullptr);
    EXPECT_EQ(node->getColor(),
              octomap::ColorOcTreeNode::Color(colour.rgb[0], colour.rgb[1], colour.rgb[2]));
  }
  // OctoMap's prune() of a ColorOcTree merges leaves of one occupancy whatever their colours
  // (keeping one), so it merges more than the export, which keeps every coloured leaf.
  colour_reference.prune();
  EXPECT_GT(colour_tree->getNumLeafNodes(), colour_reference.getNumLeafNodes());
  EXPECT_LT(colour_tree->getNumLeafNodes(), countOccupied(ball) / 2);
  std::size_t occupied_volume = 0, unoccupied_nodes = 0;
  for (auto it = colour_tree->begin_leafs(); it != colour_tree->end_leafs(); ++it) {
    if (colour_tree->isNodeOccupied(*it))
      occupied_volume += std::size_t{1} << (3 * (colour_tree->getTreeDepth() - it.getDepth()));
    else
      ++unoccupied_nodes;
  }
  EXPECT_EQ(occupied_volume, countOccupied(ball));
  EXPECT_EQ(unoccupied_nodes, 0u);
}

TEST(CrossSections, AreasAddUpToTheVolumeAndDiagonalLeavesStayApart) {
  const modeling::VoxelGrid grid = randomBlob(3);
  const auto sections = crossSections(grid);
  double area = 0;
  std::size_t polygons = 0;
  for (const auto& s : sections)
    for (const auto& p : s.polygons) {
      area += signedArea(p);
      ++polygons;
      EXPECT_EQ(p.hole, signedArea(p) < 0);
      EXPECT_GE(p.points.size(), 4u);
    }
  EXPECT_NEAR(area * grid.voxel_size, countOccupied(grid) * std::pow(grid.voxel_size, 3), 1e-12);

  // A ring of 8 leaves around a hole, and a leaf touching it only at a corner.
  modeling::VoxelGrid ring(5, 5, 1, 0.5, Eigen::Vector3d(1, 2, 3));
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) ring.set(i, j, 0, !(i == 1 && j == 1));
  ring.set(3, 3, 0, true);
  const auto one = crossSections(ring);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_DOUBLE_EQ(one[0].z, 3.25);
  ASSERT_EQ(one[0].polygons.size(), 3u);
  std::vector<double> areas;
  for (const auto& p : one[0].polygons) areas.push_back(signedArea(p));
  std::sort(areas.begin(), areas.end());
  EXPECT_DOUBLE_EQ(areas[0], -0.25);  // the hole
  EXPECT_DOUBLE_EQ(areas[1], 0.25);   // the corner leaf
  EXPECT_DOUBLE_EQ(areas[2], 2.25);   // the ring's outline
}

TEST(ContourMasks, PolygonsAreReadAndFilledAndBadLinesNamed) {
  const auto dir = srps::test::scratchDir("contours");
  {
    std::ofstream out(dir / "x-contour.txt");
    out << "0 4\n1 1 8 1 8 6 1 6\n\n1 3\n0 0 5 0 0 5\n1 3\n9 9 5 9 9 5\n";
  }
  ASSERT_TRUE(perception::findContourFile(dir));
  const auto contours = perception::loadContours(dir / "x-contour.txt");
  ASSERT_EQ(contours.size(), 2u);
  EXPECT_EQ(contours[1].polygons.size(), 2u);
  const perception::Mask mask = perception::rasterizePolygons(contours[0].polygons, 10, 8);
  int on = 0;
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 10; ++x) {
      on += mask.at(x, y);
      EXPECT_EQ(mask.at(x, y), x >= 1 && x <= 8 && y >= 1 && y <= 6) << x << "," << y;
    }
  EXPECT_EQ(on, 48);
  {
    std::ofstream out(dir / "x-contour.txt");
    out << "0 4\n1 1 8 1 8 6 1\n";
  }
  EXPECT_THAT(srps::test::thrownMessage<perception::DatasetError>(
                  [&] { perception::loadContours(dir / "x-contour.txt"); }),
              ::testing::HasSubstr("x-contour.txt:2:"));
}

TEST(MeshOfTheHull, ElephantHullGivesAClosedOutwardMeshThatCoversTheSolid) {
  const auto file = srps::test::cgalMesh("elephant.off");
  SRPS_REQUIRE_DATA(file, "libcgal-demo's elephant.off");
  const modeling::Mesh elephant = test::normalised(modeling::loadMesh(*file), 1.0);
  const auto views = test::renderViews(elephant, test::ringAndSphere(12, 12, 3.0));
  modeling::AlignedBox box = modeling::boundingBox(elephant);
  box.min.array() -= 0.02;
  box.max.array() += 0.02;
  const VisualHull hull = carveVisualHull(views, makeLattice(box, 64));
  modeling::OccupancyMeshOptions options;
  options.target_triangles = 4000;
  modeling::OccupancyMeshReport report;
  const modeling::Mesh mesh = modeling::meshFromOccupancy(hull.occupancy, options, &report);
  const modeling::MeshTopology topology = modeling::analyzeTopology(mesh);
  EXPECT_TRUE(topology.closed());
  EXPECT_TRUE(topology.consistentlyOriented());
  EXPECT_LE(mesh.triangleCount(), 4000u);
  // The hull holds the elephant, so its mesh encloses at least the elephant's volume.
  EXPECT_GT(modeling::signedVolume(mesh), modeling::signedVolume(elephant));
  EXPECT_LT(modeling::signedVolume(mesh), 1.6 * modeling::signedVolume(elephant));
}

}  // namespace
}  // namespace srps::carving
