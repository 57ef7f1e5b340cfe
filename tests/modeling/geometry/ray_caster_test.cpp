#include "modeling/geometry/ray_caster.hpp"

#include "modeling/geometry/mesh.hpp"
#include "modeling/geometry/primitive_meshes.hpp"

#include "tests/support/thrown_message.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <numbers>
#include <random>
#include <stdexcept>
#include <thread>
#include <utility>
#include <vector>

namespace srps::modeling {
namespace {

using Eigen::Vector3d;
using Eigen::Vector3i;

constexpr double kTight = 1e-12;

// The unit cube [0,1]^3; vertex i sits at (i & 1, i >> 1 & 1, i >> 2 & 1). Each face is split
// along the diagonal through its lowest-numbered vertex; triangles are wound outward.
Mesh numberedUnitCube() {
  Mesh mesh;
  for (int i = 0; i < 8; ++i) mesh.vertices.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  mesh.triangles = {
      {0, 2, 3}, {0, 3, 1},  // z = 0
      {4, 5, 7}, {4, 7, 6},  // z = 1
      {0, 1, 5}, {0, 5, 4},  // y = 0
      {2, 6, 7}, {2, 7, 3},  // y = 1
      {0, 4, 6}, {0, 6, 2},  // x = 0
      {1, 3, 7}, {1, 7, 5},  // x = 1
  };
  return mesh;
}

// Which cube face (as "axis * 2 + side") a triangle of numberedUnitCube() lies on.
int cubeFace(int triangle) {
  static const int faces[12] = {4, 4, 5, 5, 2, 2, 3, 3, 0, 0, 1, 1};
  return faces[triangle];
}

// A UV sphere: `stacks` bands in polar angle, `slices` in azimuth, wound outward.
Mesh uvSphere(const Vector3d& centre, double radius, int stacks, int slices) {
  Mesh mesh;
  const double pi = std::numbers::pi;
  mesh.vertices.push_back(centre + Vector3d(0, 0, radius));  // north pole, index 0
  for (int i = 1; i < stacks; ++i) {
    const double theta = pi * i / stacks;
    for (int j = 0; j < slices; ++j) {
      const double phi = 2.0 * pi * j / slices;
      mesh.vertices.push_back(centre + radius * Vector3d(std::sin(theta) * std::cos(phi),
                                                         std::sin(theta) * std::sin(phi),
                                                         std::cos(theta)));
    }
  }
  const int south = static_cast<int>(mesh.vertices.size());
  mesh.vertices.push_back(centre + Vector3d(0, 0, -radius));
  auto ring = [slices](int i, int j) { return 1 + (i - 1) * slices + (j % slices); };
  for (int j = 0; j < slices; ++j) mesh.triangles.emplace_back(0, ring(1, j), ring(1, j + 1));
  for (int i = 1; i + 1 < stacks; ++i) {
    for (int j = 0; j < slices; ++j) {
      mesh.triangles.emplace_back(ring(i, j), ring(i + 1, j), ring(i + 1, j + 1));
      mesh.triangles.emplace_back(ring(i, j), ring(i + 1, j + 1), ring(i, j + 1));
    }
  }
  for (int j = 0; j < slices; ++j) {
    mesh.triangles.emplace_back(ring(stacks - 1, j), south, ring(stacks - 1, j + 1));
  }
  return mesh;
}

Vector3d corner(const Mesh& mesh, int triangle, int k) {
  return mesh.corner(static_cast<std::size_t>(triangle), k);
}

Vector3d fromWeights(const Mesh& mesh, int triangle, const Vector3d& w) {
  return w[0] * corner(mesh, triangle, 0) + w[1] * corner(mesh, triangle, 1) +
         w[2] * corner(mesh, triangle, 2);
}

// The barycentric weights are a convex combination that lands on the reported point.
template <typename Hit>
void expectConsistent(const Mesh& mesh, const Hit& hit, double tolerance = kTight) {
  ASSERT_GE(hit.triangle, 0);
  ASSERT_LT(static_cast<std::size_t>(hit.triangle), mesh.triangleCount());
  EXPECT_NEAR(hit.barycentric.sum(), 1.0, kTight);
  EXPECT_GE(hit.barycentric.minCoeff(), -kTight);
  EXPECT_LE(hit.barycentric.maxCoeff(), 1.0 + kTight);
  EXPECT_LE((fromWeights(mesh, hit.triangle, hit.barycentric) - hit.point).norm(), tolerance);
}

void expectPoint(const Vector3d& actual, const Vector3d& expected, double tolerance = kTight) {
  EXPECT_LE((actual - expected).norm(), tolerance)
      << "actual " << actual.transpose() << ", expected " << expected.transpose();
}

// ---- Independent brute-force reference for the closest point ------------------------------------

double segmentDistance(const Vector3d& p, const Vector3d& a, const Vector3d& b) {
  const Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double s = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + s * ab - p).norm();
}

// Projection onto the plane when it falls inside, otherwise the best of the three edges.
double triangleDistance(const Vector3d& p, const Vector3d& a, const Vector3d& b,
                        const Vector3d& c) {
  const Vector3d n = (b - a).cross(c - a);
  const double n2 = n.squaredNorm();
  if (n2 > 0.0) {
    const Vector3d projected = p - n * ((p - a).dot(n) / n2);
    const double wa = (b - projected).cross(c - projected).dot(n) / n2;
    const double wb = (c - projected).cross(a - projected).dot(n) / n2;
    const double wc = 1.0 - wa - wb;
    if (wa >= 0.0 && wb >= 0.0 && wc >= 0.0) return (projected - p).norm();
  }
  return std::min({segmentDistance(p, a, b), segmentDistance(p, b, c), segmentDistance(p, c, a)});
}

double bruteForceDistance(const Mesh& mesh, const Vector3d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
    best = std::min(best,
                    triangleDistance(p, mesh.corner(t, 0), mesh.corner(t, 1), mesh.corner(t, 2)));
  }
  return best;
}

