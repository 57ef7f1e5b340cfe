#include "modeling/geometry/mesh_topology.hpp"

#include "modeling/geometry/mesh_measures.hpp"
#include "modeling/geometry/primitive_meshes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace srps::modeling {
namespace {

Mesh unitCube() { return makeBox(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones()); }

TEST(MeshTopology, CubeIsClosedManifoldAndConsistent) {
  const MeshTopology topo = analyzeTopology(unitCube());
  EXPECT_EQ(topo.edges.size(), 18u);  // Euler: V − E + F = 2 with V = 8, F = 12
  EXPECT_TRUE(topo.closed());
  EXPECT_TRUE(topo.manifold());
  EXPECT_TRUE(topo.consistentlyOriented());
  EXPECT_EQ(topo.components, 1);
  EXPECT_TRUE(topo.degenerate_triangles.empty());
}

TEST(MeshTopology, RemovingAFaceOpensFourBoundaryEdges) {
  Mesh cube = unitCube();
  cube.triangles.erase(cube.triangles.begin(), cube.triangles.begin() + 2);  // one square face
  const MeshTopology topo = analyzeTopology(cube);
  EXPECT_FALSE(topo.closed());
  EXPECT_EQ(topo.boundary_edges.size(), 4u);
  EXPECT_TRUE(topo.manifold());
}

TEST(MeshTopology, ThreeTrianglesOnOneEdgeAreNonManifold) {
  Mesh fin;
  fin.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}};
  fin.triangles = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};
  const MeshTopology topo = analyzeTopology(fin);
  ASSERT_EQ(topo.nonmanifold_edges.size(), 1u);
  const auto& edge = topo.edges[topo.nonmanifold_edges[0]];
  EXPECT_EQ(edge.a, 0);
  EXPECT_EQ(edge.b, 1);
  EXPECT_EQ(edge.triangles.size(), 3u);
  EXPECT_FALSE(topo.closed());
}

TEST(MeshTopology, DegenerateTrianglesAreNamed) {
  Mesh mesh;
  mesh.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {2, 0, 0}};
  mesh.triangles = {{0, 1, 2}, {0, 1, 3}, {2, 2, 1}};  // collinear, repeated vertex
  const MeshTopology topo = analyzeTopology(mesh);
  EXPECT_EQ(topo.degenerate_triangles, (std::vector<int>{1, 2}));
}

TEST(OrientOutward, RepairsRandomFlipsOnASphere) {
  Mesh sphere = makeIcosphere(Eigen::Vector3d(0.3, -0.2, 5.0), 1.5, 3);
  const double reference = signedVolume(sphere);
  ASSERT_GT(reference, 0.0);
  std::mt19937 rng(7);
  std::size_t flipped = 0;
  for (auto& tri : sphere.triangles)
    if (rng() % 3 == 0) std::swap(tri[1], tri[2]), ++flipped;
  ASSERT_GT(flipped, 0u);
  ASSERT_FALSE(analyzeTopology(sphere).consistentlyOriented());
  const OrientationReport report = orientOutward(sphere);
  EXPECT_TRUE(report.orientable);
  EXPECT_EQ(report.flipped_triangles, flipped);
  EXPECT_TRUE(analyzeTopology(sphere).consistentlyOriented());
  EXPECT_NEAR(signedVolume(sphere), reference, 1e-12 * reference);
}

TEST(OrientOutward, TurnsAnInsideOutCubeOutward) {
  Mesh cube = unitCube();
  for (auto& tri : cube.triangles) std::swap(tri[1], tri[2]);
  ASSERT_LT(signedVolume(cube), 0.0);
  EXPECT_EQ(orientOutward(cube).flipped_triangles, 12u);
  EXPECT_NEAR(signedVolume(cube), 1.0, 1e-15);
}

TEST(OrientOutward, ACavityFacesInward) {
  // A hollow ball: the outer sphere bounds the solid outward, the inner one faces the cavity.
  Mesh outer = makeIcosphere(Eigen::Vector3d::Zero(), 2.0, 2);
  const Mesh inner = makeIcosphere(Eigen::Vector3d::Zero(), 1.0, 2);
  const int offset = static_cast<int>(outer.vertices.size());
  outer.vertices.insert(outer.vertices.end(), inner.vertices.begin(), inner.vertices.end());
  for (const auto& tri : inner.triangles)
    outer.triangles.push_back(tri + Eigen::Vector3i::Constant(offset));
  const double expected = signedVolume(makeIcosphere(Eigen::Vector3d::Zero(), 2.0, 2)) -
                          signedVolume(makeIcosphere(Eigen::Vector3d::Zero(), 1.0, 2));
  orientOutward(outer);
  EXPECT_NEAR(signedVolume(outer), expected, 1e-12);
  // Both shells were given outward winding on input; only the inner one had to turn.
  Mesh again = outer;
  EXPECT_EQ(orientOutward(again).flipped_triangles, 0u);
}

TEST(OrientOutward, MobiusBandIsNotOrientable) {
  Mesh band;
  const int n = 12;
  for (int i = 0; i < n; ++i) {
    const double t = 2.0 * std::numbers::pi * i / n, w = 0.3 * std::cos(t / 2),
                 h = 0.3 * std::sin(t / 2);
    band.vertices.emplace_back((1 + w) * std::cos(t), (1 + w) * std::sin(t), h);
    band.vertices.emplace_back((1 - w) * std::cos(t), (1 - w) * std::sin(t), -h);
  }
  for (int i = 0; i < n; ++i) {
    const int a = 2 * i, b = 2 * i + 1;
    // The last strip joins the first with its sides swapped: the half twist.
    const int c = i + 1 < n ? 2 * (i + 1) : 1, d = i + 1 < n ? 2 * (i + 1) + 1 : 0;
    band.triangles.emplace_back(a, b, c);
    band.triangles.emplace_back(b, d, c);
  }
  EXPECT_FALSE(orientOutward(band).orientable);
}

}  // namespace
}  // namespace srps::modeling
