#include "apps/srps/command.hpp"
#include "apps/srps/json_output.hpp"

#include "modeling/geometry/mesh_io.hpp"
#include "modeling/geometry/primitive_meshes.hpp"
#include "modeling/geometry/roll_pitch_yaw.hpp"
#include "perception/multiview_dataset.hpp"
#include "perception/overlay_renderer.hpp"
#include "perception/silhouette.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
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
  double alpha = 0.5;
  int thumbnail_width = 320;
  std::string out;
};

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
  sub->add_option("--alpha", options->alpha, "opacity of the drawn meshes")->check(CLI::Range(0.0, 1.0))->capture_default_str();
  sub->add_option("--thumbnail", options->thumbnail_width, "contact sheet cell width, pixels")
      ->check(CLI::Range(16, 4096))
      ->capture_default_str();
  sub->add_option("--out", options->out, "output folder")->required();

  auto run = [options]() {
    if (options->object.empty() && options->bbox.empty())
      throw std::invalid_argument("nothing to draw: give --object MESH and/or --bbox");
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

    const fs::path out = options->out;
    fs::create_directories(out);
    std::vector<perception::ColorImage> rendered;
    nlohmann::json views = nlohmann::json::array();
    for (std::size_t v = 0; v < dataset.views.size(); ++v) {
      const auto& view = dataset.views[v];
      std::cerr << "\roverlay: view " << (v + 1) << "/" << dataset.views.size() << std::flush;
      const perception::ColorImage photo = perception::loadColorImage(view.image);
      const perception::RenderResult r = perception::renderOverlay(photo, view.camera, items);
      const fs::path file = out / (view.image.stem().string() + ".png");
      perception::saveImage(r.image, file);
      const auto covered = std::count_if(r.item.begin(), r.item.end(), [](int id) { return id >= 0; });
      views.push_back({{"image", view.image.string()},
                       {"out", file.string()},
                       {"pixels_drawn", covered},
                       {"fraction_drawn", static_cast<double>(covered) / static_cast<double>(r.item.size())}});
      rendered.push_back(r.image);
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