// ---- Cube: rays ---------------------------------------------------------------------------------

TEST(RayCasterCube, FirstHitOnFaceHasDistancePointTriangleAndWeights) {
  const Mesh cube = numberedUnitCube();
  const RayCaster caster(cube);
  const auto hit = caster.firstHit(Vector3d(0.25, 0.75, -2.0), Vector3d(0, 0, 1));
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->distance, 2.0, kTight);
  expectPoint(hit->point, Vector3d(0.25, 0.75, 0.0));
  // (0.25, 0.75) has y > x: the z = 0 triangle (0, 2, 3), where x = w2 and y = w1 + w2.
  EXPECT_EQ(hit->triangle, 0);
  expectPoint(hit->barycentric, Vector3d(0.25, 0.5, 0.25));
  expectConsistent(cube, *hit);
}

TEST(RayCasterCube, DirectionNeedNotBeUnitLength) {
  const Mesh cube = numberedUnitCube();
  const RayCaster caster(cube);
  const auto hit = caster.firstHit(Vector3d(3.0, 0.4, 0.6), Vector3d(-7.5, 0, 0));
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->distance, 2.0, kTight);
  expectPoint(hit->point, Vector3d(1.0, 0.4, 0.6));
  EXPECT_EQ(cubeFace(hit->triangle), 1);
  expectConsistent(cube, *hit);
}

TEST(RayCasterCube, ObliqueRayHitsAnalyticPoint) {
  const Mesh cube = numberedUnitCube();
  const RayCaster caster(cube);
  const Vector3d origin(0.1, 0.2, 2.0);
  const Vector3d direction = Vector3d(0.3, 0.4, -1.0).normalized();
  // The plane z = 1 is one unit of z below the origin, i.e. |(0.3, 0.4, -1)| along the ray.
  const double expected = Vector3d(0.3, 0.4, -1.0).norm();
  const auto hit = caster.firstHit(origin, direction);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->distance, expected, kTight);
  expectPoint(hit->point, origin + expected * direction);
  EXPECT_EQ(cubeFace(hit->triangle), 5);
  expectConsistent(cube, *hit);
}

TEST(RayCasterCube, MissesReturnNothing) {
  const Mesh cube = numberedUnitCube();
  const RayCaster caster(cube);
  EXPECT_FALSE(caster.firstHit(Vector3d(2, 2, 2), Vector3d(1, 0, 0)));
  EXPECT_FALSE(caster.firstHit(Vector3d(0.5, 0.5, -1), Vector3d(0, 0, -1)));  // points away
  EXPECT_FALSE(caster.firstHit(Vector3d(1.5, 0.5, -1), Vector3d(0, 0, 1)));   // passes beside
  EXPECT_TRUE(caster.allHits(Vector3d(2, 2, 2), Vector3d(1, 0, 0)).empty());
  EXPECT_TRUE(caster.allHits(Vector3d(0.5, 0.5, -1), Vector3d(0, 0, -1)).empty());
  // A zero direction defines no ray.
  EXPECT_FALSE(caster.firstHit(Vector3d(0.5, 0.5, -1), Vector3d::Zero()));
  EXPECT_TRUE(caster.allHits(Vector3d(0.5, 0.5, -1), Vector3d::Zero()).empty());
}

TEST(RayCasterCube, MaxDistanceIsHonoured) {
  const Mesh cube = numberedUnitCube();
  const RayCaster caster(cube);
  const Vector3d origin(0.4, 0.7, -1.0);
  const Vector3d up(0, 0, 1);
  EXPECT_FALSE(caster.firstHit(origin, up, 0.5));
  EXPECT_FALSE(caster.firstHit(origin, up, 1.0 - 1e-9));
  const auto atLimit = caster.firstHit(origin, up, 1.0);  // the bound is inclusive
  ASSERT_TRUE(atLimit);
  EXPECT_NEAR(atLimit->distance, 1.0, kTight);
  EXPECT_TRUE(caster.allHits(origin, up, 0.5).empty());
  const auto one = caster.allHits(origin, up, 1.5);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_NEAR(one[0].distance, 1.0, kTight);
  EXPECT_EQ(caster.allHits(origin, up, 2.0).size(), 2u);
  EXPECT_EQ(caster.allHits(origin, up).size(), 2u);
  EXPECT_FALSE(caster.firstHit(origin, up, 0.0));
  EXPECT_FALSE(caster.firstHit(origin, up, -1.0));
}

