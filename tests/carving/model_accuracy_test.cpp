#include "carving/model_accuracy.hpp"

#include "carving/carving_view.hpp"
#include "carving/visual_hull.hpp"
#include "modeling/geometry/primitive_meshes.hpp"
#include "tests/carving/synthetic_views.hpp"
#include "tests/carving/textured_views.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace srps::carving {
namespace {

modeling::Mesh cube(double half) {
  return modeling::makeBox({-half, -half, -half}, {half, half, half});
}

// A model 4 mm larger on every side than a 0.2 m cube. On each face of the model the points
// over the reference's face (0.2² of 0.208², 92 % of its area) lie exactly 4 mm from it, the rest
// farther: the 90 % accuracy is 4 mm. Every point of the reference lies 4 mm from the model.
TEST(ModelAccuracy, AModelLargerByADistanceIsThatAccurateAndCompleteWithinIt) {
  const modeling::Mesh reference = cube(0.1), model = cube(0.104);
  const LeafLattice coarse = makeLattice({{-0.12, -0.12, -0.12}, {0.12, 0.12, 0.12}}, 60);
  ASSERT_NEAR(coarse.leaf_size, 0.004, 1e-15);
  const ModelAccuracy a =
      compareWithReference(model, leavesInsideMesh(model, coarse), coarse, reference);
  EXPECT_NEAR(a.accuracy_m, 0.004, 1e-9);
  EXPECT_NEAR(a.completeness_distance_m, 0.005, 1e-15);
  EXPECT_DOUBLE_EQ(a.completeness, 1.0);  // 4 mm < 1.25 leaves
  EXPECT_NEAR(a.volume_ratio, std::pow(0.208 / 0.2, 3), 1e-9);
  EXPECT_NEAR(a.reference_volume_m3, 0.008, 1e-12);
  EXPECT_DOUBLE_EQ(a.solid_carved_share, 0.0);
  EXPECT_DOUBLE_EQ(a.concavity_volume_m3, 0.0);  // a cube has no concavity
  EXPECT_TRUE(a.concavities.empty());
  EXPECT_GT(a.model_samples, 10'000u);
  EXPECT_GT(a.reference_samples, 10'000u);

  // Leaves of 2 mm: 1.25 leaves is 2.5 mm, nearer than the model's 4 mm.
  const LeafLattice fine = makeLattice({{-0.12, -0.12, -0.12}, {0.12, 0.12, 0.12}}, 120);
  const ModelAccuracy b =
      compareWithReference(model, leavesInsideMesh(model, fine), fine, reference);
  EXPECT_DOUBLE_EQ(b.completeness, 0.0);
  EXPECT_NEAR(b.accuracy_m, 0.004, 1e-9);
}

TEST(ModelAccuracy, LeavesInsideAMeshAreTheCentresInsideEvenWhereColumnsRunThroughItsEdges) {
  // Leaves of 4 mm: centres at 2 mm + 4 mm n; the 0.2 m cube holds 50 per side.
  const LeafLattice lattice = makeLattice({{-0.12, -0.12, -0.12}, {0.12, 0.12, 0.12}}, 60);
  EXPECT_EQ(countOccupied(leavesInsideMesh(cube(0.1), lattice)), 125'000u);
  // The pitted block is made of 6 cm squares on lines x, y = 0.06 n, two triangles each; leaves of
  // 4 cm put columns of centres through those lines and corners (x = 0.02 + 0.04 n), where the
  // ray meets two to six triangles at one point. Lifted by 1 cm so that no centre lies on a face.
  modeling::Mesh block = test::pittedBlock();
  for (auto& v : block.vertices) v.z() += 0.01;
  const LeafLattice coarse = makeLattice({{-0.36, -0.36, -0.2}, {0.36, 0.36, 0.2}}, 18);
  ASSERT_NEAR(coarse.leaf_size, 0.04, 1e-15);
  const modeling::VoxelGrid inside = leavesInsideMesh(block, coarse);
  std::size_t wrong = 0, expected = 0;
  for (int k = 0; k < coarse.count.z(); ++k)
    for (int j = 0; j < coarse.count.y(); ++j)
      for (int i = 0; i < coarse.count.x(); ++i) {
        const Eigen::Vector3d c = coarse.leafCentre(i, j, k);
        if (std::abs(std::abs(c.x()) - 0.3) < 1e-9 || std::abs(std::abs(c.y()) - 0.3) < 1e-9)
          continue;  // on the block's side faces: either answer is right
        const Eigen::Vector3d p(c.x(), c.y(), c.z() - 0.01);
        const bool solid = std::abs(p.x()) < 0.3 && std::abs(p.y()) < 0.3 &&
                           std::abs(p.z()) < 0.18 && !test::inPit(p);
        expected += solid;
        wrong += solid != inside.at(i, j, k);
      }
  EXPECT_GT(expected, 500u);
  EXPECT_EQ(wrong, 0u);
}

// The pitted block (0.6 × 0.6 × 0.36 m, a pit 0.24 × 0.24 × 0.18 m in its top) against the
// block without its pit (what silhouettes give), against itself, and with half the pit carved.
TEST(ModelAccuracy, TheConcavityCarvedIsTheShareOfThePitTheModelLeavesFree) {
  const modeling::Mesh reference = test::pittedBlock();
  // Leaves of 15 mm: 16 × 16 × 12 centres in the pit.
  const LeafLattice lattice = makeLattice({{-0.33, -0.33, -0.21}, {0.33, 0.33, 0.21}}, 44);
  ASSERT_NEAR(lattice.leaf_size, 0.015, 1e-15);
  const double pit_volume = 0.24 * 0.24 * 0.18;

  const modeling::Mesh filled = modeling::makeBox({-0.3, -0.3, -0.18}, {0.3, 0.3, 0.18});
  const ModelAccuracy hull =
      compareWithReference(filled, leavesInsideMesh(filled, lattice), lattice, reference);
  EXPECT_NEAR(hull.concavity_volume_m3, pit_volume, 1e-12);
  ASSERT_EQ(hull.concavities.size(), 1u);
  EXPECT_EQ(hull.concavities[0].leaves, 16u * 16u * 12u);
  EXPECT_NEAR((hull.concavities[0].centre - Eigen::Vector3d(0, 0, 0.09)).norm(), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(hull.concavity_carved_share, 0.0);
  EXPECT_DOUBLE_EQ(hull.solid_carved_share, 0.0);
  EXPECT_NEAR(hull.volume_ratio, 0.1296 / (0.1296 - pit_volume), 1e-9);
  // The lid over the pit is 0.0576 of the box's 1.584 m² (3.6 %): the 90 % lie on the reference.
  EXPECT_NEAR(hull.accuracy_m, 0.0, 1e-9);
  // The reference's pit floor and walls (0.2304 of 1.7568 m²) lie beyond 1.25 leaves of the lid
  // but for the walls' top 18.75 mm.
  EXPECT_NEAR(hull.completeness, (1.7568 - 0.2304 + 4 * 0.24 * 0.01875) / 1.7568, 0.005);

  // The block's leaves from its definition (no centre lies on a face at 15 mm).
  modeling::VoxelGrid solid = lattice.emptyGrid();
  for (int k = 0; k < lattice.count.z(); ++k)
    for (int j = 0; j < lattice.count.y(); ++j)
      for (int i = 0; i < lattice.count.x(); ++i) {
        const Eigen::Vector3d c = lattice.leafCentre(i, j, k);
        solid.set(i, j, k,
                  c.cwiseAbs().x() < 0.3 && c.cwiseAbs().y() < 0.3 && std::abs(c.z()) < 0.18 &&
                      !test::inPit(c));
      }
  const ModelAccuracy exact = compareWithReference(reference, solid, lattice, reference);
  EXPECT_DOUBLE_EQ(exact.concavity_carved_share, 1.0);
  EXPECT_DOUBLE_EQ(exact.solid_carved_share, 0.0);
  EXPECT_NEAR(exact.accuracy_m, 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(exact.completeness, 1.0);
  EXPECT_NEAR(exact.volume_ratio, 1.0, 1e-12);

  modeling::VoxelGrid half = leavesInsideMesh(filled, lattice);
  for (int k = 0; k < lattice.count.z(); ++k)
    for (int j = 0; j < lattice.count.y(); ++j)
      for (int i = 0; i < lattice.count.x(); ++i) {
        const Eigen::Vector3d c = lattice.leafCentre(i, j, k);
        if (test::inPit(c) && c.z() > 0.09) half.set(i, j, k, false);
        if (c.z() < -0.17) half.set(i, j, k, false);  // and the block's bottom layer of leaves
      }
  const ModelAccuracy partial = compareWithReference(filled, half, lattice, reference);
  EXPECT_DOUBLE_EQ(partial.concavity_carved_share, 0.5);
  EXPECT_NEAR(partial.solid_carved_share, 40.0 * 40.0 / (40.0 * 40.0 * 24 - 16 * 16 * 12), 1e-12);
}

TEST(ModelAccuracy, AReferenceWithoutAnInsideIsAClearError) {
  const LeafLattice lattice = makeLattice({{-0.12, -0.12, -0.12}, {0.12, 0.12, 0.12}}, 12);
  const modeling::Mesh model = cube(0.1);
  const modeling::VoxelGrid leaves = leavesInsideMesh(model, lattice);
  const auto message = [&](const modeling::Mesh& reference) {
    try {
      compareWithReference(model, leaves, lattice, reference);
    } catch (const CarvingError& error) {
      return std::string(error.what());
    }
    return std::string("no error");
  };
  modeling::Mesh open = cube(0.1);
  open.triangles.pop_back();
  EXPECT_NE(message(open).find("not closed (3 boundary"), std::string::npos) << message(open);
  modeling::Mesh inward = cube(0.1);
  for (auto& t : inward.triangles) std::swap(t[1], t[2]);
  EXPECT_NE(message(inward).find("bounds no volume"), std::string::npos) << message(inward);
  EXPECT_NE(message(modeling::Mesh{}).find("not closed"), std::string::npos);
  EXPECT_THROW(
      compareWithReference(model, modeling::VoxelGrid(2, 2, 2, 0.1, {0, 0, 0}), lattice, model),
      CarvingError);
}

}  // namespace
}  // namespace srps::carving
