// Eq. (3) and Algorithm 1's triplets, and fingertip seats on faces and in corners.
#include "grasping/planning/detail/corner_triplets.hpp"
#include "grasping/planning/fingertip_seat.hpp"
#include "modeling/geometry/concave_corners.hpp"
#include "modeling/geometry/mesh_topology.hpp"
#include "modeling/geometry/primitive_meshes.hpp"
#include "modeling/geometry/vertex_normals.hpp"
#include "tests/grasping/planning/pitted_prism.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace srps::grasping {
namespace {

Eigen::Vector3d inPlane(double degrees) {
  const double a = degrees * std::numbers::pi / 180.0;
  return {std::cos(a), std::sin(a), 0.0};
}

TEST(CornerTriplets, Eq3ValuesWorkedByHand) {
  // A regular triangle of normals: every dot product is −0.5.
  EXPECT_NEAR(tripletIrregularity(inPlane(0), inPlane(120), inPlane(240)), 0.0, 1e-15);
  // Three equal normals: (−0.5 − 1)² three times.
  EXPECT_DOUBLE_EQ(tripletIrregularity(inPlane(0), inPlane(0), inPlane(0)), 6.75);
  // Mutually orthogonal normals: (−0.5)² three times.
  EXPECT_DOUBLE_EQ(tripletIrregularity(Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                                       Eigen::Vector3d::UnitZ()),
                   0.75);
  // 0°, 90°, 180°: dots 0, −1, 0 → 0.25 + 0.25 + 0.25.
  EXPECT_NEAR(tripletIrregularity(inPlane(0), inPlane(90), inPlane(180)), 0.75, 1e-15);
}

TEST(CornerTriplets, FiltersByWmaxAndSeparationAndSortsAscending) {
  std::vector<FingertipSeat> seats;
  const auto seat = [](const Eigen::Vector3d& normal) {
    FingertipSeat s;
    s.centre = 0.05 * normal;
    s.approach = -normal;
    return s;
  };
  for (const double a : {0.0, 120.0, 240.0, 100.0}) seats.push_back(seat(inPlane(a)));
  seats.push_back(seat(inPlane(0)));  // the same place as seat 0
  const auto triplets = cornerTriplets(seats, 1.0, 0.01);
  ASSERT_FALSE(triplets.empty());
  EXPECT_EQ(triplets.front().seats, (std::array<int, 3>{0, 1, 2}));
  EXPECT_NEAR(triplets.front().w, 0.0, 1e-15);
  for (std::size_t i = 1; i < triplets.size(); ++i) EXPECT_LE(triplets[i - 1].w, triplets[i].w);
  for (const auto& t : triplets) {
    EXPECT_LT(t.w, 1.0);
    // Seats 0 and 4 are in the same place: never together.
    const bool both = (t.seats[0] == 0 || t.seats[1] == 0 || t.seats[2] == 0) &&
                      (t.seats[0] == 4 || t.seats[1] == 4 || t.seats[2] == 4);
    EXPECT_FALSE(both);
  }
  EXPECT_TRUE(cornerTriplets(seats, 0.0, 0.01).empty());
}

TEST(FingertipSeat, OnAFlatFaceTheCentreIsOneRadiusOut) {
  const modeling::ContactSurface box(
      modeling::makeBox(Eigen::Vector3d(-0.05, -0.05, -0.05), Eigen::Vector3d(0.05, 0.05, 0.05)));
  SeatOptions options;
  const auto seat = seatOnContact(box, Contact{{0.01, 0.02, 0.05}, {0, 0, -1}, 0.5}, options);
  ASSERT_TRUE(seat);
  EXPECT_LT((seat->centre - Eigen::Vector3d(0.01, 0.02, 0.05 + options.tip_radius)).norm(), 1e-12);
  ASSERT_EQ(seat->contacts.size(), 1u);
  EXPECT_LT((seat->contacts[0].position - Eigen::Vector3d(0.01, 0.02, 0.05)).norm(), 1e-12);
  // Into an inside corner of an L-shaped block the sphere would cut the other wall: no seat.
  modeling::VoxelGrid grid(2, 1, 2, 0.05, Eigen::Vector3d::Zero());
  grid.set(0, 0, 0, true);
  grid.set(1, 0, 0, true);
  grid.set(0, 0, 1, true);
  const modeling::ContactSurface l_block(modeling::makeVoxelSurface(grid));
  EXPECT_FALSE(seatOnContact(l_block, Contact{{0.055, 0.025, 0.05}, {0, 0, -1}, 0.5}, options));
}

TEST(FingertipSeat, InAPyramidalPitTheTipTouchesAllFourFaces) {
  const modeling::Mesh prism = test::makePittedPrism(0.025, 0.012);
  const modeling::MeshTopology topology = modeling::analyzeTopology(prism);
  ASSERT_TRUE(topology.closed());
  const auto corners =
      findConcaveCorners(prism, topology, modeling::areaWeightedVertexNormals(prism));
  ASSERT_EQ(corners.size(), 3u);
  const modeling::ContactSurface surface(prism);
  SeatOptions options;
  for (const auto& corner : corners) {
    const auto seat = seatInCorner(surface, corner, options);
    ASSERT_TRUE(seat);
    EXPECT_EQ(seat->contacts.size(), 4u);
    // Resting: exactly one radius from each face it touches, and no nearer to any.
    for (const Contact& c : seat->contacts)
      EXPECT_NEAR((c.position - seat->centre).norm(), options.tip_radius, 1e-6);
    EXPECT_NEAR(surface.caster().closestPoint(seat->centre)->distance, options.tip_radius, 1e-6);
    // It pushes along the inward normal of the face the pit is in.
    EXPECT_LT(
        (seat->approach + Eigen::Vector3d(corner.position.x(), corner.position.y(), 0).normalized())
            .norm(),
        1e-6);
  }
}

}  // namespace
}  // namespace srps::grasping
