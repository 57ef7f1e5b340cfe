#include "apps/srps/regression_manifest.hpp"

#include "apps/srps/demo_dataset.hpp"
#include "modeling/world/scene_description.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <iomanip>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

namespace srps::app {
namespace {

namespace fs = std::filesystem;

// What each metric reads from summary.json and how it compares.
enum class Comparison { at_least, at_most, yes, within };
const std::map<std::string, Comparison>& metrics() {
  static const std::map<std::string, Comparison> table{
      {"min_iou", Comparison::at_least},    {"volume_m3", Comparison::within},
      {"min_grasps", Comparison::at_least}, {"min_best_epsilon", Comparison::at_least},
      {"compiles", Comparison::yes},        {"holds", Comparison::yes},
      {"min_lift_m", Comparison::at_least}, {"max_place_error_m", Comparison::at_most}};
  return table;
}

[[noreturn]] void fail(const fs::path& file, const YAML::Node& node, const std::string& message) {
  throw std::invalid_argument(file.string() + ":" + std::to_string(node.Mark().line + 1) + ": " +
                              message);
}

std::string shown(double v) {
  std::ostringstream out;
  out << std::setprecision(4) << v;
  return out.str();
}

double number(const fs::path& file, const YAML::Node& node, const std::string& field) {
  double value = 0.0;
  if (!node.IsScalar()) fail(file, node, field + ": expected a number");
  try {
    value = node.as<double>();
  } catch (const YAML::Exception&) {
    fail(file, node, field + ": '" + node.Scalar() + "' is not a number");
  }
  if (!std::isfinite(value)) fail(file, node, field + ": not a finite number");
  return value;
}

std::vector<double> numbers(const fs::path& file, const YAML::Node& node, std::size_t count,
                            const std::string& field) {
  if (!node.IsSequence() || node.size() != count)
    fail(file, node, field + ": expected " + std::to_string(count) + " numbers");
  std::vector<double> out;
  for (const auto& item : node) out.push_back(number(file, item, field));
  return out;
}

double wholeNumber(const fs::path& file, const YAML::Node& node, const std::string& field,
                   double least) {
  const double value = number(file, node, field);
  if (value != std::floor(value) || value < least || value > 1e15)
    fail(file, node, field + ": expected a whole number ≥ " + shown(least));
  return value;
}

// The stage's result in the summary, or null when it did not run or failed.
const nlohmann::json* resultOf(const nlohmann::json& summary, const std::string& stage) {
  if (!summary.contains("stages")) return nullptr;
  for (const auto& s : summary["stages"])
    if (s.value("name", "") == stage && s.value("status", "") == "ok" && s.contains("result"))
      return &s["result"];
  return nullptr;
}

}  // namespace

std::vector<RegressionRun> loadManifest(const fs::path& file) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(file.string());
  } catch (const YAML::BadFile&) {
    throw std::invalid_argument(file.string() + ": cannot open the manifest");
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(file.string() + ":" + std::to_string(e.mark.line + 1) + ": " +
                                e.msg);
  }
  if (!root.IsMap() || !root["runs"] || !root["runs"].IsSequence())
    throw std::invalid_argument(file.string() + ": expected a mapping with 'runs', a list of runs");
  const fs::path folder = file.parent_path();
  std::vector<RegressionRun> runs;
  std::set<std::string> names;
  for (const YAML::Node& node : root["runs"]) {
    if (!node.IsMap()) fail(file, node, "a run is a mapping (name, dataset, ..., expect)");
    for (const auto& field : node) {
      static const std::set<std::string> known{"name",
                                               "dataset",
                                               "scene",
                                               "object_pose",
                                               "bbox",
                                               "seed",
                                               "resolution",
                                               "touch_unobserved",
                                               "ignore_uncleared",
                                               "expect"};
      if (!known.count(field.first.Scalar()))
        fail(file, field.first, "unknown field '" + field.first.Scalar() + "'");
    }
    RegressionRun run;
    run.source = file.string() + ":" + std::to_string(node.Mark().line + 1);
    if (!node["name"] || !node["dataset"]) fail(file, node, "a run needs 'name' and 'dataset'");
    run.name = node["name"].Scalar();
    if (run.name.empty() || run.name.find_first_of("/\\") != std::string::npos)
      fail(file, node["name"], "a run's name names its output folder: no slashes, not empty");
    if (!names.insert(run.name).second)
      fail(file, node["name"], "two runs are named '" + run.name + "'");
    const std::string dataset = node["dataset"].Scalar();
    run.demo = dataset == "demo";
    if (!run.demo) run.dataset = (folder / dataset).lexically_normal();
    if (node["scene"]) run.scene = (folder / node["scene"].Scalar()).lexically_normal();
    if (node["object_pose"]) run.object_pose = numbers(file, node["object_pose"], 6, "object_pose");
    if (node["bbox"]) run.bbox = numbers(file, node["bbox"], 6, "bbox");
    if (node["seed"])
      run.seed = static_cast<std::uint64_t>(wholeNumber(file, node["seed"], "seed", 0.0));
    if (node["resolution"])
      run.resolution = static_cast<int>(wholeNumber(file, node["resolution"], "resolution", 8.0));
    for (const auto& [field, flag] :
         {std::pair<const char*, bool*>{"touch_unobserved", &run.touch_unobserved},
          std::pair<const char*, bool*>{"ignore_uncleared", &run.ignore_uncleared}})
      if (node[field] && !YAML::convert<bool>::decode(node[field], *flag))
        fail(file, node[field], std::string(field) + ": true or false");
    if (node["expect"]) {
      if (!node["expect"].IsMap()) fail(file, node["expect"], "expect: a mapping of metric: value");
      for (const auto& item : node["expect"]) {
        const std::string metric = item.first.Scalar();
        const auto kind = metrics().find(metric);
        if (kind == metrics().end()) {
          std::string list;
          for (const auto& [name, unused] : metrics()) list += (list.empty() ? "" : ", ") + name;
          fail(file, item.first, "unknown metric '" + metric + "' (" + list + ")");
        }
        Expectation e;
        e.metric = metric;
        if (kind->second == Comparison::within) {
          const std::vector<double> pair =
              numbers(file, item.second, 2, metric + " (value and relative tolerance)");
          e.value = pair[0];
          e.tolerance = pair[1];
        } else if (kind->second == Comparison::yes) {
          if (item.second.Scalar() != "true")
            fail(file, item.second, metric + ": only 'true' can be expected");
          e.value = 1.0;
        } else {
          e.value = number(file, item.second, metric);
        }
        run.expect.push_back(e);
      }
    }
    runs.push_back(std::move(run));
  }
  return runs;
}

