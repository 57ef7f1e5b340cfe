#pragma once

#include "apps/srps/pipeline_job.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace srps::app {

// One metric a run must meet: at least, at most, equal to, or within a relative tolerance of a
// value (docs/pipeline.md, "Regression manifests").
struct Expectation {
  std::string metric;  // min_iou, volume_m3, min_grasps, min_best_epsilon, compiles, holds,
                       // min_lift_m, max_place_error_m
  double value = 0.0;
  double tolerance = 0.0;  // relative, for volume_m3
};

// A data set through the pipeline with the options it runs with and what it must meet.
struct RegressionRun {
  std::string name;
  std::string source;  // "<manifest>:<line>" for messages
  // A folder or camera file (relative paths against the manifest's folder), or "demo": the
  // embedded data set, rendered into the run's folder.
  std::filesystem::path dataset;
  bool demo = false;
  std::optional<std::filesystem::path> scene;
  std::optional<std::vector<double>> object_pose;  // x y z (m) roll pitch yaw (deg)
  std::optional<std::vector<double>> bbox;         // working volume, data set frame (m)
  std::uint64_t seed = 1;
  std::optional<int> resolution;
  bool touch_unobserved = false;  // srps pipeline --touch-unobserved
  bool ignore_uncleared = false;  // srps pipeline --ignore-uncleared
  std::vector<Expectation> expect;
};

// A manifest: `runs:` a list of runs (docs/pipeline.md). Unknown fields, missing required ones
// and bad values throw std::invalid_argument naming the file and line.
std::vector<RegressionRun> loadManifest(const std::filesystem::path& file);

// The pipeline's options for a run whose outputs go to `out` (its data set rendered there
// first when it is the demo's). nullopt, with `why`, when the data set is not on this machine.
std::optional<PipelineOptions> pipelineOptionsFor(const RegressionRun& run,
                                                  const std::filesystem::path& out,
                                                  std::string& why);

struct MetricCheck {
  std::string metric;
  std::string value;     // as measured ("-" when the stage did not get there)
  std::string expected;  // "≥ 0.95", "1.62e-04 ± 25 %", "yes"
  bool ok = false;
};

// Each expectation of the run against the pipeline's summary.json.
std::vector<MetricCheck> checkRun(const RegressionRun& run, const nlohmann::json& summary);

}  // namespace srps::app
