#include "apps/srps/command.hpp"
#include "apps/srps/demo_dataset.hpp"
#include "apps/srps/json_output.hpp"
#include "apps/srps/pipeline_job.hpp"

#include "modeling/atomic_file.hpp"
#include "modeling/geometry/mesh_io.hpp"
#include "modeling/geometry/mesh_measures.hpp"

#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

namespace srps::app {
namespace {

struct DemoOptions {
  std::string out = "srps-demo";
  int resolution = 128;
  bool photo = false;
};

// The pipeline on the embedded data: photographs of a known object from calibrated cameras
// (views/), then every stage of `srps pipeline` in the default cell, the object 0.6 m in front
// of the robot; carve.json and summary.json also compare the carved model with the true block.
int runDemo(const DemoOptions& options) {
  const std::filesystem::path out = options.out;
  const DemoDataset truth = writeDemoDataset(out / "views");
  std::cerr << "demo: rendered " << truth.views << " views into " << (out / "views").string()
            << '\n';

  PipelineOptions pipeline;
  pipeline.dataset = out / "views";
  pipeline.out = out;
  pipeline.carving.resolution = options.resolution;
  // The block is printed with a texture, so that --photo's stereo can match it (on these twelve
  // views it removes hull excess but not the notch's: docs/carving.md).
  pipeline.carving.photo = options.photo;
  pipeline.reference = truth.object;
  // The cell's workspace: the table top z = 0 under the cameras, up to 12 cm above it. (From the
  // views alone the working volume would also keep what no camera sees: the space above them.)
  pipeline.setWorkingVolume({-0.05, -0.05, 0.0, 0.11, 0.11, 0.12});
  // The block's footprint is centred at (0.03, 0.03) of the data set's frame: 0.6 m in front of
  // the robot, 0.1 m to its right.
  pipeline.setObjectPose({0.57, -0.13, 0.0, 0.0, 0.0, 0.0});
  nlohmann::json summary = runPipeline(pipeline);
  const double model_volume = std::filesystem::exists(out / "model.ply")
                                  ? modeling::signedVolume(modeling::loadMesh(out / "model.ply"))
                                  : 0.0;
  summary["demo"] = {{"views", truth.views},
                     {"true_volume", modeling::signedVolume(truth.object)},
                     {"model_volume", model_volume}};
  modeling::writeFileAtomically(out / "summary.json", summary.dump(2) + "\n");
  emitJson(summary);
  return summary.value("ok", false) ? 0 : 1;
}

}  // namespace

Command addDemoCommand(CLI::App& app) {
  auto options = std::make_shared<DemoOptions>();
  CLI::App* sub = app.add_subcommand(
      "demo",
      "Run the whole pipeline on the embedded default data: photograph a known object with "
      "calibrated "
      "cameras, carve it, stand it in front of the PUMA 560, plan grasps, compile and simulate the "
      "pick-and-place program and draw the robot over every photograph (the outputs of srps "
      "pipeline)");
  sub->add_option("--out", options->out, "output folder")->capture_default_str();
  sub->add_option("--resolution", options->resolution,
                  "leaf voxels along the working volume's longest side")
      ->capture_default_str()
      ->check(CLI::Range(8, 512));
  sub->add_flag("--photo", options->photo,
                "also carve the photo-consistent model by stereo inside the visual hull (as srps "
                "pipeline --photo)");
  return {sub, [options] { return runDemo(*options); }};
}

}  // namespace srps::app
