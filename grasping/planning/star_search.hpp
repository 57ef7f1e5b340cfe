#pragma once

#include "grasping/planning/fingertip_seat.hpp"
#include "grasping/planning/grasp_star.hpp"
#include "modeling/geometry/fingertip_contact.hpp"
#include "modeling/geometry/sharp_edges.hpp"

#include <Eigen/Core>

#include <array>
#include <functional>
#include <limits>
#include <optional>
#include <random>
#include <vector>

namespace srps::grasping {

// Algorithm 2 of §4 with its criteria.
struct StarSearchOptions {
  SeatOptions seat;
  // Each arm CP, CQ, CR must lie within this fraction of the friction cone's half-angle atan μ
  // around its contact's normal: the margin keeps the grasp in closure when the contact slips a
  // little.
  double cone_fraction = 0.85;
  // a) fingertip centres at least this far apart (m); they are spheres of the tip radius.
  double min_tip_separation = 0.03;
  // b) ... and at most this far: the hand's fingertip span (fingertipSpan); +∞ leaves it to the
  // palm placement.
  double max_tip_separation = std::numeric_limits<double>::infinity();
  // c) contacts at least this far from a crease, a boundary or a non-manifold edge (m).
  double min_edge_distance = 0.004;
  // The supporting plane z = support_z, if any: contacts keep `support_exclusion` above it (§4:
  // "elements ... too close to a supporting surface" are excluded), fingertips
  // `support_clearance`.
  std::optional<double> support_z;
  double support_exclusion = 0.015;
  double support_clearance = 0.005;
  // Simulated annealing: moves tried, the initial temperature (in units of the cost) and its
  // cooling factor per move.
  int iterations = 60;
  double initial_temperature = 0.05;
  double cooling = 0.93;
  // A start that still violates a criterion after this many moves is given up: few recover (a
  // fingertip 4 mm from a crease, or two of them too close, stay so under moves this small), and
  // new starts find stars sooner. Arms outside their cones are left to anneal: on a box those
  // stars are the ones the hand can take. Measured on bunny00 and the YCB meshes.
  int hopeless_after = 2;
  // Rolls of the start's plane about CP tried before annealing, the cheapest kept (arm 0 is
  // cast once, the others once per roll). Three found 17-47% more stars per second than one on
  // bunny00, the banana, the cracker box and the mustard bottle (as many on the drill and the soup
  // can), but on the cracker box those stars are less often ones the hand can take: the planner's
  // time to ten grasps rose from 240 to 310 ms. So one by default.
  int start_rolls = 1;
  // Separation of a pinch start's two arms at the near wall, in units of min_tip_separation.
  double pinch_spread = 1.1;
  // Turns of a pinch start's plane tried, the cheapest kept.
  int pinch_rolls = 6;
  // Weights of the compensation criteria in the cost: b) distance of C from the centre of
  // gravity (relative to the object's size), c) irregularity of the PQR triangle.
  double gravity_weight = 0.2;
  double regularity_weight = 0.05;
};

// A star whose arms all lie in their friction cones, seated fingertips at its tips.
struct StarGrasp {
  GraspStar star;
  std::array<FingertipSeat, 3> seats;
  double cost =
      0.0;  // the search's cost of it; 0 for a contact region's choice, which no search ranked
  int iterations = 0;  // moves it took
};

// The search over one object: its surface, centre of gravity and sharp edges, built once.
class StarSearch {
 public:
  StarSearch(const modeling::ContactSurface& surface, const modeling::SharpEdges& sharp_edges,
             const Eigen::Vector3d& centre_of_gravity, StarSearchOptions options);

  // Fig. 2 start: a ray from the centre P of `triangle` along its inward normal to the farthest
  // penetration P′, C on it with PC = 2 P′C, the other two arms at 120° in a plane turned by
  // `roll` about CP, or the cheapest of `start_rolls` turns from `roll` on. nullopt when the ray
  // does not pass through the object, when P is nearer a sharp edge than criterion c) allows, or
  // when a fingertip cannot be seated at P.
  std::optional<GraspStar> startAtFace(int triangle, double roll) const;
  // A two-on-one start for objects thinner than the star is wide (a banana lying flat): arm 0 at
  // P as above, C a quarter of the way to the near wall P′, the other two arms across to that
  // wall on either side of P′, `pinch_spread` times the fingertip separation apart, in the
  // cheapest of `pinch_rolls` planes turned from `roll` about CP. The 120° star cannot hold such
  // an object: two of its arms would meet the far wall 60° from its normal. On a support the
  // pinch goes level, in the support's plane, from a P whose normal lies within the cone of it.
  std::optional<GraspStar> pinchStartAtFace(int triangle, double roll) const;
  // The same from a concave corner's fingertip seat (a mixed grasp): P is the seat's centre.
  std::optional<GraspStar> startAtSeat(const FingertipSeat& seat, double roll) const;

