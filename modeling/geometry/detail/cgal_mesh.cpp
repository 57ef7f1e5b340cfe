#include "modeling/geometry/detail/cgal_mesh.hpp"

#include <vector>

namespace srps::modeling::cgal {

std::optional<std::size_t> addToSurfaceMesh(const Mesh& mesh, SurfaceMesh& surface) {
  surface.reserve(static_cast<SurfaceMesh::size_type>(mesh.vertexCount()),
                  static_cast<SurfaceMesh::size_type>(3 * mesh.triangleCount() / 2),
                  static_cast<SurfaceMesh::size_type>(mesh.triangleCount()));
  for (const Eigen::Vector3d& v : mesh.vertices) surface.add_vertex(Point(v.x(), v.y(), v.z()));
  for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
    const Eigen::Vector3i& tri = mesh.triangles[t];
    const auto vertex = [&](int k) {
      return SurfaceMesh::Vertex_index(static_cast<SurfaceMesh::size_type>(tri[k]));
    };
    if (surface.add_face(vertex(0), vertex(1), vertex(2)) == SurfaceMesh::null_face()) return t;
  }
  return std::nullopt;
}

Mesh fromSurfaceMesh(const SurfaceMesh& surface) {
  Mesh mesh;
  std::vector<int> index(surface.num_vertices(), -1);  // every slot, removed ones too
  mesh.vertices.reserve(surface.number_of_vertices());
  for (const SurfaceMesh::Vertex_index v : surface.vertices()) {
    index[v.idx()] = static_cast<int>(mesh.vertices.size());
    const Point& p = surface.point(v);
    mesh.vertices.emplace_back(p.x(), p.y(), p.z());
  }
  mesh.triangles.reserve(surface.number_of_faces());
  for (const SurfaceMesh::Face_index f : surface.faces()) {
    Eigen::Vector3i tri;
    int k = 0;
    for (const SurfaceMesh::Vertex_index v : surface.vertices_around_face(surface.halfedge(f)))
      if (k < 3) tri[k++] = index[v.idx()];
    if (k == 3) mesh.triangles.push_back(tri);
  }
  return mesh;
}

bool trianglesCross(const std::array<Point, 3>& p, const std::array<int, 3>& s,
                    const std::array<Point, 3>& q, const std::array<int, 3>& t) {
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

}  // namespace srps::modeling::cgal
