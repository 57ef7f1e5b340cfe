#include "apps/srps/command.hpp"
#include "apps/srps/scene_drawing.hpp"
#include "apps/srps/scene_robot.hpp"
#include "apps/srps/json_output.hpp"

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
struct RobotFrame {
  std::string label;  // file name suffix, empty for a single frame
  modeling::PumaJoints arm = modeling::PumaJoints::Zero();
  modeling::HandConfiguration hand;
  std::vector<Eigen::Isometry3d> objects;
  nlohmann::json describe;
};

modeling::HandConfiguration handFromValues(const std::vector<double>& values, const std::string& where) {
  if (values.size() != 12) throw std::invalid_argument(where + ": expected 12 hand joint values, got " + std::to_string(values.size()));
  modeling::HandConfiguration hand;
  for (int f = 0; f < 3; ++f)
    hand.fingers.emplace_back(values[4 * f], values[4 * f + 1], values[4 * f + 2], values[4 * f + 3]);
  return hand;
}

// Key frames of a trace written by `srps run`: the first step of every program line and the last
// step.
std::vector<RobotFrame> traceFrames(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw std::invalid_argument(file.string() + ": cannot open the trace");
  nlohmann::json trace;
  try {
    trace = nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& error) {
    throw std::invalid_argument(file.string() + ": not a trace: " + error.what());
  }
  if (!trace.contains("steps") || !trace["steps"].is_array() || trace["steps"].empty())
    throw std::invalid_argument(file.string() + ": no \"steps\" in the trace");
  const nlohmann::json& steps = trace["steps"];
  std::vector<RobotFrame> frames;
  int last_line = -1;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const nlohmann::json& step = steps[i];
    const std::string where = file.string() + ": steps[" + std::to_string(i) + "]";
    try {
      const int line = step.at("line").get<int>();
      if (line == last_line && i + 1 != steps.size()) continue;
      last_line = line;
      RobotFrame frame;
      const auto arm = step.at("arm").get<std::vector<double>>();
      if (arm.size() != 6) throw std::invalid_argument("expected 6 arm joint values");
      for (int k = 0; k < 6; ++k) frame.arm[k] = arm[static_cast<std::size_t>(k)];
      frame.hand = handFromValues(step.at("hand").get<std::vector<double>>(), where);
      for (const auto& rows : step.value("objects", nlohmann::json::array())) {
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
        for (int r = 0; r < 3; ++r)
          for (int c = 0; c < 4; ++c) pose.matrix()(r, c) = rows.at(static_cast<std::size_t>(r)).at(static_cast<std::size_t>(c)).get<double>();
        frame.objects.push_back(pose);
      }
      char label[16];
      std::snprintf(label, sizeof label, "_k%02zu", frames.size());
      frame.label = label;
      frame.describe = {{"step", i}, {"line", line}, {"command", step.value("command", "")}, {"time", step.value("time", 0.0)}};
      frames.push_back(std::move(frame));
    } catch (const nlohmann::json::exception& error) {
      throw std::invalid_argument(where + ": " + error.what());
    }
  }
  return frames;
}

// Views side by side, each scaled to `cell_width`, in rows of ceil(sqrt(n)).
perception::ColorImage contactSheet(const std::vector<perception::ColorImage>& views, int cell_width) {
  const int n = static_cast<int>(views.size());
  const int columns = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
  const int rows = (n + columns - 1) / columns;
  int cell_height = 1;
  for (const auto& v : views)
    cell_height = std::max(cell_height, static_cast<int>(std::lround(static_cast<double>(v.height) * cell_width / v.width)));
  constexpr int kGap = 4;
  perception::ColorImage sheet(columns * cell_width + (columns + 1) * kGap, rows * cell_height + (rows + 1) * kGap, 40);
  for (int i = 0; i < n; ++i) {
    const auto& v = views[static_cast<std::size_t>(i)];
    const int h = std::max(1, static_cast<int>(std::lround(static_cast<double>(v.height) * cell_width / v.width)));
    const perception::ColorImage thumb = perception::resizeImage(v, cell_width, h);
    const int x0 = kGap + (i % columns) * (cell_width + kGap), y0 = kGap + (i / columns) * (cell_height + kGap);
    for (int y = 0; y < thumb.height; ++y)
      std::copy_n(thumb.pixel(0, y), static_cast<std::size_t>(thumb.width) * 3, sheet.pixel(x0, y0 + y));
  }
  return sheet;
}

}  // namespace

