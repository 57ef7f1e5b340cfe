#include "apps/srps/command.hpp"
#include "apps/srps/json_output.hpp"
#include "apps/srps/number_checks.hpp"
#include "apps/srps/output_check.hpp"
#include "apps/srps/robot_overlays.hpp"
#include "apps/srps/trace_json.hpp"
#include "modeling/world/scene_robot.hpp"

#include "control/simulator.hpp"
#include "modeling/world/scene_description.hpp"

#include "modeling/geometry/mesh_io.hpp"
#include "modeling/geometry/primitive_meshes.hpp"
#include "modeling/geometry/roll_pitch_yaw.hpp"
#include "perception/multiview_dataset.hpp"
#include "perception/overlay_renderer.hpp"
#include "perception/silhouette.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace srps::app {

namespace {

namespace fs = std::filesystem;

std::vector<RobotFrame> traceFramesOfFile(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw std::invalid_argument(file.string() + ": cannot open the trace");
  nlohmann::json trace;
  try {
    trace = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& error) {
    throw std::invalid_argument(file.string() + ": not a trace: " + error.what());
  }
  return traceKeyFrames(trace.value("steps", nlohmann::json()), file.string());
}

struct OverlayOptions {
  std::string dataset;
  std::string object;
  std::vector<double> object_pose;  // x y z (m), roll pitch yaw (degrees)
  std::vector<double> bbox;         // min xyz, max xyz (m)
  std::string scene;
  std::vector<double> config;       // arm joints, degrees
  std::vector<double> hand_config;  // 12 hand joints, degrees
  std::string trace;
  double alpha = 0.5;
  int thumbnail_width = 320;
  std::string out;
};

// One picture of the robot: the arm and hand joints and where the scene's objects are.
}  // namespace

