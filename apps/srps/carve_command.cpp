#include "apps/srps/command.hpp"
#include "apps/srps/json_output.hpp"

#include "carving/camera_refinement.hpp"
#include "carving/carving_input.hpp"
#include "carving/cross_sections.hpp"
#include "carving/octree_export.hpp"
#include "carving/surface_colours.hpp"
#include "carving/photo_hull.hpp"
#include "carving/silhouette_coverage.hpp"
#include "carving/model_silhouette.hpp"
#include "carving/visual_hull.hpp"
#include "modeling/atomic_file.hpp"
#include "modeling/geometry/mesh_from_occupancy.hpp"
#include "modeling/geometry/mesh_io.hpp"
#include "perception/multiview_dataset.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace srps::app {

namespace {

// A camera corrected by more than this is named on stderr: beyond calibration error, more likely
// a wrong camera or a silhouette of something else.
constexpr double kLargeCameraCorrectionPx = 10.0;

struct CarveOptions {
  std::string dataset;
  int resolution = 128;
  bool photo = false;
  double photo_threshold = carving::PhotoHullOptions{}.max_std_dev;
  std::vector<double> bbox;
  std::size_t faces = 20000;
  int smoothing = 10;
  bool largest_component = false;
  bool all_views = false;
  bool refine_cameras = false;
  bool raw_contours = false;
  int threads = 0;
  std::string out = "srps-carve";
};

// A progress bar on stderr, redrawn in place.
class ProgressBar {
 public:
  explicit ProgressBar(std::string stage) : stage_(std::move(stage)) { draw(0); }
  ~ProgressBar() { std::cerr << '\n'; }
  void draw(double fraction) {
    const int percent = static_cast<int>(fraction * 100 + 0.5);
    if (percent == percent_) return;
    percent_ = percent;
    const int width = 30, filled = static_cast<int>(fraction * width + 0.5);
    std::cerr << "\rcarve: " << stage_ << " [" << std::string(static_cast<std::size_t>(filled), '#')
              << std::string(static_cast<std::size_t>(width - filled), ' ') << "] " << percent
              << "%" << std::flush;
  }

 private:
  std::string stage_;
  int percent_ = -1;
};

class Stopwatch {
 public:
  double lap() {
    const auto now = std::chrono::steady_clock::now();
    const double seconds = std::chrono::duration<double>(now - last_).count();
    last_ = now;
    return seconds;
  }

