#include "apps/srps/mesh_report_json.hpp"

#include "apps/srps/json_output.hpp"

namespace srps::app {

nlohmann::json toJson(const modeling::MeshReport& report) {
  nlohmann::json corners = nlohmann::json::array();
  for (const auto& c : report.concave_corners)
    corners.push_back({{"vertex", c.vertex},
                       {"position", vec(c.position)},
                       {"normal", vec(c.normal)},
                       {"plane_normal", vec(c.plane_normal)},
                       {"edge_elevation", c.edge_elevation}});
  return {{"vertices", report.vertices},
          {"triangles", report.triangles},
          {"closed", report.closed},
          {"manifold", report.manifold},
          {"orientable", report.orientable},
          {"components", report.components},
          {"pieces", report.components},
          {"self_intersections", report.self_intersections},
          {"volume", report.volume ? nlohmann::json(*report.volume) : nlohmann::json(nullptr)},
          {"area", report.area},
          {"bbox", {{"min", vec(report.bbox.min)}, {"max", vec(report.bbox.max)}}},
          {"boundary_edges", report.boundary_edges},
          {"nonmanifold_edges", report.nonmanifold_edges},
          {"degenerate_triangles", report.degenerate_triangles.size()},
          {"flipped_triangles", report.flipped_triangles},
          {"defects", report.defects},
          {"concave_corners", corners}};
}

}  // namespace srps::app
