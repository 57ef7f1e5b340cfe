#include "apps/srps/pipeline_report.hpp"

#include "modeling/markup_text.hpp"
#include "modeling/number_text.hpp"
#include "perception/silhouette.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>

namespace srps::app {
namespace {

namespace fs = std::filesystem;

std::string base64(const std::string& bytes) {
  static const char* const kAlphabet =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
    std::uint32_t chunk = 0;
    for (std::size_t k = 0; k < 3; ++k)
      chunk = (chunk << 8) | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
    for (std::size_t k = 0; k < 4; ++k)
      out += k <= n ? kAlphabet[(chunk >> (18 - 6 * k)) & 63] : '=';
  }
  return out;
}

std::string readText(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// An <img> of the picture scaled to `width` pixels, as a data URI.
std::string image(const perception::ColorImage& picture, int width, const std::string& alt) {
  const int height = std::max(1, static_cast<int>(std::lround(static_cast<double>(picture.height) *
                                                              width / picture.width)));
  const perception::ColorImage thumb =
      picture.width > width ? perception::resizeImage(picture, width, height) : picture;
  return "<img alt=\"" + modeling::markupEscaped(alt) + "\" width=\"" +
         std::to_string(thumb.width) + "\" height=\"" + std::to_string(thumb.height) +
         "\" src=\"data:image/png;base64," + base64(perception::encodeImage(thumb, ".png")) + "\">";
}

std::string imageFile(const fs::path& file, int width, const std::string& alt) {
  return image(perception::loadColorImage(file), width, alt);
}

// A horizontal bar chart as inline SVG: one bar per label, the value written at its end.
std::string barChart(const std::string& title,
                     const std::vector<std::pair<std::string, double>>& bars, int digits,
                     const std::string& unit) {
  constexpr int kBar = 18, kLabel = 170, kWidth = 560, kTop = 28;
  double largest = 0.0;
  for (const auto& [label, value] : bars) largest = std::max(largest, value);
  if (!(largest > 0.0)) largest = 1.0;
  const int height = kTop + static_cast<int>(bars.size()) * (kBar + 6) + 8;
  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << kWidth << "\" height=\"" << height
      << "\" role=\"img\" aria-label=\"" << modeling::markupEscaped(title)
      << "\"><text x=\"0\" y=\"18\" class=\"plot-title\">" << modeling::markupEscaped(title)
      << "</text>";
  for (std::size_t i = 0; i < bars.size(); ++i) {
    const int y = kTop + static_cast<int>(i) * (kBar + 6);
    const double length = (kWidth - kLabel - 90) * bars[i].second / largest;
    svg << "<text x=\"" << kLabel - 6 << "\" y=\"" << y + 13 << "\" text-anchor=\"end\">"
        << modeling::markupEscaped(bars[i].first) << "</text><rect x=\"" << kLabel << "\" y=\"" << y
        << "\" width=\"" << modeling::fixedDecimals(std::max(length, 1.0), 1) << "\" height=\""
        << kBar << "\" class=\"bar\"/><text x=\"" << kLabel + length + 6 << "\" y=\"" << y + 13
        << "\">" << modeling::fixedDecimals(bars[i].second, digits) << unit << "</text>";
  }
  svg << "</svg>";
  return svg.str();
}

const nlohmann::json* stageResult(const nlohmann::json& summary, const std::string& name) {
  if (!summary.contains("stages")) return nullptr;
  for (const auto& s : summary["stages"])
    if (s.value("name", "") == name && s.contains("result")) return &s["result"];
  return nullptr;
}

// What a stage's result says in a line.
std::string resultLine(const nlohmann::json& stage) {
  if (stage.contains("reason")) return stage["reason"].get<std::string>();
  if (!stage.contains("result")) return "";
  const nlohmann::json& r = stage["result"];
  const std::string name = stage.value("name", "");
  if (name == "cameras")
    return r.value("format", "") + ", " + std::to_string(r.value("views", 0)) + " views";
  if (name == "carving")
    return std::to_string(r.value("views_used", 0)) + " views, " +
           std::to_string(r.value("leaves", 0)) + " leaves, " +
           modeling::fixedDecimals(1e6 * r.value("volume_m3", 0.0), 1) + " cm³, least IoU " +
           modeling::fixedDecimals(r.value("min_iou", 0.0), 3) + ", " +
           std::to_string(r.value("triangles", 0)) + " triangles";
  if (name == "scene")
    return "mass " + modeling::fixedDecimals(1000.0 * r.value("mass_kg", 0.0), 1) + " g, μ " +
           modeling::fixedDecimals(r.value("mu", 0.0), 2);
  if (name == "grasps") return std::to_string(r.value("count", 0)) + " force-closure grasps";
  if (name == "program" || name == "compile")
    return std::to_string(r.value("statements", 0)) + " statements";
  if (name == "simulate")
    return std::string(r.value("held", false) ? "held" : "not held") + ", lifted " +
           modeling::fixedDecimals(1000.0 * r.value("lifted_m", 0.0), 0) + " mm, set down " +
           modeling::fixedDecimals(1000.0 * r.value("place_error_m", 0.0), 1) +
           " mm from the place spot, " + modeling::fixedDecimals(r.value("time_s", 0.0), 1) +
           " s of robot time";
  if (name == "overlays")
    return std::to_string(r.value("pictures", 0)) + " pictures, " +
           std::to_string(r.value("key_frames", 0)) + " key frames";
  return "";
}

// The 3-D view: scene.glb (inside the page) parsed by three.js's GLTFLoader from viewer/ beside
// the report, turned with the mouse (OrbitControls). The page says how it went in
// <body data-viewer="…">: "N meshes", or the error.
constexpr const char* kViewer = R"(<script src="viewer/three.min.js"></script>
<script src="viewer/GLTFLoader.js"></script>
<script src="viewer/OrbitControls.js"></script>
<script>
(function () {
  function status(text) {
    document.body.setAttribute('data-viewer', text);
    document.getElementById('viewer-status').textContent = text;
  }
  try {
    var text = document.getElementById('scene-glb').textContent.replace(/\s+/g, '');
    var bytes = Uint8Array.from(atob(text), function (c) { return c.charCodeAt(0); });
    var canvas = document.getElementById('viewer');
    var renderer = new THREE.WebGLRenderer({canvas: canvas, antialias: true, preserveDrawingBuffer: true});
    renderer.setClearColor(0xf0f0f0);
    var scene = new THREE.Scene();
    scene.add(new THREE.AmbientLight(0xffffff, 0.6));
    var light = new THREE.DirectionalLight(0xffffff, 0.8);
    light.position.set(1, 2, 1.5);
    scene.add(light);
    var camera = new THREE.PerspectiveCamera(40, canvas.width / canvas.height, 0.01, 50);
    new THREE.GLTFLoader().parse(bytes.buffer, '', function (gltf) {
      scene.add(gltf.scene);
      var box = new THREE.Box3().setFromObject(gltf.scene);
      var centre = box.getCenter(new THREE.Vector3()), size = box.getSize(new THREE.Vector3()).length();
      camera.position.copy(centre).add(new THREE.Vector3(0.5, 0.45, 0.7).multiplyScalar(size));
      var controls = new THREE.OrbitControls(camera, canvas);
      controls.target.copy(centre);
      controls.update();
      var meshes = 0;
      gltf.scene.traverse(function (o) { if (o.isMesh) ++meshes; });
      var draw = function () { renderer.render(scene, camera); };
      controls.addEventListener('change', draw);
      draw();
      status(meshes + ' meshes');
    }, function (error) { status('error: ' + error); });
  } catch (error) {
    status('error: ' + error.message);
  }
})();
</script>)";

constexpr const char* kStyle = R"(
body { font-family: sans-serif; margin: 24px; color: #222; background: #fff; }
h1 { font-size: 22px; } h2 { font-size: 18px; margin-top: 28px; border-bottom: 1px solid #ccc; }
.status { padding: 8px 12px; font-weight: bold; }
.ok { background: #d8f0d8; } .failed { background: #f6d5d5; } .notrun { color: #888; }
table { border-collapse: collapse; } td, th { border: 1px solid #ccc; padding: 3px 8px; text-align: left; }
.grid { display: flex; flex-wrap: wrap; gap: 8px; } figure { margin: 0; } figcaption { font-size: 12px; }
.strip { display: flex; gap: 4px; overflow-x: auto; margin-bottom: 6px; align-items: flex-start; }
pre { background: #f4f4f4; padding: 8px; font-size: 12px; overflow-x: auto; }
.bar { fill: #4a7bd0; } svg text { font-size: 12px; font-family: sans-serif; } .plot-title { font-weight: bold; }
)";

// After loading, the page says how many of its pictures decoded, in the body's data and its status.
constexpr const char* kImageCheck = R"(<script>
window.addEventListener('load', function () {
  var images = document.images, loaded = 0;
  for (var i = 0; i < images.length; ++i) if (images[i].complete && images[i].naturalWidth > 0) ++loaded;
  document.body.setAttribute('data-images-loaded', loaded + '/' + images.length);
  document.getElementById('images').textContent = loaded + ' of ' + images.length + ' pictures shown';
});
</script>)";

}  // namespace

bool copyViewer(const fs::path& folder) {
  const fs::path three = "/usr/share/javascript/three";
  const fs::path files[] = {three / "three.min.js", three / "examples/js/loaders/GLTFLoader.js",
                            three / "examples/js/controls/OrbitControls.js"};
  for (const fs::path& file : files)
    if (!fs::exists(file)) return false;
  fs::create_directories(folder);
  for (const fs::path& file : files)
    fs::copy_file(file, folder / file.filename(), fs::copy_options::overwrite_existing);
  return true;
}

std::string pipelineReportHtml(const nlohmann::json& summary, const fs::path& folder,
                               const std::vector<ReportView>& views) {
  std::ostringstream html;
  const std::string dataset = summary.value("dataset", std::string());
  const bool ok = summary.value("ok", false);
  html << "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>srps pipeline: "
       << modeling::markupEscaped(dataset) << "</title><style>" << kStyle
       << "</style></head>\n<body data-report=\"srps-pipeline\">\n";
  html << "<h1>srps pipeline: " << modeling::markupEscaped(fs::path(dataset).filename().string())
       << "</h1>\n";
  html << "<p>Data set <code>" << modeling::markupEscaped(dataset) << "</code>, cell "
       << modeling::markupEscaped(summary.value("cell", std::string())) << ", seed "
       << summary.value("seed", 0) << ", "
       << modeling::fixedDecimals(summary.value("seconds", 0.0), 1)
       << " s. <span id=\"images\"></span></p>\n";
  if (ok)
    html << "<p class=\"status ok\">Every stage passed: the compiled program picks the object up "
            "and sets it down.</p>\n";
  else
    html << "<p class=\"status failed\">Stage "
         << modeling::markupEscaped(summary.value("failed_stage", std::string("?")))
         << " failed: " << modeling::markupEscaped(summary.value("reason", std::string()))
         << "</p>\n";

  html << "<h2>Stages</h2>\n<table><tr><th>stage</th><th>status</th><th>seconds</th><th>result</"
          "th></tr>\n";
  std::vector<std::pair<std::string, double>> timings;
  for (const auto& stage : summary.value("stages", nlohmann::json::array())) {
    const std::string status = stage.value("status", "");
    html << "<tr class=\""
         << (status == "ok"       ? ""
             : status == "failed" ? "failed"
                                  : "notrun")
         << "\"><td>" << modeling::markupEscaped(stage.value("name", "")) << "</td><td>"
         << modeling::markupEscaped(status) << "</td><td>"
         << (stage.contains("seconds") ? modeling::fixedDecimals(stage["seconds"].get<double>(), 2)
                                       : "")
         << "</td><td>" << modeling::markupEscaped(resultLine(stage)) << "</td></tr>\n";
    if (stage.contains("seconds"))
      timings.emplace_back(stage.value("name", ""), stage["seconds"].get<double>());
  }
  html << "</table>\n";

  if (!views.empty()) {
    html << "<h2>Input views and silhouettes</h2>\n<p>Each photograph with the silhouette the "
            "carving used tinted, and the "
            "IoU of the model's projection with it.</p>\n<div class=\"grid\">\n";
    for (const ReportView& view : views)
      html << "<figure>" << image(view.picture, 200, view.name) << "<figcaption>"
           << modeling::markupEscaped(view.name) << ", IoU " << modeling::fixedDecimals(view.iou, 3)
           << "</figcaption></figure>\n";
    html << "</div>\n";
  }

  const fs::path grasps_file = folder / "grasps.json";
  if (fs::exists(grasps_file)) {
    const nlohmann::json plan = nlohmann::json::parse(readText(grasps_file));
    const nlohmann::json& grasps = plan["grasps"];
    html << "<h2>Model and grasps</h2>\n";
    if (fs::exists(folder / "grasps.png"))
      html << "<figure>"
           << imageFile(folder / "grasps.png", 720, "the carved model with its best grasps")
           << "<figcaption>The carved model (model.ply) with the best grasps: contacts, friction "
              "cones and the hand.</figcaption></figure>\n";
    html << "<table><tr><th>rank</th><th>type</th><th>ε</th><th>least "
            "clearance</th><th>picture</th></tr>\n";
    std::vector<std::pair<std::string, double>> epsilons;
    for (std::size_t k = 0; k < grasps.size(); ++k) {
      const fs::path picture = folder / "grasps" / ("rank_" + std::to_string(k + 1) + ".png");
      html << "<tr><td>" << k + 1 << "</td><td>"
           << modeling::markupEscaped(grasps[k].value("type", "")) << "</td><td>"
           << modeling::fixedDecimals(grasps[k].value("epsilon", 0.0), 4) << "</td><td>"
           << modeling::fixedDecimals(1000.0 * grasps[k].value("min_clearance", 0.0), 1)
           << " mm</td><td>"
           << (fs::exists(picture) ? imageFile(picture, 240, "grasp " + std::to_string(k + 1)) : "")
           << "</td></tr>\n";
      epsilons.emplace_back("grasp " + std::to_string(k + 1), grasps[k].value("epsilon", 0.0));
    }
    html << "</table>\n";
    if (!epsilons.empty())
      html << barChart("ε of the ranked grasps (L1, m = 8)", epsilons, 4, "") << "\n";
  }

  const bool viewer = fs::exists(folder / "scene.glb") &&
                      fs::exists(folder / "viewer" / "three.min.js") &&
                      fs::exists(folder / "viewer" / "GLTFLoader.js") &&
                      fs::exists(folder / "viewer" / "OrbitControls.js");
  if (viewer)
    html << "<h2>The cell in 3-D (scene.glb)</h2>\n<p>Drag to turn, scroll to zoom: the cell, the "
            "carved object, each "
            "grasp's contacts (red) and the robot at every key frame (translucent). <span "
            "id=\"viewer-status\"></span></p>\n"
            "<canvas id=\"viewer\" width=\"960\" height=\"540\" style=\"border:1px solid "
            "#ccc\"></canvas>\n"
            "<script type=\"application/octet-stream\" id=\"scene-glb\">"
         << base64(readText(folder / "scene.glb")) << "</script>\n";

  for (const char* file : {"program.srps", "program.low.srps"})
    if (fs::exists(folder / file))
      html << "<h2>"
           << (std::string(file) == "program.srps" ? "The program" : "The compiled program") << " ("
           << file << ")</h2>\n<pre>" << modeling::markupEscaped(readText(folder / file))
           << "</pre>\n";

  const nlohmann::json* overlays = stageResult(summary, "overlays");
  if (overlays && fs::exists(folder / "overlays")) {
    html << "<h2>The robot over the photographs</h2>\n<p>Each camera's photograph with the cell "
            "and the robot at the key "
            "frames of the run (the end of each program line), left to right.</p>\n";
    std::map<std::string, std::vector<fs::path>> by_view;
    for (const auto& entry : fs::directory_iterator(folder / "overlays")) {
      const std::string stem = entry.path().stem().string();
      const auto mark = stem.rfind("_k");
      if (mark == std::string::npos || entry.path().extension() != ".png") continue;
      by_view[stem.substr(0, mark)].push_back(entry.path());
    }
    for (auto& [view, files] : by_view) {
      std::sort(files.begin(), files.end());
      html << "<div><b>" << modeling::markupEscaped(view) << "</b><div class=\"strip\">";
      for (const fs::path& file : files) html << imageFile(file, 120, file.stem().string());
      html << "</div></div>\n";
    }
  }

  html << "<h2>Plots</h2>\n";
  if (!views.empty()) {
    std::vector<std::pair<std::string, double>> ious;
    for (const ReportView& view : views) ious.emplace_back(view.name, view.iou);
    html << barChart("Silhouette IoU of the model per view", ious, 3, "") << "\n";
  }
  html << barChart("Stage timings", timings, 2, " s") << "\n";
  html << kImageCheck << "\n";
  if (viewer) html << kViewer << "\n";
  html << "</body></html>\n";
  return html.str();
}

}  // namespace srps::app
