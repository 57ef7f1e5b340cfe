#include "apps/srps/command.hpp"
#include "apps/srps/grasp_picture.hpp"
#include "apps/srps/grasp_planning_job.hpp"
#include "apps/srps/number_checks.hpp"
#include "apps/srps/output_check.hpp"

#include "modeling/atomic_file.hpp"
#include "modeling/geometry/mesh_io.hpp"
#include "modeling/world/scene_description.hpp"

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace srps::app {
namespace {

struct PlanOptions {
  std::string mesh;
  double mu = 0.5;
  std::size_t count = 10;
  std::uint64_t seed = 1;
  std::optional<double> support_z;
  double scale = 1.0;
  std::string hand;
  std::optional<std::string> scene;
  std::optional<std::string> object;
  std::optional<std::string> out;
  std::optional<std::string> picture;
};

int runPlan(const PlanOptions& options, bool mu_given) {
  if (options.out) checkOutputFile(*options.out);
  if (options.picture) checkOutputFile(*options.picture);
  GraspPlanRequest request;
  request.mu = options.mu;
  request.count = options.count;
  request.seed = options.seed;
  request.support_z = options.support_z;
  request.hand_file = options.hand;
  std::optional<modeling::Scene> scene;
  if (options.scene) {
    scene = modeling::loadScene(*options.scene);
    request.scene = &*scene;
    if (options.hand.empty() && !scene->hand_file.empty())
      request.hand_file = scene->hand_file.string();
  }
  modeling::Mesh mesh;
  std::string source = options.mesh;
  if (options.object) {
    if (!scene) throw CLI::ValidationError("--object", "names an object of the --scene");
    const modeling::SceneObject* object = scene->findObject(*options.object);
    if (!object) {
      std::string names;
      for (const auto& o : scene->objects) names += (names.empty() ? "" : ", ") + o.name;
      throw std::runtime_error(*options.scene + ": no object '" + *options.object +
                               "' (objects: " + (names.empty() ? "none" : names) + ")");
    }
    request.object = static_cast<std::size_t>(object - scene->objects.data());
    if (!mu_given) request.mu = object->mu;
    mesh = object->mesh;
    for (auto& v : mesh.vertices) v = object->world_T_object * v;
    source = *options.scene + ": object " + object->name;
  } else {
    if (options.mesh.empty())
      throw std::runtime_error("srps plan needs a MESH, or --scene with --object");
    mesh = modeling::loadMesh(options.mesh);
    for (auto& v : mesh.vertices) v *= options.scale;
  }
  GraspPlanOutcome outcome = planGraspsOnMesh(std::move(mesh), source, request);
  outcome.json["scale"] = options.scale;
  // The grasps file and the picture appear together or not at all.
  const std::string text = outcome.json.dump(2) + "\n";
  std::vector<std::pair<std::filesystem::path, std::string>> files;
  if (options.out) files.emplace_back(*options.out, text);
  if (options.picture) {
    const perception::ColorImage picture =
        drawGraspPicture(outcome.surface->mesh(), outcome.hand, outcome.plan.grasps, request.mu,
                         GraspPictureContext{request.support_z, request.scene, 1});
    try {
      files.emplace_back(
          *options.picture,
          perception::encodeImage(picture,
                                  std::filesystem::path(*options.picture).extension().string()));
    } catch (const perception::ImageWriteError& e) {
      throw perception::ImageWriteError(*options.picture + ": " + e.what());
    }
  }
  modeling::writeFilesAtomically(files);
  std::cout << text << std::flush;
  return 0;
}

}  // namespace

Command addPlanCommand(CLI::App& app) {
  auto options = std::make_shared<PlanOptions>();
  CLI::App* plan = app.add_subcommand(
      "plan", "Plan ranked force-closure grasps of the three-fingered hand on a mesh");
  plan->add_option(
      "MESH", options->mesh,
      "closed object mesh (OFF, PLY, OBJ, STL), in world metres unless --scale; not with --object");
  plan->add_option("--mu", options->mu, "friction coefficient of the object's surface")
      ->capture_default_str()
      ->check(finiteAtLeast(0.0));
  plan->add_option("--count", options->count, "grasps to return")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  plan->add_option("--seed", options->seed, "seed of every random choice")->capture_default_str();
  plan->add_option("--support-z", options->support_z, "height of the supporting table plane (m)")
      ->check(finite());
  plan->add_option("--scale", options->scale, "factor from the mesh's units to metres")
      ->capture_default_str()
      ->check(finitePositive());
  plan->add_option("--hand", options->hand,
                   "hand description YAML (default: the built-in data/robots/hand.yaml)");
  plan->add_option("--scene", options->scene,
                   "scene YAML (docs/simulation.md): its support, obstacles and other objects "
                   "surround the object");
  plan->add_option("--object", options->object,
                   "plan on this object of the --scene (its mesh, pose, mu, centre of gravity, "
                   "touchable faces)")
      ->needs("--scene");
  plan->add_option("--out", options->out, "write the grasps to this file as well");
  plan->add_option(
      "--picture", options->picture,
      "PNG of the best grasps (up to four): object, contacts, friction cones and hand");
  return {plan, [options, plan] { return runPlan(*options, plan->count("--mu") > 0); }};
}

}  // namespace srps::app
