#include "modeling/geometry/hole_filling.hpp"

#include "modeling/geometry/mesh_measures.hpp"
#include "modeling/geometry/mesh_topology.hpp"

#include "modeling/geometry/detail/cgal_mesh.hpp"

// CGAL stays inside this file: its headers take seconds to compile.
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>

#include <iterator>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>

namespace srps::modeling {

namespace {

using cgal::Kernel;
using cgal::SurfaceMesh;

// A hole's border as it runs beside the missing triangles: opposite to the winding of the
// triangles that bound it.
struct Border {
  std::vector<int> vertices;  // from the smallest index on
  double perimeter = 0.0;
};

std::string point(const Eigen::Vector3d& p) {
  std::ostringstream out;
  out.precision(17);
  out << '(' << p.x() << ", " << p.y() << ", " << p.z() << ')';
  return out.str();
}

std::string holeName(const Border& border) {
  std::ostringstream out;
  out << "the hole at vertex " << border.vertices.front() << " (" << border.vertices.size()
      << " boundary edges, perimeter " << border.perimeter << " m)";
  return out.str();
}

// The border cycles, each a simple cycle: every boundary vertex has one border edge out and one in.
std::vector<Border> borders(const Mesh& mesh, const MeshTopology& topo) {
  std::map<int, int> next;  // border edge from → to, ordered by vertex
  std::map<int, int> incoming;
  for (const int e : topo.boundary_edges) {
    const MeshTopology::Edge& edge = topo.edges[static_cast<std::size_t>(e)];
    const Eigen::Vector3i& tri = mesh.triangles[static_cast<std::size_t>(edge.triangles.front())];
    bool forward = false;  // the triangle runs a → b, so its hole's border runs b → a
    for (int k = 0; k < 3; ++k)
      forward = forward || (tri[k] == edge.a && tri[(k + 1) % 3] == edge.b);
    const int from = forward ? edge.b : edge.a, to = forward ? edge.a : edge.b;
    const int twice = next.count(from) ? from : incoming.count(to) ? to : -1;
    if (twice >= 0)
      throw std::invalid_argument("the border of a hole passes twice through vertex " +
                                  std::to_string(twice) + " at " +
                                  point(mesh.vertices[static_cast<std::size_t>(twice)]) +
                                  ": it is not a simple cycle, which hole filling cannot close");
    next[from] = to;
    incoming[to] = from;
  }
  std::vector<Border> result;
  std::map<int, bool> done;
  for (const auto& [start, ignored] : next) {
    if (done[start]) continue;
    Border border;
    for (int v = start; !done[v];) {
      done[v] = true;
      border.vertices.push_back(v);
      const auto to = next.find(v);
      if (to == next.end())
        throw std::invalid_argument("the border of a hole ends at vertex " + std::to_string(v) +
                                    ": the triangles around it are not wound consistently");
      border.perimeter += (mesh.vertices[static_cast<std::size_t>(to->second)] -
                           mesh.vertices[static_cast<std::size_t>(v)])
                              .norm();
      v = to->second;
    }
    result.push_back(std::move(border));
  }
  return result;
}

SurfaceMesh surfaceMesh(const Mesh& mesh) {
  SurfaceMesh surface;
  if (const std::optional<std::size_t> t = cgal::addToSurfaceMesh(mesh, surface)) {
    const Eigen::Vector3i& tri = mesh.triangles[*t];
    throw std::invalid_argument(
        "triangle " + std::to_string(*t) + " (" + std::to_string(tri[0]) + ", " +
        std::to_string(tri[1]) + ", " + std::to_string(tri[2]) +
        ") does not join its neighbours as a surface (a repeated vertex, a vertex where "
        "separate fans of triangles meet, or a winding against theirs): hole filling "
        "needs a manifold, consistently wound surface");
  }
  return surface;
}

}  // namespace

HoleFilling fillHoles(const Mesh& mesh, const HoleFillingOptions& options) {
  HoleFilling result{mesh, mesh.triangleCount(), {}};
  const MeshTopology topo = analyzeTopology(mesh);
  if (!topo.nonmanifold_edges.empty()) {
    const MeshTopology::Edge& edge =
        topo.edges[static_cast<std::size_t>(topo.nonmanifold_edges.front())];
    throw std::invalid_argument(std::to_string(topo.nonmanifold_edges.size()) +
                                " non-manifold edges, the first (" + std::to_string(edge.a) + ", " +
                                std::to_string(edge.b) + ") in " +
                                std::to_string(edge.triangles.size()) +
                                " triangles: hole filling needs edges of one or two triangles");
  }
  if (topo.boundary_edges.empty()) return result;

  const std::vector<Border> holes = borders(mesh, topo);
  const AlignedBox box = boundingBox(mesh);
  const double diagonal = (box.max - box.min).norm();
  const double limit = options.max_perimeter_fraction * diagonal;
  for (const Border& border : holes)
    if (!(border.perimeter <= limit)) {
      std::ostringstream why;
      why << holeName(border)
          << " is larger than the holes that are filled: a perimeter of at most " << limit << " m, "
          << options.max_perimeter_fraction << " of the bounding box's " << diagonal
          << " m diagonal";
      throw std::invalid_argument(why.str());
    }

  SurfaceMesh surface = surfaceMesh(mesh);
  for (const Border& border : holes) {
    const auto from =
        SurfaceMesh::Vertex_index(static_cast<SurfaceMesh::size_type>(border.vertices[0]));
    const auto to = SurfaceMesh::Vertex_index(
        static_cast<SurfaceMesh::size_type>(border.vertices[1 % border.vertices.size()]));
    const SurfaceMesh::Halfedge_index h = surface.halfedge(from, to);
    if (h == SurfaceMesh::null_halfedge() || !surface.is_border(h))
      throw std::invalid_argument(holeName(border) + " has no border edge from vertex " +
                                  std::to_string(from.idx()) + " to " + std::to_string(to.idx()) +
                                  " in the halfedge surface");
    std::vector<SurfaceMesh::Face_index> faces;
    std::vector<SurfaceMesh::Vertex_index> vertices;
    const bool faired = std::get<0>(CGAL::Polygon_mesh_processing::triangulate_refine_and_fair_hole(
        surface, h, std::back_inserter(faces), std::back_inserter(vertices)));
    if (faces.empty()) throw std::invalid_argument("no triangulation closes " + holeName(border));
    result.holes.push_back({border.vertices.front(), border.vertices.size(), border.perimeter,
                            vertices.size(), faces.size(), faired});
  }
  if (surface.has_garbage())
    throw std::logic_error("hole filling removed elements of the surface it was to add to");

  for (std::size_t v = mesh.vertexCount(); v < surface.number_of_vertices(); ++v) {
    const Kernel::Point_3& p =
        surface.point(SurfaceMesh::Vertex_index(static_cast<SurfaceMesh::size_type>(v)));
    result.mesh.vertices.emplace_back(p.x(), p.y(), p.z());
  }
  for (std::size_t f = mesh.triangleCount(); f < surface.number_of_faces(); ++f) {
    Eigen::Vector3i tri;
    int k = 0;
    for (const SurfaceMesh::Vertex_index v : CGAL::vertices_around_face(
             surface.halfedge(SurfaceMesh::Face_index(static_cast<SurfaceMesh::size_type>(f))),
             surface))
      if (k < 3) tri[k++] = static_cast<int>(v.idx());
    result.mesh.triangles.push_back(tri);
  }

  const MeshTopology filled = analyzeTopology(result.mesh);
  if (!filled.closed()) {
    std::ostringstream why;
    why << "filling " << holes.size() << " holes left " << filled.boundary_edges.size()
        << " boundary and " << filled.nonmanifold_edges.size() << " non-manifold edges";
    throw std::invalid_argument(why.str());
  }
  return result;
}

}  // namespace srps::modeling
