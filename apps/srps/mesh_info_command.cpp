#include "apps/srps/command.hpp"
#include "apps/srps/json_output.hpp"
#include "apps/srps/mesh_report_json.hpp"
#include "apps/srps/number_checks.hpp"
#include "apps/srps/output_check.hpp"

#include "modeling/geometry/mesh_io.hpp"
#include "modeling/geometry/mesh_report.hpp"

#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

namespace srps::app {

namespace {
struct MeshInfoOptions {
  std::string mesh;
  std::string out;
  double min_edge_elevation = modeling::ConcaveCornerOptions{}.min_edge_elevation;
};
}  // namespace

Command addMeshInfoCommand(CLI::App& app) {
  auto options = std::make_shared<MeshInfoOptions>();
  CLI::App* sub = app.add_subcommand(
      "mesh-info",
      "Load a mesh (OFF, PLY, OBJ, STL), orient it outward and print counts, closedness, "
      "pieces, self-intersections, volume, area, bounding box, defects and concave corners as one "
      "JSON object");
  sub->add_option("MESH", options->mesh, "mesh file")->required();
  sub->add_option("--out", options->out, "also write the JSON to this file");
  sub->add_option("--min-edge-elevation", options->min_edge_elevation,
                  "smallest angle (rad) between a concave corner's edges and its separating plane")
      ->check(finiteIn(0.0, 1.5));

  auto run = [options]() {
    if (!options->out.empty()) checkOutputFile(options->out);
    modeling::Mesh mesh = modeling::loadMesh(options->mesh);
    const modeling::MeshReport report = modeling::inspectMesh(mesh, {options->min_edge_elevation});
    std::cerr << options->mesh << ": " << (report.closed ? "closed" : "open") << ", "
              << (report.manifold ? "manifold" : "non-manifold") << ", " << report.components
              << (report.components == 1 ? " piece, " : " pieces, ") << report.self_intersections
              << " pairs of self-intersecting triangles\n";
    for (const auto& defect : report.defects)
      std::cerr << options->mesh << ": warning: " << defect << '\n';
    nlohmann::json result = toJson(report);
    result["file"] = options->mesh;
    emitJson(result, options->out.empty() ? std::nullopt
                                          : std::optional<std::filesystem::path>(options->out));
    return 0;
  };
  return {sub, run};
}

}  // namespace srps::app
