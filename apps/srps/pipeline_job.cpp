#include "apps/srps/pipeline_job.hpp"

#include "apps/srps/carve_report_json.hpp"
#include "apps/srps/grasp_picture.hpp"
#include "apps/srps/grasp_planning_job.hpp"
#include "apps/srps/json_output.hpp"
#include "apps/srps/pipeline_report.hpp"
#include "apps/srps/program_job.hpp"
#include "apps/srps/robot_overlays.hpp"
#include "apps/srps/scene_drawing.hpp"
#include "apps/srps/scene_gltf.hpp"
#include "apps/srps/stage_progress.hpp"
#include "apps/srps/trace_json.hpp"
#include "modeling/world/scene_robot.hpp"

#include "control/interpreter.hpp"
#include "control/parser.hpp"
#include "control/program_compiler.hpp"
#include "control/scene_program.hpp"
#include "control/simulator.hpp"
#include "modeling/atomic_file.hpp"
#include "modeling/geometry/mesh_io.hpp"
#include "modeling/geometry/mesh_measures.hpp"
#include "modeling/geometry/roll_pitch_yaw.hpp"
#include "modeling/number_text.hpp"
#include "modeling/world/object_library.hpp"
#include "modeling/world/scene_writer.hpp"
#include "perception/multiview_dataset.hpp"
#include "perception/overlay_meshes.hpp"
#include "perception/recognition.hpp"
#include "perception/silhouette.hpp"

