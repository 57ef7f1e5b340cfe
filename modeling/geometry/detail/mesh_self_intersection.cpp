#include "modeling/geometry/detail/mesh_self_intersection.hpp"

// CGAL stays inside this file: its headers take seconds to compile.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/box_intersection_d.h>

#include <algorithm>
#include <array>
#include <iterator>
#include <optional>

namespace srps::modeling {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using SurfaceMesh = CGAL::Surface_mesh<Point>;
using TrianglePair = std::pair<int, int>;

std::vector<Point> cgalPoints(const Mesh& mesh) {
  std::vector<Point> points;
  points.reserve(mesh.vertexCount());
  for (const Eigen::Vector3d& v : mesh.vertices) points.emplace_back(v.x(), v.y(), v.z());
  return points;
}

// The mesh as a halfedge structure, face i being triangle i; empty when a triangle cannot be
// added (a non-manifold edge or vertex, a winding against its neighbours', a repeated vertex).
std::optional<SurfaceMesh> surfaceMesh(const Mesh& mesh, const std::vector<Point>& points) {
  SurfaceMesh surface;
  for (const Point& p : points) surface.add_vertex(p);
  for (const Eigen::Vector3i& t : mesh.triangles) {
    const auto face =
        surface.add_face(SurfaceMesh::Vertex_index(static_cast<SurfaceMesh::size_type>(t[0])),
                         SurfaceMesh::Vertex_index(static_cast<SurfaceMesh::size_type>(t[1])),
                         SurfaceMesh::Vertex_index(static_cast<SurfaceMesh::size_type>(t[2])));
    if (face == SurfaceMesh::null_face()) return std::nullopt;
  }
  return surface;
}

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

// PMP's test of a face pair (self_intersections.h, do_faces_intersect) with adjacency read from
// shared vertex indices instead of halfedges, so that it holds on meshes no halfedge structure
// can represent.
bool trianglesIntersect(const std::array<Point, 3>& p, const Eigen::Vector3i& s,
                        const std::array<Point, 3>& q, const Eigen::Vector3i& t) {
  std::array<int, 3> shared_in_s{}, shared_in_t{};
  int shared = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (s[i] == t[j]) shared_in_s[shared] = i, shared_in_t[shared] = j, ++shared;
  if (shared == 3) return true;  // the same triangle twice: they overlap everywhere
  if (shared == 2) {
    // Across a common edge: only a coplanar fold back onto the other triangle overlaps.
    const Point& u = p[shared_in_s[0]];
    const Point& v = p[shared_in_s[1]];
    const Point& r = p[3 - shared_in_s[0] - shared_in_s[1]];
    const Point& w = q[3 - shared_in_t[0] - shared_in_t[1]];
    return CGAL::coplanar(u, v, r, w) && CGAL::coplanar_orientation(u, v, r, w) == CGAL::POSITIVE;
  }
  const Kernel::Triangle_3 first(p[0], p[1], p[2]);
  const Kernel::Triangle_3 second(q[0], q[1], q[2]);
  if (shared == 1) {
    // At a common vertex: they cross when the side opposite it in one meets the other.
    const int i = shared_in_s[0], j = shared_in_t[0];
    const Kernel::Segment_3 opposite_in_first(p[(i + 1) % 3], p[(i + 2) % 3]);
    const Kernel::Segment_3 opposite_in_second(q[(j + 1) % 3], q[(j + 2) % 3]);
    return CGAL::do_intersect(first, opposite_in_second) ||
           CGAL::do_intersect(second, opposite_in_first);
  }
  return CGAL::do_intersect(first, second);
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
    if (trianglesIntersect(corners(s), mesh.triangles[static_cast<std::size_t>(s)], corners(t),
                           mesh.triangles[static_cast<std::size_t>(t)]))
      pairs.emplace_back(s, t);
  };
  constexpr std::ptrdiff_t kCutoff = 2000;  // PMP's: below it, boxes are compared all against all
  CGAL::box_self_intersection_d<CGAL::Sequential_tag>(box_pointers.begin(), box_pointers.end(),
                                                      test, kCutoff);
  return pairs;
}

}  // namespace

SelfIntersections findSelfIntersections(const Mesh& mesh, std::size_t pairs_kept) {
  const std::vector<Point> points = cgalPoints(mesh);
  const std::optional<SurfaceMesh> surface = surfaceMesh(mesh, points);
  std::vector<TrianglePair> pairs = surface ? onSurfaceMesh(*surface) : onSoup(mesh, points);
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