TEST(RayCasterCube, AllHitsThroughFacesGivesEntryAndExit) {
  const Mesh cube = numberedUnitCube();
  const RayCaster caster(cube);
  const auto hits = caster.allHits(Vector3d(0.2, 0.7, -0.5), Vector3d(0, 0, 1));
  ASSERT_EQ(hits.size(), 2u);
  EXPECT_NEAR(hits[0].distance, 0.5, kTight);
  EXPECT_NEAR(hits[1].distance, 1.5, kTight);
  expectPoint(hits[0].point, Vector3d(0.2, 0.7, 0.0));
  expectPoint(hits[1].point, Vector3d(0.2, 0.7, 1.0));
  EXPECT_EQ(cubeFace(hits[0].triangle), 4);
  EXPECT_EQ(cubeFace(hits[1].triangle), 5);
  for (const RayHit& hit : hits) expectConsistent(cube, hit);
}

TEST(RayCasterCube, AllHitsThroughFaceDiagonalsCountsEachCrossingOnce) {
  const Mesh cube = numberedUnitCube();
  const RayCaster caster(cube);
  // x = y lies on the diagonals of both the z = 0 and the z = 1 face.
  for (const double s : {0.1, 0.3, 0.5, 0.77}) {
    const auto hits = caster.allHits(Vector3d(s, s, -1.0), Vector3d(0, 0, 1));
    ASSERT_EQ(hits.size(), 2u) << "s = " << s;
    EXPECT_NEAR(hits[0].distance, 1.0, kTight);
    EXPECT_NEAR(hits[1].distance, 2.0, kTight);
    expectPoint(hits[0].point, Vector3d(s, s, 0.0));
    expectPoint(hits[1].point, Vector3d(s, s, 1.0));
    for (const RayHit& hit : hits) expectConsistent(cube, hit);
    const auto first = caster.firstHit(Vector3d(s, s, -1.0), Vector3d(0, 0, 1));
    ASSERT_TRUE(first);
    EXPECT_NEAR(first->distance, 1.0, kTight);
  }
}

TEST(RayCasterCube, AllHitsThroughCubeCornersCountsEachCrossingOnce) {
  const Mesh cube = numberedUnitCube();
  const RayCaster caster(cube);
  // The main diagonal enters at vertex 0 and leaves at vertex 7, each shared by six triangles.
  const Vector3d direction = Vector3d(1, 1, 1).normalized();
  const auto hits = caster.allHits(Vector3d(-1, -1, -1), direction);
  ASSERT_EQ(hits.size(), 2u);
  EXPECT_NEAR(hits[0].distance, std::sqrt(3.0), kTight);
  EXPECT_NEAR(hits[1].distance, 2.0 * std::sqrt(3.0), kTight);
  expectPoint(hits[0].point, Vector3d::Zero());
  expectPoint(hits[1].point, Vector3d::Ones());
  for (const RayHit& hit : hits) expectConsistent(cube, hit);
  const auto first = caster.firstHit(Vector3d(-1, -1, -1), direction);
  ASSERT_TRUE(first);
  EXPECT_NEAR(first->distance, std::sqrt(3.0), kTight);
  expectPoint(first->point, Vector3d::Zero());
}

TEST(RayCasterCube, AllHitsThroughCubeEdgesCountsEachCrossingOnce) {
  const Mesh cube = numberedUnitCube();
  const RayCaster caster(cube);
  // Enters through the edge x = y = 0 and leaves through x = y = 1, at height z.
  for (const double z : {0.5, 0.25, 0.9}) {
    const auto hits = caster.allHits(Vector3d(-1, -1, z), Vector3d(1, 1, 0));
    ASSERT_EQ(hits.size(), 2u) << "z = " << z;
    EXPECT_NEAR(hits[0].distance, std::sqrt(2.0), kTight);
    EXPECT_NEAR(hits[1].distance, 2.0 * std::sqrt(2.0), kTight);
    expectPoint(hits[0].point, Vector3d(0, 0, z));
    expectPoint(hits[1].point, Vector3d(1, 1, z));
  }
  // In through the edge between the z = 0 and x = 1 faces, out through the opposite edge.
  const auto hits = caster.allHits(Vector3d(2, 0.3, -1), Vector3d(-1, 0, 1));
  ASSERT_EQ(hits.size(), 2u);
  EXPECT_NEAR(hits[0].distance, std::sqrt(2.0), kTight);
  EXPECT_NEAR(hits[1].distance, 2.0 * std::sqrt(2.0), kTight);
  expectPoint(hits[0].point, Vector3d(1, 0.3, 0));
  expectPoint(hits[1].point, Vector3d(0, 0.3, 1));
}

TEST(RayCasterCube, RayGrazingAnEdgeTouchesOnce) {
  const Mesh cube = numberedUnitCube();
  const RayCaster caster(cube);
  // x - y = 1 touches the cube only along the edge x = 1, y = 0.
  // Both faces at the edge report it; it is one touching point, not an entry and an exit.
  const auto hits = caster.allHits(Vector3d(2, 1, 0.5), Vector3d(-1, -1, 0));
  ASSERT_EQ(hits.size(), 1u);
  EXPECT_NEAR(hits[0].distance, std::sqrt(2.0), kTight);
  expectPoint(hits[0].point, Vector3d(1, 0, 0.5));
}

