#pragma once

#include "grasping/planning/grasp_planner.hpp"
#include "modeling/robots/hand_model.hpp"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>

namespace srps::grasping {

// What a grasps file says about where its plan came from.
struct GraspPlanSource {
  std::string mesh;  // the mesh (or scene object) planned on
  double mu = 0.5;
  std::uint64_t seed = 1;
  std::optional<double> support_z;  // as planned with
  std::string scene;                // the scene file, if any
  std::string no_grasps_reason;     // empty when the plan has grasps
};

// Eq. (4)'s check as the grasps file and `srps eval` report it: the verdicts and, per contact,
// the balance term, the angle to the normal and its limit.
nlohmann::json starEquilibriumJson(const StarEquilibrium& equilibrium);

// One planned grasp as the grasps file holds it: the grasp file of DESIGN.md (contacts, com,
// star_centre) with the grasp's type, ε, the frictionless ε (form_epsilon), eq. (4)'s check (star
// grasps), w (form grasps), the palm pose (4×4, world_T_palm), the 12 finger joints (rad, finger by
// finger), each fingertip's centre and contacts (and, for force grasps, its region), and the hand's
// measured least clearance with the part and body that come that near.
nlohmann::json plannedGraspJson(const PlannedGrasp& planned, const modeling::HandModel& hand);

// The grasps file of `srps plan` and `srps pipeline`: the source, the hand, the centre of gravity,
// the planner's statistics and the grasps, best first. Only what the inputs and the seed
// determine (no timings), so that the same call writes the same bytes; readGraspFile reads a
// grasp of it back.
nlohmann::json graspPlanJson(const GraspPlan& plan, const modeling::HandModel& hand,
                             const Eigen::Vector3d& centre_of_gravity,
                             const GraspPlanSource& source);

}  // namespace srps::grasping
