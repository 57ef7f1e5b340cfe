#include "grasping/planning/detail/star_centre.hpp"

#include "grasping/planning/detail/unit_vectors.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace srps::grasping {
namespace {

// Three contacts 120° apart on a circle of radius 5 cm in the plane z = 1 cm.
std::array<Eigen::Vector3d, 3> circleContacts() {
  std::array<Eigen::Vector3d, 3> points;
  for (int i = 0; i < 3; ++i) {
    const double angle = 2.0 * std::numbers::pi * i / 3.0 + 0.3;
    points[static_cast<std::size_t>(i)] =
        Eigen::Vector3d(0.05 * std::cos(angle), 0.05 * std::sin(angle), 0.01);
  }
  return points;
}

// The normal at `p` turned by `angle` about the plane's normal (z).
Eigen::Vector3d turned(const Eigen::Vector3d& n, double angle) {
  return Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()) * n;
}

TEST(CentreWithinCones, NormalsThroughOnePointGiveThatPoint) {
  // Inward normals aimed at a point inside the triangle (not its centroid): there every force is
  // along its normal, the best place for C.
  const auto points = circleContacts();
  const Eigen::Vector3d target(0.008, -0.005, 0.01);
  std::array<Eigen::Vector3d, 3> inward;
  for (std::size_t i = 0; i < 3; ++i) inward[i] = (target - points[i]).normalized();
  const auto centre = centreWithinCones(points, inward, 0.3);
  ASSERT_TRUE(centre);
  EXPECT_NEAR((*centre - target).norm(), 0.0, 1e-12);
}

TEST(CentreWithinCones, NormalsLeavingThePlaneLessThanTheConeStillMeetAtTheirProjection) {
  // Tilted out of the plane by 0.2 rad, each normal's in-plane part still points at the circle's
  // centre; the cone (0.3 rad) leaves an in-plane wedge about that line.
  const auto points = circleContacts();
  std::array<Eigen::Vector3d, 3> inward;
  for (std::size_t i = 0; i < 3; ++i) {
    const Eigen::Vector3d in_plane = (Eigen::Vector3d(0.0, 0.0, 0.01) - points[i]).normalized();
    inward[i] = std::cos(0.2) * in_plane + std::sin(0.2) * Eigen::Vector3d::UnitZ();
  }
  const auto centre = centreWithinCones(points, inward, 0.3);
  ASSERT_TRUE(centre);
  EXPECT_NEAR((*centre - Eigen::Vector3d(0.0, 0.0, 0.01)).norm(), 0.0, 1e-12);
  // Tilted by more than the cone, no force in the plane is within it.
  for (std::size_t i = 0; i < 3; ++i) {
    const Eigen::Vector3d in_plane = (Eigen::Vector3d(0.0, 0.0, 0.01) - points[i]).normalized();
    inward[i] = std::cos(0.31) * in_plane + std::sin(0.31) * Eigen::Vector3d::UnitZ();
  }
  EXPECT_FALSE(centreWithinCones(points, inward, 0.3));
}

TEST(CentreWithinCones, WhenTheNormalsMissEachOtherCIsNearestTheirLines) {
  // Each normal turned by its own angle about z: the three lines no longer meet. C is the point
  // of the plane nearest them (least squares), checked here against the sum of squared distances
  // at the circle's centre and at points around C; every force stays in its cone.
  const auto points = circleContacts();
  const double half_angle = 0.3;
  const std::array<double, 3> turns{0.25, -0.1, 0.05};
  std::array<Eigen::Vector3d, 3> inward;
  for (std::size_t i = 0; i < 3; ++i)
    inward[i] = turned((Eigen::Vector3d(0.0, 0.0, 0.01) - points[i]).normalized(), turns[i]);
  const auto centre = centreWithinCones(points, inward, half_angle);
  ASSERT_TRUE(centre);
  EXPECT_NEAR(centre->z(), 0.01, 1e-12);
  for (std::size_t i = 0; i < 3; ++i)
    EXPECT_LT(angleBetween(*centre - points[i], inward[i]), half_angle) << "contact " << i;
  const auto squaredDistances = [&](const Eigen::Vector3d& x) {
    double sum = 0.0;
    for (std::size_t i = 0; i < 3; ++i) sum += (x - points[i]).cross(inward[i]).squaredNorm();
    return sum;
  };
  const double at_centre = squaredDistances(*centre);
  EXPECT_LT(at_centre, squaredDistances(Eigen::Vector3d(0.0, 0.0, 0.01)));
  for (int k = 0; k < 8; ++k) {
    const double angle = std::numbers::pi * k / 4.0;
    const Eigen::Vector3d nearby =
        *centre + 1e-3 * Eigen::Vector3d(std::cos(angle), std::sin(angle), 0.0);
    EXPECT_GT(squaredDistances(nearby), at_centre) << "direction " << k;
  }
}

