#include "modeling/geometry/vertex_normals.hpp"

#include "modeling/geometry/primitive_meshes.hpp"

#include <gtest/gtest.h>

#include <Eigen/QR>

#include <numbers>
#include <random>

namespace srps::modeling {
namespace {

// Eq. (1) written the paper's way, independently of the library: for each vertex, the line from
// it through the point meets the opposite edge; a1 is the distance vertex→point, a2 point→edge,
// and the vertex normal is weighted by a2 / (a1 + a2).
Eigen::Vector3d paperNormal(const Eigen::Vector3d (&corner)[3], const Eigen::Vector3d (&normal)[3],
                            const Eigen::Vector3d& x) {
  Eigen::Vector3d s = Eigen::Vector3d::Zero();
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d& v = corner[i];
    const Eigen::Vector3d& p = corner[(i + 1) % 3];
    const Eigen::Vector3d& q = corner[(i + 2) % 3];
    // Solve v + t (x − v) = p + u (q − p) in the least-squares sense (the lines are coplanar).
    Eigen::Matrix<double, 3, 2> A;
    A.col(0) = x - v;
    A.col(1) = p - q;
    const Eigen::Vector2d tu = A.colPivHouseholderQr().solve(p - v);
    const Eigen::Vector3d edge_point = v + tu[0] * (x - v);
    const double a1 = (x - v).norm(), a2 = (edge_point - x).norm();
    s += normal[i] * a2 / (a1 + a2);
  }
  return s.normalized();
}

TEST(VertexNormals, AreAreaWeightedAndNotNormalised) {
  // A flat fan of four right triangles of area 0.5, 0.5, 2 and 2 around the origin.
  Mesh fan;
  fan.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {-2, 0, 0}, {0, -2, 0}};
  fan.triangles = {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 1}};
  const auto normals = areaWeightedVertexNormals(fan);
  ASSERT_EQ(normals.size(), 5u);
  EXPECT_TRUE(normals[0].isApprox(Eigen::Vector3d(0, 0, 0.5 + 1.0 + 2.0 + 1.0)));
  EXPECT_TRUE(normals[1].isApprox(Eigen::Vector3d(0, 0, 0.5 + 1.0)));
  EXPECT_TRUE(normals[3].isApprox(Eigen::Vector3d(0, 0, 1.0 + 2.0)));
}

TEST(VertexNormals, CubeCornerWeightsEachFaceByItsTriangleArea) {
  const Mesh cube = makeBox(Eigen::Vector3d::Zero(), Eigen::Vector3d(1, 2, 3));
  const auto normals = areaWeightedVertexNormals(cube);
  for (std::size_t v = 0; v < cube.vertices.size(); ++v) {
    // Outward face normals at this corner, weighted by the areas of the triangles that use it.
    Eigen::Vector3d expected = Eigen::Vector3d::Zero();
    for (std::size_t t = 0; t < cube.triangles.size(); ++t)
      for (int k = 0; k < 3; ++k)
        if (cube.triangles[t][k] == static_cast<int>(v)) {
          const Eigen::Vector3d& a = cube.corner(t, 0);
          const Eigen::Vector3d& b = cube.corner(t, 1);
          const Eigen::Vector3d& c = cube.corner(t, 2);
          expected += 0.5 * (b - a).cross(c - a);
        }
    EXPECT_TRUE(normals[v].isApprox(expected)) << "vertex " << v;
    // Points away from the box centre: outward.
    EXPECT_GT(normals[v].dot(cube.vertices[v] - Eigen::Vector3d(0.5, 1, 1.5)), 0.0);
  }
}

TEST(InterpolatedNormal, AtAVertexIsThatVertexNormalsDirection) {
  const Mesh sphere = makeIcosphere(Eigen::Vector3d::Zero(), 1.0, 2);
  const auto normals = areaWeightedVertexNormals(sphere);
  for (std::size_t t = 0; t < sphere.triangles.size(); t += 7)
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3d bary = Eigen::Vector3d::Zero();
      bary[k] = 1.0;
      const Eigen::Vector3d s = interpolatedNormal(sphere, normals, static_cast<int>(t), bary);
      EXPECT_NEAR(s.norm(), 1.0, 1e-15);
      EXPECT_TRUE(s.isApprox(normals[static_cast<std::size_t>(sphere.triangles[t][k])].normalized(),
                             1e-14));
    }
}

