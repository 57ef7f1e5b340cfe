#include "modeling/geometry/detail/mesh_self_intersection.hpp"

#include "modeling/geometry/detail/cgal_mesh.hpp"

// CGAL stays inside this file: its headers take seconds to compile.
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/box_intersection_d.h>

#include <algorithm>
#include <array>
#include <iterator>
#include <optional>

namespace srps::modeling {

namespace {

using cgal::Point;
using cgal::SurfaceMesh;
using TrianglePair = std::pair<int, int>;

std::vector<TrianglePair> onSurfaceMesh(const SurfaceMesh& surface) {
  std::vector<std::pair<SurfaceMesh::Face_index, SurfaceMesh::Face_index>> faces;
  CGAL::Polygon_mesh_processing::self_intersections(surface, std::back_inserter(faces));
  std::vector<TrianglePair> pairs;
  pairs.reserve(faces.size());
  for (const auto& [f, g] : faces)
    // PMP lists a face with collinear corners as paired with itself: a degeneracy, not a crossing.
    if (f != g) pairs.emplace_back(static_cast<int>(f.idx()), static_cast<int>(g.idx()));
  return pairs;
}

// The same search as PMP's on the triangles as a soup: boxes of the non-degenerate triangles
// (CGAL's box intersection), then the exact test of each pair of overlapping boxes.
std::vector<TrianglePair> onSoup(const Mesh& mesh, const std::vector<Point>& points) {
  using Box =
      CGAL::Box_intersection_d::Box_with_info_d<double, 3, int,
                                                CGAL::Box_intersection_d::ID_FROM_BOX_ADDRESS>;
  auto corners = [&](int t) {
    const Eigen::Vector3i& tri = mesh.triangles[static_cast<std::size_t>(t)];
    return std::array<Point, 3>{points[static_cast<std::size_t>(tri[0])],
                                points[static_cast<std::size_t>(tri[1])],
                                points[static_cast<std::size_t>(tri[2])]};
  };
  std::vector<Box> boxes;
  boxes.reserve(mesh.triangleCount());
  for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
    const std::array<Point, 3> c = corners(static_cast<int>(t));
    if (!CGAL::collinear(c[0], c[1], c[2]))
      boxes.emplace_back(c[0].bbox() + c[1].bbox() + c[2].bbox(), static_cast<int>(t));
  }
  std::vector<const Box*> box_pointers;
  box_pointers.reserve(boxes.size());
  for (const Box& box : boxes) box_pointers.push_back(&box);
  std::vector<TrianglePair> pairs;
  auto test = [&](const Box* a, const Box* b) {
    const int s = a->info(), t = b->info();
    const Eigen::Vector3i& u = mesh.triangles[static_cast<std::size_t>(s)];
    const Eigen::Vector3i& v = mesh.triangles[static_cast<std::size_t>(t)];
    if (cgal::trianglesCross(corners(s), {u[0], u[1], u[2]}, corners(t), {v[0], v[1], v[2]}))
      pairs.emplace_back(s, t);
  };
  constexpr std::ptrdiff_t kCutoff = 2000;  // PMP's: below it, boxes are compared all against all
  CGAL::box_self_intersection_d<CGAL::Sequential_tag>(box_pointers.begin(), box_pointers.end(),
                                                      test, kCutoff);
  return pairs;
}

}  // namespace

SelfIntersections findSelfIntersections(const Mesh& mesh, std::size_t pairs_kept) {
  // On a halfedge structure PMP's own search runs; a mesh it cannot represent is searched as a
  // soup of triangles with the same test.
  SurfaceMesh surface;
  std::vector<TrianglePair> pairs;
  if (!cgal::addToSurfaceMesh(mesh, surface)) {
    pairs = onSurfaceMesh(surface);
  } else {
    std::vector<Point> points;
    points.reserve(mesh.vertexCount());
    for (const Eigen::Vector3d& v : mesh.vertices) points.emplace_back(v.x(), v.y(), v.z());
    pairs = onSoup(mesh, points);
  }
  for (auto& [a, b] : pairs)
    if (a > b) std::swap(a, b);
  std::sort(pairs.begin(), pairs.end());
  SelfIntersections result;
  result.count = pairs.size();
  pairs.resize(std::min(pairs.size(), pairs_kept));
  result.first_pairs = std::move(pairs);
  return result;
}

}  // namespace srps::modeling