#include <chrono>
#include <cmath>
#include <functional>
#include <iomanip>
#include <iostream>
#include <memory>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace srps::app {
namespace {

namespace fs = std::filesystem;

constexpr double kDegree = std::numbers::pi / 180.0;
// The carved object's name in the scene and the program ("object" is an SRPS keyword).
constexpr const char* kObjectName = "carved";
// The obstacle made of the space beside the object that the views could not clear.
constexpr const char* kUnclearedSpace = "uncleared_space";
// The program lowers the object to this height above the place spot before OPEN (mm): it drops
// the last millimetre, as a hand that cannot feel the support lets go a little above it.
constexpr double kReleaseHeightMm = 1.0;
// ... after coming over it this high, round whatever is on the support (mm).
constexpr double kApproachHeightMm = 30.0;

// The object as the scene holds it: its frame level with the world, its origin at the centre of
// its footprint on the support's top; the mesh moved into that frame.
struct PlacedObject {
  modeling::SceneObject object;
  Eigen::Isometry3d world_T_dataset = Eigen::Isometry3d::Identity();  // after setting it down
};

PlacedObject placeOnSupport(const modeling::Mesh& carved, const std::vector<bool>& observed_faces,
                            const Eigen::Isometry3d& world_T_dataset,
                            const modeling::Support& support, const PipelineOptions& options) {
  if ((support.up - Eigen::Vector3d::UnitZ()).norm() > 1e-9)
    throw std::runtime_error(
        "the cell's support is not level (its up is not the world's z): the object cannot be stood "
        "on it");
  modeling::Mesh world_mesh = carved;
  for (auto& v : world_mesh.vertices) v = world_T_dataset * v;
  const modeling::AlignedBox box = modeling::boundingBox(world_mesh);
  const Eigen::Vector3d origin(0.5 * (box.min.x() + box.max.x()), 0.5 * (box.min.y() + box.max.y()),
                               box.min.z());
  PlacedObject placed;
  modeling::SceneObject& object = placed.object;
  object.name = kObjectName;
  object.mesh = std::move(world_mesh);
  for (auto& v : object.mesh.vertices) v -= origin;
  object.mesh_source = "carved";
  object.world_T_object.translation() = Eigen::Vector3d(origin.x(), origin.y(), support.height);
  object.mu = options.mu;
  const double volume = modeling::signedVolume(object.mesh);
  if (!(volume > 0.0)) throw std::runtime_error("the carved model encloses no volume");
  object.mass = options.density * volume;
  object.centre_of_gravity = *modeling::volumeCentroid(object.mesh);
  object.damping = 50.0;
  object.touchable.assign(object.mesh.triangleCount(), true);
  if (!options.touch_unobserved && observed_faces.size() == object.touchable.size())
    object.touchable = observed_faces;
  placed.world_T_dataset =
      Eigen::Translation3d(0.0, 0.0, support.height - origin.z()) * world_T_dataset;
  return placed;
}

// How messages and comments name the object: the carved model, or the library object recognised.
std::string describedObject(const modeling::SceneObject& object) {
  return object.name == kObjectName ? "the carved object" : "the recognised object " + object.name;
}

// program.srps: GRASPIN the object (which lifts it), carry it round the cell to the place spot,
// set it down, let go, go home.
std::string pickAndPlaceProgram(const PipelineOptions& options, const modeling::SceneObject& object,
                                const modeling::PumaJoints& home) {
  const Eigen::Vector3d place =
      object.world_T_object.translation() +
      Eigen::Vector3d(options.place_shift.x(), options.place_shift.y(), 0.0);
  // The object is set down turned as it stood (a carved model's frame is the world's; a
  // recognised object's is its own).
  std::string turn = "0 0 0";
  if (!object.world_T_object.linear().isIdentity(1e-12)) {
    const Eigen::Vector3d rpy = modeling::rpyFromRotation(object.world_T_object.linear()) / kDegree;
    turn = modeling::fixedDecimals(rpy.x(), 6) + " " + modeling::fixedDecimals(rpy.y(), 6) + " " +
           modeling::fixedDecimals(rpy.z(), 6);
  }
  std::ostringstream text;
  text << "; Written by srps pipeline for " << options.dataset.filename().string() << ": pick "
       << describedObject(object) << " up and set it down "
       << modeling::fixedDecimals(1000.0 * options.place_shift.norm(), 0)
       << " mm away on the support.\n"
       << "; GRASPIN plans the grasp with the arm in the loop and lifts the object 100 mm; 'place' "
          "is the\n"
       << "; spot on the support (world, mm, deg) where the object's frame goes.\n\n"
       << "GRASPIN " << object.name << "\n"
       << "FRAME place = " << modeling::fixedDecimals(1000.0 * place.x(), 3) << " "
       << modeling::fixedDecimals(1000.0 * place.y(), 3) << " "
       << modeling::fixedDecimals(1000.0 * place.z(), 3) << " " << turn << "\n"
       << "GOIN HELD 0 0 " << modeling::fixedDecimals(kApproachHeightMm, 0) << " 0 0 0\n"
       << "GOS HELD 0 0 " << modeling::fixedDecimals(kReleaseHeightMm, 0) << " 0 0 0\n"
       << "OPEN\n"
       << "UNFRAME place\n"
       << "GOIN J";
  for (int k = 0; k < 6; ++k) text << " " << modeling::fixedDecimals(home[k] / kDegree, 6);
  text << "\n";
  return text.str();
}

// Each carved view's photograph with its silhouette tinted.
std::vector<ReportView> reportViews(const carving::CarvedModel& model) {
  std::vector<ReportView> views;
  for (const carving::ViewAgreement& agreement : model.views) {
    ReportView view;
    view.name = agreement.image;
    view.iou = agreement.mesh_iou;
    view.picture = perception::loadColorImage(agreement.photograph);
    const perception::Mask& mask = agreement.mask;
    if (mask.width == view.picture.width && mask.height == view.picture.height)
      for (int y = 0; y < mask.height; ++y)
        for (int x = 0; x < mask.width; ++x)
          if (mask.at(x, y)) {
            std::uint8_t* bgr = view.picture.pixel(x, y);
            const std::uint8_t tint[3] = {255, 200,
                                          0};  // BGR: a light blue that shows on any object
            for (int c = 0; c < 3; ++c)
              bgr[c] = static_cast<std::uint8_t>(0.55 * bgr[c] + 0.45 * tint[c]);
          }
    views.push_back(std::move(view));
  }
  return views;
}

class StageFailed : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The stages in order, each timed and reported; the first that throws stops the rest.
class StageRunner {
 public:
  StageRunner(nlohmann::json& summary, std::size_t count) : summary_(summary), count_(count) {
    summary_["stages"] = nlohmann::json::array();
  }
  bool ok() const { return ok_; }
  void run(const std::string& name, const std::function<nlohmann::json()>& stage) {
    if (!ok_) {
      summary_["stages"].push_back({{"name", name}, {"status", "not run"}});
      return;
    }
    ++index_;
    std::cerr << "pipeline: [" << index_ << "/" << count_ << "] " << name << "...\n";
    const auto started = std::chrono::steady_clock::now();
    nlohmann::json record{{"name", name}};
    try {
      record["result"] = stage();
      record["status"] = "ok";
    } catch (const std::exception& error) {
      ok_ = false;
      record["status"] = "failed";
      record["reason"] = error.what();
      summary_["failed_stage"] = name;
      summary_["reason"] = error.what();
      std::cerr << "pipeline: " << name << " failed: " << error.what() << "\n";
    }
    record["seconds"] =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    summary_["stages"].push_back(record);
  }

