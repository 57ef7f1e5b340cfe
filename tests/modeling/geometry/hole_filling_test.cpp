#include "modeling/geometry/hole_filling.hpp"

#include "modeling/geometry/detail/mesh_self_intersection.hpp"
#include "modeling/geometry/mesh_io.hpp"
#include "modeling/geometry/mesh_measures.hpp"
#include "modeling/geometry/mesh_topology.hpp"
#include "modeling/geometry/primitive_meshes.hpp"
#include "tests/support/test_data.hpp"
#include "tests/support/thrown_message.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace srps::modeling {
namespace {

using Eigen::Vector3d;
using ::testing::HasSubstr;

// A cube of 8 × 8 × 8 voxels of 1 cm, 0.08 m on a side: 64 squares of two triangles a face.
Mesh voxelCube() {
  VoxelGrid grid(8, 8, 8, 0.01, Vector3d::Zero());
  for (int k = 0; k < 8; ++k)
    for (int j = 0; j < 8; ++j)
      for (int i = 0; i < 8; ++i) grid.set(i, j, k, true);
  return makeVoxelSurface(grid);
}

void removeTriangles(Mesh& mesh, const std::function<bool(const Vector3d&)>& at_centroid) {
  std::erase_if(mesh.triangles, [&](const Eigen::Vector3i& t) {
    return at_centroid((mesh.vertices[t[0]] + mesh.vertices[t[1]] + mesh.vertices[t[2]]) / 3.0);
  });
}

// Squares of the top face (z = 0.08) with their lower corner at (x, y) in centimetres.
std::function<bool(const Vector3d&)> topSquares(std::vector<std::pair<int, int>> squares) {
  return [squares](const Vector3d& c) {
    if (c.z() < 0.0799) return false;
    for (const auto& [x, y] : squares)
      if (c.x() > 0.01 * x && c.x() < 0.01 * (x + 1) && c.y() > 0.01 * y && c.y() < 0.01 * (y + 1))
        return true;
    return false;
  };
}

std::string refusal(const Mesh& mesh) {
  return srps::test::thrownMessage<std::invalid_argument>([&] { fillHoles(mesh); });
}

void expectClosedExtension(const Mesh& open, const HoleFilling& filled) {
  const MeshTopology topo = analyzeTopology(filled.mesh);
  EXPECT_TRUE(topo.closed());
  EXPECT_TRUE(topo.manifold());
  EXPECT_TRUE(topo.consistentlyOriented());
  EXPECT_EQ(filled.original_triangles, open.triangleCount());
  ASSERT_GE(filled.mesh.vertexCount(), open.vertexCount());
  for (std::size_t v = 0; v < open.vertexCount(); ++v)
    ASSERT_EQ(filled.mesh.vertices[v], open.vertices[v]) << v;
  for (std::size_t t = 0; t < open.triangleCount(); ++t)
    ASSERT_EQ(filled.mesh.triangles[t], open.triangles[t]) << t;
  // No patch cuts through the surface: the crossings are the open mesh's own.
  const std::size_t all = filled.mesh.triangleCount() * filled.mesh.triangleCount();
  EXPECT_EQ(findSelfIntersections(filled.mesh, all).first_pairs,
            findSelfIntersections(open, all).first_pairs);
}

TEST(HoleFilling, AClosedMeshComesBackAsItIs) {
  const Mesh ball = makeIcosphere(Vector3d::Zero(), 0.05, 2);
  const HoleFilling filled = fillHoles(ball);
  EXPECT_TRUE(filled.holes.empty());
  EXPECT_EQ(filled.mesh.vertices, ball.vertices);
  EXPECT_EQ(filled.mesh.triangles, ball.triangles);
}

TEST(HoleFilling, ASquareMissingFromACubeIsClosedFlat) {
  Mesh cube = voxelCube();
  removeTriangles(cube, topSquares({{3, 4}}));
  const HoleFilling filled = fillHoles(cube);
  expectClosedExtension(cube, filled);
  ASSERT_EQ(filled.holes.size(), 1u);
  EXPECT_EQ(filled.holes[0].boundary_edges, 4u);
  EXPECT_NEAR(filled.holes[0].perimeter, 0.04, 1e-12);
  // The hole is planar, so its patch lies in the face and the cube's volume comes back.
  EXPECT_NEAR(signedVolume(filled.mesh), 0.08 * 0.08 * 0.08, 1e-12);
}

TEST(HoleFillingRefuses, AHoleAboveHalfTheDiagonalNamingItsSizeAndTheLimit) {
  // Four squares of the voxel cube: perimeter 0.08 m, above half of the 0.1386 m diagonal.
  Mesh cube = voxelCube();
  removeTriangles(cube, topSquares({{3, 4}, {4, 4}, {3, 5}, {4, 5}}));
  EXPECT_THAT(refusal(cube),
              HasSubstr("(8 boundary edges, perimeter 0.08 m) is larger than the holes that are "
                        "filled: a perimeter of at most 0.069282 m, 0.5 of the bounding box's "
                        "0.138564 m diagonal"));
  // A box without its lid: 0.4 m around, the diagonal 0.173 m.
  Mesh lidless = makeBox(Vector3d::Zero(), Vector3d::Constant(0.1));
  removeTriangles(lidless, [](const Vector3d& c) { return c.z() > 0.0999; });
  EXPECT_THAT(refusal(lidless),
              HasSubstr("(4 boundary edges, perimeter 0.4 m) is larger than the holes that are "
                        "filled: a perimeter of at most 0.0866025 m"));
  EXPECT_THAT(refusal(lidless), ::testing::StartsWith("the hole at vertex "));
  // The same box missing one triangle of its lid: 0.34 m around, still large against the box.
  Mesh chipped = makeBox(Vector3d::Zero(), Vector3d::Constant(0.1));
  const auto lid = std::find_if(chipped.triangles.begin(), chipped.triangles.end(),
                                [&](const Eigen::Vector3i& t) {
                                  return chipped.vertices[t[0]].z() + chipped.vertices[t[1]].z() +
                                             chipped.vertices[t[2]].z() >
                                         0.2999;
                                });
  chipped.triangles.erase(lid);
  EXPECT_THAT(refusal(chipped),
              HasSubstr("(3 boundary edges, perimeter 0.341421 m) is larger than"));
}

TEST(HoleFillingRefuses, ABorderThroughAVertexTwice) {
  // Two squares meeting at their corner (4, 4): one border that passes through it twice.
  Mesh cube = voxelCube();
  removeTriangles(cube, topSquares({{3, 3}, {4, 4}}));
  EXPECT_THAT(refusal(cube), HasSubstr("passes twice through vertex"));
  EXPECT_THAT(refusal(cube),
              HasSubstr("at (0.040000000000000001, 0.040000000000000001, 0.080000000000000002)"));
}

TEST(HoleFillingRefuses, ANonManifoldEdge) {
  Mesh fin = makeBox(Vector3d::Zero(), Vector3d::Constant(0.1));
  fin.vertices.emplace_back(0.05, -0.1, -0.1);
  const int a = fin.triangles[0][0], b = fin.triangles[0][1];
  fin.triangles.emplace_back(a, b, static_cast<int>(fin.vertexCount()) - 1);
  EXPECT_THAT(refusal(fin), HasSubstr("1 non-manifold edges, the first"));
  EXPECT_THAT(refusal(fin),
              HasSubstr("in 3 triangles: hole filling needs edges of one or two triangles"));
}

TEST(HoleFilling, CurvedHolesOfABallAreFairedCloseToTheBall) {
  // The five triangles around vertex 0 of an icosphere, and one triangle elsewhere.
  const Mesh ball = makeIcosphere(Vector3d::Zero(), 0.05, 3);
  Mesh open = ball;
  const Vector3d elsewhere = Vector3d(0.3, -0.5, 0.81).normalized();
  std::size_t farthest = 0;
  for (std::size_t t = 0; t < ball.triangleCount(); ++t)
    if ((ball.corner(t, 0) + ball.corner(t, 1) + ball.corner(t, 2)).dot(elsewhere) >
        (ball.corner(farthest, 0) + ball.corner(farthest, 1) + ball.corner(farthest, 2))
            .dot(elsewhere))
      farthest = t;
  open.triangles.erase(open.triangles.begin() + static_cast<std::ptrdiff_t>(farthest));
  std::erase_if(open.triangles, [](const Eigen::Vector3i& t) { return (t.array() == 0).any(); });
  ASSERT_EQ(ball.triangleCount() - open.triangleCount(),
            6u);  // vertex 0 of an icosahedron has valence 5
  const HoleFilling filled = fillHoles(open);
  expectClosedExtension(open, filled);
  ASSERT_EQ(filled.holes.size(), 2u);
  // The patches replace a cap of under 1 % of the ball's surface: its volume is the ball's to
  // well within that share.
  EXPECT_NEAR(signedVolume(filled.mesh), signedVolume(ball), 0.002 * signedVolume(ball));
}

// The reference volume of an open mesh closed by flat fans: each border cycle (traced here from
// the directed edges that have no twin) joined to its centroid, summed with the mesh's own
// triangles by the divergence theorem (tetrahedra to the origin). Independent of fillHoles and of
// CGAL; a faired patch bulges a little beyond a flat fan over the same border, so for small
// holes the two volumes agree to a small share.
struct FanReference {
  double volume = 0.0;
  std::vector<std::pair<std::size_t, double>>
      holes;  // boundary edges and perimeter, by smallest vertex
};

FanReference fanReference(const Mesh& mesh) {
  auto tetra = [](const Vector3d& a, const Vector3d& b, const Vector3d& c) {
    return a.dot(b.cross(c)) / 6.0;
  };
  FanReference ref;
  std::set<std::pair<int, int>> directed;
  for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
    for (int k = 0; k < 3; ++k)
      directed.insert({mesh.triangles[t][k], mesh.triangles[t][(k + 1) % 3]});
    ref.volume += tetra(mesh.corner(t, 0), mesh.corner(t, 1), mesh.corner(t, 2));
  }
  std::map<int, int> border;  // the hole's side runs b → a beside a triangle's a → b
  for (const auto& [a, b] : directed)
    if (!directed.count({b, a})) border[b] = a;
  std::set<int> seen;
  for (const auto& [start, ignored] : border) {
    if (seen.count(start)) continue;
    std::vector<int> loop;
    for (int v = start; !seen.count(v); v = border.at(v)) seen.insert(v), loop.push_back(v);
    Vector3d centre = Vector3d::Zero();
    for (int v : loop) centre += mesh.vertices[v] / static_cast<double>(loop.size());
    double perimeter = 0.0;
    for (std::size_t i = 0; i < loop.size(); ++i) {
      const Vector3d& a = mesh.vertices[loop[i]];
      const Vector3d& b = mesh.vertices[loop[(i + 1) % loop.size()]];
      ref.volume += tetra(a, b, centre);
      perimeter += (b - a).norm();
    }
    ref.holes.emplace_back(loop.size(), perimeter);
  }
  return ref;
}