Command addOverlayCommand(CLI::App& app) {
  auto options = std::make_shared<OverlayOptions>();
  CLI::App* sub = app.add_subcommand(
      "overlay",
      "Draw meshes over every image of a multi-view data set through its calibrated cameras (lens "
      "distortion, z-buffer, transparency, outlines); one PNG per view and a contact sheet");
  sub->add_option("DATASET", options->dataset, "data set folder or its camera file")->required();
  sub->add_option("--object", options->object, "object mesh (OFF, PLY, OBJ, STL; metres)");
  sub->add_option("--object-pose", options->object_pose,
                  "world_T_object: X Y Z (metres) ROLL PITCH YAW (degrees)")
      ->expected(6);
  sub->add_option("--bbox", options->bbox,
                  "also draw a box: XMIN YMIN ZMIN XMAX YMAX ZMAX (metres, world frame)")
      ->expected(6);
  sub->add_option("--scene", options->scene,
                  "scene YAML (docs/simulation.md) in the cameras' world frame: its support, "
                  "obstacles, objects and robot");
  sub->add_option("--config", options->config,
                  "the arm's joints Q1..Q6 (degrees; default: the simulator's start)")
      ->expected(6)
      ->needs("--scene");
  sub->add_option("--hand-config", options->hand_config,
                  "the hand's 12 joints (degrees; default: open)")
      ->expected(12)
      ->needs("--scene");
  sub->add_option("--trace", options->trace,
                  "a trace of `srps run`: one picture per view and key frame")
      ->needs("--scene")
      ->excludes("--config");
  sub->add_option("--alpha", options->alpha, "opacity of the drawn meshes")
      ->check(finiteIn(0.0, 1.0))
      ->capture_default_str();
  sub->add_option("--thumbnail", options->thumbnail_width, "contact sheet cell width, pixels")
      ->check(CLI::Range(16, 4096))
      ->capture_default_str();
  sub->add_option("--out", options->out, "output folder")->required();

  auto run = [options]() {
    if (options->object.empty() && options->bbox.empty() && options->scene.empty())
      throw std::invalid_argument("nothing to draw: give --object MESH, --bbox and/or --scene");
    if (!options->object_pose.empty() && options->object.empty())
      throw std::invalid_argument("--object-pose needs --object");
    const perception::MultiViewDataset dataset = perception::loadDataset(options->dataset);
    if (dataset.views.empty())
      throw std::invalid_argument(options->dataset + ": the data set has no views");

    std::vector<modeling::Mesh> meshes;
    std::vector<perception::OverlayItem> items;
    nlohmann::json drawn = nlohmann::json::array();
    meshes.reserve(2);
    if (!options->object.empty()) {
      meshes.push_back(modeling::loadMesh(options->object));
      Eigen::Isometry3d world_T_object = Eigen::Isometry3d::Identity();
      if (!options->object_pose.empty()) {
        const auto& p = options->object_pose;
        constexpr double kDeg = M_PI / 180.0;
        world_T_object.linear() = modeling::rotationFromRpy(p[3] * kDeg, p[4] * kDeg, p[5] * kDeg);
        world_T_object.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
      }
      perception::OverlayItem item;
      item.world_T_mesh = world_T_object;
      item.colour = {255, 150, 30};
      item.alpha = options->alpha;
      items.push_back(item);
      drawn.push_back({{"mesh", options->object}, {"triangles", meshes.back().triangleCount()}});
    }
    if (!options->bbox.empty()) {
      const auto& b = options->bbox;
      const Eigen::Vector3d lo(b[0], b[1], b[2]), hi(b[3], b[4], b[5]);
      if (!(lo.array() < hi.array()).all())
        throw std::invalid_argument("--bbox: each minimum must be below its maximum");
      meshes.push_back(modeling::makeBox(lo, hi));
      perception::OverlayItem item;
      item.colour = {40, 200, 255};
      item.alpha = options->alpha;
      items.push_back(item);
      drawn.push_back({{"bbox", b}});
    }
    for (std::size_t i = 0; i < items.size(); ++i) items[i].mesh = &meshes[i];

    // The robot's frames: none without a scene, one at --config (or the start), or a trace's.
    std::optional<modeling::Scene> scene;
    std::optional<modeling::RobotModel> robot;
    std::vector<RobotFrame> frames;
    constexpr double kDegree = M_PI / 180.0;
    if (!options->scene.empty()) {
      scene = modeling::loadScene(options->scene);
      robot = modeling::robotForScene(*scene);
      if (!options->trace.empty()) {
        frames = traceFramesOfFile(options->trace);
      } else {
        RobotFrame frame;
        frame.arm = control::SimulationOptions().start;
        if (!options->config.empty()) {
          const auto& joints = robot->arm().chain().joints();
          const auto formatDegrees = [](double value) {
            char text[32];
            std::snprintf(text, sizeof text, "%.6g", value);
            return std::string(text);
          };
          for (int k = 0; k < 6; ++k) {
            const double value = options->config[static_cast<std::size_t>(k)];
            const modeling::DhJoint& joint = joints[static_cast<std::size_t>(k)];
            if (value * kDegree < joint.q_min - 1e-9 || value * kDegree > joint.q_max + 1e-9)
              throw CLI::ValidationError(
                  "--config", "joint " + std::to_string(k + 1) + " (" + joint.name + ") is " +
                                  formatDegrees(value) + " deg, outside its limits " +
                                  formatDegrees(joint.q_min / kDegree) + " to " +
                                  formatDegrees(joint.q_max / kDegree) + " deg");
            frame.arm[k] = value * kDegree;
          }
        }
        frame.hand = robot->hand().openConfiguration();
        if (!options->hand_config.empty()) {
          std::vector<double> radians;
          for (const double v : options->hand_config) radians.push_back(v * kDegree);
          frame.hand = handFromValues(radians, "--hand-config");
        }
        frames.push_back(std::move(frame));
      }
      drawn.push_back({{"scene", options->scene}, {"frames", frames.size()}});
    } else {
      frames.emplace_back();
    }

    StagedOutputFolder staged(options->out);
    const fs::path out = staged.path();
    OverlayContent content;
    content.items = items;
    content.scene = scene ? &*scene : nullptr;
    content.robot = robot ? &*robot : nullptr;
    content.frames = std::move(frames);
    content.alpha = options->alpha;
    const OverlayPictures pictures = drawOverlays(dataset.views, content, out);
    const std::vector<perception::ColorImage>& rendered = pictures.images;
    perception::saveImage(contactSheet(rendered, options->thumbnail_width),
                          out / "contact_sheet.png");
    staged.commit();
    // Reported where they now are, in the output folder.
    const fs::path sheet = fs::path(options->out) / "contact_sheet.png";
    nlohmann::json views = pictures.views;
    for (auto& view : views)
      view["out"] =
          (fs::path(options->out) / fs::path(view["out"].get<std::string>()).filename()).string();

    nlohmann::json result;
    result["dataset"] = dataset.folder.string();
    result["format"] = std::string(perception::formatName(dataset.format));
    result["drawn"] = drawn;
    result["views"] = views;
    result["contact_sheet"] = sheet.string();
    emitJson(result);
    return 0;
  };
  return {sub, run};
}

}  // namespace srps::app
