#include "apps/srps/command.hpp"
#include "apps/srps/json_output.hpp"
#include "apps/srps/number_checks.hpp"
#include "apps/srps/output_check.hpp"

#include "perception/contour_masks.hpp"
#include "perception/multiview_dataset.hpp"
#include "perception/silhouette.hpp"

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>

namespace srps::app {

namespace {

struct DatasetInfoOptions {
  std::string dataset;
  std::string out;
  std::string method = "auto";
  std::string background;
  double threshold = perception::SilhouetteOptions{}.threshold;
};

template <typename Derived>
nlohmann::json rows(const Eigen::MatrixBase<Derived>& m) {
  nlohmann::json out = nlohmann::json::array();
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index c = 0; c < m.cols(); ++c) row.push_back(m(r, c));
    out.push_back(row);
  }
  return out;
}

}  // namespace

Command addDatasetInfoCommand(CLI::App& app) {
  auto options = std::make_shared<DatasetInfoOptions>();
  CLI::App* sub = app.add_subcommand(
      "dataset-info",
      "Load a multi-view data set (Middlebury *_par.txt, a file of 3x4 projection matrices, or "
      "OpenCV YAML cameras) and print each view's camera, silhouette fraction and quality flags");
  sub->add_option("DATASET", options->dataset, "data set folder or its camera file")->required();
  sub->add_option(
         "--silhouette", options->method,
         "auto (the view's mask, else the data set's polygon contour, else threshold), threshold, "
         "background, grabcut, given")
      ->check(CLI::IsMember({"auto", "threshold", "background", "grabcut", "given"}));
  sub->add_option("--background", options->background,
                  "background image for --silhouette background");
  sub->add_option("--threshold", options->threshold, "grey (or colour distance) threshold, 0..1")
      ->check(finiteIn(0.0, 1.0));
  sub->add_option("--out", options->out, "also write the JSON to this file");

  auto run = [options]() {
    if (!options->out.empty()) checkOutputFile(options->out);
    const perception::MultiViewDataset dataset = perception::loadDataset(options->dataset);
    perception::SilhouetteOptions silhouette;
    silhouette.threshold = options->threshold;
    if (!options->background.empty()) silhouette.background = options->background;
    static const std::map<std::string, perception::SilhouetteMethod> kMethods{
        {"threshold", perception::SilhouetteMethod::threshold},
        {"background", perception::SilhouetteMethod::background_subtraction},
        {"grabcut", perception::SilhouetteMethod::grabcut},
        {"given", perception::SilhouetteMethod::given}};

    // The silhouettes `srps carve` would use: a view's mask, else the data set's contour.
    const std::optional<perception::ContoursByView> contours =
        options->method == "auto" ? perception::datasetContours(dataset) : std::nullopt;
    nlohmann::json views = nlohmann::json::array();
    for (std::size_t v = 0; v < dataset.views.size(); ++v) {
      const perception::View& view = dataset.views[v];
      perception::Silhouette s;
      std::string source = options->method;
      std::size_t backdrop_cleared_px = 0;
      if (options->method == "auto") {
        // A view a contour set has no contour for is thresholded here; carve leaves it out.
        auto own = perception::datasetSilhouette(dataset, v, contours, silhouette);
        if (!own) own = perception::datasetSilhouette(dataset, v, std::nullopt, silhouette);
        s = std::move(own->silhouette);
        source = own->source;
        backdrop_cleared_px = own->backdrop_cleared_px;
      } else {
        perception::SilhouetteOptions per_view = silhouette;
        per_view.method = kMethods.at(options->method);
        s = perception::extractSilhouette(view, per_view);
      }
      const Eigen::Isometry3d camera_T_world = view.camera.cameraTWorld();
      nlohmann::json entry;
      entry["image"] = view.image.string();
      entry["K"] = rows(view.camera.K);
      entry["R"] = rows(camera_T_world.linear());
      entry["t"] = {camera_T_world.translation().x(), camera_T_world.translation().y(),
                    camera_T_world.translation().z()};
      entry["distortion"] = rows(view.camera.distortion.transpose())[0];
      entry["size"] = {view.camera.width, view.camera.height};
      if (view.mask) entry["mask"] = view.mask->string();
      entry["silhouette_source"] = source;
      if (source == "contour") entry["backdrop_cleared_px"] = backdrop_cleared_px;
      entry["silhouette_fraction"] = s.silhouette_fraction;
      entry["flags"] = s.quality.flags();
      views.push_back(entry);
    }
    nlohmann::json result;
    result["dataset"] = dataset.folder.string();
    result["format"] = std::string(perception::formatName(dataset.format));
    if (!dataset.camera_file.empty()) result["camera_file"] = dataset.camera_file.string();
    result["views"] = views;
    emitJson(result, options->out.empty() ? std::nullopt
                                          : std::optional<std::filesystem::path>(options->out));
    return 0;
  };
  return {sub, run};
}

}  // namespace srps::app