TEST(CentreWithinCones, TurningEveryNormalAlikeKeepsCAtTheCentre) {
  // Turned 0.25 rad the same way, the lines bound a small triangle about the circle's centre; by
  // symmetry C stays there, every force 0.25 rad off its normal.
  const auto points = circleContacts();
  std::array<Eigen::Vector3d, 3> inward;
  for (std::size_t i = 0; i < 3; ++i)
    inward[i] = turned((Eigen::Vector3d(0.0, 0.0, 0.01) - points[i]).normalized(), 0.25);
  const auto centre = centreWithinCones(points, inward, 0.3);
  ASSERT_TRUE(centre);
  EXPECT_NEAR((*centre - Eigen::Vector3d(0.0, 0.0, 0.01)).norm(), 0.0, 1e-12);
  EXPECT_FALSE(centreWithinCones(points, inward, 0.24));
}

TEST(CentreWithinCones, ForcesThatCannotMeetInsideTheTriangleGiveNone) {
  // From each corner of an equilateral triangle, the directions into it lie within 30° of the
  // one towards its centre. Normals turned 45° from those, with 10° cones, leave no room.
  const auto points = circleContacts();
  std::array<Eigen::Vector3d, 3> inward;
  for (std::size_t i = 0; i < 3; ++i)
    inward[i] =
        turned((Eigen::Vector3d(0.0, 0.0, 0.01) - points[i]).normalized(), std::numbers::pi / 4.0);
  EXPECT_FALSE(centreWithinCones(points, inward, 10.0 * std::numbers::pi / 180.0));
  // With 50° cones every wedge holds the direction towards the centre.
  EXPECT_TRUE(centreWithinCones(points, inward, 50.0 * std::numbers::pi / 180.0));
}

TEST(CentreWithinCones, WhereTheNormalsMeetOutsideTheTriangleCStaysInsideIt) {
  // The normals' lines meet 1 cm beyond the middle of an edge (the triangle's inradius is 2.5 cm),
  // outside the contacts' triangle, where the forces could not balance. C goes towards that point
  // but stays inside the triangle, every force in its cone.
  const auto points = circleContacts();
  const Eigen::Vector3d edge_middle =
      0.5 * (points[2] + points[0]) - Eigen::Vector3d(0.0, 0.0, 0.01);
  const Eigen::Vector3d way = edge_middle.normalized();
  const Eigen::Vector3d meeting = Eigen::Vector3d(0.0, 0.0, 0.01) + 0.035 * way;
  std::array<Eigen::Vector3d, 3> inward;
  for (std::size_t i = 0; i < 3; ++i) inward[i] = (meeting - points[i]).normalized();
  const double half_angle = 0.6;
  const auto centre = centreWithinCones(points, inward, half_angle);
  ASSERT_TRUE(centre);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_LT(angleBetween(*centre - points[i], inward[i]), half_angle) << "contact " << i;
    // Inside: on the same side of each edge as the opposite corner.
    const Eigen::Vector3d& a = points[i];
    const Eigen::Vector3d& b = points[(i + 1) % 3];
    const Eigen::Vector3d& c = points[(i + 2) % 3];
    EXPECT_GT((b - a).cross(*centre - a).dot((b - a).cross(c - a)), 0.0) << "edge " << i;
  }
  EXPECT_GT((*centre - Eigen::Vector3d(0.0, 0.0, 0.01)).dot(way),
            0.0);  // moved towards the meeting point
}

TEST(CentreWithinCones, ContactsOnOneLineGiveNone) {
  const std::array<Eigen::Vector3d, 3> points{Eigen::Vector3d(0.0, 0.0, 0.0),
                                              Eigen::Vector3d(0.01, 0.0, 0.0),
                                              Eigen::Vector3d(0.03, 0.0, 0.0)};
  const std::array<Eigen::Vector3d, 3> inward{Eigen::Vector3d::UnitY(), -Eigen::Vector3d::UnitY(),
                                              Eigen::Vector3d::UnitY()};
  EXPECT_FALSE(centreWithinCones(points, inward, 0.5));
}

}  // namespace
}  // namespace srps::grasping
