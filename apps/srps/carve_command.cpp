#include "apps/srps/carve_report_json.hpp"
#include "apps/srps/command.hpp"
#include "apps/srps/json_output.hpp"
#include "apps/srps/number_checks.hpp"
#include "apps/srps/output_check.hpp"
#include "apps/srps/stage_progress.hpp"

#include "carving/carve_model.hpp"
#include "carving/model_accuracy.hpp"
#include "modeling/geometry/mesh_io.hpp"
#include "perception/multiview_dataset.hpp"

#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace srps::app {

namespace {

struct CarveOptions {
  std::string dataset;
  carving::CarveModelOptions carving;
  std::vector<double> bbox;
  std::string reference;
  std::string out = "srps-carve";
};

}  // namespace

Command addCarveCommand(CLI::App& app) {
  auto options = std::make_shared<CarveOptions>();
  options->carving.mesh.target_triangles = 20000;
  CLI::App* sub = app.add_subcommand(
      "carve",
      "Carve a multi-view data set into a visual hull (an OctoMap octree), its B-Rep mesh and "
      "planar "
      "cross-sections; writes model.bt, model.ot, model.ply, sections.json and carve.json");
  sub->add_option("DATASET", options->dataset, "data set folder or its camera file")->required();
  sub->add_option("--resolution", options->carving.resolution,
                  "leaf voxels along the working volume's longest side")
      ->capture_default_str()
      ->check(CLI::Range(2, 4096));
  sub->add_flag("--photo", options->carving.photo,
                "also carve the photo-consistent model inside the visual hull");
  sub->add_option("--photo-method", options->carving.photo_method,
                  "stereo (depth maps fused as free space) or variance (space carving by colour "
                  "variance)")
      ->transform(CLI::CheckedTransformer(
          std::map<std::string, carving::PhotoMethod>{
              {"stereo", carving::PhotoMethod::stereo},
              {"variance", carving::PhotoMethod::colour_variance}},
          CLI::ignore_case))
      ->default_str("stereo");
  sub->add_option("--photo-threshold", options->carving.photo_hull.max_std_dev,
                  "with --photo-method variance: largest colour standard deviation (grey "
                  "levels) of a photo-consistent leaf")
      ->capture_default_str()
      ->check(finiteIn(0.0, 255.0));
  sub->add_option("--bbox", options->bbox,
                  "working volume X0 Y0 Z0 X1 Y1 Z1 in metres (default: from the views)")
      ->expected(6);
  sub->add_option("--faces", options->carving.mesh.target_triangles,
                  "triangles of the decimated mesh (0: no decimation)")
      ->capture_default_str();
  sub->add_flag(
      "--largest-component", options->carving.mesh.largest_component_only,
      "mesh only the largest connected piece of the hull (one object: drops ghost pieces)");
  sub->add_option("--smoothing", options->carving.mesh.smoothing_iterations,
                  "Taubin smoothing iterations")
      ->capture_default_str()
      ->check(CLI::Range(0, 1000));
  sub->add_flag("--all-views", options->carving.all_views,
                "also carve with views the data set marks as bad silhouettes");
  sub->add_flag("--refine-cameras", options->carving.refine_cameras,
                "correct each camera by the image shift and roll that lay its silhouette best onto "
                "the hull of the other views (silhouette coherence), then carve");
  sub->add_flag("--raw-contours", options->carving.raw_contours,
                "carve with polygon contours as drawn (default: cleared where the photograph shows "
                "the backdrop, the holes a polygon cannot hold)");
  sub->add_option("--threads", options->carving.threads, "carving threads (0: one per core)")
      ->capture_default_str()
      ->check(CLI::Range(0, 1024));
  sub->add_option("--reference", options->reference,
                  "closed mesh of the true object in the data set's frame (m): carve.json then "
                  "reports the model's accuracy, completeness, volume ratio and concavity carved");
  sub->add_option("--out", options->out, "output folder")->capture_default_str();

  auto run = [options]() {
    StagedOutputFolder out(options->out);
    carving::CarveModelOptions carve = options->carving;
    if (!options->bbox.empty()) {
      const auto& b = options->bbox;
      carve.volume = modeling::AlignedBox{Eigen::Vector3d(b[0], b[1], b[2]),
                                          Eigen::Vector3d(b[3], b[4], b[5])};
    }
    auto progress = std::make_shared<StageProgress>("carve: ");
    carve.progress = [progress](const std::string& stage, double fraction) {
      (*progress)(stage, fraction);
    };
    // The reference is read and checked before the carving, which takes far longer.
    std::optional<modeling::Mesh> reference;
    if (!options->reference.empty()) {
      reference = modeling::loadMesh(options->reference);
      try {
        carving::checkReferenceMesh(*reference);
      } catch (const carving::CarvingError& error) {
        throw carving::CarvingError(options->reference + ": " + error.what());
      }
    }
    const perception::MultiViewDataset dataset = perception::loadDataset(options->dataset);
    const carving::CarvedModel model = carving::carveModel(dataset, carve);
    progress.reset();
    std::cerr << "carve: " << model.views_used << " of " << model.views_total << " views\n";
    for (const std::string& warning : model.warnings)
      std::cerr << "carve: warning: " << warning << "\n";
    writeCarveOutputs(model, out.path());
    nlohmann::json report = carveReportJson(model, dataset.folder.string(), carve);
    if (reference) {
      report["reference"] = modelAccuracyJson(
          carving::compareWithReference(model.mesh, model.occupancy, model.lattice, *reference));
      report["reference"]["file"] = options->reference;
    }
    emitJson(report, out.path() / "carve.json");
    out.commit();
    return 0;
  };
  return {sub, run};
}

}  // namespace srps::app
