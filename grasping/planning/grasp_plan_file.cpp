#include "grasping/planning/grasp_plan_file.hpp"

#include "grasping/evaluation/grasp_file.hpp"

namespace srps::grasping {
namespace {

nlohmann::json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

nlohmann::json poseRows(const Eigen::Isometry3d& pose) {
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < 4; ++r) rows.push_back({pose(r, 0), pose(r, 1), pose(r, 2), pose(r, 3)});
  return rows;
}

}  // namespace

nlohmann::json starEquilibriumJson(const StarEquilibrium& equilibrium) {
  return {{"holds", equilibrium.holds()},
          {"balanced", equilibrium.balanced},
          {"within_friction_cones", equilibrium.within_friction_cones},
          {"coplanar", equilibrium.coplanar},
          {"balance_terms", equilibrium.balance_terms},
          {"cone_angles", equilibrium.cone_angles},
          {"cone_limits", equilibrium.cone_limits}};
}

nlohmann::json plannedGraspJson(const PlannedGrasp& planned, const modeling::HandModel& hand) {
  nlohmann::json json = graspToJson(planned.grasp);
  json["type"] = toString(planned.type);
  json["epsilon"] = planned.quality.epsilon;
  json["form_epsilon"] = planned.form_epsilon;
  if (planned.equilibrium) json["equilibrium"] = starEquilibriumJson(*planned.equilibrium);
  if (planned.irregularity) json["w"] = *planned.irregularity;
  json["palm_pose"] = poseRows(planned.hand.world_T_palm);
  nlohmann::json joints = nlohmann::json::array();
  nlohmann::json fingertips = nlohmann::json::array();
  std::size_t first_contact = 0;
  for (std::size_t k = 0; k < planned.seats.size(); ++k) {
    const modeling::FingerJoints& q = planned.hand.configuration.fingers[k];
    for (int j = 0; j < 4; ++j) joints.push_back(q[j]);
    const FingertipSeat& seat = planned.seats[k];
    nlohmann::json contacts = nlohmann::json::array();
    for (std::size_t c = 0; c < seat.contacts.size(); ++c) contacts.push_back(first_contact + c);
    first_contact += seat.contacts.size();
    nlohmann::json fingertip{
        {"finger", hand.finger(k).name}, {"centre", vec(seat.centre)}, {"contacts", contacts}};
    if (k < planned.regions.size()) {
      nlohmann::json region = nlohmann::json::array();
      for (const FingertipSeat& place : planned.regions[k])
        region.push_back(vec(place.contacts.front().position));
      fingertip["region"] = region;
    }
    fingertips.push_back(std::move(fingertip));
  }
  json["joints"] = joints;
  json["fingertips"] = fingertips;
  json["min_clearance"] = planned.hand.min_clearance;
  json["nearest"] = {{"hand_part", planned.hand.nearest_part}, {"body", planned.hand.nearest_body}};
  return json;
}

nlohmann::json graspPlanJson(const GraspPlan& plan, const modeling::HandModel& hand,
                             const Eigen::Vector3d& centre_of_gravity,
                             const GraspPlanSource& source) {
  const GraspPlanStatistics& s = plan.statistics;
  nlohmann::json grasps = nlohmann::json::array();
  for (const PlannedGrasp& planned : plan.grasps) grasps.push_back(plannedGraspJson(planned, hand));
  nlohmann::json json{{"mesh", source.mesh},
                      {"mu", source.mu},
                      {"seed", source.seed},
                      {"hand", hand.description().name},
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
                        {"form_relabelled", s.form_relabelled},
                        {"star_equilibria", s.star_equilibria},
                        {"family_members", s.family_members},
                        {"refined", s.refined}}},
                      {"grasps", grasps}};
  if (source.support_z) json["support_z"] = *source.support_z;
  if (!source.no_grasps_reason.empty()) json["no_grasps_reason"] = source.no_grasps_reason;
  if (!source.scene.empty()) json["scene"] = source.scene;
  return json;
}

}  // namespace srps::grasping
