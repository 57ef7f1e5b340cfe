#include "apps/srps/command.hpp"
#include "apps/srps/json_output.hpp"
#include "apps/srps/number_checks.hpp"
#include "apps/srps/pipeline_job.hpp"
#include "apps/srps/regression_manifest.hpp"

#include "modeling/world/scene_description.hpp"

#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace srps::app {
namespace {

struct PipelineCommandOptions {
  std::string dataset;
  std::string out = "srps-pipeline";
  std::string scene;
  std::vector<double> object_pose;  // x y z (m), roll pitch yaw (degrees)
  std::vector<double> bbox;         // min xyz, max xyz (m, data set frame)
  std::vector<double> place_shift;  // dx dy (m)
  std::string manifest;
  std::string shard;  // "I/N"
  PipelineOptions pipeline;
};

// "I/N" with 0 ≤ I < N.
std::pair<std::size_t, std::size_t> parseShard(const std::string& text) {
  const auto slash = text.find('/');
  std::size_t i = 0, n = 0, used_i = 0, used_n = 0;
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    i = std::stoul(text.substr(0, slash), &used_i);
    n = std::stoul(text.substr(slash + 1), &used_n);
  } catch (const std::exception&) {
    used_i = 0;
  }
  if (used_i != slash || used_n != text.size() - slash - 1 || n == 0 || i >= n)
    throw std::invalid_argument(
        "--shard: expected I/N with 0 <= I < N (the share of the manifest's runs k with k mod N = "
        "I), not " +
        text);
  return {i, n};
}

// The share of a manifest's runs, each into its own folder of `out`.
int runShard(const PipelineCommandOptions& options) {
  const auto [index, count] =
      options.shard.empty() ? std::pair<std::size_t, std::size_t>(0, 1) : parseShard(options.shard);
  const std::vector<RegressionRun> runs = loadManifest(options.manifest);
  nlohmann::json results = nlohmann::json::array();
  bool ok = true;
  for (std::size_t k = index; k < runs.size(); k += count) {
    const RegressionRun& run = runs[k];
    std::string why;
    const auto pipeline =
        pipelineOptionsFor(run, std::filesystem::path(options.out) / run.name, why);
    if (!pipeline) {
      std::cerr << "pipeline: " << run.name << " skipped: " << why << "\n";
      results.push_back({{"name", run.name}, {"status", "skipped"}, {"reason", why}});
      continue;
    }
    const nlohmann::json summary = runPipeline(*pipeline);
    nlohmann::json result{
        {"name", run.name},
        {"status", summary.value("ok", false) ? "ok" : "failed"},
        {"summary", (std::filesystem::path(options.out) / run.name / "summary.json").string()}};
    if (summary.contains("failed_stage")) result["failed_stage"] = summary["failed_stage"];
    ok = ok && summary.value("ok", false);
    results.push_back(result);
  }
  emitJson({{"manifest", options.manifest}, {"shard", {index, count}}, {"runs", results}});
  return ok ? 0 : 1;
}

}  // namespace