TEST(RayCasterCube, RayLeavingTheSurfaceIgnoresItsStartingTriangle) {
  const Mesh cube = numberedUnitCube();
  const RayCaster caster(cube);
  // From a face point straight into the cube: the next crossing is the opposite face.
  const Vector3d onFace(0.3, 0.6, 0.0);
  const auto hit = caster.firstHit(onFace, Vector3d(0, 0, 1));
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->distance, 1.0, kTight);
  EXPECT_EQ(cubeFace(hit->triangle), 5);
  const auto hits = caster.allHits(onFace, Vector3d(0, 0, 1));
  ASSERT_EQ(hits.size(), 1u);
  EXPECT_NEAR(hits[0].distance, 1.0, kTight);
  // Leaving outward there is nothing more to hit.
  EXPECT_FALSE(caster.firstHit(onFace, Vector3d(0, 0, -1)));
  EXPECT_TRUE(caster.allHits(onFace, Vector3d(0, 0, -1)).empty());

  // From a point reconstructed from a previous hit's weights, as the grasp star does.
  const auto entry = caster.firstHit(Vector3d(0.45, 0.15, -3), Vector3d(0, 0.2, 1));
  ASSERT_TRUE(entry);
  const auto exit = caster.firstHit(entry->point, Vector3d(0, 0.2, 1));
  ASSERT_TRUE(exit);
  EXPECT_NEAR(exit->distance, Vector3d(0, 0.2, 1).norm(), 1e-12);
  EXPECT_EQ(cubeFace(exit->triangle), 5);

  // From a diagonal (an edge of two triangles) and from a corner (six triangles).
  const auto fromDiagonal = caster.firstHit(Vector3d(0.5, 0.5, 0), Vector3d(0, 0, 1));
  ASSERT_TRUE(fromDiagonal);
  EXPECT_NEAR(fromDiagonal->distance, 1.0, kTight);
  const auto fromCorner = caster.firstHit(Vector3d::Zero(), Vector3d(1, 1, 1));
  ASSERT_TRUE(fromCorner);
  EXPECT_NEAR(fromCorner->distance, std::sqrt(3.0), kTight);
  expectPoint(fromCorner->point, Vector3d::Ones());
}

TEST(RayCasterCube, RayFromInsideHitsTheWallOnce) {
  const Mesh cube = numberedUnitCube();
  const RayCaster caster(cube);
  const auto hits = caster.allHits(Vector3d(0.5, 0.4, 0.3), Vector3d(1, 0, 0));
  ASSERT_EQ(hits.size(), 1u);
  EXPECT_NEAR(hits[0].distance, 0.5, kTight);
  expectPoint(hits[0].point, Vector3d(1, 0.4, 0.3));
  EXPECT_EQ(cubeFace(hits[0].triangle), 1);
}

// ---- Flat pieces: shared edges and vertices -----------------------------------------------------

TEST(RayCasterFlat, SharedEdgeOfCoplanarTrianglesIsOneHit) {
  Mesh square;
  square.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  square.triangles = {{0, 1, 2}, {0, 2, 3}};
  const RayCaster caster(square);
  for (const double s : {0.5, 0.01, 0.99, 1.0 / 3.0}) {
    const auto hits = caster.allHits(Vector3d(s, s, 1), Vector3d(0, 0, -1));
    ASSERT_EQ(hits.size(), 1u) << "s = " << s;
    EXPECT_NEAR(hits[0].distance, 1.0, kTight);
    expectPoint(hits[0].point, Vector3d(s, s, 0));
    expectConsistent(square, hits[0]);
  }
  // Off the diagonal each side is hit on its own.
  const auto below = caster.allHits(Vector3d(0.7, 0.2, 1), Vector3d(0, 0, -1));
  ASSERT_EQ(below.size(), 1u);
  EXPECT_EQ(below[0].triangle, 0);
  const auto above = caster.allHits(Vector3d(0.2, 0.7, 1), Vector3d(0, 0, -1));
  ASSERT_EQ(above.size(), 1u);
  EXPECT_EQ(above[0].triangle, 1);
}

TEST(RayCasterFlat, VertexOfSixTriangleFanIsOneHit) {
  Mesh fan;
  fan.vertices.emplace_back(0.2, -0.1, 0.5);  // the shared centre
  for (int k = 0; k < 6; ++k) {
    const double angle = std::numbers::pi * k / 3.0 + 0.1;
    fan.vertices.push_back(fan.vertices[0] + Vector3d(std::cos(angle), std::sin(angle), 0));
  }
  for (int k = 0; k < 6; ++k) fan.triangles.emplace_back(0, 1 + k, 1 + (k + 1) % 6);
  const RayCaster caster(fan);
  for (const Vector3d& direction :
       {Vector3d(0, 0, -1), Vector3d(0.3, -0.2, -1), Vector3d(-1, 0.5, -0.2)}) {
    const Vector3d origin = fan.vertices[0] - 2.0 * direction.normalized();
    const auto hits = caster.allHits(origin, direction);
    ASSERT_EQ(hits.size(), 1u) << direction.transpose();
    EXPECT_NEAR(hits[0].distance, 2.0, kTight);
    expectPoint(hits[0].point, fan.vertices[0]);
    expectConsistent(fan, hits[0]);
    const auto first = caster.firstHit(origin, direction);
    ASSERT_TRUE(first);
    EXPECT_NEAR(first->distance, 2.0, kTight);
  }
  // Along a spoke, through the edge shared by two of the six.
  const Vector3d spokePoint = 0.5 * (fan.vertices[0] + fan.vertices[3]);
  const auto hits = caster.allHits(spokePoint + Vector3d(0, 0, 1), Vector3d(0, 0, -1));
  ASSERT_EQ(hits.size(), 1u);
  expectPoint(hits[0].point, spokePoint);
}

