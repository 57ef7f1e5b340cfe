#include "apps/srps/grasp_planning_job.hpp"

#include "apps/srps/json_output.hpp"
#include "grasping/planning/grasp_plan_file.hpp"
#include "grasping/planning/scene_grasp_planning.hpp"
#include "modeling/robots/built_in_hand.hpp"
#include "modeling/robots/hand_description.hpp"

#include <iostream>
#include <stdexcept>

namespace srps::app {
namespace {

modeling::HandModel handOf(const GraspPlanRequest& request) {
  return request.hand_file.empty() ? modeling::builtInHand()
                                   : modeling::loadHandModel(request.hand_file);
}

}  // namespace

GraspPlanOutcome planGraspsOnMesh(modeling::Mesh mesh, const std::string& source,
                                  const GraspPlanRequest& request) {
  GraspPlanOutcome outcome{handOf(request), nullptr, {}, {}};
  grasping::GraspPlanningOptions planning;
  planning.mu = request.mu;
  planning.count = request.count;
  planning.seed = request.seed;
  planning.support_z = request.support_z;
  grasping::GraspSurroundings surroundings;
  surroundings.scene = request.scene;
  surroundings.object = request.object;
  grasping::MeshGraspPlan planned =
      grasping::planGraspsOnWorldMesh(std::move(mesh), source, outcome.hand, planning, surroundings,
                                      modeling::HoleFillingOptions{});
  planning = planned.options;
  if (!planned.filled_holes.empty()) {
    std::cerr << "srps: warning: " << source << ": closed " << planned.filled_holes.size()
              << (planned.filled_holes.size() == 1 ? " hole" : " holes")
              << " before planning (no fingertip is placed on the patches):";
    for (std::size_t i = 0; i < planned.filled_holes.size(); ++i) {
      const modeling::FilledHole& hole = planned.filled_holes[i];
      std::cerr << (i ? ";" : "") << " at vertex " << hole.first_vertex << ", "
                << hole.boundary_edges << " edges, perimeter " << hole.perimeter << " m";
    }
    std::cerr << "\n";
  }
  // An object that reaches well below its table is likelier on a wrong --support-z than rough
  // at its bottom (a carved model dips a fraction of a voxel): the contacts' exclusion band above
  // the support then sits elsewhere than meant. Warned once it moves the band by a tenth.
  const double sunk = planned.depth_below_support;
  if (sunk > 0.1 * planning.support_exclusion)
    std::cerr << "srps: warning: " << source << " reaches " << 1000.0 * sunk
              << " mm below the support plane z = " << *planning.support_z
              << " (its lowest point is at z = " << *planning.support_z - sunk << ")\n";
  const std::string& no_grasps = planned.no_grasps_reason;
  if (!no_grasps.empty()) std::cerr << "srps: no grasps: " << no_grasps << "\n";
  outcome.surface = std::move(planned.surface);
  outcome.plan = std::move(planned.plan);
  const Eigen::Vector3d centre_of_gravity = planned.centre_of_gravity;

  const grasping::GraspPlanStatistics& s = outcome.plan.statistics;
  std::cerr << "srps: " << outcome.plan.grasps.size() << " grasps in " << s.seconds << " s ("
            << s.concave_corners << " concave corners, " << s.accessible_corners << " accessible, "
            << s.triplets << " triplets, " << s.star_starts << " star starts, " << s.star_candidates
            << " stars in their cones, " << s.force_closure << " force closure, " << s.hand_placed
            << " placed, " << s.refined << " refined over " << s.family_members
            << " family members; seconds: corners " << s.corner_seconds << ", stars "
            << s.star_seconds << ", evaluation " << s.evaluation_seconds << ", placement "
            << s.placement_seconds << ", refinement " << s.refinement_seconds << ", regions "
            << s.region_seconds << ")\n";
  grasping::GraspPlanSource source_info;
  source_info.mesh = source;
  source_info.mu = request.mu;
  source_info.seed = request.seed;
  source_info.support_z = planning.support_z;
  source_info.no_grasps_reason = no_grasps;
  if (request.scene) source_info.scene = request.scene->source;
  outcome.json =
      grasping::graspPlanJson(outcome.plan, outcome.hand, centre_of_gravity, source_info);
  return outcome;
}

}  // namespace srps::app
