#include "grasping/planning/grasp_planner.hpp"

#include "grasping/evaluation/grasp_evaluator.hpp"
#include "grasping/planning/detail/contact_regions.hpp"
#include "grasping/planning/detail/corner_triplets.hpp"
#include "grasping/planning/detail/star_centre.hpp"
#include "modeling/geometry/concave_corners.hpp"
#include "modeling/geometry/mesh_topology.hpp"
#include "modeling/geometry/sharp_edges.hpp"
#include "modeling/geometry/vertex_normals.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <random>

namespace srps::grasping {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// The planner's bookkeeping of accepted grasps.
class Collector {
 public:
  Collector(const GraspPlanningProblem& problem, const GraspPlanningOptions& options,
            GraspPlanStatistics& statistics)
      : problem_(problem), options_(options), statistics_(statistics) {}

  bool full() const { return grasps_.size() >= options_.count; }

  // Evaluates, deduplicates and places one candidate; true when it was accepted.
  bool offer(GraspType type, const std::vector<FingertipSeat>& seats,
             std::optional<Eigen::Vector3d> star_centre, std::optional<double> irregularity) {
    Evaluated e = evaluate(seats, star_centre);
    if (!e.quality.force_closure) return false;
    ++statistics_.force_closure;
    return accept(type, seats, std::move(e), irregularity, false);
  }

  // The last grasp accepted, a star's, refined over the star's family: its moved stars and, from
  // its contact regions, every fingertip moved alone and the best of those moves together, each
  // evaluated; the best that replaceLast takes (up to max_refinement_placements tried) in its
  // place. The regions' other choices are not evaluated: hundreds of them would cost more than the
  // rest of the plan, and the moves that each raise ε most are the likeliest to raise it together.
  void refineLast(const StarSearch& search, const StarGrasp& found) {
    const auto refining = Clock::now();
    StarFamilyOptions family_options = options_.family;
    family_options.duplicate_distance = options_.duplicate_distance;
    family_options.region_steps = 0;
    struct Member {
      std::vector<FingertipSeat> seats;
      Evaluated evaluated;
    };
    std::vector<Member> members;
    const auto consider = [&](std::vector<FingertipSeat> member_seats,
                              const Eigen::Vector3d& star_centre) {
      Evaluated evaluated = evaluate(member_seats, star_centre);
      ++statistics_.family_members;
      if (!evaluated.quality.force_closure) return -1.0;
      const double epsilon = evaluated.quality.epsilon;
      members.push_back({std::move(member_seats), std::move(evaluated)});
      return epsilon;
    };
    for (const StarGrasp& member : starFamily(search, found, family_options))
      consider({member.seats.begin(), member.seats.end()}, member.star.centre);
    if (options_.family.region_steps > 0) {
      const ContactRegions regions = contactRegions(
          search, found,
          {options_.family.step, options_.family.region_steps, options_.duplicate_distance});
      const double found_epsilon = grasps_.back().quality.epsilon;
      std::array<std::size_t, 3> best{};  // per arm, the place whose move alone gives the best ε
      std::array<double, 3> best_epsilon{found_epsilon, found_epsilon, found_epsilon};
      for (const SingleMove& move : singleMoves(regions, found.seats, search)) {
        std::vector<FingertipSeat> moved{found.seats.begin(), found.seats.end()};
        moved[move.arm] = regions.places[move.arm][move.place];
        const double epsilon = consider(std::move(moved), found.star.centre);
        if (epsilon > best_epsilon[move.arm])
          best_epsilon[move.arm] = epsilon, best[move.arm] = move.place;
      }
      if (std::count_if(best.begin(), best.end(), [](std::size_t p) { return p > 0; }) >= 2) {
        std::vector<FingertipSeat> together;
        for (std::size_t i = 0; i < 3; ++i) together.push_back(regions.places[i][best[i]]);
        if (search.apart(together[0], together[1]) && search.apart(together[1], together[2]) &&
            search.apart(together[0], together[2]))
          consider(std::move(together), found.star.centre);
      }
    }
    std::stable_sort(members.begin(), members.end(), [](const Member& l, const Member& r) {
      return l.evaluated.quality.epsilon > r.evaluated.quality.epsilon;
    });
    for (std::size_t i = 0; i < members.size() && i < options_.max_refinement_placements; ++i) {
      if (replaceLast(members[i].seats, std::move(members[i].evaluated))) {
        ++statistics_.refined;
        break;
      }
    }
    statistics_.refinement_seconds += secondsSince(refining);
  }

  std::vector<PlannedGrasp> take() { return std::move(grasps_); }