Command addOverlayCommand(CLI::App& app) {
  auto options = std::make_shared<OverlayOptions>();
  CLI::App* sub = app.add_subcommand(
      "overlay", "Draw meshes over every image of a multi-view data set through its calibrated cameras (lens "
                 "distortion, z-buffer, transparency, outlines); one PNG per view and a contact sheet");
  sub->add_option("DATASET", options->dataset, "data set folder or its camera file")->required();
  sub->add_option("--object", options->object, "object mesh (OFF, PLY, OBJ, STL; metres)");
  sub->add_option("--object-pose", options->object_pose, "world_T_object: X Y Z (metres) ROLL PITCH YAW (degrees)")
      ->expected(6);
  sub->add_option("--bbox", options->bbox, "also draw a box: XMIN YMIN ZMIN XMAX YMAX ZMAX (metres, world frame)")
      ->expected(6);
  sub->add_option("--scene", options->scene,
                   "scene YAML (docs/simulation.md) in the cameras' world frame: its support, obstacles, objects and robot");
  sub->add_option("--config", options->config, "the arm's joints Q1..Q6 (degrees; default: the simulator's start)")
      ->expected(6)
      ->needs("--scene");
  sub->add_option("--hand-config", options->hand_config, "the hand's 12 joints (degrees; default: open)")
      ->expected(12)
      ->needs("--scene");
  sub->add_option("--trace", options->trace, "a trace of `srps run`: one picture per view and key frame")
      ->needs("--scene")
      ->excludes("--config");
  sub->add_option("--alpha", options->alpha, "opacity of the drawn meshes")->check(CLI::Range(0.0, 1.0))->capture_default_str();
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
    if (dataset.views.empty()) throw std::invalid_argument(options->dataset + ": the data set has no views");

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
      robot = robotForScene(*scene);
      if (!options->trace.empty()) {
        frames = traceFrames(options->trace);
      } else {
        RobotFrame frame;
        frame.arm = control::SimulationOptions().start;
        if (!options->config.empty())
          for (int k = 0; k < 6; ++k) frame.arm[k] = options->config[static_cast<std::size_t>(k)] * kDegree;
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

    const fs::path out = options->out;
    fs::create_directories(out);
    std::vector<perception::ColorImage> rendered;
    nlohmann::json views = nlohmann::json::array();
    for (std::size_t v = 0; v < dataset.views.size(); ++v) {
      const auto& view = dataset.views[v];
      std::cerr << "\roverlay: view " << (v + 1) << "/" << dataset.views.size() << std::flush;
      const perception::ColorImage photo = perception::loadColorImage(view.image);
      for (const RobotFrame& frame : frames) {
        SceneDrawing drawing;
        std::vector<perception::OverlayItem> all = items;
        if (scene) {
          drawScene(*scene, frame.objects, options->alpha, drawing);
          drawRobot(*robot, frame.arm, frame.hand, options->alpha, drawing);
          all.insert(all.end(), drawing.items.begin(), drawing.items.end());
        }
        const perception::RenderResult r = perception::renderOverlay(photo, view.camera, all);
        const fs::path file = out / (view.image.stem().string() + frame.label + ".png");
        perception::saveImage(r.image, file);
        const auto covered = std::count_if(r.item.begin(), r.item.end(), [](int id) { return id >= 0; });
        nlohmann::json entry{{"image", view.image.string()},
                             {"out", file.string()},
                             {"pixels_drawn", covered},
                             {"fraction_drawn", static_cast<double>(covered) / static_cast<double>(r.item.size())}};
        if (!frame.describe.is_null()) entry["frame"] = frame.describe;
        views.push_back(entry);
        rendered.push_back(r.image);
      }
    }
    std::cerr << '\n';
    const fs::path sheet = out / "contact_sheet.png";
    perception::saveImage(contactSheet(rendered, options->thumbnail_width), sheet);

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
