#include "modeling/geometry/mesh_topology.hpp"

#include "modeling/geometry/mesh_measures.hpp"
#include "modeling/geometry/ray_caster.hpp"

#include <algorithm>
#include <deque>
#include <memory>
#include <numeric>

namespace srps::modeling {

namespace {

// A triangle whose area is this small relative to its longest edge squared has no usable normal.
constexpr double kDegenerateAreaRatio = 1e-12;

bool isDegenerate(const Mesh& mesh, std::size_t t) {
  const auto& tri = mesh.triangles[t];
  if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2]) return true;
  const Eigen::Vector3d& a = mesh.corner(t, 0);
  const Eigen::Vector3d& b = mesh.corner(t, 1);
  const Eigen::Vector3d& c = mesh.corner(t, 2);
  const double longest =
      std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
  return mesh.areaNormal(t).norm() <= kDegenerateAreaRatio * longest;
}

// True when triangle t runs from a to b (in its winding order).
bool runsForward(const Eigen::Vector3i& tri, int a, int b) {
  for (int k = 0; k < 3; ++k)
    if (tri[k] == a && tri[(k + 1) % 3] == b) return true;
  return false;
}

}  // namespace

MeshTopology analyzeTopology(const Mesh& mesh) {
  MeshTopology topo;
  struct HalfEdge {
    int a, b, triangle;
  };
  std::vector<HalfEdge> half;
  half.reserve(mesh.triangles.size() * 3);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    if (isDegenerate(mesh, t)) topo.degenerate_triangles.push_back(static_cast<int>(t));
    const auto& tri = mesh.triangles[t];
    for (int k = 0; k < 3; ++k) {
      const int a = tri[k], b = tri[(k + 1) % 3];
      if (a == b) continue;
      half.push_back({std::min(a, b), std::max(a, b), static_cast<int>(t)});
    }
  }
  std::sort(half.begin(), half.end(), [](const HalfEdge& x, const HalfEdge& y) {
    return x.a != y.a ? x.a < y.a : x.b != y.b ? x.b < y.b : x.triangle < y.triangle;
  });
  for (std::size_t i = 0; i < half.size();) {
    MeshTopology::Edge edge{half[i].a, half[i].b, {}};
    for (; i < half.size() && half[i].a == edge.a && half[i].b == edge.b; ++i)
      edge.triangles.push_back(half[i].triangle);
    const int index = static_cast<int>(topo.edges.size());
    if (edge.triangles.size() == 1) topo.boundary_edges.push_back(index);
    if (edge.triangles.size() >= 3) topo.nonmanifold_edges.push_back(index);
    if (edge.triangles.size() == 2) {
      const bool first = runsForward(mesh.triangles[edge.triangles[0]], edge.a, edge.b);
      const bool second = runsForward(mesh.triangles[edge.triangles[1]], edge.a, edge.b);
      if (first == second) topo.misoriented_edges.push_back(index);
    }
    topo.edges.push_back(std::move(edge));
  }

  // Components by union-find over edges shared by any number of triangles.
  std::vector<int> parent(mesh.triangles.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (const auto& edge : topo.edges)
    for (std::size_t k = 1; k < edge.triangles.size(); ++k)
      parent[find(edge.triangles[k])] = find(edge.triangles[0]);
  topo.component_of_triangle.assign(mesh.triangles.size(), -1);
  std::vector<int> label(mesh.triangles.size(), -1);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const int root = find(static_cast<int>(t));
    if (label[root] < 0) label[root] = topo.components++;
    topo.component_of_triangle[t] = label[root];
  }
  return topo;
}