 private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

nlohmann::json sectionsJson(const std::vector<carving::CrossSection>& sections, double leaf_size) {
  nlohmann::json slices = nlohmann::json::array();
  for (const auto& section : sections) {
    nlohmann::json polygons = nlohmann::json::array();
    for (const auto& polygon : section.polygons) {
      nlohmann::json points = nlohmann::json::array();
      for (const auto& p : polygon.points) points.push_back({p.x(), p.y()});
      polygons.push_back(
          {{"hole", polygon.hole}, {"area", carving::signedArea(polygon)}, {"points", points}});
    }
    slices.push_back({{"z", section.z}, {"polygons", polygons}});
  }
  return {{"units", "m"}, {"thickness", leaf_size}, {"slices", slices}};
}

}  // namespace

Command addCarveCommand(CLI::App& app) {
  auto options = std::make_shared<CarveOptions>();
  CLI::App* sub = app.add_subcommand(
      "carve",
      "Carve a multi-view data set into a visual hull (an OctoMap octree), its B-Rep mesh and "
      "planar "
      "cross-sections; writes model.bt, model.ot, model.ply, sections.json and carve.json");
  sub->add_option("DATASET", options->dataset, "data set folder or its camera file")->required();
  sub->add_option("--resolution", options->resolution,
                  "leaf voxels along the working volume's longest side")
      ->capture_default_str()
      ->check(CLI::Range(2, 4096));
  sub->add_flag("--photo", options->photo,
                "also carve the photo hull (space carving) inside the visual hull");
  sub->add_option("--photo-threshold", options->photo_threshold,
                  "largest colour standard deviation (grey levels) of a photo-consistent leaf")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 255.0));
  sub->add_option("--bbox", options->bbox,
                  "working volume X0 Y0 Z0 X1 Y1 Z1 in metres (default: from the views)")
      ->expected(6);
  sub->add_option("--faces", options->faces, "triangles of the decimated mesh (0: no decimation)")
      ->capture_default_str();
  sub->add_flag("--largest-component", options->largest_component,
                "mesh only the largest connected piece of the hull (one object: drops ghost pieces)");
  sub->add_option("--smoothing", options->smoothing, "Taubin smoothing iterations")
      ->capture_default_str()
      ->check(CLI::Range(0, 1000));
  sub->add_flag("--all-views", options->all_views,
                "also carve with views the data set marks as bad silhouettes");
  sub->add_flag("--refine-cameras", options->refine_cameras,
                "correct each camera by the image shift and roll that lay its silhouette best onto "
                "the hull of the other views (silhouette coherence), then carve");
  sub->add_flag("--raw-contours", options->raw_contours,
                "carve with polygon contours as drawn (default: cleared where the photograph shows "
                "the backdrop, the holes a polygon cannot hold)");
  sub->add_option("--threads", options->threads, "carving threads (0: one per core)")
      ->capture_default_str();
  sub->add_option("--out", options->out, "output folder")->capture_default_str();

  auto run = [options]() {
    Stopwatch clock;
    nlohmann::json timings;
    const std::filesystem::path out = options->out;
    std::filesystem::create_directories(out);

    const perception::MultiViewDataset dataset = perception::loadDataset(options->dataset);
    carving::CarvingInputOptions input_options;
    input_options.good_views_only = !options->all_views;
    input_options.load_colour = true;
    input_options.silhouette.clear_contour_backdrop = !options->raw_contours;
    carving::CarvingInput input = carving::prepareCarvingInput(dataset, input_options);
    timings["load_and_silhouettes"] = clock.lap();
    std::cerr << "carve: " << input.views.size() << " of " << dataset.views.size() << " views\n";

    modeling::AlignedBox volume;
    const bool given_box = !options->bbox.empty();
    if (given_box) {
      volume.min = {options->bbox[0], options->bbox[1], options->bbox[2]};
      volume.max = {options->bbox[3], options->bbox[4], options->bbox[5]};
    } else {
      volume = carving::workingVolumeFromViews(input.views);
    }
    const carving::LeafLattice lattice = carving::makeLattice(volume, options->resolution);
    timings["working_volume"] = clock.lap();

    std::vector<carving::ViewCorrection> corrections;
    if (options->refine_cameras) {
      std::cerr << "carve: refining the cameras...\n";
      carving::CameraRefinementOptions refine_options;
      refine_options.threads = options->threads;
      carving::CameraRefinement refined = carving::refineCameras(input.views, volume, refine_options);
      input.views = std::move(refined.views);
      corrections = std::move(refined.corrections);
      timings["camera_refinement"] = clock.lap();
      for (std::size_t v = 0; v < corrections.size(); ++v)
        if (corrections[v].largest_motion_px > kLargeCameraCorrectionPx)
          std::cerr << "carve: warning: the camera of "
                    << dataset.views[input.dataset_index[v]].image.filename().string()
                    << " disagrees with the other views by "
                    << corrections[v].largest_motion_px << " px\n";
    }

    auto bar = std::make_unique<ProgressBar>("visual hull");
    carving::VisualHullOptions hull_options;
    hull_options.threads = options->threads;
    hull_options.progress = [&bar](double f) { bar->draw(f); };
    const carving::VisualHull hull = carving::carveVisualHull(input.views, lattice, hull_options);
    bar.reset();
    timings["visual_hull"] = clock.lap();
    if (hull.stats.occupied_leaves == 0)
      throw carving::CarvingError(
          "the visual hull is empty: the silhouettes' cones do not meet inside the working "
          "volume (check the cameras, the silhouettes or --bbox)");
    const std::size_t unseen = carving::countUnseenLeaves(hull.occupancy, lattice, input.views);
    if (unseen > 0)
      std::cerr << "carve: warning: " << unseen << " of " << hull.stats.occupied_leaves
                << " leaves are seen by no view and kept; the working volume reaches beyond the "
                   "cameras' views\n";
    modeling::VoxelGrid model = hull.occupancy;
    nlohmann::json photo_json;
    if (options->photo) {
      std::cerr << "carve: photo hull...\n";
      carving::PhotoHullOptions photo_options;
      photo_options.max_std_dev = options->photo_threshold;
      const carving::PhotoHull photo =
          carving::carvePhotoHull(model, lattice, input.views, input.colours, photo_options);
      timings["photo_hull"] = clock.lap();
      photo_json = {{"removed", photo.stats.removed},
                    {"checked", photo.stats.checked},
                    {"sweeps", photo.stats.sweeps},
                    {"passes", photo.stats.passes},
                    {"max_std_dev", photo_options.max_std_dev}};
      model = photo.occupancy;
      if (carving::countOccupied(model) == 0)
        throw carving::CarvingError(
            "the photo hull is empty: no leaf is photo-consistent at --photo-threshold " +
            std::to_string(options->photo_threshold));
    }

    std::cerr << "carve: octree...\n";
    const auto colours = carving::surfaceColours(model, lattice, input.views, input.colours);
    modeling::writeFileAtomically(out / "model.bt", carving::octreeBinary(model, lattice));
    modeling::writeFileAtomically(out / "model.ot", carving::colorOctree(model, lattice, colours));
    timings["octree"] = clock.lap();

    std::cerr << "carve: mesh...\n";
    modeling::OccupancyMeshOptions mesh_options;
    mesh_options.smoothing_iterations = options->smoothing;
    mesh_options.target_triangles = options->faces;
    mesh_options.largest_component_only = options->largest_component;
    modeling::OccupancyMeshReport mesh_report;
    const modeling::Mesh mesh = modeling::meshFromOccupancy(model, mesh_options, &mesh_report);
    modeling::saveMesh(mesh, out / "model.ply");
    timings["mesh"] = clock.lap();

    std::cerr << "carve: cross-sections...\n";
    const auto sections = carving::crossSections(model);
    modeling::writeFileAtomically(out / "sections.json",
                                  sectionsJson(sections, lattice.leaf_size).dump(1) + "\n");
    timings["sections"] = clock.lap();

    std::cerr << "carve: silhouette consistency...\n";
    nlohmann::json views = nlohmann::json::array();
    double worst = 1;
    for (std::size_t v = 0; v < input.views.size(); ++v) {
      const perception::Mask& silhouette = input.views[v].silhouette;
      const perception::Mask leaves = carving::projectOccupancy(model, input.views[v].camera);
      const double iou =
          carving::maskIoU(carving::projectMesh(mesh, input.views[v].camera), silhouette);
      worst = std::min(worst, iou);
      nlohmann::json view = {
          {"image", dataset.views[input.dataset_index[v]].image.filename().string()},
          {"silhouette", input.silhouette_source[v]},
          {"backdrop_cleared_px", input.backdrop_cleared_px[v]},
          {"iou", iou},
          {"leaf_iou", carving::maskIoU(leaves, silhouette)},
          {"uncovered_band_px", carving::silhouetteCoverage(silhouette, leaves).uncoveredBandPx()}};
      if (!corrections.empty()) {
        const carving::ViewCorrection& c = corrections[v];
        view["camera_correction"] = {{"shift_px", {c.shift_px.x(), c.shift_px.y()}},
                                     {"roll_mrad", c.rotation_rad * 1e3},
                                     {"largest_motion_px", c.largest_motion_px},
                                     {"iou_before", c.iou_before},
                                     {"iou_after", c.iou_after}};
      }
      views.push_back(view);
    }
    timings["silhouette_consistency"] = clock.lap();

    const std::size_t occupied = carving::countOccupied(model);
    nlohmann::json result;
    result["dataset"] = dataset.folder.string();
    result["views_used"] = input.views.size();
    result["views_total"] = dataset.views.size();
    result["resolution"] = options->resolution;
    result["leaf_size"] = lattice.leaf_size;
    result["working_volume"] = {
        {"min", vec(volume.min)}, {"max", vec(volume.max)}, {"from", given_box ? "bbox" : "views"}};
    result["lattice"] = {{"min", vec(lattice.box().min)},
                         {"max", vec(lattice.box().max)},
                         {"leaves", {lattice.count.x(), lattice.count.y(), lattice.count.z()}}};
    result["voxels"] = {
        {"visual_hull", hull.stats.occupied_leaves},
        {"unseen", unseen},
        {"model", occupied},
        {"volume_m3", static_cast<double>(occupied) * std::pow(lattice.leaf_size, 3)},
        {"inside_nodes", hull.stats.inside_nodes},
        {"node_tests", hull.stats.node_tests},
        {"leaf_tests", hull.stats.leaf_tests},
        {"coloured_surface_leaves", colours.size()}};
    if (!photo_json.is_null()) result["photo_hull"] = photo_json;
    result["mesh"] = {{"triangles", mesh.triangleCount()},
                      {"vertices", mesh.vertexCount()},
                      {"voxel_triangles", mesh_report.voxel_triangles},
                      {"filled_voxels", mesh_report.filled_voxels},
                      {"removed_voxels", mesh_report.removed_voxels},
                      {"closed", mesh_report.closed},
                      {"manifold", mesh_report.manifold}};
    result["sections"] = sections.size();
    result["cameras_refined"] = options->refine_cameras;
    result["views"] = views;
    result["min_iou"] = worst;  // of model.ply's projection
    result["timings_s"] = timings;
    result["files"] = {"model.bt", "model.ot", "model.ply", "sections.json", "carve.json"};
    emitJson(result, out / "carve.json");
    return 0;
  };
  return {sub, run};
}

}  // namespace srps::app
