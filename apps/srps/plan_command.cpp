#include "apps/srps/command.hpp"
#include "apps/srps/grasp_picture.hpp"
#include "apps/srps/json_output.hpp"
#include "apps/srps/grasp_planning_job.hpp"

#include "modeling/geometry/mesh_io.hpp"

#include <memory>
#include <optional>
#include <string>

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
  std::optional<std::string> out;
  std::optional<std::string> picture;
};

int runPlan(const PlanOptions& options) {
  modeling::Mesh mesh = modeling::loadMesh(options.mesh);
  for (auto& v : mesh.vertices) v *= options.scale;
  GraspPlanRequest request;
  request.mu = options.mu;
  request.count = options.count;
  request.seed = options.seed;
  request.support_z = options.support_z;
  request.hand_file = options.hand;
  GraspPlanOutcome outcome = planGraspsOnMesh(std::move(mesh), options.mesh, request);
  outcome.json["scale"] = options.scale;
  emitJson(outcome.json, options.out ? std::optional<std::filesystem::path>(*options.out) : std::nullopt);
  if (options.picture)
    writeGraspPicture(*options.picture, outcome.surface->mesh(), outcome.hand, outcome.plan.grasps, options.mu);
  return 0;
}

}  // namespace

Command addPlanCommand(CLI::App& app) {
  auto options = std::make_shared<PlanOptions>();
  CLI::App* plan = app.add_subcommand("plan", "Plan ranked force-closure grasps of the three-fingered hand on a mesh");
  plan->add_option("MESH", options->mesh, "closed object mesh (OFF, PLY, OBJ, STL), in metres unless --scale")
      ->required();
  plan->add_option("--mu", options->mu, "friction coefficient of the object's surface")->capture_default_str();
  plan->add_option("--count", options->count, "grasps to return")->capture_default_str()->check(CLI::PositiveNumber);
  plan->add_option("--seed", options->seed, "seed of every random choice")->capture_default_str();
  plan->add_option("--support-z", options->support_z, "height of the supporting table plane (m)");
  plan->add_option("--scale", options->scale, "factor from the mesh's units to metres")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  plan->add_option("--hand", options->hand, "hand description YAML (default: the built-in data/robots/hand.yaml)");
  plan->add_option("--out", options->out, "write the grasps to this file as well");
  plan->add_option("--picture", options->picture,
                   "PNG of the best grasps (up to four): object, contacts, friction cones and hand");
  return {plan, [options] { return runPlan(*options); }};
}

}  // namespace srps::app
