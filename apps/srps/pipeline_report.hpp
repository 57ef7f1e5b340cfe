#pragma once

#include "perception/image.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace srps::app {

// An input view as the report shows it: the photograph with its silhouette tinted, and how well
// the model's projection agrees with the silhouette.
struct ReportView {
  std::string name;
  perception::ColorImage picture;
  double iou = 0.0;
};

// report.html: one file that needs nothing else (every picture inside it as a data URI, the plots
// as inline SVG, no script or style from elsewhere), read from what the pipeline wrote into
// `folder` (summary.json's content, grasps.json, grasps/, program.srps, program.low.srps,
// overlays/) and `views`. Whatever a failed stage did not write is left out, and the page says
// which stage failed and why. When the page has loaded, <body data-images-loaded="k/n"> says how
// many of its n pictures the browser decoded. With scene.glb and the three.js viewer in
// `folder`/viewer/ (copyViewer), an interactive 3-D view of the cell too, whose outcome
// <body data-viewer="N meshes"> (or the error) says.
// three.js (Debian's libjs-three: three.min.js, its GLTFLoader and OrbitControls) copied into
// `folder`; false, copying nothing, when it is not installed.
bool copyViewer(const std::filesystem::path& folder);

std::string pipelineReportHtml(const nlohmann::json& summary, const std::filesystem::path& folder,
                               const std::vector<ReportView>& views);

}  // namespace srps::app