 private:
  nlohmann::json& summary_;
  std::size_t count_;
  std::size_t index_ = 0;
  bool ok_ = true;
};

}  // namespace

void PipelineOptions::setObjectPose(const std::vector<double>& p) {
  if (p.size() != 6)
    throw std::invalid_argument("an object pose is X Y Z ROLL PITCH YAW, 6 numbers");
  world_T_dataset = modeling::poseFromXyzRpyDegrees(p[0], p[1], p[2], p[3], p[4], p[5]);
}

void PipelineOptions::setWorkingVolume(const std::vector<double>& b) {
  if (b.size() != 6)
    throw std::invalid_argument("a working volume is X0 Y0 Z0 X1 Y1 Z1, 6 numbers");
  const Eigen::Vector3d lo(b[0], b[1], b[2]), hi(b[3], b[4], b[5]);
  if (!(lo.array() < hi.array()).all())
    throw std::invalid_argument(
        "the working volume's minimum must be below its maximum on every axis");
  carving.volume = modeling::AlignedBox{lo, hi};
}

carving::CarveModelOptions PipelineOptions::defaultCarving() {
  carving::CarveModelOptions carving;
  carving.mesh.smoothing_iterations = 40;
  carving.mesh.target_triangles = 4000;
  carving.mesh.largest_component_only = true;
  return carving;
}

modeling::Scene defaultCell() {
  modeling::Scene cell;
  cell.source = "the default cell";
  modeling::Support table;
  table.name = "table";
  modeling::OrientedBox top;
  top.world_T_box.translation() = Eigen::Vector3d(0.65, 0.0, -0.32);
  top.half_extents = Eigen::Vector3d(0.3, 0.5, 0.02);
  table.shape = top;
  table.height = -0.3;
  cell.support = table;
  return cell;
}

