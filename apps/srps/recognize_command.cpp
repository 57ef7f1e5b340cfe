#include "apps/srps/command.hpp"
#include "apps/srps/json_output.hpp"
#include "apps/srps/number_checks.hpp"
#include "apps/srps/output_check.hpp"

#include "carving/carve_model.hpp"
#include "modeling/ascii_case.hpp"
#include "modeling/geometry/mesh_io.hpp"
#include "modeling/geometry/roll_pitch_yaw.hpp"
#include "modeling/world/object_library.hpp"
#include "modeling/world/scene_description.hpp"
#include "modeling/world/scene_writer.hpp"
#include "perception/camera_yaml.hpp"
#include "perception/image.hpp"
#include "perception/multiview_dataset.hpp"
#include "perception/planar_recognition.hpp"
#include "perception/point_cloud.hpp"
#include "perception/recognition.hpp"
#include "perception/silhouette.hpp"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace srps::app {

namespace {

struct RecognizeOptions {
  std::string library;
  std::vector<std::string> inputs;
  std::string units = "m";
  std::string out;
  std::string scene_out;
  std::string scene;
  std::vector<double> input_pose;
  std::string camera;
  int resolution = 128;
  perception::RecognitionOptions recognition;
};

// What an input is, and the cloud recognition works on.
struct RecognitionInput {
  std::string kind;  // "point cloud", "mesh", "scan mesh", "data set (carved)"
  perception::PointCloud cloud;
};

// A mesh file is a closed object (all round) or, when open, one scan from the origin of its
// frame. Samples are taken three to a leaf, as the library's are.
RecognitionInput meshInput(modeling::Mesh mesh, double leaf, std::uint32_t seed) {
  RecognitionInput input;
  input.cloud = perception::cloudFromMesh(mesh, leaf / 3.0, seed, Eigen::Vector3d::Zero());
  input.kind = input.cloud.viewpoint ? "scan mesh" : "mesh";
  return input;
}

RecognitionInput readInput(const std::filesystem::path& path, double scale, double leaf,
                           int resolution, std::uint32_t seed) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) {
    // A multi-view data set: its carved visual hull, in the data set's frame (metres).
    carving::CarveModelOptions carve;
    carve.resolution = resolution;
    const carving::CarvedModel model = carving::carveModel(perception::loadDataset(path), carve);
    RecognitionInput input = meshInput(model.mesh, leaf, seed);
    input.kind = "data set (carved)";
    return input;
  }
  const std::string extension = modeling::asciiLower(path.extension().string());
  if (extension == ".pcd") return {"point cloud", perception::loadPointCloud(path, scale)};
  if (extension == ".ply" || extension == ".off" || extension == ".obj" || extension == ".stl") {
    modeling::Mesh mesh = modeling::loadMesh(path);
    if (mesh.empty()) {
      if (extension == ".ply") return {"point cloud", perception::loadPointCloud(path, scale)};
      throw std::runtime_error(path.string() +
                               ": the mesh has no triangles and no points to recognise");
    }
    for (Eigen::Vector3d& v : mesh.vertices) v *= scale;
    return meshInput(std::move(mesh), leaf, seed);
  }
  throw std::runtime_error(path.string() +
                           ": expected a point cloud (.ply, .pcd), a mesh (.ply, .off, .obj, .stl) "
                           "or a data set folder");
}

