// The FCL-backed collision world against distances worked out by hand.
#include "modeling/world/collision_world.hpp"
#include "modeling/geometry/primitive_meshes.hpp"
#include "modeling/world/shape_distance.hpp"

#include "tests/support/thrown_message.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

namespace srps::modeling {
namespace {

TEST(CollisionWorld, DistancesToAMeshBoxMatchTheGeometry) {
  CollisionWorld world;
  const std::size_t cube = world.addMesh(
      "cube", makeBox(Eigen::Vector3d(-0.5, -0.5, -0.5), Eigen::Vector3d(0.5, 0.5, 0.5)));
  EXPECT_EQ(world.name(cube), "cube");
  EXPECT_NEAR(world.proximity(Sphere{{2.0, 0.0, 0.0}, 0.5}, cube).distance, 1.0, 1e-9);
  // Past a corner the nearest point is the corner itself.
  EXPECT_NEAR(world.proximity(Sphere{{1.5, 1.5, 1.5}, 0.1}, cube).distance, std::sqrt(3.0) - 0.1,
              1e-9);
  // A capsule lying parallel to a face.
  EXPECT_NEAR(world.proximity(Capsule{{-0.3, 0.0, 0.8}, {0.3, 0.0, 0.8}, 0.1}, cube).distance, 0.2,
              1e-6);  // GJK tolerance
  const Proximity touching = world.proximity(Capsule{{0.0, 0.0, 0.4}, {0.0, 0.0, 1.4}, 0.05}, cube);
  EXPECT_TRUE(touching.overlapping);
  EXPECT_EQ(touching.distance, 0.0);
  // A box probe turned by 45° about z: its edge is √2·0.1 from its centre.
  OrientedBox probe;
  probe.world_T_box.translation() = Eigen::Vector3d(1.0, 0.0, 0.0);
  probe.world_T_box.linear() =
      Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  probe.half_extents = Eigen::Vector3d(0.1, 0.1, 0.1);
  EXPECT_NEAR(world.proximity(probe, cube).distance, 0.5 - std::sqrt(2.0) * 0.1, 1e-9);
}

TEST(CollisionWorld, PrimitivesAndTheTable) {
  CollisionWorld world;
  const std::size_t table =
      world.addHalfSpace("table", HalfSpace{{0.0, 0.0, 2.0}, 0.2});  // z ≤ 0.1
  Cylinder post;
  post.world_T_cylinder.translation() = Eigen::Vector3d(1.0, 0.0, 0.5);
  post.radius = 0.1;
  post.length = 1.0;
  const std::size_t column = world.addCylinder("post", post);
  EXPECT_NEAR(world.proximity(Sphere{{0.0, 0.0, 0.5}, 0.1}, table).distance, 0.3, 1e-12);
  EXPECT_TRUE(world.proximity(Capsule{{0.0, 0.0, 0.5}, {0.0, 0.0, 0.05}, 0.01}, table).overlapping);
  EXPECT_NEAR(world.proximity(Sphere{{0.5, 0.0, 0.5}, 0.1}, column).distance, 0.3, 1e-6);
  const Proximity nearest = world.nearest(Sphere{{0.5, 0.0, 0.6}, 0.1});  // table 0.4 away
  EXPECT_EQ(nearest.body, column);
  EXPECT_NEAR(nearest.distance, 0.3, 1e-6);
  EXPECT_TRUE(std::isinf(CollisionWorld().nearest(Sphere{{0, 0, 0}, 1.0}).distance));
}

TEST(CollisionWorld, RejectsBodiesThatCannotExist) {
  CollisionWorld world;
  EXPECT_THROW(world.addMesh("empty", Mesh{}), std::invalid_argument);
  Mesh broken = makeBox(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones());
  broken.triangles[3] = Eigen::Vector3i(0, 1, 99);
  EXPECT_EQ(
      srps::test::thrownMessage<std::invalid_argument>([&] { world.addMesh("broken", broken); }),
      "collision body 'broken': triangle 3 refers to vertex 99 but the mesh has 8 vertices");
  broken = makeBox(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones());
  broken.vertices[6].y() = -std::numeric_limits<double>::infinity();
  EXPECT_EQ(
      srps::test::thrownMessage<std::invalid_argument>([&] { world.addMesh("broken", broken); }),
      "collision body 'broken': vertex 6 has a non-finite coordinate (-inf)");
  EXPECT_THROW(world.addBox("flat", OrientedBox{Eigen::Isometry3d::Identity(), {1.0, 0.0, 1.0}}),
               std::invalid_argument);
  EXPECT_THROW(world.addHalfSpace("none", HalfSpace{{0.0, 0.0, 0.0}, 1.0}), std::invalid_argument);
  const std::size_t cube =
      world.addBox("cube", OrientedBox{Eigen::Isometry3d::Identity(), {1.0, 1.0, 1.0}});
  EXPECT_THROW(world.proximity(Sphere{{5.0, 0.0, 0.0}, -1.0}, cube), std::invalid_argument);
}

// The cheap lower bound the motion proofs use, against FCL's exact distance to the same mesh (a
// fine icosphere), over random capsules and spheres around it: it must never exceed FCL's, and
// must stay within half the capsule's axis sampling (2 mm here) of it.
TEST(CollisionWorld, TheDistanceLowerBoundIsBelowFclAndWithinHalfItsSampling) {
  CollisionWorld world;
  const double R = 0.1;
  const std::size_t ball = world.addMesh("ball", makeIcosphere(Eigen::Vector3d::Zero(), R, 5));
  std::mt19937 random(7);
  std::uniform_real_distribution<double> coordinate(-0.3, 0.3), radius(0.005, 0.03);
  int near = 0;
  for (int i = 0; i < 300; ++i) {
    const Eigen::Vector3d a(coordinate(random), coordinate(random), coordinate(random));
    const Eigen::Vector3d b =
        a + 0.05 * Eigen::Vector3d(coordinate(random), coordinate(random), coordinate(random));
    const Capsule capsule{a, b, radius(random)};
    const Sphere sphere{a, radius(random)};
    for (const ProbeShape& probe : {ProbeShape(capsule), ProbeShape(sphere)}) {
      const Proximity exact = world.proximity(probe, ball);
      if (exact.overlapping) continue;
      const double bound = world.distanceLowerBound(probe, ball, 1.0, 0.004);
      EXPECT_LE(bound, exact.distance + 1e-6) << "probe " << i;
      // Tight to 10 µm beyond the sampling: float closest points and FCL's iterative GJK each
      // carry micrometres (a clang -O1 build lands 3 µm past 1e-6).
      EXPECT_GE(bound, exact.distance - 0.002 - 1e-5) << "probe " << i;
      near += exact.distance < 0.05;
    }
  }
  EXPECT_GT(near, 50);  // the battery reaches close to the surface
  // Capped: a far probe comes back as the cap.
  EXPECT_EQ(world.distanceLowerBound(Sphere{Eigen::Vector3d(1.0, 0.0, 0.0), 0.01}, ball, 0.2), 0.2);
}

TEST(ShapeDistance, SegmentsAgainstDenseSampling) {
  std::mt19937 random(5u);
  std::uniform_real_distribution<double> coordinate(-1.0, 1.0);
  const auto point = [&] {
    return Eigen::Vector3d(coordinate(random), coordinate(random), coordinate(random));
  };
  for (int trial = 0; trial < 300; ++trial) {
    const Eigen::Vector3d a0 = point(), a1 = trial % 10 == 0 ? a0 : point(), b0 = point(),
                          b1 = point();
    double sampled = 1e9;
    for (int i = 0; i <= 200; ++i)
      for (int j = 0; j <= 200; ++j)
        sampled =
            std::min(sampled, (a0 + (a1 - a0) * (i / 200.0) - b0 - (b1 - b0) * (j / 200.0)).norm());
    const double exact = segmentDistance(a0, a1, b0, b1);
    EXPECT_LE(exact, sampled + 1e-12);
    EXPECT_GT(exact, sampled - 0.02);
  }
  // Parallel segments side by side, and crossing ones.
  EXPECT_NEAR(segmentDistance({0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {2, 1, 0}), 1.0, 1e-15);
  EXPECT_NEAR(segmentDistance({-1, 0, 0}, {1, 0, 0}, {0, -1, 0.25}, {0, 1, 0.25}), 0.25, 1e-15);
  EXPECT_NEAR(
      clearance(Capsule{{-1, 0, 0}, {1, 0, 0}, 0.1}, Capsule{{0, -1, 0.25}, {0, 1, 0.25}, 0.05}),
      0.1, 1e-15);
}

}  // namespace
}  // namespace srps::modeling
