#include "apps/srps/robot_overlays.hpp"

#include "apps/srps/scene_drawing.hpp"
#include "apps/srps/stage_progress.hpp"
#include "perception/silhouette.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>

namespace srps::app {

OverlayPictures drawOverlays(const std::vector<perception::View>& views,
                             const OverlayContent& content, const std::filesystem::path& folder) {
  OverlayPictures pictures;
  std::vector<RobotFrame> frames = content.frames;
  if (frames.empty()) frames.emplace_back();
  for (std::size_t v = 0; v < views.size(); ++v) {
    const perception::View& view = views[v];
    if (StageProgress::onTerminal())
      std::cerr << "\roverlay: view " << (v + 1) << "/" << views.size() << std::flush;
    const perception::ColorImage photo = perception::loadColorImage(view.image);
    for (const RobotFrame& frame : frames) {
      SceneDrawing drawing;
      std::vector<perception::OverlayItem> all = content.items;
      if (content.scene && content.robot) {
        drawScene(*content.scene, frame.objects, content.alpha, drawing);
        drawRobot(*content.robot, frame.arm, frame.hand, content.alpha, drawing);
        all.insert(all.end(), drawing.items.begin(), drawing.items.end());
      }
      perception::RenderResult r = perception::renderOverlay(photo, view.camera, all);
      // Which camera and which moment of the run, on the picture itself.
      std::string caption = view.image.stem().string();
      if (!frame.describe.is_null())
        caption += "   key frame " + frame.label.substr(2) + ": " +
                   frame.describe.value("command", std::string()) + " (line " +
                   std::to_string(frame.describe.value("line", 0)) + ")";
      const double text = std::clamp(r.image.height / 30.0, 10.0, 28.0);
      perception::fillRect(r.image, 0, 0,
                           std::min(r.image.width - 1, perception::textWidth(caption, text) + 16),
                           static_cast<int>(text * 1.8), 0, 0, 0, 0.55);
      perception::drawText(r.image, 8, static_cast<int>(text * 1.35), caption, text, 255, 255, 255);
      const std::filesystem::path file =
          folder / (view.image.stem().string() + frame.label + ".png");
      perception::saveImage(r.image, file);
      const auto covered =
          std::count_if(r.item.begin(), r.item.end(), [](int id) { return id >= 0; });
      nlohmann::json entry{
          {"image", view.image.string()},
          {"out", file.string()},
          {"pixels_drawn", covered},
          {"fraction_drawn", static_cast<double>(covered) / static_cast<double>(r.item.size())}};
      if (!frame.describe.is_null()) entry["frame"] = frame.describe;
      pictures.views.push_back(entry);
      pictures.images.push_back(r.image);
    }
  }
  if (StageProgress::onTerminal()) std::cerr << '\n';
  return pictures;
}

perception::ColorImage contactSheet(const std::vector<perception::ColorImage>& pictures,
                                    int cell_width) {
  const int n = static_cast<int>(pictures.size());
  const int columns = std::max(1, static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n)))));
  const int rows = std::max(1, (n + columns - 1) / columns);
  int cell_height = 1;
  for (const auto& v : pictures)
    cell_height = std::max(cell_height, static_cast<int>(std::lround(static_cast<double>(v.height) *
                                                                     cell_width / v.width)));
  constexpr int kGap = 4;
  perception::ColorImage sheet(columns * cell_width + (columns + 1) * kGap,
                               rows * cell_height + (rows + 1) * kGap, 40);
  for (int i = 0; i < n; ++i) {
    const auto& v = pictures[static_cast<std::size_t>(i)];
    const int h = std::max(
        1, static_cast<int>(std::lround(static_cast<double>(v.height) * cell_width / v.width)));
    const perception::ColorImage thumb = perception::resizeImage(v, cell_width, h);
    const int x0 = kGap + (i % columns) * (cell_width + kGap),
              y0 = kGap + (i / columns) * (cell_height + kGap);
    for (int y = 0; y < thumb.height; ++y)
      std::copy_n(thumb.pixel(0, y), static_cast<std::size_t>(thumb.width) * 3,
                  sheet.pixel(x0, y0 + y));
  }
  return sheet;
}

}  // namespace srps::app
