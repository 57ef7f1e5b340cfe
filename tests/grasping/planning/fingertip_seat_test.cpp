#include "grasping/planning/fingertip_seat.hpp"

#include "modeling/geometry/mesh_io.hpp"
#include "modeling/geometry/primitive_meshes.hpp"
#include "modeling/geometry/vertex_normals.hpp"
#include "tests/grasping/planning/planning_fixture.hpp"
#include "tests/grasping/planning_scene.hpp"
#include "tests/support/test_data.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

namespace srps::grasping {
namespace {

std::vector<FingertipSeat> seatsAt(const std::vector<Eigen::Vector3d>& centres) {
  std::vector<FingertipSeat> seats;
  for (const Eigen::Vector3d& c : centres)
    seats.push_back(FingertipSeat{c, Eigen::Vector3d::UnitZ(), {}, -1});
  return seats;
}

TEST(FingertipPlaces, DistanceIsTheFarthestFingertipFromItsNearestCounterpart) {
  const auto a = seatsAt({{0, 0, 0}, {0.1, 0, 0}, {0, 0.1, 0}});
  // The same places in another order, one of them moved by 3-4-5.
  const auto b = seatsAt({{0, 0.1, 0}, {0.003, 0.004, 0}, {0.1, 0, 0}});
  EXPECT_NEAR(fingertipPlacesDistance(a, b), 0.005, 1e-15);
  EXPECT_NEAR(fingertipPlacesDistance(b, a), 0.005, 1e-15);
  EXPECT_TRUE(sameFingertipPlaces(a, b, 0.005));
  EXPECT_FALSE(sameFingertipPlaces(a, b, 0.0049));
  EXPECT_EQ(fingertipPlacesDistance(a, a), 0.0);
}

TEST(FingertipPlaces, DistanceIsDirected) {
  // Two of a's fingertips on one of b's: every one of a's is near b, b's third is 10 cm from a.
  const auto a = seatsAt({{0, 0, 0}, {0, 0, 0.001}, {0.1, 0, 0}});
  const auto b = seatsAt({{0, 0, 0}, {0.1, 0, 0}, {0, 0.1, 0}});
  EXPECT_NEAR(fingertipPlacesDistance(a, b), 0.001, 1e-15);
  EXPECT_NEAR(fingertipPlacesDistance(b, a), 0.1, 1e-15);  // (0, 0.1, 0) to (0, 0, 0)
}

TEST(FingertipPlaces, DifferentFingertipCountsAreNeverTheSamePlaces) {
  const auto a = seatsAt({{0, 0, 0}, {0.1, 0, 0}, {0, 0.1, 0}});
  const auto b = seatsAt({{0, 0, 0}, {0.1, 0, 0}});
  EXPECT_EQ(fingertipPlacesDistance(a, b), std::numeric_limits<double>::infinity());
  EXPECT_FALSE(sameFingertipPlaces(a, b, 1.0));
}

TEST(FingertipSeat, StartedAlongATiltedNormalItRestsOneRadiusAboveTheFace) {
  // The start, along a normal 10° off the face's, is more than one radius above the face: the
  // sphere moves straight down onto the foot of its centre.
  const modeling::ContactSurface box(
      modeling::makeBox(Eigen::Vector3d(-0.05, -0.05, -0.05), Eigen::Vector3d(0.05, 0.05, 0.05)));
  const SeatOptions options;
  const double tilt = 10.0 * std::numbers::pi / 180.0;
  const Eigen::Vector3d inward(-std::sin(tilt), 0.0, -std::cos(tilt));
  const auto seat = seatOnContact(box, Contact{{0.01, 0.02, 0.05}, inward, 0.5}, options);
  ASSERT_TRUE(seat);
  EXPECT_NEAR(seat->centre.z(), 0.05 + options.tip_radius, 1e-12);
  ASSERT_EQ(seat->contacts.size(), 1u);
  EXPECT_LT((seat->contacts[0].position - Eigen::Vector3d(seat->centre.x(), seat->centre.y(), 0.05))
                .norm(),
            1e-12);
  EXPECT_LT((seat->approach - Eigen::Vector3d(0, 0, -1)).norm(), 1e-12);
  // It moved along the tilt, by less than the settling allowed.
  EXPECT_GT(seat->centre.x(), 0.01 + 1e-3);
  EXPECT_LT((seat->contacts[0].position - Eigen::Vector3d(0.01, 0.02, 0.05)).norm(),
            options.max_settling);
}

TEST(FingertipSeat, SeatsOnBunnyTouchWithoutCuttingIn) {
  // Every seat on the scanned bunny (10 cm, the planner's 12 mm fingertip), checked against
  // every one of its 75k faces: the sphere touches at its contact and nothing comes nearer.
  const auto bunny = srps::test::cgalMesh("bunny00.off");
  SRPS_REQUIRE_DATA(bunny, "libcgal-demo's bunny00.off");
  const modeling::ContactSurface surface(test::scaledTo(modeling::loadMesh(*bunny), 0.1));
  const modeling::Mesh& mesh = surface.mesh();
  const SeatOptions options;
  const double r = options.tip_radius;
  std::mt19937_64 random(7);
  std::uniform_int_distribution<std::size_t> face(0, mesh.triangles.size() - 1);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int seats = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const std::size_t t = face(random);
    double a = unit(random), b = unit(random);
    if (a + b > 1.0) a = 1.0 - a, b = 1.0 - b;
    const Eigen::Vector3d weights(1.0 - a - b, a, b);
    const Eigen::Vector3d point = weights[0] * mesh.corner(t, 0) + weights[1] * mesh.corner(t, 1) +
                                  weights[2] * mesh.corner(t, 2);
    const Eigen::Vector3d outward =
        modeling::interpolatedNormal(mesh, surface.cornerNormals(), static_cast<int>(t), weights);
    // Half the trials say which face the contact is on, half leave the search to find it.
    const auto seat = seatOnContact(surface, Contact{point, -outward, 0.5}, options,
                                    trial % 2 ? static_cast<int>(t) : -1);
    if (!seat) continue;
    ++seats;
    ASSERT_EQ(seat->contacts.size(), 1u);
    const Eigen::Vector3d& touch = seat->contacts[0].position;
    EXPECT_NEAR((seat->centre - touch).norm(), r, 1e-9) << "trial " << trial;
    EXPECT_GE(test::meshDistance(mesh, seat->centre), r - 1e-8) << "trial " << trial;
    EXPECT_LT(test::meshDistance(mesh, touch), 1e-9) << "trial " << trial;
    EXPECT_LT((seat->approach - (touch - seat->centre).normalized()).norm(), 1e-9)
        << "trial " << trial;
    EXPECT_LE((touch - point).norm(), options.max_settling) << "trial " << trial;
  }
  // More than half the places on the bunny take a fingertip (173 of these 300); in the others it
  // slides more than max_settling, into a crevice or off a bump.
  EXPECT_GT(seats, 150);
}

}  // namespace
}  // namespace srps::grasping