// ---- Sphere -------------------------------------------------------------------------------------

class RayCasterSphere : public ::testing::Test {
 protected:
  static constexpr int kStacks = 48;
  static constexpr int kSlices = 96;
  const Vector3d centre_{0.3, -0.2, 0.5};
  const double radius_ = 2.0;
  const Mesh sphere_ = uvSphere(centre_, radius_, kStacks, kSlices);
  const RayCaster caster_{sphere_};

  // The inscribed polyhedron falls short of the sphere by at most r (1 - cos(rho)), rho being the
  // largest angular circumradius of a triangle: under half the diagonal of a UV cell.
  double tessellationError() const {
    const double dTheta = std::numbers::pi / kStacks;
    const double dPhi = 2.0 * std::numbers::pi / kSlices;
    return radius_ * (1.0 - std::cos(0.5 * std::hypot(dTheta, dPhi)));
  }
};

TEST_F(RayCasterSphere, HitsAreWithinTessellationErrorOfTheSphere) {
  std::mt19937 random(20240611u);
  std::normal_distribution<double> gaussian;
  std::uniform_real_distribution<double> uniform(1.2, 6.0);
  const double error = tessellationError();
  for (int i = 0; i < 500; ++i) {
    const Vector3d away =
        Vector3d(gaussian(random), gaussian(random), gaussian(random)).normalized();
    const double range = uniform(random) * radius_;
    const Vector3d origin = centre_ + range * away;
    const auto hit = caster_.firstHit(origin, -away);
    ASSERT_TRUE(hit);
    EXPECT_GE(hit->distance, range - radius_ - 1e-12);
    EXPECT_LE(hit->distance, range - radius_ + error);
    expectConsistent(sphere_, *hit, 1e-12);

    const auto hits = caster_.allHits(origin, -away);
    ASSERT_EQ(hits.size(), 2u) << "ray " << i;
    EXPECT_NEAR(hits[0].distance, hit->distance, 1e-12);
    const double chord = hits[1].distance - hits[0].distance;
    EXPECT_LE(chord, 2.0 * radius_ + 1e-12);
    EXPECT_GE(chord, 2.0 * (radius_ - error));
    for (const RayHit& h : hits) expectConsistent(sphere_, h, 1e-12);
  }
}

TEST_F(RayCasterSphere, RaysThroughPolesAndRingVerticesCrossTwice) {
  // The poles are shared by a whole (non-flat) fan of triangles, ring vertices by six.
  const double range = 3.0 * radius_;
  for (const Vector3d& axis : {Vector3d(0, 0, 1), Vector3d(1, 0, 0), Vector3d(0, 1, 0)}) {
    const auto hits = caster_.allHits(centre_ + range * axis, -axis);
    ASSERT_EQ(hits.size(), 2u) << axis.transpose();
    EXPECT_NEAR(hits[0].distance, range - radius_, 1e-12);
    EXPECT_NEAR(hits[1].distance, range + radius_, 1e-12);
  }
}

// Far from the origin Embree's float noise (~1e-4 here) dwarfs the 1e-9 near bound, and a ray
// restarted on the surface near an edge can see the neighbouring triangle "at" its origin.
TEST(RayCasterFarSphere, RayRestartedOnTheSurfaceFindsOnlyTheExit) {
  const Vector3d centre(1000.3, 2000.1, -500.7);
  const double radius = 2.0;
  const Mesh sphere = uvSphere(centre, radius, 40, 80);
  const RayCaster caster(sphere);
  std::mt19937 random(5u);
  std::normal_distribution<double> gaussian;
  for (int i = 0; i < 2000; ++i) {
    const Vector3d origin =
        centre + 8.0 * Vector3d(gaussian(random), gaussian(random), gaussian(random)).normalized();
    const Vector3d target =
        centre + 1.5 * Vector3d(gaussian(random), gaussian(random), gaussian(random)).normalized();
    const Vector3d direction = target - origin;
    const auto hits = caster.allHits(origin, direction);
    ASSERT_EQ(hits.size(), 2u) << "ray " << i;
    const double chord = hits[1].distance - hits[0].distance;
    const auto onward = caster.allHits(hits[0].point, direction);
    ASSERT_EQ(onward.size(), 1u) << "ray " << i;
    EXPECT_NEAR(onward[0].distance, chord, 1e-3) << "ray " << i;
    const auto next = caster.firstHit(hits[0].point, direction);
    ASSERT_TRUE(next) << "ray " << i;
    EXPECT_NEAR(next->distance, chord, 1e-3) << "ray " << i;
  }
}

TEST_F(RayCasterSphere, MissesPassingOutsideTheSphere) {
  const Vector3d origin = centre_ + Vector3d(0, 0, 10);
  EXPECT_FALSE(caster_.firstHit(origin + Vector3d(radius_ * 1.01, 0, 0), Vector3d(0, 0, -1)));
  EXPECT_TRUE(caster_.allHits(origin + Vector3d(0, radius_ * 1.01, 0), Vector3d(0, 0, -1)).empty());
}

