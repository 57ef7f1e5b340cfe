#include "apps/srps/command.hpp"
#include "apps/srps/embedded_hand.hpp"
#include "apps/srps/grasp_picture.hpp"
#include "apps/srps/json_output.hpp"

#include "grasping/grasp_file.hpp"
#include "grasping/grasp_planner.hpp"
#include "modeling/geometry/mesh_io.hpp"
#include "modeling/geometry/mesh_measures.hpp"
#include "modeling/geometry/mesh_topology.hpp"
#include "modeling/robots/hand_description.hpp"
#include "modeling/world/collision_world.hpp"

#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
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

nlohmann::json poseJson(const Eigen::Isometry3d& pose) {
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < 4; ++r) rows.push_back({pose(r, 0), pose(r, 1), pose(r, 2), pose(r, 3)});
  return rows;
}

nlohmann::json plannedGraspJson(const grasping::PlannedGrasp& planned, const modeling::HandModel& hand) {
  nlohmann::json json = grasping::graspToJson(planned.grasp);
  json["type"] = grasping::toString(planned.type);
  json["epsilon"] = planned.quality.epsilon;
  if (planned.irregularity) json["w"] = *planned.irregularity;
  json["palm_pose"] = poseJson(planned.hand.world_T_palm);
  nlohmann::json joints = nlohmann::json::array();
  nlohmann::json fingertips = nlohmann::json::array();
  std::size_t first_contact = 0;
  for (std::size_t k = 0; k < planned.seats.size(); ++k) {
    const modeling::FingerJoints& q = planned.hand.configuration.fingers[k];
    for (int j = 0; j < 4; ++j) joints.push_back(q[j]);
    const grasping::FingertipSeat& seat = planned.seats[k];
    nlohmann::json contacts = nlohmann::json::array();
    for (std::size_t c = 0; c < seat.contacts.size(); ++c) contacts.push_back(first_contact + c);
    first_contact += seat.contacts.size();
    fingertips.push_back({{"finger", hand.finger(k).name}, {"centre", vec(seat.centre)}, {"contacts", contacts}});
  }
  json["joints"] = joints;
  json["fingertips"] = fingertips;
  json["min_clearance"] = planned.hand.min_clearance;
  return json;
}

int runPlan(const PlanOptions& options) {
  modeling::Mesh mesh = modeling::loadMesh(options.mesh);
  for (auto& v : mesh.vertices) v *= options.scale;
  const modeling::MeshTopology topology = modeling::analyzeTopology(mesh);
  if (!topology.closed())
    throw std::runtime_error(options.mesh + ": the mesh is not closed (" + std::to_string(topology.boundary_edges.size()) +
                             " boundary and " + std::to_string(topology.nonmanifold_edges.size()) +
                             " non-manifold edges): grasp stars need a solid");
  modeling::orientOutward(mesh);
  const auto centre = modeling::volumeCentroid(mesh);
  if (!centre) throw std::runtime_error(options.mesh + ": the mesh encloses no volume");
  if (!(options.mu >= 0.0)) throw std::runtime_error("--mu must be non-negative");

  const modeling::HandModel hand = options.hand.empty()
                                       ? modeling::parseHandModel(embeddedHandDescription(), "built-in hand.yaml")
                                       : modeling::loadHandModel(options.hand);
  modeling::CollisionWorld world;
  const std::size_t object_body = world.addMesh("object", mesh);
  if (options.support_z) world.addHalfSpace("support", modeling::HalfSpace{Eigen::Vector3d::UnitZ(), *options.support_z});
  const modeling::ContactSurface surface(mesh);

  grasping::GraspPlanningOptions planning;
  planning.mu = options.mu;
  planning.count = options.count;
  planning.seed = options.seed;
  planning.support_z = options.support_z;
  const grasping::GraspPlan plan =
      grasping::planGrasps(grasping::GraspPlanningProblem{surface, *centre, hand, world, object_body}, planning);

  const grasping::GraspPlanStatistics& s = plan.statistics;
  std::cerr << "srps plan: " << plan.grasps.size() << " grasps in " << s.seconds << " s (" << s.concave_corners
            << " concave corners, " << s.accessible_corners << " accessible, " << s.triplets << " triplets, "
            << s.star_starts << " star starts, " << s.star_candidates << " stars in their cones, " << s.force_closure
            << " force closure, " << s.hand_placed << " placed; seconds: corners " << s.corner_seconds << ", stars "
            << s.star_seconds << ", evaluation " << s.evaluation_seconds << ", placement " << s.placement_seconds
            << ")\n";
  nlohmann::json grasps = nlohmann::json::array();
  for (const auto& planned : plan.grasps) grasps.push_back(plannedGraspJson(planned, hand));
  // Only what the inputs and the seed determine: the same call writes the same bytes.
  nlohmann::json result{{"mesh", options.mesh},
                        {"scale", options.scale},
                        {"mu", options.mu},
                        {"seed", options.seed},
                        {"hand", hand.description().name},
                        {"com", vec(*centre)},
                        {"statistics",
                         {{"concave_corners", s.concave_corners},
                          {"accessible_corners", s.accessible_corners},
                          {"triplets", s.triplets},
                          {"star_starts", s.star_starts},
                          {"star_candidates", s.star_candidates},
                          {"force_closure", s.force_closure},
                          {"duplicates", s.duplicates},
                          {"hand_placed", s.hand_placed}}},
                        {"grasps", grasps}};
  if (options.support_z) result["support_z"] = *options.support_z;
  emitJson(result, options.out ? std::optional<std::filesystem::path>(*options.out) : std::nullopt);
  if (options.picture) writeGraspPicture(*options.picture, surface.mesh(), hand, plan.grasps, options.mu);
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