  // Anneals the star until all three arms are in their cones and the criteria hold, or the moves
  // run out. With `fixed_first`, arm 0 ends in that seat whatever C does (a mixed grasp).
  std::optional<StarGrasp> anneal(
      const GraspStar& start, std::mt19937_64& random,
      const std::optional<FingertipSeat>& fixed_first = std::nullopt) const;

  // The star's fingertips seated for real, when its arms are in their cones and the criteria hold.
  // With `recentre`, a star whose arms leave their cones while the criteria hold is first moved
  // to where the cones of the contacts it makes meet (centreWithinCones), its arms re-aimed at
  // those contacts; the grasp returned is that star's.
  std::optional<StarGrasp> seated(const GraspStar& star, bool recentre = false) const;

  // The fingertip at the end of an arm from `centre` along `direction`, seated, when the arm lies
  // within its cone there and the fingertip meets the criteria that concern it alone (a touchable
  // face, c) and the support); nullopt otherwise.
  std::optional<FingertipSeat> seatedArm(const Eigen::Vector3d& centre,
                                         const Eigen::Vector3d& direction) const;
  // Whether two fingertips are as far apart as criteria a) and b) want.
  bool apart(const FingertipSeat& a, const FingertipSeat& b) const;

  const StarSearchOptions& options() const { return options_; }
  double objectSize() const { return size_; }

 private:
  struct ArmExit;
  struct ArmPlacement;
  struct Evaluation;
  // The face's centre P and outward normal when a start there can be made (criterion c and a
  // fingertip seated at P), and the ray's crossings of the object along the inward normal.
  struct FaceStart;
  std::optional<FaceStart> faceStart(int triangle) const;
  // The cheapest of `rolls` stars `star_at(roll + kπ / rolls)`, arm 0 aimed at the fixed seat if
  // any.
  std::optional<GraspStar> bestRoll(const std::function<GraspStar(double)>& star_at, int rolls,
                                    double roll,
                                    const std::optional<FingertipSeat>& fixed_first) const;
  // With `settle`, each fingertip is seated on the facets (seatOnContact); without, it is placed
  // one radius out along the eq. (1) normal at the arm's exit, which is what the annealing moves
  // need and a fraction of the cost.
  // `rejected`, given a lower bound on the cost, says the caller would turn the star down at that
  // cost already; the evaluation then stops with nullopt. `previous`, the evaluation of the star
  // this one was proposed from, only decides which arm is cast first. `cast`, an evaluation of the
  // same star, lends its arms' exits instead of casting them again.
  using RejectedAt = std::function<bool(double)>;
  std::optional<Evaluation> evaluate(const GraspStar& star,
                                     const std::optional<FingertipSeat>& fixed_first, bool settle,
                                     const RejectedAt& rejected = {},
                                     const Evaluation* previous = nullptr,
                                     const Evaluation* cast = nullptr) const;

  // One arm's fingertip at its exit (cast, or `lent` by an evaluation of the same arm), settled
  // with `settle`; nullopt when the ray misses or the fingertip cannot rest there.
  std::optional<ArmPlacement> placeArm(const Eigen::Vector3d& centre,
                                       const Eigen::Vector3d& direction, bool settle,
                                       const ArmExit* lent) const;
  // The support's criteria broken by one fingertip: too low, or touching too near the support.
  int supportViolations(const FingertipSeat& seat) const;

  // The star moved to where the cones of the contacts `e` found for it meet, its arms re-aimed at
  // those contacts: §4's compensation by moving C, in one step.
  std::optional<GraspStar> recentred(const GraspStar& star, const Evaluation& e) const;

  const modeling::ContactSurface& surface_;
  const modeling::SharpEdges& sharp_edges_;
  Eigen::Vector3d centre_of_gravity_;
  StarSearchOptions options_;
  double size_ = 1.0;
};

}  // namespace srps::grasping
