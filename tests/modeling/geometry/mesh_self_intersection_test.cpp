#include "modeling/geometry/detail/mesh_self_intersection.hpp"

#include "modeling/geometry/mesh_io.hpp"
#include "modeling/geometry/mesh_report.hpp"
#include "modeling/geometry/mesh_topology.hpp"
#include "tests/support/test_data.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <utility>
#include <vector>

namespace srps::modeling {
namespace {

using Eigen::Vector3d;
using Eigen::Vector3i;
using Pairs = std::vector<std::pair<int, int>>;

// An axis-aligned box as 12 outward triangles, each square split along the diagonal from its
// corner nearest `min`; corner i is at min + (i&1, i&2, i&4) of the size, offset by `first`.
void addBox(Mesh& mesh, const Vector3d& min, const Vector3d& max) {
  const int first = static_cast<int>(mesh.vertexCount());
  for (int i = 0; i < 8; ++i)
    mesh.vertices.emplace_back(i & 1 ? max.x() : min.x(), i & 2 ? max.y() : min.y(),
                               i & 4 ? max.z() : min.z());
  // Each square counter-clockwise seen from outside, split along its first corner's diagonal.
  const std::array<std::array<int, 4>, 6> squares = {{{0, 2, 3, 1},    // z = min
                                                      {4, 5, 7, 6},    // z = max
                                                      {0, 1, 5, 4},    // y = min
                                                      {2, 6, 7, 3},    // y = max
                                                      {0, 4, 6, 2},    // x = min
                                                      {1, 3, 7, 5}}};  // x = max
  for (const auto& q : squares) {
    mesh.triangles.emplace_back(first + q[0], first + q[1], first + q[2]);
    mesh.triangles.emplace_back(first + q[0], first + q[2], first + q[3]);
  }
}

Mesh box(const Vector3d& min, const Vector3d& max) {
  Mesh mesh;
  addBox(mesh, min, max);
  return mesh;
}

// Reference, written without CGAL, in double precision, for meshes in general position (no
// coplanar neighbours, no edge grazing another's edge): a segment crosses a triangle when it
// changes sides of the triangle's plane at a point inside the triangle.
bool segmentMeetsTriangle(const Vector3d& p, const Vector3d& q, const std::array<Vector3d, 3>& t) {
  const Vector3d n = (t[1] - t[0]).cross(t[2] - t[0]);
  const double dp = n.dot(p - t[0]), dq = n.dot(q - t[0]);
  if (dp * dq > 0.0 || dp == dq) return false;
  const Vector3d x = p + (q - p) * (dp / (dp - dq));
  for (int k = 0; k < 3; ++k)
    if ((t[(k + 1) % 3] - t[k]).cross(x - t[k]).dot(n) < 0.0) return false;
  return true;
}

// Two triangles in general position cross when an edge of one meets the other; edges through a
// shared vertex meet the other triangle there and do not count, and two triangles on a shared
// edge (not coplanar) meet only along it.
Pairs bruteForcePairs(const Mesh& mesh) {
  Pairs pairs;
  auto corners = [&](std::size_t t) {
    return std::array<Vector3d, 3>{mesh.corner(t, 0), mesh.corner(t, 1), mesh.corner(t, 2)};
  };
  auto edgesMeet = [&](std::size_t s, std::size_t t) {
    for (int k = 0; k < 3; ++k) {
      const int a = mesh.triangles[s][k], b = mesh.triangles[s][(k + 1) % 3];
      const bool shared =
          (mesh.triangles[t].array() == a).any() || (mesh.triangles[t].array() == b).any();
      if (!shared && segmentMeetsTriangle(mesh.vertices[a], mesh.vertices[b], corners(t)))
        return true;
    }
    return false;
  };
  for (std::size_t s = 0; s < mesh.triangleCount(); ++s)
    for (std::size_t t = s + 1; t < mesh.triangleCount(); ++t) {
      int shared = 0;
      for (int i = 0; i < 3; ++i)
        shared += (mesh.triangles[t].array() == mesh.triangles[s][i]).any();
      if (shared < 2 && (edgesMeet(s, t) || edgesMeet(t, s)))
        pairs.emplace_back(static_cast<int>(s), static_cast<int>(t));
    }
  return pairs;
}

Pairs allPairs(const Mesh& mesh) {
  return findSelfIntersections(mesh, mesh.triangleCount() * mesh.triangleCount()).first_pairs;
}

TEST(MeshSelfIntersection, TwoDisjointCubesDoNotIntersectAndAreTwoPieces) {
  Mesh mesh = box(Vector3d::Zero(), Vector3d::Ones());
  addBox(mesh, Vector3d(2, 0, 0), Vector3d(3, 1, 1));
  const SelfIntersections found = findSelfIntersections(mesh);
  EXPECT_EQ(found.count, 0u);
  EXPECT_TRUE(found.first_pairs.empty());
  const MeshReport report = inspectMesh(mesh);
  EXPECT_EQ(report.self_intersections, 0u);
  EXPECT_EQ(report.components, 2u);
  EXPECT_TRUE(report.closed);
  EXPECT_TRUE(report.defects.empty()) << report.defects.front();
}

TEST(MeshSelfIntersection, InterpenetratingCubesListTheirCrossingTriangles) {
  // B's corner at its min lies inside A, A's corner (1, 1, 1) inside B: the two surfaces cross
  // along a closed loop of six segments, where B's faces x = 0.5, y = 0.3, z = 0.2 meet A's faces
  // x = 1, y = 1, z = 1 (each B face the two A faces it is not parallel to). A segment that
  // crosses k of its two squares' diagonals passes through k + 1 pairs of triangles. With the
  // diagonals from each square's first corner (A's along x = y, y = z, x = z on its faces z = 1,
  // x = 1, y = 1; B's offset alike) the six segments cross 0, 1, 2, 0, 1, 2 of them: 12 pairs.
  Mesh mesh = box(Vector3d::Zero(), Vector3d::Ones());
  addBox(mesh, Vector3d(0.5, 0.3, 0.2), Vector3d(1.5, 1.3, 1.2));
  const Pairs reference = bruteForcePairs(mesh);
  ASSERT_EQ(reference.size(), 12u);
  for (const auto& [a, b] : reference) {
    EXPECT_LT(a, 12);  // every crossing is between a triangle of A and one of B
    EXPECT_GE(b, 12);
  }
  const SelfIntersections found = findSelfIntersections(mesh, 100);
  EXPECT_EQ(found.count, reference.size());
  EXPECT_EQ(found.first_pairs, reference);
  // A's face y = 1 (triangles 6, 7) is crossed by B's face x = 0.5 (triangles 20, 21) along
  // x = 0.5, z from 0.2 to 1: A's triangle 6 holds (0.5, 1, 0.45), B's 20 holds it as well.
  EXPECT_NE(std::find(found.first_pairs.begin(), found.first_pairs.end(), std::pair{6, 20}),
            found.first_pairs.end());

  const SelfIntersections few = findSelfIntersections(mesh, 3);
  EXPECT_EQ(few.count, 12u);
  EXPECT_EQ(few.first_pairs, Pairs(reference.begin(), reference.begin() + 3));

  const MeshReport report = inspectMesh(mesh);
  EXPECT_EQ(report.self_intersections, 12u);
  EXPECT_EQ(report.components, 2u);
  ASSERT_FALSE(report.defects.empty());
  const std::string& defect = report.defects.back();
  EXPECT_EQ(
      defect.rfind(
          "12 pairs of self-intersecting triangles (the surface crosses itself): triangles " +
              std::to_string(reference[0].first) + " and " + std::to_string(reference[0].second),
          0),
      0u)
      << defect;
  EXPECT_NE(defect.find("and 7 more"), std::string::npos) << defect;
}

TEST(MeshSelfIntersection, AVertexPushedThroughTheOppositeFace) {
  // Corner 7 = (1, 1, 1) moved to (0.4, 0.3, -0.25): its segment from where it was crosses the
  // bottom face z = 0 at (0.52, 0.44, 0), so the triangles around it pierce the bottom.
  Mesh mesh = box(Vector3d::Zero(), Vector3d::Ones());
  mesh.vertices[7] = Vector3d(0.4, 0.3, -0.25);
  const Pairs reference = bruteForcePairs(mesh);
  ASSERT_FALSE(reference.empty());
  const SelfIntersections found = findSelfIntersections(mesh, 100);
  EXPECT_EQ(found.count, reference.size());
  EXPECT_EQ(found.first_pairs, reference);
  for (const auto& [a, b] : found.first_pairs)  // one of each pair has the pushed corner
    EXPECT_TRUE((mesh.triangles[a].array() == 7).any() || (mesh.triangles[b].array() == 7).any())
        << a << ", " << b;
  EXPECT_TRUE(analyzeTopology(mesh).closed());
}

TEST(MeshSelfIntersection, AClosedTetrahedronDoesNotIntersect) {
  Mesh tetra;
  tetra.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  tetra.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  EXPECT_EQ(findSelfIntersections(tetra).count, 0u);
}

TEST(MeshSelfIntersection, ZeroAreaTrianglesAreLeftOutWithoutCrashing) {
  // A cube with a sliver of zero area on edge (0, 1), collinear through its midpoint, and a
  // triangle repeating a vertex: neither can join a halfedge surface, so the search runs on the
  // triangles as a soup.
  Mesh mesh = box(Vector3d::Zero(), Vector3d::Ones());
  mesh.vertices.emplace_back(0.5, 0.0, 0.0);
  mesh.triangles.emplace_back(0, 8, 1);
  mesh.triangles.emplace_back(2, 2, 3);
  EXPECT_EQ(findSelfIntersections(mesh).count, 0u);
  Mesh only_degenerate;
  only_degenerate.vertices = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  only_degenerate.triangles = {{0, 1, 2}, {0, 0, 1}, {2, 2, 2}};
  EXPECT_EQ(findSelfIntersections(only_degenerate).count, 0u);
  EXPECT_EQ(findSelfIntersections(Mesh{}).count, 0u);
}

TEST(MeshSelfIntersection, NonManifoldMeshesGiveTheSamePairsAsManifoldOnes) {
  // The interpenetrating cubes with a fin on A's edge (0, 1): a third triangle on an edge that
  // no halfedge surface holds, so the soup search runs; the fin itself crosses nothing.
  Mesh mesh = box(Vector3d::Zero(), Vector3d::Ones());
  addBox(mesh, Vector3d(0.5, 0.3, 0.2), Vector3d(1.5, 1.3, 1.2));
  const Pairs manifold = allPairs(mesh);
  mesh.vertices.emplace_back(0.5, -1.0, -1.0);
  mesh.triangles.emplace_back(0, 1, static_cast<int>(mesh.vertexCount()) - 1);
  EXPECT_EQ(allPairs(mesh), manifold);
  EXPECT_EQ(bruteForcePairs(mesh), manifold);
  // The fin folded flat onto A's bottom face overlaps it: coplanar across their shared edge.
  mesh.vertices.back() = Vector3d(0.6, 0.3, 0.0);
  const Pairs folded = allPairs(mesh);
  EXPECT_EQ(folded.size(), manifold.size() + 1);
  // It lies inside A's bottom triangle 1 = (0, 3, 1), below the square's diagonal, and touches
  // triangle 0 = (0, 2, 3) only at their shared corner.
  EXPECT_NE(std::find(folded.begin(), folded.end(), std::pair{1, 24}), folded.end());
}

// Real meshes of CGAL's own demo data, whose shapes are known: a sphere, the elephant and a blob
// of three pieces, each a clean surface; a tetrahedron that, as its name says, a triangle cuts.
TEST(MeshSelfIntersection, CgalDemoMeshes) {
  struct Case {
    const char* name;
    bool crosses;
    std::size_t pieces;
  };
  for (const Case& c :
       {Case{"sphere.off", false, 1}, Case{"elephant.off", false, 1},
        Case{"blobby_3cc.off", false, 3}, Case{"tetra_intersected_by_triangle.off", true, 2}}) {
    const auto file = srps::test::cgalMesh(c.name);
    SRPS_REQUIRE_DATA(file, std::string("libcgal-demo mesh ") + c.name + " (set SRPS_CGAL_MESHES)");
    Mesh mesh = loadMesh(*file);
    const MeshReport report = inspectMesh(mesh);
    EXPECT_EQ(report.self_intersections > 0, c.crosses)
        << c.name << ": " << report.self_intersections;
    EXPECT_EQ(report.components, c.pieces) << c.name;
    EXPECT_EQ(allPairs(mesh), bruteForcePairs(mesh)) << c.name;
  }
}

// The pig (open at its feet and snout) crosses itself: triangle 535 = (332, 341, 343) cuts three
// triangles around vertex 331 (504, 505 and 533), found alike by the reference.
TEST(MeshSelfIntersection, CgalDemoPigCrossesItselfAtOnePlace) {
  const auto file = srps::test::cgalMesh("pig.off");
  SRPS_REQUIRE_DATA(file, "libcgal-demo mesh pig.off (set SRPS_CGAL_MESHES)");
  const Mesh pig = loadMesh(*file);
  const Pairs expected = {{504, 535}, {505, 535}, {533, 535}};
  EXPECT_EQ(allPairs(pig), expected);
  EXPECT_EQ(bruteForcePairs(pig), expected);
  for (const auto& [a, b] : expected) EXPECT_TRUE((pig.triangles[a].array() == 331).any()) << a;
}

}  // namespace
}  // namespace srps::modeling