 private:
  // The candidate's grasp (every contact of every seat) and its ε.
  struct Evaluated {
    Grasp grasp;
    GraspQuality quality;
  };
  Evaluated evaluate(const std::vector<FingertipSeat>& seats,
                     std::optional<Eigen::Vector3d> star_centre) {
    Evaluated e;
    e.grasp.centre_of_mass = problem_.centre_of_gravity;
    e.grasp.star_centre = star_centre;
    for (const FingertipSeat& seat : seats)
      e.grasp.contacts.insert(e.grasp.contacts.end(), seat.contacts.begin(), seat.contacts.end());
    const auto evaluated = Clock::now();
    e.quality = evaluateGrasp(e.grasp, rankingEvaluation(options_.friction_edges));
    statistics_.evaluation_seconds += secondsSince(evaluated);
    return e;
  }

  // The last grasp accepted, replaced by a candidate of higher ε the hand takes as well and that is
  // no duplicate of another grasp; true when it was.
  bool replaceLast(const std::vector<FingertipSeat>& seats, Evaluated candidate) {
    if (grasps_.empty() || !candidate.quality.force_closure ||
        !(candidate.quality.epsilon > grasps_.back().quality.epsilon))
      return false;
    const std::vector<FingertipSeat>& replaced = grasps_.back().seats;
    const auto apart = [](const std::vector<FingertipSeat>& a,
                          const std::vector<FingertipSeat>& b) {
      return std::max(fingertipPlacesDistance(a, b), fingertipPlacesDistance(b, a));
    };
    for (auto other = grasps_.begin(); other + 1 != grasps_.end(); ++other)
      if (apart(seats, other->seats) <
          std::min(apart(replaced, other->seats), options_.refinement_separation))
        return false;
    return accept(grasps_.back().type, seats, std::move(candidate), grasps_.back().irregularity,
                  true);
  }

  // A duplicate of an accepted grasp (but the last one, when that is to be replaced).
  bool duplicate(const std::vector<FingertipSeat>& seats, bool except_last) const {
    const auto end = except_last && !grasps_.empty() ? grasps_.end() - 1 : grasps_.end();
    return std::any_of(grasps_.begin(), end, [&](const PlannedGrasp& other) {
      return sameFingertipPlaces(seats, other.seats, options_.duplicate_distance);
    });
  }

  // Deduplicates and places an evaluated force-closure candidate, then adds it (or puts it in the
  // last one's place).
  bool accept(GraspType type, const std::vector<FingertipSeat>& seats, Evaluated candidate,
              std::optional<double> irregularity, bool replace_last) {
    if (duplicate(seats, replace_last)) {
      if (!replace_last) ++statistics_.duplicates;
      return false;
    }
    const auto placed = Clock::now();
    const auto placement =
        placeHand(problem_.hand, problem_.world, problem_.object_body, seats, options_.palm);
    statistics_.placement_seconds += secondsSince(placed);
    if (!placement) return false;
    if (!replace_last) ++statistics_.hand_placed;
    PlannedGrasp planned;
    planned.type = type;
    planned.quality = candidate.quality;
    const GraspQuality frictionless = evaluateFormClosure(candidate.grasp);
    planned.form_epsilon = frictionless.force_closure ? frictionless.epsilon : 0.0;
    if (type == GraspType::form && !frictionless.force_closure) {
      planned.type = GraspType::force;
      ++statistics_.form_relabelled;
    }
    planned.hand = *placement;
    planned.irregularity = irregularity;
    // Contacts and seats in finger order, so that finger k's joints go with seats[k].
    for (const int seat : placement->seat_of_finger)
      planned.seats.push_back(seats[static_cast<std::size_t>(seat)]);
    planned.grasp = std::move(candidate.grasp);
    planned.grasp.contacts.clear();
    for (const FingertipSeat& seat : planned.seats)
      planned.grasp.contacts.insert(planned.grasp.contacts.end(), seat.contacts.begin(),
                                    seat.contacts.end());
    if (replace_last)
      grasps_.back() = std::move(planned);
    else
      grasps_.push_back(std::move(planned));
    return true;
  }

  const GraspPlanningProblem& problem_;
  const GraspPlanningOptions& options_;
  GraspPlanStatistics& statistics_;
  std::vector<PlannedGrasp> grasps_;
};

}  // namespace

StarSearchOptions starSearchOptions(const GraspPlanningProblem& problem,
                                    const GraspPlanningOptions& options) {
  StarSearchOptions star_options = options.star;
  SeatOptions& seat_options = star_options.seat;
  seat_options.tip_radius = problem.hand.tipRadius();
  seat_options.mu = options.mu;
  seat_options.excluded_triangles = options.untouchable_triangles;
  seat_options.excluded_triangles.resize(problem.object.mesh().triangles.size(), false);
  star_options.support_z = options.support_z;
  star_options.support_exclusion = options.support_exclusion;
  star_options.max_tip_separation =
      std::min(star_options.max_tip_separation, fingertipSpan(problem.hand));
  return star_options;
}