TEST_F(RayCasterSphere, ClosestPointMatchesBruteForceOnRandomBattery) {
  std::mt19937 random(7u);
  std::uniform_real_distribution<double> box(-2.5 * radius_, 2.5 * radius_);
  std::normal_distribution<double> gaussian;
  for (int i = 0; i < 1000; ++i) {
    // Half spread through a box around the sphere, half hugging the surface, where neighbouring
    // triangles compete most closely.
    Vector3d query;
    if (i % 2 == 0) {
      query = centre_ + Vector3d(box(random), box(random), box(random));
    } else {
      const Vector3d away =
          Vector3d(gaussian(random), gaussian(random), gaussian(random)).normalized();
      query = centre_ + radius_ * (1.0 + 0.02 * gaussian(random)) * away;
    }
    const double expected = bruteForceDistance(sphere_, query);
    const auto closest = caster_.closestPoint(query);
    ASSERT_TRUE(closest) << "query " << i;
    EXPECT_NEAR(closest->distance, expected, 1e-12) << "query " << i;
    EXPECT_NEAR((closest->point - query).norm(), closest->distance, 1e-12);
    expectConsistent(sphere_, *closest, 1e-12);
    // The triangle reported really is (one of) the nearest.
    EXPECT_NEAR(triangleDistance(query, corner(sphere_, closest->triangle, 0),
                                 corner(sphere_, closest->triangle, 1),
                                 corner(sphere_, closest->triangle, 2)),
                expected, 1e-12);
  }
}

// A face hint only speeds the search: with the face of a nearby answer, or any face at all, the
// distance is the brute-force one and the face reported is a nearest one.
TEST_F(RayCasterSphere, ClosestPointWithAFaceHintMatchesBruteForce) {
  std::mt19937 random(11u);
  std::normal_distribution<double> gaussian;
  std::uniform_int_distribution<int> anyFace(0, static_cast<int>(sphere_.triangles.size()) - 1);
  for (int i = 0; i < 1000; ++i) {
    const Vector3d away =
        Vector3d(gaussian(random), gaussian(random), gaussian(random)).normalized();
    // A fingertip centre a little off the surface, as a seat's settling asks.
    const Vector3d query = centre_ + (radius_ + 0.1 + 0.05 * gaussian(random)) * away;
    const Vector3d nudged =
        query + 0.05 * Vector3d(gaussian(random), gaussian(random), gaussian(random));
    const auto near = caster_.closestPoint(nudged);
    ASSERT_TRUE(near);
    const double expected = bruteForceDistance(sphere_, query);
    for (const int hint : {near->triangle, anyFace(random)}) {
      const auto closest = caster_.closestPoint(query, RayCaster::kUnbounded, hint);
      ASSERT_TRUE(closest) << "query " << i;
      EXPECT_NEAR(closest->distance, expected, 1e-12) << "query " << i << " hint " << hint;
      expectConsistent(sphere_, *closest, 1e-12);
      EXPECT_NEAR(triangleDistance(query, corner(sphere_, closest->triangle, 0),
                                   corner(sphere_, closest->triangle, 1),
                                   corner(sphere_, closest->triangle, 2)),
                  expected, 1e-12);
    }
    // A hint beyond max_distance does not stretch it.
    EXPECT_FALSE(caster_.closestPoint(query, 0.5 * expected, near->triangle));
  }
}

// ---- Cube: closest point ------------------------------------------------------------------------

TEST(RayCasterCubeClosest, MatchesAnalyticClosestPointInEveryRegion) {
  const Mesh cube = numberedUnitCube();
  const RayCaster caster(cube);
  struct Case {
    Vector3d query;
    Vector3d expected;
  };
  const Case cases[] = {
      {{0.3, 0.4, -0.5}, {0.3, 0.4, 0.0}},    // below the z = 0 face
      {{0.6, 1.7, 0.2}, {0.6, 1.0, 0.2}},     // beside the y = 1 face
      {{0.5, 0.5, 1.25}, {0.5, 0.5, 1.0}},    // above a diagonal
      {{1.5, 0.4, -0.5}, {1.0, 0.4, 0.0}},    // edge region
      {{-0.3, 0.8, 1.1}, {0.0, 0.8, 1.0}},    // edge region
      {{1.2, 1.3, 1.4}, {1.0, 1.0, 1.0}},     // corner region
      {{-1.0, -2.0, -0.5}, {0.0, 0.0, 0.0}},  // corner region
      {{0.2, 0.5, 0.6}, {0.0, 0.5, 0.6}},     // inside, nearest the x = 0 wall
      {{0.5, 0.45, 0.9}, {0.5, 0.45, 1.0}},   // inside, nearest the top
      {{0.7, 0.2, 0.0}, {0.7, 0.2, 0.0}},     // on the surface
  };
  for (const Case& c : cases) {
    const auto closest = caster.closestPoint(c.query);
    ASSERT_TRUE(closest) << c.query.transpose();
    expectPoint(closest->point, c.expected);
    EXPECT_NEAR(closest->distance, (c.expected - c.query).norm(), kTight);
    expectConsistent(cube, *closest);
  }
}

TEST(RayCasterCubeClosest, MaxDistanceIsHonoured) {
  const Mesh cube = numberedUnitCube();
  const RayCaster caster(cube);
  const Vector3d query(0.3, 0.4, -0.5);
  EXPECT_FALSE(caster.closestPoint(query, 0.4));
  EXPECT_FALSE(caster.closestPoint(query, 0.5 - 1e-9));
  const auto atLimit = caster.closestPoint(query, 0.5);
  ASSERT_TRUE(atLimit);
  EXPECT_NEAR(atLimit->distance, 0.5, kTight);
  EXPECT_TRUE(caster.closestPoint(query, 0.6));
  EXPECT_FALSE(caster.closestPoint(Vector3d(5, 5, 5), 1.0));
  EXPECT_FALSE(caster.closestPoint(query, -1.0));
}