// 2-D recognition of one photograph against every library object with a reference image; the
// input frame of a detection's pose is the camera's. Detections go into `all` and, with a pose,
// to `place`.
template <typename Place>
nlohmann::json recognizeInImage(const std::string& file, const modeling::ObjectLibrary& library,
                                const std::optional<perception::Camera>& camera,
                                nlohmann::json& all, const Place& place) {
  const perception::ColorImage photo = perception::loadColorImage(file);
  nlohmann::json summary = {
      {"input", file}, {"kind", "image"}, {"candidates", nlohmann::json::array()}};
  bool any = false;
  for (const modeling::LibraryObject& entry : library.objects) {
    if (!entry.image) continue;
    any = true;
    const auto found =
        perception::findPlanarTarget(perception::loadColorImage(entry.image->file), photo, {},
                                     camera ? &*camera : nullptr, entry.image->width);
    const double score =
        found ? static_cast<double>(found->inliers) / static_cast<double>(found->matches) : 0.0;
    summary["candidates"].push_back({{"name", entry.object.name}, {"score", score}});
    if (!found) continue;
    nlohmann::json j = {{"name", entry.object.name},
                        {"input", file},
                        {"score", score},
                        {"matches", found->matches},
                        {"inliers", found->inliers},
                        {"inlier_rms_px", found->inlier_rms_px},
                        {"corners_px", nlohmann::json::array()}};
    for (const Eigen::Vector2d& corner : found->corners)
      j["corners_px"].push_back({corner.x(), corner.y()});
    std::cerr << file << ": " << entry.object.name << " (" << found->inliers << " of "
              << found->matches << " matches agree)\n";
    if (found->camera_T_target) {
      const Eigen::Isometry3d camera_T_object =
          *found->camera_T_target * entry.image->object_T_image.inverse();
      j["pose"] = poseRows(camera_T_object);
      j["pose_rms_px"] = found->pose_rms_px;
      place(entry.object.name, camera_T_object);
    } else {
      std::cerr << file << ": no --camera, so " << entry.object.name
                << " has corners but no pose\n";
    }
    all.push_back(j);
  }
  if (!any)
    throw std::runtime_error(library.folder.string() +
                             ": no library object has a reference image for 2-D recognition "
                             "(library.yaml: image: {file, width})");
  return summary;
}

nlohmann::json detectionJson(const perception::Detection& d,
                             const modeling::ObjectLibrary& library) {
  nlohmann::json j = {{"name", d.name},
                      {"pose", poseRows(d.input_T_object)},
                      {"score", d.score},
                      {"surface_share", d.surface_share},
                      {"rms", d.rms},
                      {"visible_samples", d.visible_samples},
                      {"inlier_samples", d.inlier_samples},
                      {"input_share", d.input_share}};
  if (d.name == "unknown") j["best_match"] = d.best_match;
  for (const modeling::LibraryObject& entry : library.objects)
    if (entry.object.name == d.best_match && entry.symmetry)
      j["symmetry"] = {{"axis", vec(entry.symmetry->axis)},
                       {"point", vec(entry.symmetry->point)},
                       {"order", entry.symmetry->order}};
  return j;
}

const modeling::LibraryObject& libraryObject(const modeling::ObjectLibrary& library,
                                             const std::string& name) {
  for (const modeling::LibraryObject& entry : library.objects)
    if (entry.object.name == name) return entry;
  throw std::logic_error("a detection names an object the library does not hold: " + name);
}

}  // namespace