Command addPipelineCommand(CLI::App& app) {
  auto options = std::make_shared<PipelineCommandOptions>();
  CLI::App* sub = app.add_subcommand("pipeline",
                                     "From a multi-view data set to a robot program that picks the "
                                     "object: carve the model, stand it in the "
                                     "cell, plan grasps, write the pick-and-place program, compile "
                                     "it, simulate it and draw the robot over "
                                     "every photograph; writes model.*, scene.yaml, grasps.json, "
                                     "program.srps, program.low.srps, trace.json, "
                                     "overlays/ and summary.json");
  sub->add_option("DATASET", options->dataset, "data set folder or its camera file");
  sub->add_option("--manifest", options->manifest,
                  "instead of DATASET: the runs of a regression manifest (data/regression/), each "
                  "into DIR/<name>")
      ->excludes("DATASET");
  sub->add_option("--shard", options->shard,
                  "with --manifest: run only the share I/N (runs k with k mod N = I)")
      ->needs("--manifest");
  sub->add_option("--out", options->out, "output folder")->capture_default_str();
  sub->add_option("--scene", options->scene,
                  "the cell (scene YAML: robot, support, obstacles); default: the PUMA 560 and a "
                  "table in reach");
  sub->add_option("--object-pose", options->object_pose,
                  "the data set's frame in the world: X Y Z (metres) ROLL PITCH YAW (degrees); the "
                  "object is then "
                  "set down on the support")
      ->expected(6);
  sub->add_option(
      "--library", options->pipeline.library,
      "model library (docs/recognition.md): a recognised object takes the carved model's place");
  sub->add_flag("--photo", options->pipeline.carving.photo,
                "also carve the photo-consistent model by stereo inside the visual hull (as srps "
                "carve --photo)");
  sub->add_flag("--touch-unobserved", options->pipeline.touch_unobserved,
                "let the hand also touch the carved model where no two views saw its surface "
                "(by default only the faces carve.json counts in mesh.observed_faces are "
                "touchable: elsewhere the silhouettes only guessed it)");
  sub->add_flag("--ignore-uncleared", options->pipeline.ignore_uncleared,
                "leave out of the scene the carved leaves beside the object that no view "
                "cleared (pockets between the views' cones); by default they are the obstacle "
                "uncleared_space, which the planners keep the robot out of");
  sub->add_option("--seed", options->pipeline.seed, "seed of every random choice")
      ->capture_default_str();
  sub->add_option("--plan-time", options->pipeline.plan_time, "seconds per GOIN leg at most")
      ->capture_default_str()
      ->check(finiteIn(0.01, 3600.0));
  sub->add_option("--resolution", options->pipeline.carving.resolution,
                  "leaf voxels along the working volume's longest side")
      ->capture_default_str()
      ->check(CLI::Range(8, 1024));
  sub->add_option(
         "--bbox", options->bbox,
         "working volume X0 Y0 Z0 X1 Y1 Z1 in metres, data set frame (default: from the views)")
      ->expected(6);
  sub->add_option("--faces", options->pipeline.carving.mesh.target_triangles,
                  "triangles of the decimated model (0: no decimation)")
      ->capture_default_str();
  sub->add_option("--smoothing", options->pipeline.carving.mesh.smoothing_iterations,
                  "Taubin smoothing iterations of the model")
      ->capture_default_str()
      ->check(CLI::Range(0, 1000));
  sub->add_option("--mu", options->pipeline.mu, "friction coefficient of the object's surface")
      ->capture_default_str()
      ->check(finiteIn(0.0, 10.0));
  sub->add_option("--density", options->pipeline.density,
                  "the object's density (kg/m³): its mass is the model's volume times it")
      ->capture_default_str()
      ->check(finiteIn(1.0, 30000.0));
  sub->add_option("--place-shift", options->place_shift,
                  "where the program sets the object down: DX DY (metres) from where it stood")
      ->expected(2);

  auto run = [options]() {
    if (!options->manifest.empty()) return runShard(*options);
    if (options->dataset.empty())
      throw std::invalid_argument("srps pipeline needs a DATASET, or --manifest FILE");
    PipelineOptions pipeline = options->pipeline;
    pipeline.dataset = options->dataset;
    pipeline.out = options->out;
    if (!options->scene.empty()) {
      pipeline.cell = modeling::loadScene(options->scene);
      pipeline.cell_source = options->scene;
    }
    if (!options->object_pose.empty()) pipeline.setObjectPose(options->object_pose);
    if (!options->bbox.empty()) pipeline.setWorkingVolume(options->bbox);
    if (!options->place_shift.empty())
      pipeline.place_shift = Eigen::Vector2d(options->place_shift[0], options->place_shift[1]);
    const nlohmann::json summary = runPipeline(pipeline);
    emitJson(summary);
    return summary.value("ok", false) ? 0 : 1;
  };
  return {sub, run};
}

}  // namespace srps::app
