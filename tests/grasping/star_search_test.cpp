#include "grasping/star_search.hpp"

#include "modeling/geometry/mesh_topology.hpp"
#include "modeling/geometry/primitive_meshes.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <limits>
#include <random>

namespace srps::grasping {
namespace {

// Distance from p to the nearest of the twelve edges of the box [lo, hi], by brute force.
double distanceToBoxEdges(const Eigen::Vector3d& p, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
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
  const modeling::SharpEdges sharp_edges{mesh, modeling::analyzeTopology(mesh), modeling::ContactSurface::kDefaultCreaseAngle,
                                         2.0 * options.min_edge_distance};
  const StarSearch search{surface, sharp_edges, 0.5 * (lo + hi), options};
};

TEST(StarSearch, StartsOnlyFromFacesWhoseCentreIsClearOfTheCreases) {
  const Plate plate;
  int started = 0;
  for (std::size_t t = 0; t < plate.mesh.triangles.size(); ++t) {
    const Eigen::Vector3d centre = (plate.mesh.corner(t, 0) + plate.mesh.corner(t, 1) + plate.mesh.corner(t, 2)) / 3.0;
    const bool clear = distanceToBoxEdges(centre, plate.lo, plate.hi) >= plate.options.min_edge_distance;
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
  const modeling::SharpEdges sharp_edges(ball, modeling::analyzeTopology(ball), modeling::ContactSurface::kDefaultCreaseAngle,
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
      EXPECT_GE((a->seats[i].centre - a->seats[(i + 1) % 3].centre).norm(), options.min_tip_separation);
  }
  EXPECT_GT(found, 0);
}

}  // namespace
}  // namespace srps::grasping
