#pragma once

#include "apps/srps/trace_json.hpp"

#include "modeling/robots/robot_model.hpp"
#include "modeling/world/scene.hpp"
#include "perception/image.hpp"
#include "perception/multiview_dataset.hpp"
#include "perception/overlay_renderer.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <vector>

namespace srps::app {

// What is drawn over the photographs: fixed items (meshes in the cameras' world) and, when a
// scene is given, its bodies and its robot at each frame.
struct OverlayContent {
  std::vector<perception::OverlayItem> items;
  const modeling::Scene* scene = nullptr;
  const modeling::RobotModel* robot = nullptr;
  std::vector<RobotFrame> frames;  // at least one when a scene is given
  double alpha = 0.5;
};

struct OverlayPictures {
  std::vector<perception::ColorImage> images;      // view by view, frame by frame
  nlohmann::json views = nlohmann::json::array();  // per picture: image, out, pixels drawn, frame
};

// One PNG per view and frame into `folder` (`<image stem><frame label>.png`), each view's
// photograph under the content drawn through its camera (lens distortion, z-buffer,
// transparency, outlines), captioned with the view's name and the frame's command and line.
// Progress goes to stderr.
OverlayPictures drawOverlays(const std::vector<perception::View>& views,
                             const OverlayContent& content, const std::filesystem::path& folder);

// The pictures as thumbnails `cell_width` wide on a grid.
perception::ColorImage contactSheet(const std::vector<perception::ColorImage>& pictures,
                                    int cell_width);

}  // namespace srps::app