TEST(HoleFilling, CgalDemoPigBecomesAClosedManifoldSolid) {
  const auto file = srps::test::cgalMesh("pig.off");
  SRPS_REQUIRE_DATA(file, "libcgal-demo mesh pig.off (set SRPS_CGAL_MESHES)");
  Mesh pig = loadMesh(*file);
  orientOutward(pig);
  const MeshTopology open = analyzeTopology(pig);
  ASSERT_EQ(open.boundary_edges.size(), 55u);
  const FanReference reference = fanReference(pig);
  ASSERT_EQ(reference.holes.size(), 7u);

  const HoleFilling filled = fillHoles(pig);
  expectClosedExtension(pig, filled);
  EXPECT_GT(filled.mesh.vertexCount(), pig.vertexCount());
  ASSERT_EQ(filled.holes.size(), reference.holes.size());
  std::size_t edges = 0;
  for (std::size_t i = 0; i < filled.holes.size(); ++i) {
    EXPECT_EQ(filled.holes[i].boundary_edges, reference.holes[i].first) << i;
    EXPECT_NEAR(filled.holes[i].perimeter, reference.holes[i].second, 1e-12) << i;
    EXPECT_LE(filled.holes[i].perimeter,
              0.5 * (boundingBox(pig).max - boundingBox(pig).min).norm());
    edges += filled.holes[i].boundary_edges;
  }
  EXPECT_EQ(edges, 55u);
  const double volume = signedVolume(filled.mesh);
  EXPECT_GT(volume, 0.0);
  EXPECT_NEAR(volume, reference.volume, 0.01 * reference.volume)
      << "fan reference " << reference.volume;
}

}  // namespace
}  // namespace srps::modeling