std::optional<PipelineOptions> pipelineOptionsFor(const RegressionRun& run, const fs::path& out,
                                                  std::string& why) {
  PipelineOptions options;
  options.out = out;
  options.seed = run.seed;
  if (run.demo) {
    writeDemoDataset(out / "views");
    options.dataset = out / "views";
  } else {
    std::error_code ec;
    if (!fs::exists(run.dataset, ec)) {
      why = "the data set " + run.dataset.string() + " is not on this machine";
      return std::nullopt;
    }
    options.dataset = run.dataset;
  }
  if (run.scene) {
    options.cell = modeling::loadScene(*run.scene);
    options.cell_source = run.scene->string();
  }
  if (run.object_pose) options.setObjectPose(*run.object_pose);
  if (run.bbox) options.setWorkingVolume(*run.bbox);
  if (run.resolution) options.carving.resolution = *run.resolution;
  options.touch_unobserved = run.touch_unobserved;
  options.ignore_uncleared = run.ignore_uncleared;
  return options;
}

std::vector<MetricCheck> checkRun(const RegressionRun& run, const nlohmann::json& summary) {
  const nlohmann::json* carving = resultOf(summary, "carving");
  const nlohmann::json* grasps = resultOf(summary, "grasps");
  const nlohmann::json* compiled = resultOf(summary, "compile");
  const nlohmann::json* simulated = resultOf(summary, "simulate");
  std::vector<MetricCheck> checks;
  for (const Expectation& e : run.expect) {
    MetricCheck check;
    check.metric = e.metric;
    std::optional<double> measured;
    if (e.metric == "min_iou" && carving) measured = (*carving)["min_iou"].get<double>();
    if (e.metric == "volume_m3" && carving) measured = (*carving)["volume_m3"].get<double>();
    if (e.metric == "min_grasps") measured = grasps ? (*grasps)["count"].get<double>() : 0.0;
    if (e.metric == "min_best_epsilon" && grasps && !(*grasps)["grasps"].empty())
      measured = (*grasps)["grasps"][0]["epsilon"].get<double>();
    if (e.metric == "compiles") measured = compiled ? 1.0 : 0.0;
    if (e.metric == "holds") measured = simulated && (*simulated)["held"].get<bool>() ? 1.0 : 0.0;
    if (e.metric == "min_lift_m" && simulated) measured = (*simulated)["lifted_m"].get<double>();
    if (e.metric == "max_place_error_m" && simulated)
      measured = (*simulated)["place_error_m"].get<double>();
    switch (metrics().at(e.metric)) {
      case Comparison::at_least:
        check.expected = "≥ " + shown(e.value);
        check.ok = measured && *measured >= e.value;
        break;
      case Comparison::at_most:
        check.expected = "≤ " + shown(e.value);
        check.ok = measured && *measured <= e.value;
        break;
      case Comparison::within:
        check.expected = shown(e.value) + " ± " + shown(100.0 * e.tolerance) + " %";
        check.ok = measured && std::abs(*measured - e.value) <= e.tolerance * std::abs(e.value);
        break;
      case Comparison::yes:
        check.expected = "yes";
        check.ok = measured && *measured == 1.0;
        break;
    }
    if (metrics().at(e.metric) == Comparison::yes)
      check.value = measured && *measured == 1.0 ? "yes" : "no";
    else
      check.value = measured ? shown(*measured) : "-";
    checks.push_back(std::move(check));
  }
  return checks;
}

}  // namespace srps::app
