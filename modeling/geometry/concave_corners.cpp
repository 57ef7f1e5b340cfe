#include "modeling/geometry/concave_corners.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

namespace srps::modeling {

namespace {

// The smallest spherical cap containing unit vectors, as centre and cosine of its radius.
struct Cap {
  Eigen::Vector3d centre;
  double cos_radius;
  bool contains(const Eigen::Vector3d& u) const { return u.dot(centre) >= cos_radius - 1e-12; }
};

Cap capOf(const Eigen::Vector3d& a) { return {a, 1.0}; }

std::optional<Cap> capOf(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d mid = a + b;
  if (mid.norm() < 1e-12) return std::nullopt;  // antipodal: no cap smaller than a hemisphere
  const Eigen::Vector3d c = mid.normalized();
  return Cap{c, a.dot(c)};
}

std::optional<Cap> capOf(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                         const Eigen::Vector3d& c) {
  Eigen::Vector3d n = (b - a).cross(c - a);
  if (n.norm() < 1e-15) return std::nullopt;
  n.normalize();
  if (n.dot(a) < 0.0) n = -n;  // of the two caps through the three points, the smaller
  return Cap{n, n.dot(a)};
}

// Welzl's incremental minimum enclosing circle, on the sphere. It is only meaningful when the
// points lie in an open hemisphere; the caller checks the result against every point.
std::optional<Cap> smallestCap(const std::vector<Eigen::Vector3d>& u) {
  if (u.empty()) return std::nullopt;
  Cap cap = capOf(u[0]);
  for (std::size_t i = 1; i < u.size(); ++i) {
    if (cap.contains(u[i])) continue;
    cap = capOf(u[i]);
    for (std::size_t j = 0; j < i; ++j) {
      if (cap.contains(u[j])) continue;
      auto two = capOf(u[i], u[j]);
      if (!two) return std::nullopt;
      cap = *two;
      for (std::size_t k = 0; k < j; ++k) {
        if (cap.contains(u[k])) continue;
        auto three = capOf(u[i], u[j], u[k]);
        if (!three) return std::nullopt;
        cap = *three;
      }
    }
  }
  return cap;
}

// Signed solid angle of the spherical triangle (m, a, b) of unit vectors (Van Oosterom and
// Strackee): positive when a→b turns counter-clockwise seen from outside along m.
double signedSolidAngle(const Eigen::Vector3d& m, const Eigen::Vector3d& a,
                        const Eigen::Vector3d& b) {
  return 2.0 * std::atan2(m.dot(a.cross(b)), 1.0 + m.dot(a) + m.dot(b) + a.dot(b));
}

}  // namespace

std::vector<ConcaveCorner> findConcaveCorners(const Mesh& mesh, const MeshTopology& topology,
                                              const std::vector<Eigen::Vector3d>& vertex_normals,
                                              const ConcaveCornerOptions& options) {
  if (vertex_normals.size() != mesh.vertices.size())
    throw std::invalid_argument("findConcaveCorners: vertex normals do not belong to this mesh");
  const std::size_t n = mesh.vertices.size();

  std::vector<char> eligible(n, 0);
  for (const auto& tri : mesh.triangles)
    for (int k = 0; k < 3; ++k) eligible[static_cast<std::size_t>(tri[k])] = 1;
  for (const auto* list : {&topology.boundary_edges, &topology.nonmanifold_edges})
    for (int e : *list) eligible[topology.edges[e].a] = eligible[topology.edges[e].b] = 0;

  // Triangles around each vertex (compressed rows).
  std::vector<int> start(n + 1, 0);
  for (const auto& tri : mesh.triangles)
    for (int k = 0; k < 3; ++k) ++start[static_cast<std::size_t>(tri[k]) + 1];
  for (std::size_t v = 0; v < n; ++v) start[v + 1] += start[v];
  std::vector<int> fan(start[n]);
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k)
      fan[fill[static_cast<std::size_t>(mesh.triangles[t][k])]++] = static_cast<int>(t);

  const double min_sine = std::sin(options.min_edge_elevation);
  std::vector<ConcaveCorner> corners;
  std::vector<Eigen::Vector3d> edges;
  for (std::size_t v = 0; v < n; ++v) {
    if (!eligible[v]) continue;
    const Eigen::Vector3d& p = mesh.vertices[v];
    auto unitEdge = [&](int w) -> std::optional<Eigen::Vector3d> {
      const Eigen::Vector3d e = mesh.vertices[static_cast<std::size_t>(w)] - p;
      const double length = e.norm();
      if (!(length > 0.0)) return std::nullopt;
      return e / length;
    };
    edges.clear();
    for (int i = start[v]; i < start[v + 1]; ++i) {
      const auto& tri = mesh.triangles[static_cast<std::size_t>(fan[i])];
      for (int k = 0; k < 3; ++k)
        if (tri[k] != static_cast<int>(v))
          if (auto e = unitEdge(tri[k])) edges.push_back(*e);
    }
    // First condition: all edges strictly on one side of some plane through the vertex.
    const auto cap = smallestCap(edges);
    if (!cap || cap->cos_radius <= min_sine) continue;
    double lowest = 1.0;
    for (const auto& e : edges) lowest = std::min(lowest, e.dot(cap->centre));
    if (lowest <= min_sine) continue;

    // Second condition: the object lies outside the cone of the edges. Seen along the plane
    // normal, outward-wound faces then turn counter-clockwise around it, so their signed solid
    // angles add up to the (positive) solid angle of the empty cone; for a convex corner, where
    // the object fills the cone, they add up to its negative.
    double solid_angle = 0.0;
    for (int i = start[v]; i < start[v + 1]; ++i) {
      const auto& tri = mesh.triangles[static_cast<std::size_t>(fan[i])];
      const int k = tri[0] == static_cast<int>(v) ? 0 : tri[1] == static_cast<int>(v) ? 1 : 2;
      const auto a = unitEdge(tri[(k + 1) % 3]);
      const auto b = unitEdge(tri[(k + 2) % 3]);
      if (a && b) solid_angle += signedSolidAngle(cap->centre, *a, *b);
    }
    if (!(solid_angle > 0.0)) continue;
    corners.push_back(
        {static_cast<int>(v), p, vertex_normals[v], cap->centre, std::asin(std::min(1.0, lowest))});
  }
  return corners;
}

}  // namespace srps::modeling
