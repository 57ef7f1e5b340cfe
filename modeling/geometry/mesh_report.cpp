#include "modeling/geometry/mesh_report.hpp"

#include "modeling/geometry/detail/mesh_self_intersection.hpp"
#include "modeling/geometry/mesh_measures.hpp"
#include "modeling/geometry/mesh_topology.hpp"
#include "modeling/geometry/vertex_normals.hpp"

#include <sstream>

namespace srps::modeling {

namespace {

constexpr std::size_t kExamples = 5;  // elements named per defect before "and N more"

template <typename Describe>
std::string listed(const std::string& what, const std::vector<int>& items, Describe describe) {
  std::ostringstream out;
  out << items.size() << ' ' << what << ": ";
  for (std::size_t i = 0; i < items.size() && i < kExamples; ++i)
    out << (i ? ", " : "") << describe(items[i]);
  if (items.size() > kExamples) out << " and " << items.size() - kExamples << " more";
  return out.str();
}

std::string edgeName(const MeshTopology& topo, int e) {
  std::ostringstream out;
  const auto& edge = topo.edges[e];
  out << "edge (" << edge.a << ", " << edge.b << ") in triangles";
  for (int t : edge.triangles) out << ' ' << t;
  return out.str();
}

}  // namespace

MeshReport inspectMesh(Mesh& mesh, const ConcaveCornerOptions& corner_options) {
  MeshReport report;
  const OrientationReport orientation = orientOutward(mesh);
  const MeshTopology topo = analyzeTopology(mesh);
  report.vertices = mesh.vertexCount();
  report.triangles = mesh.triangleCount();
  report.orientable = orientation.orientable && topo.consistentlyOriented();
  report.closed = !mesh.empty() && topo.closed();
  report.manifold = topo.manifold();
  report.components = static_cast<std::size_t>(topo.components);
  report.boundary_edges = topo.boundary_edges.size();
  report.nonmanifold_edges = topo.nonmanifold_edges.size();
  report.flipped_triangles = orientation.flipped_triangles;
  report.degenerate_triangles = topo.degenerate_triangles;
  report.area = surfaceArea(mesh);
  report.bbox = boundingBox(mesh);
  const SelfIntersections crossings = findSelfIntersections(mesh, kExamples);
  report.self_intersections = crossings.count;
  if (report.closed && report.orientable) report.volume = signedVolume(mesh);

  auto edge = [&](int e) { return edgeName(topo, e); };
  if (mesh.empty()) report.defects.push_back("the mesh has no triangles");
  if (!topo.boundary_edges.empty())
    report.defects.push_back(
        listed("boundary edges (the surface is open)", topo.boundary_edges, edge));
  if (!topo.nonmanifold_edges.empty())
    report.defects.push_back(listed("non-manifold edges (shared by three or more triangles)",
                                    topo.nonmanifold_edges, edge));
  if (!report.orientable)
    report.defects.push_back(
        listed("edges whose triangles cannot be wound consistently (non-orientable)",
               topo.misoriented_edges, edge));
  if (!topo.degenerate_triangles.empty())
    report.defects.push_back(listed("degenerate triangles (repeated vertex or zero area)",
                                    topo.degenerate_triangles,
                                    [](int t) { return "triangle " + std::to_string(t); }));
  if (crossings.count > 0) {
    std::ostringstream out;
    out << crossings.count
        << " pairs of self-intersecting triangles (the surface crosses itself): ";
    for (std::size_t i = 0; i < crossings.first_pairs.size(); ++i)
      out << (i ? ", " : "") << "triangles " << crossings.first_pairs[i].first << " and "
          << crossings.first_pairs[i].second;
    if (crossings.count > crossings.first_pairs.size())
      out << " and " << crossings.count - crossings.first_pairs.size() << " more";
    report.defects.push_back(out.str());
  }

  report.concave_corners =
      findConcaveCorners(mesh, topo, areaWeightedVertexNormals(mesh), corner_options);
  return report;
}

}  // namespace srps::modeling
