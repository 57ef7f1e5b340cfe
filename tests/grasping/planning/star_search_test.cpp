#include "grasping/planning/star_search.hpp"

#include "modeling/geometry/mesh_topology.hpp"
#include "modeling/geometry/primitive_meshes.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <limits>
#include <numbers>
#include <random>

namespace srps::grasping {
namespace {

// Distance from p to the nearest of the twelve edges of the box [lo, hi], by brute force.
double distanceToBoxEdges(const Eigen::Vector3d& p, const Eigen::Vector3d& lo,
                          const Eigen::Vector3d& hi) {
  double nearest = std::numeric_limits<double>::infinity();
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    for (const double cu : {lo[u], hi[u]})
      for (const double cv : {lo[v], hi[v]}) {
        Eigen::Vector3d q;
        q[axis] = std::clamp(p[axis], lo[axis], hi[axis]);
        q[u] = cu;
        q[v] = cv;
        nearest = std::min(nearest, (p - q).norm());
      }
  }
  return nearest;
}

struct Plate {
  // 5 cm square, 6 mm thick: the centres of its side faces lie 2 mm from its creases, those of
  // its broad faces 16 mm.
  const Eigen::Vector3d lo{0.0, 0.0, 0.0};
  const Eigen::Vector3d hi{0.05, 0.05, 0.006};
  const modeling::Mesh mesh = modeling::makeBox(lo, hi);
  const modeling::ContactSurface surface{mesh};
  const StarSearchOptions options{};
  const modeling::SharpEdges sharp_edges{mesh, modeling::analyzeTopology(mesh),
                                         modeling::ContactSurface::kDefaultCreaseAngle,
                                         2.0 * options.min_edge_distance};
  const StarSearch search{surface, sharp_edges, 0.5 * (lo + hi), options};
};

TEST(StarSearch, StartsOnlyFromFacesWhoseCentreIsClearOfTheCreases) {
  const Plate plate;
  int started = 0;
  for (std::size_t t = 0; t < plate.mesh.triangles.size(); ++t) {
    const Eigen::Vector3d centre =
        (plate.mesh.corner(t, 0) + plate.mesh.corner(t, 1) + plate.mesh.corner(t, 2)) / 3.0;
    const bool clear =
        distanceToBoxEdges(centre, plate.lo, plate.hi) >= plate.options.min_edge_distance;
    const auto start = plate.search.startAtFace(static_cast<int>(t), 0.3);
    EXPECT_EQ(start.has_value(), clear) << "triangle " << t;
    if (start) {
      ++started;
      // Fig. 2: C two thirds of the way through the plate, arm 0 back towards the face's centre.
      EXPECT_NEAR(start->centre.z(), centre.z() > 0.003 ? 0.002 : 0.004, 1e-12);
      EXPECT_GT(start->directions[0].dot(centre - start->centre), 0.0);
    }
  }
  EXPECT_EQ(started, 4);  // the two triangles of each broad face
}

TEST(StarSearch, SameRandomStateSameStar) {
  const modeling::Mesh ball = modeling::makeIcosphere(Eigen::Vector3d::Zero(), 0.04, 4);
  const modeling::ContactSurface surface(ball);
  StarSearchOptions options;
  const modeling::SharpEdges sharp_edges(ball, modeling::analyzeTopology(ball),
                                         modeling::ContactSurface::kDefaultCreaseAngle,
                                         2.0 * options.min_edge_distance);
  const StarSearch search(surface, sharp_edges, Eigen::Vector3d::Zero(), options);
  int found = 0;
  for (int t = 0; t < 200; t += 7) {
    const auto start = search.startAtFace(t, 0.1 * t);
    ASSERT_TRUE(start);
    std::mt19937_64 first(static_cast<std::uint64_t>(t)), second(static_cast<std::uint64_t>(t));
    const auto a = search.anneal(*start, first);
    const auto b = search.anneal(*start, second);
    ASSERT_EQ(a.has_value(), b.has_value()) << "start " << t;
    if (!a) continue;
    ++found;
    EXPECT_EQ(a->star.centre, b->star.centre);
    EXPECT_EQ(a->iterations, b->iterations);
    for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(a->seats[i].centre, b->seats[i].centre);
    // What the search reports meets the criteria: seated fingertips far enough apart.
    for (std::size_t i = 0; i < 3; ++i)
      EXPECT_GE((a->seats[i].centre - a->seats[(i + 1) % 3].centre).norm(),
                options.min_tip_separation);
  }
  EXPECT_GT(found, 0);
}

TEST(StarSearch, StartRollsTurnABadStartTowardsTheCrossSectionOfASpheroid) {
  // A prolate spheroid along z: from a face on its equator, the star in the equatorial plane has
  // every arm along its normal; the plane through the axis is the worst.
  modeling::Mesh spheroid = modeling::makeIcosphere(Eigen::Vector3d::Zero(), 0.03, 4);
  for (Eigen::Vector3d& v : spheroid.vertices) v.z() *= 3.0;
  const modeling::ContactSurface surface(spheroid);
  const auto searchWith = [&](int rolls) {
    StarSearchOptions options;
    options.start_rolls = rolls;
    return options;
  };
  const StarSearchOptions one = searchWith(1), three = searchWith(3);
  const modeling::SharpEdges sharp_edges(spheroid, modeling::analyzeTopology(spheroid),
                                         modeling::ContactSurface::kDefaultCreaseAngle,
                                         2.0 * one.min_edge_distance);
  const StarSearch single(surface, sharp_edges, Eigen::Vector3d::Zero(), one);
  const StarSearch rolled(surface, sharp_edges, Eigen::Vector3d::Zero(), three);
  int equator = 0;
  for (std::size_t t = 0; t < spheroid.triangles.size(); ++t) {
    const auto centre = [&](std::size_t f) {
      return (spheroid.corner(f, 0) + spheroid.corner(f, 1) + spheroid.corner(f, 2)) / 3.0;
    };
    if (centre(t).x() > centre(static_cast<std::size_t>(equator)).x())
      equator = static_cast<int>(t);
  }
  const auto tiltFromAxis = [](const GraspStar& star) {  // angle of the star's plane normal from z
    const Eigen::Vector3d normal = star.directions[0].cross(star.directions[1]).normalized();
    return std::acos(std::min(1.0, std::abs(normal.z())));
  };
  // The roll whose plane holds the axis, found with one roll per start.
  double worst_roll = 0.0, worst_tilt = 0.0;
  for (int k = 0; k < 72; ++k) {
    const double roll = std::numbers::pi * k / 72.0;
    const auto start = single.startAtFace(equator, roll);
    ASSERT_TRUE(start);
    if (tiltFromAxis(*start) > worst_tilt) worst_tilt = tiltFromAxis(*start), worst_roll = roll;
  }
  EXPECT_GT(worst_tilt, 0.49 * std::numbers::pi);
  const auto start = rolled.startAtFace(equator, worst_roll);
  ASSERT_TRUE(start);
  // Three rolls 60° apart: the best is within 30° of the equatorial plane.
  EXPECT_LT(tiltFromAxis(*start), std::numbers::pi / 6.0 + 0.05);
}

}  // namespace
}  // namespace srps::grasping