nlohmann::json runPipeline(const PipelineOptions& options) {
  const fs::path& out = options.out;
  fs::create_directories(out);
  const auto started = std::chrono::steady_clock::now();
  nlohmann::json summary{
      {"dataset", options.dataset.string()}, {"cell", options.cell_source}, {"seed", options.seed}};
  StageRunner stages(summary, options.library.empty() ? 9 : 10);

  std::optional<perception::MultiViewDataset> dataset;
  std::optional<carving::CarvedModel> model;
  modeling::Scene scene = options.cell ? *options.cell : defaultCell();
  std::optional<modeling::RobotModel> robot;
  Eigen::Isometry3d world_T_dataset = options.world_T_dataset;
  std::optional<control::Program> program;
  std::optional<control::Program> compiled_program;
  std::vector<control::TraceStep> trace;
  std::vector<std::vector<Eigen::Vector3d>> grasp_contacts;  // of each ranked grasp, world
  std::optional<modeling::ObjectLibrary> library;
  std::optional<perception::Detection> recognised;  // a library object, data set frame

  stages.run("cameras", [&] {
    dataset = perception::loadDataset(options.dataset);
    if (dataset->views.empty())
      throw StageFailed(options.dataset.string() + ": the data set has no views");
    return nlohmann::json{{"format", std::string(perception::formatName(dataset->format))},
                          {"views", dataset->views.size()}};
  });

  stages.run("carving", [&] {
    carving::CarveModelOptions carve = options.carving;
    auto progress = std::make_shared<StageProgress>("pipeline:   carving: ");
    carve.progress = [progress](const std::string& stage, double fraction) {
      (*progress)(stage, fraction);
    };
    model = carving::carveModel(*dataset, carve);
    progress.reset();
    for (const std::string& warning : model->warnings)
      std::cerr << "pipeline: warning: " << warning << "\n";
    writeCarveOutputs(*model, out);
    nlohmann::json report = carveReportJson(*model, dataset->folder.string(), carve);
    if (options.reference && model->mesh.triangleCount() > 0)
      report["reference"] = modelAccuracyJson(carving::compareWithReference(
          model->mesh, model->occupancy, model->lattice, *options.reference));
    modeling::writeFileAtomically(out / "carve.json", report.dump(2) + "\n");
    if (!model->mesh_report.closed)
      throw StageFailed(
          "the carved mesh is not closed, so it has no inside to grasp (see carve.json)");
    nlohmann::json stage{{"views_used", model->views_used},
                         {"leaves", model->occupiedLeaves()},
                         {"volume_m3", model->volumeM3()},
                         {"min_iou", model->min_mesh_iou},
                         {"triangles", model->mesh.triangleCount()},
                         {"closed", model->mesh_report.closed},
                         {"manifold", model->mesh_report.manifold},
                         {"pieces", model->mesh_report.pieces},
                         {"self_intersections", model->mesh_report.self_intersections}};
    if (report.contains("reference"))
      for (const char* key :
           {"accuracy_m", "completeness", "volume_ratio", "concavity_carved_share"})
        stage["reference_" + std::string(key)] = report["reference"][key];
    return stage;
  });

  if (!options.library.empty())
    stages.run("recognition", [&] {
      library = modeling::loadObjectLibrary(options.library);
      perception::RecognitionOptions recognition;
      recognition.seed = static_cast<std::uint32_t>(options.seed);
      const perception::PreparedLibrary prepared(*library, 0.0, recognition.seed);
      const perception::RecognitionResult found = perception::recognizeObjects(
          perception::cloudFromMesh(model->mesh, prepared.leaf() / 3.0, recognition.seed), prepared,
          recognition);
      const perception::Detection& best = found.detections.front();
      nlohmann::json candidates = nlohmann::json::array();
      for (const perception::Detection& candidate : found.candidates)
        candidates.push_back({{"name", candidate.name}, {"score", candidate.score}});
      if (best.name != "unknown") recognised = best;
      std::cerr << "pipeline:   recognised " << best.name << " (score " << best.score << ")"
                << (recognised ? "" : "; the carved model stands in for it") << "\n";
      return nlohmann::json{{"name", best.name},
                            {"score", best.score},
                            {"pose", poseRows(best.input_T_object)},
                            {"candidates", candidates},
                            {"object", recognised ? best.name : std::string(kObjectName)}};
    });

  stages.run("scene", [&] {
    if (!scene.support)
      throw StageFailed(options.cell_source + " has no support to stand the object on");
    const std::string name = recognised ? recognised->name : std::string(kObjectName);
    if (scene.findObject(name))
      throw StageFailed(options.cell_source + " already has an object named '" + name + "'");
    // The carved model decides where the object stands on the support; a recognised object
    // takes its place at the recognised pose, carried along by the same placement.
    PlacedObject placed = placeOnSupport(model->mesh, model->observed_faces,
                                         options.world_T_dataset, *scene.support, options);
    world_T_dataset = placed.world_T_dataset;
    if (recognised) {
      for (const modeling::LibraryObject& entry : library->objects)
        if (entry.object.name == recognised->name) placed.object = entry.object;
      placed.object.world_T_object = world_T_dataset * recognised->input_T_object;
    }
    scene.objects.push_back(std::move(placed.object));
    // What the views could not clear beside the object is an obstacle to the arm and the hand:
    // nobody saw it free (carving::unclearedSpaceBesideTheObject).
    const modeling::VoxelGrid uncleared = carving::unclearedSpaceBesideTheObject(model->occupancy);
    const std::size_t uncleared_leaves = carving::countOccupied(uncleared);
    if (uncleared_leaves > 0 && !options.ignore_uncleared) {
      if (std::any_of(scene.obstacles.begin(), scene.obstacles.end(),
                      [](const modeling::Obstacle& o) { return o.name == kUnclearedSpace; }))
        throw StageFailed(options.cell_source + " already has an obstacle named '" +
                          kUnclearedSpace + "'");
      scene.obstacles.push_back(
          {kUnclearedSpace,
           modeling::PlacedMesh{modeling::makeVoxelSurface(uncleared), world_T_dataset}});
    }
    robot = modeling::robotForScene(scene);
    modeling::saveScene(scene, out / "scene.yaml");
    const modeling::SceneObject& object = scene.objects.back();
    return nlohmann::json{{"object_pose", poseRows(object.world_T_object)},
                          {"world_T_dataset", poseRows(world_T_dataset)},
                          {"mass_kg", object.mass},
                          {"mu", object.mu},
                          {"uncleared_leaves", uncleared_leaves},
                          {"file", "scene.yaml"}};
  });

  stages.run("grasps", [&] {
    const modeling::SceneObject& object = scene.objects.back();
    GraspPlanRequest request;
    request.mu = object.mu;
    request.count = options.grasp_count;
    request.seed = options.seed;
    request.hand_file = scene.hand_file.string();
    request.scene = &scene;
    request.object = scene.objects.size() - 1;
    modeling::Mesh mesh = object.mesh;
    for (auto& v : mesh.vertices) v = object.world_T_object * v;
    const std::string what = describedObject(object);
    const GraspPlanOutcome planned = planGraspsOnMesh(std::move(mesh), what, request);
    modeling::writeFileAtomically(out / "grasps.json", planned.json.dump(2) + "\n");
    GraspPictureContext context;
    context.scene = &scene;
    writeGraspPicture(out / "grasps.png", planned.surface->mesh(), planned.hand,
                      planned.plan.grasps, request.mu, context);
    // One picture per ranked grasp, for the report.
    fs::create_directories(out / "grasps");
    for (std::size_t k = 0; k < planned.plan.grasps.size(); ++k) {
      context.first_rank = k + 1;
      writeGraspPicture(out / "grasps" / ("rank_" + std::to_string(k + 1) + ".png"),
                        planned.surface->mesh(), planned.hand, {planned.plan.grasps[k]}, request.mu,
                        context);
    }
    if (planned.plan.grasps.empty()) {
      const bool some_untouchable =
          std::count(object.touchable.begin(), object.touchable.end(), false) > 0;
      throw StageFailed(
          "no grasp of " + what + ": " +
          planned.json.value("no_grasps_reason", std::string("see grasps.json")) +
          (some_untouchable && !options.touch_unobserved && object.mesh_source == "carved"
               ? " (the faces no two views saw are untouchable; --touch-unobserved allows them)"
               : ""));
    }
    for (const auto& grasp : planned.plan.grasps) {
      grasp_contacts.emplace_back();
      for (const auto& contact : grasp.grasp.contacts)
        grasp_contacts.back().push_back(contact.position);
    }
    nlohmann::json ranked = nlohmann::json::array();
    for (const auto& grasp : planned.plan.grasps)
      ranked.push_back(
          {{"type", grasping::toString(grasp.type)}, {"epsilon", grasp.quality.epsilon}});
    return nlohmann::json{
        {"count", planned.plan.grasps.size()}, {"grasps", ranked}, {"file", "grasps.json"}};
  });

  stages.run("program", [&] {
    const std::string text =
        pickAndPlaceProgram(options, scene.objects.back(), control::SimulationOptions().start);
    modeling::writeFileAtomically(out / "program.srps", text);
    // Named as in the folder, so that the compiled program's comments depend on the inputs alone.
    program = parseAndCheck((out / "program.srps").string(), scene, *robot, "program.srps");
    if (!program)
      throw StageFailed("program.srps does not pass the checker (the errors are on stderr)");
    return nlohmann::json{{"file", "program.srps"}, {"statements", program->statements.size()}};
  });

  stages.run("compile", [&] {
    ProgramPlanning planning;
    planning.seed = options.seed;
    planning.plan_time = options.plan_time;
    const control::CompileResult compiled =
        control::compileInScene(*program, scene, compileOptions(planning));
    if (!compiled.ok()) throw StageFailed(control::formatRunError(*compiled.run.error));
    modeling::writeFileAtomically(out / "program.low.srps",
                                  control::printCompiledProgram(*program, compiled));
    compiled_program = control::compiledProgramText(*program, compiled, "program.low.srps");
    return nlohmann::json{{"file", "program.low.srps"},
                          {"statements", compiled_program->statements.size()}};
  });

  stages.run("simulate", [&] {
    control::Simulator simulator(scene, *robot);
    const control::RunResult run = control::runProgram(*compiled_program, simulator);
    trace = simulator.trace();
    modeling::writeFileAtomically(
        out / "trace.json",
        nlohmann::json{
            {"program", "program.low.srps"}, {"scene", "scene.yaml"}, {"steps", traceJson(trace)}}
                .dump(1) +
            "\n");
    for (const auto& w : run.warnings)
      std::cerr << "pipeline:   " << control::formatRunWarning(w) << "\n";
    if (!run.ok()) throw StageFailed(control::formatRunError(*run.error));
    const std::size_t index = scene.objects.size() - 1;
    double highest = -std::numeric_limits<double>::infinity();
    bool held = false;
    for (const control::TraceStep& step : trace)
      if (step.held) {
        held = true;
        highest = std::max(highest, step.objects[index].translation().z());
      }
    if (!held) throw StageFailed("the hand never held the object");
    const Eigen::Vector3d start = scene.objects[index].world_T_object.translation();
    const Eigen::Vector3d end = simulator.objectPose(index).translation();
    const Eigen::Vector3d wanted =
        start + Eigen::Vector3d(options.place_shift.x(), options.place_shift.y(), 0.0);
    return nlohmann::json{{"file", "trace.json"},
                          {"steps", trace.size()},
                          {"time_s", simulator.time()},
                          {"held", held},
                          {"lifted_m", highest - start.z()},
                          {"placed_at", vec(end)},
                          {"place_error_m", (end - wanted).norm()}};
  });

  stages.run("overlays", [&] {
    std::vector<perception::View> views = dataset->views;
    for (perception::View& view : views)
      view.camera.world_T_camera = world_T_dataset * view.camera.world_T_camera;
    OverlayContent content;
    content.scene = &scene;
    content.robot = &*robot;
    content.frames = traceKeyFrames(traceJson(trace), "the trace");
    const fs::path folder = out / "overlays";
    fs::create_directories(folder);
    const OverlayPictures pictures = drawOverlays(views, content, folder);
    perception::saveImage(contactSheet(pictures.images, 160), folder / "contact_sheet.png");
    return nlohmann::json{{"folder", "overlays"},
                          {"pictures", pictures.images.size()},
                          {"key_frames", content.frames.size()},
                          {"contact_sheet", "overlays/contact_sheet.png"}};
  });

  stages.run("gltf", [&] {
    const std::vector<RobotFrame> frames = traceKeyFrames(traceJson(trace), "the trace");
    // A drawing's items point into its own meshes: the groups are built in place, never moved.
    std::vector<GltfGroup> groups;
    groups.reserve(2 + grasp_contacts.size() + frames.size());
    modeling::Scene cell = scene;
    cell.objects.clear();
    drawScene(cell, {}, 1.0, groups.emplace_back(GltfGroup{"cell", {}}).drawing);
    modeling::Scene objects = scene;
    objects.support.reset();
    objects.obstacles.clear();
    drawScene(objects, {}, 1.0, groups.emplace_back(GltfGroup{"carved object", {}}).drawing);
    for (std::size_t k = 0; k < grasp_contacts.size(); ++k) {
      SceneDrawing& grasp =
          groups.emplace_back(GltfGroup{"grasp " + std::to_string(k + 1), {}}).drawing;
      for (const Eigen::Vector3d& p : grasp_contacts[k]) {
        grasp.meshes.push_back(perception::makeContactMarker(p, 0.003));
        grasp.items.push_back(
            {&grasp.meshes.back(), Eigen::Isometry3d::Identity(), {230, 40, 40}, 1.0, false});
      }
    }
    for (const RobotFrame& frame : frames) {
      SceneDrawing& drawing =
          groups
              .emplace_back(GltfGroup{"robot at key frame " + frame.label.substr(2) + " (" +
                                          frame.describe.value("command", "") + ")",
                                      {}})
              .drawing;
      drawRobot(*robot, frame.arm, frame.hand, 0.6, drawing);
      drawScene(objects, frame.objects, 0.6, drawing);
    }
    modeling::writeFileAtomically(out / "scene.glb", gltfBinary(groups));
    // The report's 3-D view reads it with three.js, copied beside the report.
    const bool viewer = copyViewer(out / "viewer");
    if (!viewer)
      std::cerr << "pipeline: warning: three.js (Debian libjs-three) is not installed: report.html "
                   "has no 3-D view\n";
    return nlohmann::json{{"file", "scene.glb"},
                          {"groups", groups.size()},
                          {"key_frames", frames.size()},
                          {"viewer", viewer}};
  });

  summary["ok"] = stages.ok();
  summary["seconds"] =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  modeling::writeFileAtomically(out / "summary.json", summary.dump(2) + "\n");
  // The report, whatever happened: it says which stage failed and shows what the others made.
  std::cerr << "pipeline: report.html...\n";
  modeling::writeFileAtomically(
      out / "report.html",
      pipelineReportHtml(summary, out, model ? reportViews(*model) : std::vector<ReportView>{}));
  return summary;
}

}  // namespace srps::app