OrientationReport orientOutward(Mesh& mesh) {
  OrientationReport report;
  if (mesh.triangles.empty()) return report;
  const MeshTopology topo = analyzeTopology(mesh);

  // Triangles adjacent through manifold edges; the winding propagates only across those.
  std::vector<std::vector<std::pair<int, int>>> neighbours(mesh.triangles.size());  // (tri, edge)
  for (std::size_t e = 0; e < topo.edges.size(); ++e) {
    const auto& tris = topo.edges[e].triangles;
    if (tris.size() != 2) continue;
    neighbours[tris[0]].push_back({tris[1], static_cast<int>(e)});
    neighbours[tris[1]].push_back({tris[0], static_cast<int>(e)});
  }
  std::vector<char> flip(mesh.triangles.size(), 0), seen(mesh.triangles.size(), 0);
  auto forward = [&](int t, int a, int b) {
    return runsForward(mesh.triangles[t], a, b) != static_cast<bool>(flip[t]);
  };
  for (std::size_t start = 0; start < mesh.triangles.size(); ++start) {
    if (seen[start]) continue;
    std::deque<int> queue{static_cast<int>(start)};
    seen[start] = 1;
    while (!queue.empty()) {
      const int t = queue.front();
      queue.pop_front();
      for (const auto& [n, e] : neighbours[t]) {
        const auto& edge = topo.edges[e];
        // Consistent winding: the two triangles run their shared edge in opposite directions.
        const bool want_flip =
            forward(t, edge.a, edge.b) == runsForward(mesh.triangles[n], edge.a, edge.b);
        if (!seen[n]) {
          seen[n] = 1;
          flip[n] = want_flip;
          queue.push_back(n);
        } else if (forward(t, edge.a, edge.b) == forward(n, edge.a, edge.b)) {
          report.orientable = false;
        }
      }
    }
  }
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    if (flip[t]) std::swap(mesh.triangles[t][1], mesh.triangles[t][2]);

  // Closed components: outward means positive enclosed volume, or negative for a cavity.
  std::vector<char> component_closed(topo.components, 1);
  for (int e : topo.boundary_edges)
    component_closed[topo.component_of_triangle[topo.edges[e].triangles[0]]] = 0;
  for (int e : topo.nonmanifold_edges)
    component_closed[topo.component_of_triangle[topo.edges[e].triangles[0]]] = 0;
  const AlignedBox box = boundingBox(mesh);
  const Eigen::Vector3d apex = 0.5 * (box.min + box.max);
  std::vector<double> volume(topo.components, 0.0);
  std::vector<int> probe(topo.components, -1);  // largest triangle, a point to test nesting from
  std::vector<double> probe_area(topo.components, -1.0);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const int c = topo.component_of_triangle[t];
    volume[c] += signedVolumeTerm(mesh, t, apex);
    const double area = mesh.areaNormal(t).norm();
    if (area > probe_area[c]) probe_area[c] = area, probe[c] = static_cast<int>(t);
  }
  std::vector<char> reverse(topo.components, 0);
  const bool nested_possible = topo.components > 1;
  const bool any_open =
      std::find(component_closed.begin(), component_closed.end(), 0) != component_closed.end();
  std::unique_ptr<RayCaster> caster;
  if (nested_possible || any_open) caster = std::make_unique<RayCaster>(mesh);
  // Open components (a scan with holes, a model missing a face): each triangle's normal votes by
  // the parity of the surface crossings ahead of it, odd meaning it looks into the solid; the
  // majority of up to 31 triangles spread over the component decides.
  if (any_open) {
    std::vector<std::vector<int>> members(topo.components);
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
      if (!component_closed[topo.component_of_triangle[t]])
        members[topo.component_of_triangle[t]].push_back(static_cast<int>(t));
    const double offset = 1e-7 * (box.max - box.min).norm();
    for (int c = 0; c < topo.components; ++c) {
      if (component_closed[c] || members[c].empty()) continue;
      int inward = 0, outward = 0;
      const std::size_t step = std::max<std::size_t>(1, members[c].size() / 31);
      for (std::size_t k = 0; k < members[c].size(); k += step) {
        const int t = members[c][k];
        const Eigen::Vector3d area_normal = mesh.areaNormal(static_cast<std::size_t>(t));
        if (!(area_normal.norm() > 0.0)) continue;
        const Eigen::Vector3d n = area_normal.normalized();
        const Eigen::Vector3d from =
            (mesh.corner(t, 0) + mesh.corner(t, 1) + mesh.corner(t, 2)) / 3.0 + offset * n;
        const Eigen::Vector3d dir = n + 0.01 * Eigen::Vector3d(0.5773, 0.5774, 0.5775);
        const std::size_t crossings = caster->allHits(from, dir).size();
        (crossings % 2 == 1 ? inward : outward) += 1;
      }
      reverse[c] = inward > outward;
    }
  }
  for (int c = 0; c < topo.components; ++c) {
    if (!component_closed[c] || volume[c] == 0.0) continue;
    int depth = 0;  // how many other closed components enclose this one
    if (nested_possible) {
      const int t = probe[c];
      const Eigen::Vector3d from =
          (mesh.corner(t, 0) + mesh.corner(t, 1) + mesh.corner(t, 2)) / 3.0;
      // An irrational-looking direction avoids grazing edges of axis-aligned models.
      const Eigen::Vector3d dir =
          Eigen::Vector3d(0.5773, 0.5774, 0.5775) + 0.01 * mesh.areaNormal(t).normalized();
      std::vector<int> crossings(topo.components, 0);
      for (const RayHit& hit : caster->allHits(from, dir))
        ++crossings[topo.component_of_triangle[hit.triangle]];
      for (int other = 0; other < topo.components; ++other)
        if (other != c && component_closed[other] && crossings[other] % 2 == 1) ++depth;
    }
    const bool cavity = depth % 2 == 1;
    reverse[c] = (volume[c] < 0.0) != cavity;
  }
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    if (reverse[topo.component_of_triangle[t]])
      std::swap(mesh.triangles[t][1], mesh.triangles[t][2]);
    if (reverse[topo.component_of_triangle[t]] != static_cast<bool>(flip[t]))
      ++report.flipped_triangles;
  }
  return report;
}

}  // namespace srps::modeling