Command addRecognizeCommand(CLI::App& app) {
  auto options = std::make_shared<RecognizeOptions>();
  CLI::App* sub = app.add_subcommand(
      "recognize",
      "Find known objects (a model library: a folder of meshes) in point clouds, meshes and carved "
      "data sets (FPFH features, consensus, ICP and a visibility-aware verification) and in "
      "photographs (SIFT, homography, PnP); writes the detections as JSON (best first) and, with "
      "--scene-out, a scene of them");
  sub->add_option("--library", options->library,
                  "model library folder (meshes, optional library.yaml)")
      ->required();
  sub->add_option(
         "INPUT", options->inputs,
         "point cloud (.ply, .pcd), mesh (.ply, .off, .obj, .stl), multi-view data set folder, or "
         "photograph (.png, .jpg, ...) for the library objects with a reference image")
      ->required();
  sub->add_option("--units", options->units, "length unit of the point clouds and meshes given")
      ->capture_default_str()
      ->check(CLI::IsMember({"m", "cm", "mm"}));
  sub->add_option("--leaf", options->recognition.leaf,
                  "voxel edge in metres (default: 1/64 of the median library object's diameter)")
      ->check(finitePositive());
  sub->add_option("--min-score", options->recognition.min_score,
                  "score a detection needs: for a scan the share of the object's visible surface "
                  "on it; for a "
                  "carved hull that share combined with the share of the hull the object explains")
      ->capture_default_str()
      ->check(finiteIn(0.0, 1.0));
  sub->add_option("--iterations", options->recognition.iterations, "consensus draws per object")
      ->capture_default_str()
      ->check(CLI::Range(1, 10'000'000));
  sub->add_option("--seed", options->recognition.seed, "seed of every random choice")
      ->capture_default_str();
  sub->add_option("--resolution", options->resolution,
                  "leaves along a data set's working volume when carving it")
      ->capture_default_str()
      ->check(CLI::Range(16, 512));
  sub->add_option("--camera", options->camera,
                  "calibration (OpenCV YAML) of the camera that took the image inputs: their "
                  "detections get a pose");
  sub->add_option("--out", options->out, "also write the detections to this JSON file");
  sub->add_option("--scene-out", options->scene_out,
                  "write a scene whose objects are the detections, with their library properties");
  sub->add_option("--scene", options->scene,
                  "cell the --scene-out objects are added to (robot, support, obstacles)");
  sub->add_option("--input-pose", options->input_pose,
                  "world_T_input for --scene-out: X Y Z (m) ROLL PITCH YAW (deg); default identity")
      ->expected(6);

  auto run = [options]() {
    if (!options->out.empty()) checkOutputFile(options->out);
    if (!options->scene_out.empty()) checkOutputFile(options->scene_out);
    const modeling::ObjectLibrary library = modeling::loadObjectLibrary(options->library);
    // Prepared once, when the first 3-D input needs it.
    std::optional<perception::PreparedLibrary> prepared;
    const auto preparedLibrary = [&]() -> const perception::PreparedLibrary& {
      if (!prepared)
        prepared.emplace(library, options->recognition.leaf, options->recognition.seed,
                         options->recognition.threads);
      return *prepared;
    };
    // The scene is read first so that a bad cell is reported before any recognition work.
    std::optional<modeling::Scene> scene;
    if (!options->scene_out.empty())
      scene = options->scene.empty() ? modeling::Scene{} : modeling::loadScene(options->scene);
    std::optional<perception::Camera> camera;
    // Intrinsics only: 2-D detections are in the camera's frame, placed by --input-pose.
    if (!options->camera.empty()) camera = perception::readCameraYaml(options->camera).camera;
    Eigen::Isometry3d world_T_input = Eigen::Isometry3d::Identity();
    if (!options->input_pose.empty()) {
      const auto& p = options->input_pose;
      world_T_input = modeling::poseFromXyzRpyDegrees(p[0], p[1], p[2], p[3], p[4], p[5]);
    }

    nlohmann::json result = {{"library", options->library}, {"inputs", nlohmann::json::array()}};
    nlohmann::json all = nlohmann::json::array();
    std::map<std::string, int> placed;  // objects of the scene per library name
    const auto place = [&](const std::string& name, const Eigen::Isometry3d& input_T_object) {
      if (!scene) return;
      modeling::SceneObject object = libraryObject(library, name).object;
      const int count = ++placed[name];
      if (count > 1) object.name += "_" + std::to_string(count);
      object.world_T_object = world_T_input * input_T_object;
      scene->objects.push_back(std::move(object));
    };
    for (const std::string& file : options->inputs) {
      if (perception::hasImageExtension(file)) {
        result["inputs"].push_back(recognizeInImage(file, library, camera, all, place));
        continue;
      }
      const double leaf = preparedLibrary().leaf();
      result["leaf"] = leaf;
      const RecognitionInput input = readInput(file, *modeling::metresPerUnit(options->units), leaf,
                                               options->resolution, options->recognition.seed);
      const perception::RecognitionResult found =
          perception::recognizeObjects(input.cloud, preparedLibrary(), options->recognition);
      nlohmann::json summary = {{"input", file},
                                {"kind", input.kind},
                                {"points", input.cloud.points.size()},
                                {"points_on_grid", found.input_points},
                                {"seconds", found.seconds},
                                {"candidates", nlohmann::json::array()}};
      for (const perception::Detection& candidate : found.candidates)
        summary["candidates"].push_back({{"name", candidate.name}, {"score", candidate.score}});
      result["inputs"].push_back(summary);
      for (const perception::Detection& detection : found.detections) {
        nlohmann::json j = detectionJson(detection, library);
        j["input"] = file;
        all.push_back(j);
        std::cerr << file << ": " << detection.name << " (score " << detection.score << ")\n";
        if (detection.name != "unknown") place(detection.name, detection.input_T_object);
      }
    }
    std::stable_sort(all.begin(), all.end(), [](const nlohmann::json& a, const nlohmann::json& b) {
      return a["score"].get<double>() > b["score"].get<double>();
    });
    result["detections"] = all;
    if (scene) {
      modeling::saveScene(*scene, options->scene_out);
      result["scene"] = options->scene_out;
    }
    emitJson(result, options->out.empty() ? std::nullopt
                                          : std::optional<std::filesystem::path>(options->out));
    return 0;
  };
  return {sub, run};
}

}  // namespace srps::app