TEST(InterpolatedNormal, OnAFlatPatchEqualsTheFaceNormal) {
  Mesh fan;
  fan.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {-2, 0, 0}, {0, -2, 0}};
  fan.triangles = {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 1}};
  const auto normals = areaWeightedVertexNormals(fan);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 100; ++i) {
    double a = u(rng), b = u(rng);
    if (a + b > 1) a = 1 - a, b = 1 - b;
    const Eigen::Vector3d s =
        interpolatedNormal(fan, normals, i % 4, Eigen::Vector3d(1 - a - b, a, b));
    EXPECT_TRUE(s.isApprox(Eigen::Vector3d::UnitZ(), 1e-15));
  }
}

TEST(InterpolatedNormal, MatchesThePapersDistanceWeights) {
  const Mesh sphere = makeIcosphere(Eigen::Vector3d(0.1, 0.2, 0.3), 0.5, 1);
  const auto normals = areaWeightedVertexNormals(sphere);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.05, 0.9);
  for (std::size_t t = 0; t < sphere.triangles.size(); ++t) {
    double a = u(rng), b = u(rng);
    if (a + b > 0.95) a *= 0.5, b *= 0.5;
    const Eigen::Vector3d bary(1 - a - b, a, b);
    const Eigen::Vector3d corner[3] = {sphere.corner(t, 0), sphere.corner(t, 1),
                                       sphere.corner(t, 2)};
    const Eigen::Vector3d normal[3] = {normals[sphere.triangles[t][0]],
                                       normals[sphere.triangles[t][1]],
                                       normals[sphere.triangles[t][2]]};
    const Eigen::Vector3d x = bary[0] * corner[0] + bary[1] * corner[1] + bary[2] * corner[2];
    EXPECT_TRUE(interpolatedNormal(sphere, normals, static_cast<int>(t), bary)
                    .isApprox(paperNormal(corner, normal, x), 1e-10))
        << "triangle " << t;
  }
}

TEST(CreasedCornerNormals, OnABoxEveryFaceKeepsItsOwnNormal) {
  const Mesh box = makeBox(Eigen::Vector3d(-1, -1, -1), Eigen::Vector3d(1, 1, 0));
  const CornerNormals corners = creasedCornerNormals(box, 30.0 * std::numbers::pi / 180.0);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(0.0, 0.5);
  for (std::size_t t = 0; t < box.triangles.size(); ++t) {
    const Eigen::Vector3d bary(u(rng), u(rng), 0.0);
    const Eigen::Vector3d s =
        interpolatedNormal(box, corners, static_cast<int>(t),
                           Eigen::Vector3d(bary[0], bary[1], 1 - bary[0] - bary[1]));
    EXPECT_TRUE(s.isApprox(box.areaNormal(t).normalized(), 1e-14)) << "triangle " << t;
  }
}

TEST(CreasedCornerNormals, WithNoCreaseAreThePapersVertexNormals) {
  const Mesh box = makeBox(Eigen::Vector3d(-1, -1, -1), Eigen::Vector3d(1, 1, 0));
  const auto vertex_normals = areaWeightedVertexNormals(box);
  const CornerNormals corners = creasedCornerNormals(box, std::numbers::pi);
  for (std::size_t t = 0; t < box.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k)
      EXPECT_TRUE(corners[t][static_cast<std::size_t>(k)].isApprox(
          vertex_normals[static_cast<std::size_t>(box.triangles[t][k])]));
}

TEST(InterpolatedNormal, RejectsATriangleOutsideTheMesh) {
  const Mesh cube = makeBox(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones());
  const auto normals = areaWeightedVertexNormals(cube);
  EXPECT_THROW(interpolatedNormal(cube, normals, 12, Eigen::Vector3d(1, 0, 0)), std::out_of_range);
}

}  // namespace
}  // namespace srps::modeling