modeling::SharpEdges sharpEdgesFor(const modeling::Mesh& mesh,
                                   const modeling::MeshTopology& topology,
                                   const StarSearchOptions& star_options) {
  return modeling::SharpEdges(mesh, topology, modeling::ContactSurface::kDefaultCreaseAngle,
                              2.0 * std::max(star_options.min_edge_distance, 1e-6));
}

std::vector<double> starStartWeights(const modeling::Mesh& mesh,
                                     const StarSearchOptions& star_options) {
  std::vector<double> weights(mesh.triangles.size(), 0.0);
  const std::optional<double>& support_z = star_options.support_z;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const double highest =
        std::max({mesh.corner(t, 0).z(), mesh.corner(t, 1).z(), mesh.corner(t, 2).z()});
    const bool below = support_z && highest < *support_z + star_options.support_exclusion;
    if (star_options.seat.touchable(static_cast<int>(t)) && !below)
      weights[t] = mesh.areaNormal(t).norm();
  }
  return weights;
}

const char* toString(GraspType type) {
  switch (type) {
    case GraspType::form:
      return "form";
    case GraspType::force:
      return "force";
    case GraspType::mixed:
      return "mixed";
  }
  return "unknown";
}

GraspPlan planGrasps(const GraspPlanningProblem& problem, const GraspPlanningOptions& options) {
  const auto started = Clock::now();
  GraspPlan plan;
  GraspPlanStatistics& statistics = plan.statistics;
  const modeling::Mesh& mesh = problem.object.mesh();

  // The fingertip's seat options, shared by both algorithms.
  const StarSearchOptions star_options = starSearchOptions(problem, options);
  const SeatOptions& seat_options = star_options.seat;
  // Contacts near the support are excluded point by point (a coarse mesh's side face reaches the
  // table with one corner and rises far above it).
  const auto nearSupport = [&](const FingertipSeat& seat) {
    if (!options.support_z) return false;
    for (const Contact& c : seat.contacts)
      if (c.position.z() < *options.support_z + options.support_exclusion) return true;
    return seat.centre.z() - seat_options.tip_radius <
           *options.support_z + star_options.support_clearance;
  };

  const auto cornered = Clock::now();
  const modeling::MeshTopology topology = modeling::analyzeTopology(mesh);
  const modeling::SharpEdges sharp_edges = sharpEdgesFor(mesh, topology, star_options);
  const StarSearch search(problem.object, sharp_edges, problem.centre_of_gravity, star_options);
  Collector collector(problem, options, statistics);
  std::mt19937_64 random(options.seed);

  // Concave corners accessible to the fingertip, most distinct first; one seat per place.
  const std::vector<modeling::ConcaveCorner> corners =
      modeling::findConcaveCorners(mesh, topology, modeling::areaWeightedVertexNormals(mesh));
  statistics.concave_corners = corners.size();
  std::vector<FingertipSeat> seats;
  // Corners closer together than a fraction of the fingertip seat it in the same place: try one.
  std::vector<Eigen::Vector3d> tried;
  const double same_place = 0.25 * seat_options.tip_radius;
  for (const modeling::ConcaveCorner& corner : corners) {
    if (std::any_of(tried.begin(), tried.end(), [&](const Eigen::Vector3d& p) {
          return (p - corner.position).norm() < same_place;
        }))
      continue;
    tried.push_back(corner.position);
    auto seat = seatInCorner(problem.object, corner, seat_options);
    if (!seat) continue;
    if (nearSupport(*seat)) continue;
    const bool repeated = std::any_of(seats.begin(), seats.end(), [&](const FingertipSeat& s) {
      return (s.centre - seat->centre).norm() < 0.5 * seat_options.tip_radius;
    });
    if (!repeated) seats.push_back(std::move(*seat));
  }
  statistics.accessible_corners = seats.size();
  std::stable_sort(seats.begin(), seats.end(), [](const FingertipSeat& l, const FingertipSeat& r) {
    return contactSpread(l) > contactSpread(r);
  });
  if (seats.size() > options.max_corner_seats) seats.resize(options.max_corner_seats);
  statistics.corner_seconds = secondsSince(cornered);

  // Algorithm 1: triplets of corners by eq. (3).
  const std::vector<CornerTriplet> triplets =
      cornerTriplets(seats, options.w_max, star_options.min_tip_separation);
  statistics.triplets = triplets.size();
  for (std::size_t i = 0; i < triplets.size() && i < options.max_triplets && !collector.full();
       ++i) {
    const CornerTriplet& triplet = triplets[i];
    collector.offer(GraspType::form,
                    {seats[static_cast<std::size_t>(triplet.seats[0])],
                     seats[static_cast<std::size_t>(triplet.seats[1])],
                     seats[static_cast<std::size_t>(triplet.seats[2])]},
                    std::nullopt, triplet.w);
  }

  std::uniform_real_distribution<double> roll(0.0, 2.0 * std::numbers::pi);
  const auto tryStar = [&](GraspType type, const std::optional<GraspStar>& start,
                           const std::optional<FingertipSeat>& fixed) {
    ++statistics.star_starts;
    if (!start) return;
    const auto annealed = Clock::now();
    const auto found = search.anneal(*start, random, fixed);
    statistics.star_seconds += secondsSince(annealed);
    if (!found) return;
    ++statistics.star_candidates;
    if (!collector.offer(type, {found->seats[0], found->seats[1], found->seats[2]},
                         found->star.centre, std::nullopt))
      return;
    // A force grasp the hand takes, refined over its star's family (a mixed grasp's first arm is
    // held in its corner, which the family's moves do not keep).
    if (type == GraspType::force && options.refine_over_family)
      collector.refineLast(search, *found);
  };

  // Mixed grasps: stars from the corners.
  for (std::size_t i = 0; i < seats.size() && i < options.max_mixed_starts && !collector.full();
       ++i) {
    const double turn = roll(random);
    tryStar(GraspType::mixed, search.startAtSeat(seats[i], turn), seats[i]);
  }

  // Algorithm 2 from faces picked in proportion to their area among the touchable ones.
  const std::vector<double> weights = starStartWeights(mesh, star_options);
  if (std::any_of(weights.begin(), weights.end(), [](double w) { return w > 0.0; })) {
    std::discrete_distribution<int> face(weights.begin(), weights.end());
    for (std::size_t start = 0; start < options.max_star_starts && !collector.full(); ++start) {
      const int triangle = face(random);
      const double turn = roll(random);
      tryStar(GraspType::force, search.startAtFace(triangle, turn), std::nullopt);
    }
    for (std::size_t start = 0; start < options.max_pinch_starts && !collector.full(); ++start) {
      const int triangle = face(random);
      const double turn = roll(random);
      ++statistics.pinch_starts;
      tryStar(GraspType::force, search.pinchStartAtFace(triangle, turn), std::nullopt);
    }
  }

  plan.grasps = collector.take();
  std::stable_sort(plan.grasps.begin(), plan.grasps.end(),
                   [](const PlannedGrasp& l, const PlannedGrasp& r) {
                     return l.quality.epsilon > r.quality.epsilon;
                   });
  const auto regions_started = Clock::now();
  for (PlannedGrasp& planned : plan.grasps) {
    if (planned.type != GraspType::force || !planned.grasp.star_centre || planned.seats.size() != 3)
      continue;
    const std::array<FingertipSeat, 3> seats{planned.seats[0], planned.seats[1], planned.seats[2]};
    const auto moves = singleMoveRegions(
        search, *planned.grasp.star_centre, seats, problem.centre_of_gravity,
        options.friction_edges,
        {options.family.step, options.family.region_steps, options.duplicate_distance});
    planned.regions.assign(moves.begin(), moves.end());
  }
  statistics.region_seconds = secondsSince(regions_started);
  // The search's star centre guided the arms; three forces in equilibrium meet in a point of the
  // contacts' plane inside their triangle, which the search's centre seldom is (the contacts lie on
  // the fingertip spheres, off the arms). Each star grasp of three contacts reports the centre
  // within the friction cones where its forces do balance, when there is one, and eq. (4)'s check
  // at the centre it reports.
  for (PlannedGrasp& planned : plan.grasps) {
    if (!planned.grasp.star_centre) continue;
    const std::vector<Contact>& contacts = planned.grasp.contacts;
    if (contacts.size() == 3) {
      double mu = contacts[0].mu;
      for (const Contact& c : contacts) mu = std::min(mu, c.mu);
      const auto centre = centreWithinCones(
          {contacts[0].position, contacts[1].position, contacts[2].position},
          {contacts[0].normal, contacts[1].normal, contacts[2].normal}, std::atan(mu));
      if (centre) planned.grasp.star_centre = *centre;
    }
    planned.equilibrium = checkStarEquilibrium(planned.grasp);
    if (planned.equilibrium && planned.equilibrium->holds()) ++statistics.star_equilibria;
  }
  statistics.seconds = secondsSince(started);
  return plan;
}

}  // namespace srps::grasping