TEST(RayCasterCubeClosest, MatchesBruteForceOnRandomBattery) {
  const Mesh cube = numberedUnitCube();
  const RayCaster caster(cube);
  std::mt19937 random(99u);
  std::uniform_real_distribution<double> box(-1.0, 2.0);
  for (int i = 0; i < 1000; ++i) {
    const Vector3d query(box(random), box(random), box(random));
    // The cube's own analytic answer, independent of any triangle code.
    const Vector3d clamped = query.cwiseMax(0.0).cwiseMin(1.0);
    double expected = (clamped - query).norm();
    if (expected == 0.0) {
      expected = std::min({query.minCoeff(), 1.0 - query.maxCoeff()});
    }
    const auto closest = caster.closestPoint(query);
    ASSERT_TRUE(closest);
    EXPECT_NEAR(closest->distance, expected, kTight) << query.transpose();
    EXPECT_NEAR(closest->distance, bruteForceDistance(cube, query), kTight);
    expectConsistent(cube, *closest);
  }
}

TEST(RayCasterCubeClosest, PointsWithinMatchBruteForceTriangleByTriangle) {
  const Mesh sphere = makeIcosphere(Vector3d(0.1, -0.2, 0.3), 1.0, 3);
  const RayCaster caster(sphere);
  std::mt19937 random(7u);
  std::uniform_real_distribution<double> box(-1.5, 1.5);
  for (int i = 0; i < 200; ++i) {
    const Vector3d query(box(random), box(random), box(random));
    const double radius = 0.05 + 0.3 * std::uniform_real_distribution<double>(0.0, 1.0)(random);
    std::vector<int> expected;
    for (std::size_t t = 0; t < sphere.triangles.size(); ++t) {
      Mesh one;
      for (int k = 0; k < 3; ++k)
        one.vertices.push_back(sphere.vertices[static_cast<std::size_t>(sphere.triangles[t][k])]);
      one.triangles.push_back(Eigen::Vector3i(0, 1, 2));
      if (bruteForceDistance(one, query) <= radius) expected.push_back(static_cast<int>(t));
    }
    std::vector<int> found;
    for (const ClosestPoint& point : caster.pointsWithin(query, radius)) {
      EXPECT_LE(point.distance, radius);
      found.push_back(point.triangle);
    }
    std::sort(found.begin(), found.end());
    EXPECT_EQ(found, expected) << query.transpose() << " r " << radius;
  }
  EXPECT_TRUE(caster.pointsWithin(Vector3d(5, 5, 5), 1.0).empty());
}

// ---- Edge cases ---------------------------------------------------------------------------------

TEST(RayCasterEdgeCases, EmptyMeshNeverHits) {
  const Mesh empty;
  const RayCaster caster(empty);
  EXPECT_FALSE(caster.firstHit(Vector3d::Zero(), Vector3d(1, 0, 0)));
  EXPECT_TRUE(caster.allHits(Vector3d::Zero(), Vector3d(1, 0, 0)).empty());
  EXPECT_FALSE(caster.closestPoint(Vector3d::Zero()));

  Mesh verticesOnly;
  verticesOnly.vertices = {{0, 0, 0}, {1, 0, 0}};
  const RayCaster pointsCaster(verticesOnly);
  EXPECT_FALSE(pointsCaster.firstHit(Vector3d(-1, 0, 0), Vector3d(1, 0, 0)));
  EXPECT_FALSE(pointsCaster.closestPoint(Vector3d::Zero()));
}

