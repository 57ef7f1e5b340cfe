#include "apps/srps/command.hpp"
#include "apps/srps/demo_dataset.hpp"
#include "apps/srps/grasp_picture.hpp"
#include "apps/srps/grasp_planning_job.hpp"
#include "apps/srps/json_output.hpp"

#include "carving/carving_input.hpp"
#include "carving/model_silhouette.hpp"
#include "carving/visual_hull.hpp"
#include "modeling/atomic_file.hpp"
#include "modeling/geometry/mesh_from_occupancy.hpp"
#include "modeling/geometry/mesh_io.hpp"
#include "modeling/geometry/mesh_measures.hpp"
#include "perception/multiview_dataset.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

namespace srps::app {
namespace {

struct DemoOptions {
  std::string out = "srps-demo";
  int resolution = 128;
};

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The pipeline on the embedded data: photographs of a known object from calibrated cameras, its
// visual hull carved into an octree, the closed mesh of the hull, and grasps of the hand on it.
int runDemo(const DemoOptions& options) {
  const std::filesystem::path out = options.out;
  const auto started = std::chrono::steady_clock::now();
  const DemoDataset truth = writeDemoDataset(out / "views");
  std::cerr << "demo: rendered " << truth.views << " views into " << (out / "views").string() << '\n';

  const perception::MultiViewDataset dataset = perception::loadDataset(out / "views");
  const carving::CarvingInput input = carving::prepareCarvingInput(dataset);
  // The cell's workspace: the table top z = 0 under the cameras, up to 12 cm above it. (From the
  // views alone the working volume would also keep what no camera sees: the space above them.)
  const modeling::AlignedBox volume{Eigen::Vector3d(-0.05, -0.05, 0.0), Eigen::Vector3d(0.11, 0.11, 0.12)};
  const carving::LeafLattice lattice = carving::makeLattice(volume, options.resolution);
  const carving::VisualHull hull = carving::carveVisualHull(input.views, lattice);
  // Smoothed well past the staircase: the planner keeps contacts off creases, and a voxel
  // surface decimated with little smoothing is creases everywhere.
  modeling::OccupancyMeshOptions mesh_options;
  mesh_options.smoothing_iterations = 40;
  mesh_options.target_triangles = 4000;
  mesh_options.largest_component_only = true;  // one object on the table
  modeling::OccupancyMeshReport mesh_report;
  const modeling::Mesh model = modeling::meshFromOccupancy(hull.occupancy, mesh_options, &mesh_report);
  modeling::saveMesh(model, out / "model.ply");
  double min_iou = 1.0;
  for (const carving::CarvingView& view : input.views)
    min_iou = std::min(min_iou, carving::maskIoU(carving::projectOccupancy(hull.occupancy, view.camera), view.silhouette));
  std::cerr << "demo: carved " << hull.stats.occupied_leaves << " leaves into " << (out / "model.ply").string() << '\n';

  GraspPlanRequest request;
  request.count = 5;
  request.support_z = 0.0;
  const GraspPlanOutcome planned = planGraspsOnMesh(model, (out / "model.ply").string(), request);
  modeling::writeFileAtomically(out / "grasps.json", planned.json.dump(2) + "\n");
  writeGraspPicture(out / "grasps.png", planned.surface->mesh(), planned.hand, planned.plan.grasps, request.mu);

  nlohmann::json grasps = nlohmann::json::array();
  for (const auto& grasp : planned.plan.grasps)
    grasps.push_back({{"type", grasping::toString(grasp.type)}, {"epsilon", grasp.quality.epsilon}});
  const nlohmann::json summary{
      {"views", {{"folder", (out / "views").string()}, {"count", truth.views}}},
      {"carving",
       {{"resolution", options.resolution},
        {"leaf_size", lattice.leaf_size},
        {"occupied_leaves", hull.stats.occupied_leaves},
        {"min_silhouette_iou", min_iou},
        {"true_volume", modeling::signedVolume(truth.object)},
        {"model_volume", modeling::signedVolume(model)},
        {"model", (out / "model.ply").string()},
        {"triangles", model.triangles.size()},
        {"closed", mesh_report.closed},
        {"manifold", mesh_report.manifold}}},
      {"grasping",
       {{"file", (out / "grasps.json").string()}, {"picture", (out / "grasps.png").string()}, {"grasps", grasps}}},
      {"seconds", secondsSince(started)}};
  emitJson(summary, out / "demo.json");
  return planned.plan.grasps.empty() ? 1 : 0;
}

}  // namespace

Command addDemoCommand(CLI::App& app) {
  auto options = std::make_shared<DemoOptions>();
  CLI::App* sub = app.add_subcommand(
      "demo", "Run the pipeline on the embedded default data: photograph a known object with calibrated cameras, "
              "carve its visual hull, mesh it and plan grasps of the three-fingered hand on it");
  sub->add_option("--out", options->out, "output folder")->capture_default_str();
  sub->add_option("--resolution", options->resolution, "leaf voxels along the working volume's longest side")
      ->capture_default_str()
      ->check(CLI::Range(8, 512));
  return {sub, [options] { return runDemo(*options); }};
}

}  // namespace srps::app
