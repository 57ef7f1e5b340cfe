#pragma once

#include "grasping/evaluation/contact.hpp"
#include "grasping/evaluation/grasp_quality.hpp"
#include "grasping/evaluation/star_equilibrium.hpp"
#include "grasping/planning/fingertip_seat.hpp"
#include "grasping/planning/palm_placement.hpp"
#include "grasping/planning/star_family.hpp"
#include "grasping/planning/star_search.hpp"
#include "modeling/geometry/fingertip_contact.hpp"
#include "modeling/geometry/mesh_topology.hpp"
#include "modeling/geometry/sharp_edges.hpp"
#include "modeling/robots/hand_model.hpp"
#include "modeling/world/collision_world.hpp"

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace srps::grasping {

// §4's three kinds: every fingertip in a concave corner (Algorithm 1), none (the grasp star,
// Algorithm 2), or a star started from a corner.
enum class GraspType { form, force, mixed };
const char* toString(GraspType type);

struct PlannedGrasp {
  GraspType type = GraspType::force;
  Grasp grasp;                       // every contact of every fingertip, the centre of gravity, C
  std::vector<FingertipSeat> seats;  // finger k rests in seats[k]
  GraspQuality quality;              // L1 wrench space of the grasp's contacts
  // ε of the same contacts without friction (evaluateFormClosure): > 0 exactly when the grasp is
  // form closure. Every grasp typed `form` has it; a corner triplet without it is typed `force`
  // (it holds by friction alone).
  double form_epsilon = 0.0;
  // Eq. (4) and the cones at grasp.star_centre, for star grasps (force and mixed) of three
  // contacts: the forces through the centre balance within their cones when it holds.
  std::optional<StarEquilibrium> equilibrium;
  HandPlacement hand;
  std::optional<double> irregularity;  // w of eq. (3), for form grasps
  // Force grasps: per finger, the places a step about its seat it may land at instead, alone,
  // with the grasp still force closure (singleMoveRegions); empty for form and mixed grasps.
  std::vector<std::vector<FingertipSeat>> regions;
};

struct GraspPlanningOptions {
  double mu = 0.5;
  std::size_t count = 10;  // grasps to return
  std::uint64_t seed = 1;
  double w_max = 1.0;      // eq. (3) bound of Algorithm 1
  int friction_edges = 8;  // m of the ranking's L1 evaluation
  // Contacts lower than this above the support are excluded (m), fingertips keep
  // star.support_clearance above it.
  double support_exclusion = 0.015;
  // The fingertip's own seat options (tip radius, μ, excluded faces) are filled in from the
  // hand, `mu` and the support; the rest of `star` and `palm` is used as given.
  StarSearchOptions star;
  PalmPlacementOptions palm;
  // Each force grasp the hand takes is refined over its star's family: the member with the best ε
  // that the hand takes too, and that is not a duplicate of another grasp, replaces it. Its
  // duplicate distance is the planner's own.
  bool refine_over_family = true;
  StarFamilyOptions family;
  // Palm placements tried per refinement, best ε first.
  std::size_t max_refinement_placements = 3;
  // A refined grasp comes no nearer another accepted grasp than the grasp it replaces was, unless
  // both stay this far apart (m; fingertipPlacesDistance, either way): better grasps lie in few
  // places, and unchecked the refined grasps crowd there.
  double refinement_separation = 0.02;
  std::vector<bool> untouchable_triangles;  // empty: every face may be touched
  std::optional<double> support_z;
  std::size_t max_corner_seats = 40;  // best-spread accessible corners kept for Algorithm 1
  std::size_t max_triplets = 200;     // Algorithm 1 candidates tried
  std::size_t max_mixed_starts = 20;  // stars started from corners
  std::size_t max_star_starts =
      1600;  // stars started from faces (many are given up after two moves)
  // Two-on-one stars started from faces (StarSearch::pinchStartAtFace) when the others left the
  // grasps short of `count`: a thin object (a banana lying flat) that no 120° star holds.
  std::size_t max_pinch_starts = 1600;
  // Two grasps whose fingertips are all within this distance of each other are one (m).
  double duplicate_distance = 0.005;
  // The memory planning on a mesh may take (bytes; 0: what the process may still allocate,
  // modeling::availableMemoryBytes). planGraspsOnWorldMesh refuses a mesh that needs more
  // (planningBytes) before it builds anything for it.
  std::uint64_t memory_limit_bytes = 0;
};

struct GraspPlanStatistics {
  std::size_t concave_corners = 0;
  std::size_t accessible_corners = 0;
  std::size_t triplets = 0;
  std::size_t star_starts = 0;
  std::size_t pinch_starts = 0;     // of star_starts, two-on-one starts
  std::size_t star_candidates = 0;  // stars whose arms all reached their cones
  std::size_t force_closure = 0;    // candidates with force closure
  std::size_t duplicates = 0;
  std::size_t hand_placed = 0;
  std::size_t form_relabelled =
      0;  // corner triplets typed `force`: no form closure without friction
  std::size_t star_equilibria =
      0;  // star grasps whose forces balance through their star centre (eq. 4)
  std::size_t family_members = 0;   // family members of accepted force grasps, evaluated
  std::size_t refined = 0;          // accepted grasps replaced by a better member of their family
  double seconds = 0.0;             // wall time of the whole plan
  double corner_seconds = 0.0;      // finding and seating the concave corners
  double star_seconds = 0.0;        // annealing grasp stars
  double evaluation_seconds = 0.0;  // ε of the candidates
  double placement_seconds = 0.0;   // palm placement and finger IK
  // Refining accepted grasps: their families, the members' ε and placement (the last two are in
  // evaluation_seconds and placement_seconds as well).
  double refinement_seconds = 0.0;
  double region_seconds = 0.0;  // the returned force grasps' regions
};

struct GraspPlan {
  std::vector<PlannedGrasp> grasps;  // best ε first
  GraspPlanStatistics statistics;
};

// What is planned on: the object's surface (in the world frame, metres), its centre of gravity,
// the hand and everything the hand must stay clear of (`world` holds the object as body
// `object_body`, the support and obstacles).
struct GraspPlanningProblem {
  const modeling::ContactSurface& object;
  Eigen::Vector3d centre_of_gravity = Eigen::Vector3d::Zero();
  const modeling::HandModel& hand;
  const modeling::CollisionWorld& world;
  std::size_t object_body = 0;
};

// The star search's options as planGrasps sets them for `problem`: options.star with the hand's
// tip radius, μ, the untouchable faces and the support filled in, the span capped by the hand's.
StarSearchOptions starSearchOptions(const GraspPlanningProblem& problem,
                                    const GraspPlanningOptions& options);

// The sharp edges criterion c) keeps contacts away from, as planGrasps builds them.
modeling::SharpEdges sharpEdgesFor(const modeling::Mesh& mesh,
                                   const modeling::MeshTopology& topology,
                                   const StarSearchOptions& star_options);

// Per face, the weight planGrasps picks it with as a star's start: its area when it is touchable
// and rises above the support's exclusion, 0 otherwise.
std::vector<double> starStartWeights(const modeling::Mesh& mesh,
                                     const StarSearchOptions& star_options);

// §4: Algorithm 1 on the accessible concave corners first, then grasp stars from corners (mixed)
// and from faces, each candidate with force closure placed by the hand; the first `count` that
// the hand can take, ranked by ε. Deterministic for a given seed.
GraspPlan planGrasps(const GraspPlanningProblem& problem, const GraspPlanningOptions& options);

}  // namespace srps::grasping