TEST(RayCasterEdgeCases, DegenerateTrianglesDoNotBreakQueries) {
  Mesh mesh = numberedUnitCube();
  const int first = static_cast<int>(mesh.vertices.size());
  // A needle: three collinear points above the cube.
  mesh.vertices.emplace_back(0.5, 0.5, 2.0);
  mesh.vertices.emplace_back(1.5, 0.5, 2.0);
  mesh.vertices.emplace_back(2.5, 0.5, 2.0);
  // A point: one vertex used three times.
  mesh.vertices.emplace_back(5.0, 5.0, 5.0);
  mesh.triangles.emplace_back(first, first + 1, first + 2);
  mesh.triangles.emplace_back(first + 3, first + 3, first + 3);
  // Two coincident corners.
  mesh.triangles.emplace_back(first, first, first + 2);
  const int needle = 12;
  const int point = 13;

  const RayCaster caster(mesh);
  // The rays cross the needle, which has no area, and reach the cube top.
  for (const Vector3d& origin : {Vector3d(0.5, 0.5, 3.0), Vector3d(0.8, 0.5, 3.0)}) {
    const auto hit = caster.firstHit(origin, Vector3d(0, 0, -1));
    ASSERT_TRUE(hit);
    EXPECT_LT(hit->triangle, 12);
    EXPECT_NEAR(hit->distance, 2.0, kTight);
    const auto hits = caster.allHits(origin, Vector3d(0, 0, -1));
    ASSERT_EQ(hits.size(), 2u);
    EXPECT_NEAR(hits[1].distance, 3.0, kTight);
  }
  EXPECT_FALSE(caster.firstHit(Vector3d(5, 5, 6), Vector3d(0, 0, -1)));

  const auto nearNeedle = caster.closestPoint(Vector3d(1.5, 0.5, 2.3));
  ASSERT_TRUE(nearNeedle);
  EXPECT_NEAR(nearNeedle->distance, 0.3, kTight);
  expectPoint(nearNeedle->point, Vector3d(1.5, 0.5, 2.0));
  EXPECT_TRUE(nearNeedle->triangle == needle || nearNeedle->triangle == needle + 2);
  expectConsistent(mesh, *nearNeedle);

  const auto beyondNeedle = caster.closestPoint(Vector3d(3.0, 0.5, 2.0));
  ASSERT_TRUE(beyondNeedle);
  EXPECT_NEAR(beyondNeedle->distance, 0.5, kTight);

  const auto nearPoint = caster.closestPoint(Vector3d(5.0, 5.1, 5.0));
  ASSERT_TRUE(nearPoint);
  EXPECT_EQ(nearPoint->triangle, point);
  EXPECT_NEAR(nearPoint->distance, 0.1, kTight);
  expectConsistent(mesh, *nearPoint);

  // The cube still answers as before.
  const auto closest = caster.closestPoint(Vector3d(0.3, 0.4, -0.5));
  ASSERT_TRUE(closest);
  EXPECT_NEAR(closest->distance, 0.5, kTight);

  std::mt19937 random(3u);
  std::uniform_real_distribution<double> box(-1.0, 6.0);
  for (int i = 0; i < 200; ++i) {
    const Vector3d query(box(random), box(random), box(random));
    const auto found = caster.closestPoint(query);
    ASSERT_TRUE(found);
    EXPECT_NEAR(found->distance, bruteForceDistance(mesh, query), kTight);
  }
}

TEST(RayCasterEdgeCases, InvalidIndicesAndCoordinatesAreRejectedByName) {
  const auto refusal = [](const Mesh& mesh) {
    return srps::test::thrownMessage<std::invalid_argument>([&] { RayCaster caster(mesh); });
  };
  Mesh mesh = numberedUnitCube();
  const std::size_t last = mesh.triangles.size();
  mesh.triangles.emplace_back(0, 1, 8);
  EXPECT_EQ(refusal(mesh), "RayCaster: triangle " + std::to_string(last) +
                               " refers to vertex 8 but the mesh has 8 vertices");
  mesh.triangles.back() = Vector3i(0, -1, 2);
  EXPECT_EQ(refusal(mesh), "RayCaster: triangle " + std::to_string(last) +
                               " refers to vertex -1 but the mesh has 8 vertices");
  mesh = numberedUnitCube();
  mesh.vertices[5].z() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(refusal(mesh), "RayCaster: vertex 5 has a non-finite coordinate (nan)");
  // Embree traces only within ±1.844e18; kMaxMeshCoordinate is the bound.
  mesh = numberedUnitCube();
  mesh.vertices[2].x() = -4e18;
  EXPECT_EQ(refusal(mesh),
            "RayCaster: vertex 2 has a coordinate beyond 1e+18 in magnitude (-4e+18)");
}

TEST(RayCasterEdgeCases, CasterOwnsItsGeometryAndMoves) {
  auto mesh = std::make_unique<Mesh>(numberedUnitCube());
  RayCaster caster(*mesh);
  mesh.reset();
  RayCaster moved(std::move(caster));
  const auto hit = moved.firstHit(Vector3d(0.5, 0.5, -1), Vector3d(0, 0, 1));
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->distance, 1.0, kTight);
  // A moved-from caster answers nothing rather than crashing.
  EXPECT_FALSE(caster.firstHit(Vector3d(0.5, 0.5, -1), Vector3d(0, 0, 1)));

  RayCaster other(Mesh{});
  other = std::move(moved);
  EXPECT_TRUE(other.closestPoint(Vector3d(2, 2, 2)));
}

TEST(RayCasterEdgeCases, ConcurrentQueriesAgreeWithSerialOnes) {
  const Mesh sphere = uvSphere(Vector3d::Zero(), 1.0, 32, 64);
  const RayCaster caster(sphere);
  std::vector<Vector3d> origins;
  std::mt19937 random(11u);
  std::normal_distribution<double> gaussian;
  for (int i = 0; i < 2000; ++i) {
    origins.push_back(3.0 * Vector3d(gaussian(random), gaussian(random), gaussian(random)));
  }
  std::vector<double> serial;
  for (const Vector3d& o : origins) {
    serial.push_back(caster.firstHit(o, -o)->distance + caster.closestPoint(o)->distance +
                     static_cast<double>(caster.allHits(o, -o).size()));
  }
  std::vector<double> parallel(origins.size());
  auto work = [&](std::size_t begin) {
    for (std::size_t i = begin; i < origins.size(); i += 2) {
      const Vector3d& o = origins[i];
      parallel[i] = caster.firstHit(o, -o)->distance + caster.closestPoint(o)->distance +
                    static_cast<double>(caster.allHits(o, -o).size());
    }
  };
  std::thread a(work, 0);
  std::thread b(work, 1);
  a.join();
  b.join();
  EXPECT_EQ(serial, parallel);
}

}  // namespace
}  // namespace srps::modeling
