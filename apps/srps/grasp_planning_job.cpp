#include "apps/srps/grasp_planning_job.hpp"

#include "apps/srps/embedded_hand.hpp"
#include "apps/srps/json_output.hpp"
#include "grasping/grasp_file.hpp"
#include "grasping/scene_grasp_planning.hpp"
#include "modeling/robots/hand_description.hpp"

#include <iostream>
#include <stdexcept>

namespace srps::app {
namespace {

modeling::HandModel handOf(const GraspPlanRequest& request) {
  return request.hand_file.empty() ? modeling::parseHandModel(embeddedHandDescription(), "built-in hand.yaml")
                                   : modeling::loadHandModel(request.hand_file);
}

}  // namespace

GraspPlanOutcome planGraspsOnMesh(modeling::Mesh mesh, const std::string& source, const GraspPlanRequest& request) {
  GraspPlanOutcome outcome{handOf(request), nullptr, {}, {}};
  grasping::GraspPlanningOptions planning;
  planning.mu = request.mu;
  planning.count = request.count;
  planning.seed = request.seed;
  planning.support_z = request.support_z;
  grasping::GraspSurroundings surroundings;
  surroundings.scene = request.scene;
  surroundings.object = request.object;
  grasping::MeshGraspPlan planned = grasping::planGraspsOnWorldMesh(std::move(mesh), source, outcome.hand, planning, surroundings);
  planning = planned.options;
  // An object that reaches well below its table is likelier on a wrong --support-z than rough
  // at its bottom (a carved model dips a fraction of a voxel): the contacts' exclusion band above
  // the support then sits elsewhere than meant. Warned once it moves the band by a tenth.
  const double sunk = planned.depth_below_support;
  if (sunk > 0.1 * planning.support_exclusion)
    std::cerr << "srps: warning: " << source << " reaches " << 1000.0 * sunk << " mm below the support plane z = "
              << *planning.support_z << " (its lowest point is at z = " << *planning.support_z - sunk << ")\n";
  const std::string& no_grasps = planned.no_grasps_reason;
  if (!no_grasps.empty()) std::cerr << "srps: no grasps: " << no_grasps << "\n";
  outcome.surface = std::move(planned.surface);
  outcome.plan = std::move(planned.plan);
  const Eigen::Vector3d centre_of_gravity = planned.centre_of_gravity;

  const grasping::GraspPlanStatistics& s = outcome.plan.statistics;
  std::cerr << "srps: " << outcome.plan.grasps.size() << " grasps in " << s.seconds << " s (" << s.concave_corners
            << " concave corners, " << s.accessible_corners << " accessible, " << s.triplets << " triplets, "
            << s.star_starts << " star starts, " << s.star_candidates << " stars in their cones, " << s.force_closure
            << " force closure, " << s.hand_placed << " placed, " << s.refined << " refined over "
            << s.family_members << " family members; seconds: corners " << s.corner_seconds << ", stars "
            << s.star_seconds << ", evaluation " << s.evaluation_seconds << ", placement " << s.placement_seconds
            << ", refinement " << s.refinement_seconds << ", regions " << s.region_seconds << ")\n";
  nlohmann::json grasps = nlohmann::json::array();
  for (const auto& planned : outcome.plan.grasps) grasps.push_back(plannedGraspJson(planned, outcome.hand));
  outcome.json = {{"mesh", source},
                  {"mu", request.mu},
                  {"seed", request.seed},
                  {"hand", outcome.hand.description().name},
                  {"com", vec(centre_of_gravity)},
                  {"statistics",
                   {{"concave_corners", s.concave_corners},
                    {"accessible_corners", s.accessible_corners},
                    {"triplets", s.triplets},
                    {"star_starts", s.star_starts},
                    {"pinch_starts", s.pinch_starts},
                    {"star_candidates", s.star_candidates},
                    {"force_closure", s.force_closure},
                    {"duplicates", s.duplicates},
                    {"hand_placed", s.hand_placed},
                    {"family_members", s.family_members},
                    {"refined", s.refined}}},
                  {"grasps", grasps}};
  if (planning.support_z) outcome.json["support_z"] = *planning.support_z;
  if (!no_grasps.empty()) outcome.json["no_grasps_reason"] = no_grasps;
  if (request.scene) outcome.json["scene"] = request.scene->source;
  return outcome;
}

nlohmann::json plannedGraspJson(const grasping::PlannedGrasp& planned, const modeling::HandModel& hand) {
  nlohmann::json json = grasping::graspToJson(planned.grasp);
  json["type"] = grasping::toString(planned.type);
  json["epsilon"] = planned.quality.epsilon;
  if (planned.irregularity) json["w"] = *planned.irregularity;
  json["palm_pose"] = poseRows(planned.hand.world_T_palm);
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
    nlohmann::json fingertip{{"finger", hand.finger(k).name}, {"centre", vec(seat.centre)}, {"contacts", contacts}};
    if (k < planned.regions.size()) {
      nlohmann::json region = nlohmann::json::array();
      for (const grasping::FingertipSeat& place : planned.regions[k]) region.push_back(vec(place.contacts.front().position));
      fingertip["region"] = region;
    }
    fingertips.push_back(std::move(fingertip));
  }
  json["joints"] = joints;
  json["fingertips"] = fingertips;
  json["min_clearance"] = planned.hand.min_clearance;
  return json;
}

}  // namespace srps::app
