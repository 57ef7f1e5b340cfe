#include "grasping/planning/star_search.hpp"

#include "grasping/planning/detail/star_centre.hpp"
#include "grasping/planning/detail/unit_vectors.hpp"

#include "modeling/geometry/mesh_measures.hpp"
#include "modeling/geometry/vertex_normals.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

namespace srps::grasping {
namespace {

constexpr double kPi = std::numbers::pi;

Eigen::Vector3d randomUnit(std::mt19937_64& random) {
  std::normal_distribution<double> gauss(0.0, 1.0);
  Eigen::Vector3d v(gauss(random), gauss(random), gauss(random));
  return v.norm() > 1e-12 ? v.normalized() : Eigen::Vector3d::UnitX();
}

// The unit normal of the plane that holds the fingertips' approach directions best (least squares:
// the scatter's least eigenvector), on the side of `side`.
Eigen::Vector3d planeOfApproaches(const std::array<FingertipSeat, 3>& seats,
                                  const Eigen::Vector3d& side) {
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const FingertipSeat& seat : seats) scatter += seat.approach * seat.approach.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(scatter);
  const Eigen::Vector3d normal = eigen.eigenvectors().col(0);
  return normal.dot(side) < 0.0 ? Eigen::Vector3d(-normal) : normal;
}

// The star with arm 0 along `first` and the others 120° on in the plane turned by `roll` about it.
GraspStar starAround(const Eigen::Vector3d& centre, const Eigen::Vector3d& first, double roll) {
  const Eigen::Vector3d arm = first.normalized();
  const Eigen::Vector3d plane_normal = Eigen::AngleAxisd(roll, arm) * anyPerpendicular(arm);
  return regularStar(centre, plane_normal, arm);
}

}  // namespace

// Where an arm leaves the object: the point, its eq. (1) normal and face (none for a fixed first
// arm). Seating the fingertips of the same star starts from them instead of casting again.
struct StarSearch::ArmExit {
  Eigen::Vector3d point;
  Eigen::Vector3d normal;
  int triangle = -1;
};

// One arm's fingertip: placed at the arm's exit, the angle of the arm's push from the seat's
// approach, and the criteria the fingertip alone breaks (an untouchable face, a sharp edge, the
// support).
struct StarSearch::ArmPlacement {
  ArmExit exit;
  FingertipSeat seat;
  double deviation = 0.0;
  int violations = 0;
};

struct StarSearch::Evaluation {
  std::array<ArmExit, 3> exits;
  std::array<FingertipSeat, 3> seats;
  std::array<double, 3> deviation{};  // angle of each arm's force from its seat's approach
  std::array<double, 3> limit{};      // the largest deviation the arm's cone allows
  int violations = 0;  // criteria a), b) (span) and c), the support, untouchable faces
  double cost = 0.0;

  bool inCones() const {
    for (std::size_t i = 0; i < 3; ++i)
      if (deviation[i] > limit[i]) return false;
    return true;
  }
  bool acceptable() const { return violations == 0 && inCones(); }
};

StarSearch::StarSearch(const modeling::ContactSurface& surface,
                       const modeling::SharpEdges& sharp_edges,
                       const Eigen::Vector3d& centre_of_gravity, StarSearchOptions options)
    : surface_(surface),
      sharp_edges_(sharp_edges),
      centre_of_gravity_(centre_of_gravity),
      options_(std::move(options)) {
  const modeling::AlignedBox box = modeling::boundingBox(surface_.mesh());
  size_ = std::max((box.max - box.min).norm(), 1e-9);
}

struct StarSearch::FaceStart {
  Eigen::Vector3d p;
  Eigen::Vector3d outward;
  FingertipSeat seat;  // the fingertip at P
};

std::optional<StarSearch::FaceStart> StarSearch::faceStart(int triangle) const {
  const modeling::Mesh& mesh = surface_.mesh();
  const auto t = static_cast<std::size_t>(triangle);
  if (triangle < 0 || t >= mesh.triangles.size()) return std::nullopt;
  const Eigen::Vector3d area_normal = mesh.areaNormal(t);
  if (!(area_normal.norm() > 0.0)) return std::nullopt;
  const Eigen::Vector3d outward = area_normal.normalized();
  const Eigen::Vector3d p = (mesh.corner(t, 0) + mesh.corner(t, 1) + mesh.corner(t, 2)) / 3.0;
  // Arm 0 ends at P, and the moves that re-aim the arms keep it there: a P nearer a sharp edge
  // than criterion c) allows is given up before any ray is cast. On the drill such faces are 46%
  // of the starts and gave 6% of the stars.
  if (sharp_edges_.anyNearerThan(p, options_.min_edge_distance)) return std::nullopt;
  // So is a P where the fingertip cannot rest (a crevice narrower than the tip, or one it slides
  // out of): on bunny00 such starts were 37% of those cast and gave 12% of the stars.
  std::optional<FingertipSeat> seat =
      seatOnContact(surface_, Contact{p, -outward, options_.seat.mu}, options_.seat, triangle);
  if (!seat) return std::nullopt;
  return FaceStart{p, outward, std::move(*seat)};
}

std::optional<GraspStar> StarSearch::startAtFace(int triangle, double roll) const {
  const std::optional<FaceStart> start = faceStart(triangle);
  if (!start) return std::nullopt;
  const auto hits = surface_.caster().allHits(start->p, -start->outward);
  if (hits.empty()) return std::nullopt;
  // Fig. 2: C between P and the farthest penetration P′ with PC = 2 P′C.
  const Eigen::Vector3d centre = start->p + (2.0 / 3.0) * (hits.back().point - start->p);
  const Eigen::Vector3d first = start->p - centre;
  return bestRoll([&](double r) { return starAround(centre, first, r); }, options_.start_rolls,
                  roll, std::nullopt);
}

std::optional<GraspStar> StarSearch::pinchStartAtFace(int triangle, double roll) const {
  const std::optional<FaceStart> start = faceStart(triangle);
  if (!start) return std::nullopt;
  Eigen::Vector3d inward = -start->outward;
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  if (options_.support_z) {
    // On a support the hand comes from above and squeezes along it: the pinch goes across
    // level, from a P whose normal is within the cone of level (arm 0 then lies in its cone).
    // A pinch along a steeper normal would reach the far wall below the widest section, where
    // the fingertips come down onto the support.
    if (std::abs(inward.z()) > std::sin(options_.cone_fraction * std::atan(options_.seat.mu)))
      return std::nullopt;
    // Arm 0 stays at P: a fingertip there too near the support is given up before a ray is cast.
    if (supportViolations(start->seat) > 0) return std::nullopt;
    inward.z() = 0.0;
    inward.normalize();
  }
  const auto hits = surface_.caster().allHits(start->p, inward);
  const auto near_wall = std::find_if(
      hits.begin(), hits.end(), [](const modeling::RayHit& hit) { return hit.distance > 1e-6; });
  if (near_wall == hits.end()) return std::nullopt;
  const Eigen::Vector3d centre = start->p + 0.25 * (near_wall->point - start->p);
  const Eigen::Vector3d across = near_wall->point - centre;
  if (!(across.norm() > 1e-9)) return std::nullopt;
  const double half = 0.5 * options_.pinch_spread * options_.min_tip_separation;
  const auto pinch = [&](const Eigen::Vector3d& plane_normal) {
    const Eigen::Vector3d sideways = plane_normal.cross(across).normalized();
    GraspStar star;
    star.centre = centre;
    star.directions = {(start->p - centre).normalized(), (across + half * sideways).normalized(),
                       (across - half * sideways).normalized()};
    return star;
  };
  if (options_.support_z) return pinch(up);
  // Only the planes across the object's length let both arms reach the wall: the cheapest of
  // several turns about CP is kept.
  const Eigen::Vector3d axis = across.normalized();
  return bestRoll(
      [&](double r) { return pinch(Eigen::AngleAxisd(r, axis) * anyPerpendicular(axis)); },
      options_.pinch_rolls, roll, std::nullopt);
}

std::optional<GraspStar> StarSearch::startAtSeat(const FingertipSeat& seat, double roll) const {
  const Eigen::Vector3d p = seat.centre + options_.seat.tip_radius * seat.approach;
  const auto hits = surface_.caster().allHits(seat.centre, seat.approach);
  if (hits.size() < 2) return std::nullopt;
  const Eigen::Vector3d centre = p + (2.0 / 3.0) * (hits.back().point - p);
  const Eigen::Vector3d first = seat.centre - centre;
  return bestRoll([&](double r) { return starAround(centre, first, r); }, options_.start_rolls,
                  roll, seat);
}

std::optional<GraspStar> StarSearch::bestRoll(
    const std::function<GraspStar(double)>& star_at, int rolls, double roll,
    const std::optional<FingertipSeat>& fixed_first) const {
  rolls = std::max(1, rolls);
  if (rolls == 1) return star_at(roll);
  // Turning the star by π swaps arms 1 and 2, so the rolls tried are spread over [roll, roll + π).
  // Arm 0 is the same in all of them: it is cast once. A roll already costlier than the best
  // so far is left before its last arm is cast.
  std::optional<GraspStar> best;
  std::optional<Evaluation> first_arm;
  double best_cost = std::numeric_limits<double>::infinity();
  for (int k = 0; k < rolls; ++k) {
    GraspStar star = star_at(roll + kPi * k / rolls);
    if (fixed_first) star.directions[0] = (fixed_first->centre - star.centre).normalized();
    const auto worse = [&](double bound) { return bound >= best_cost; };
    const auto e =
        evaluate(star, fixed_first, false, worse, nullptr, first_arm ? &*first_arm : nullptr);
    if (!e) continue;
    if (!first_arm) {
      first_arm = *e;
      first_arm->exits[1].triangle = first_arm->exits[2].triangle = -1;
    }
    if (e->cost < best_cost) {
      best_cost = e->cost;
      best = std::move(star);
    }
  }
  return best;
}

int StarSearch::supportViolations(const FingertipSeat& seat) const {
  if (!options_.support_z) return 0;
  int violations = 0;
  if (seat.centre.z() - options_.seat.tip_radius < *options_.support_z + options_.support_clearance)
    ++violations;
  for (const Contact& c : seat.contacts)
    if (c.position.z() < *options_.support_z + options_.support_exclusion) ++violations;
  return violations;
}

bool StarSearch::apart(const FingertipSeat& a, const FingertipSeat& b) const {
  const double separation = (a.centre - b.centre).norm();
  return separation >= options_.min_tip_separation && separation <= options_.max_tip_separation;
}

std::optional<StarSearch::ArmPlacement> StarSearch::placeArm(const Eigen::Vector3d& centre,
                                                             const Eigen::Vector3d& direction,
                                                             bool settle,
                                                             const ArmExit* lent) const {
  ArmPlacement arm;
  if (lent) {
    arm.exit = *lent;
  } else {
    const auto hits = surface_.caster().allHits(centre, direction);
    // Inside a closed object every ray crosses the surface an odd number of times.
    if (hits.empty() || hits.size() % 2 == 0) return std::nullopt;
    const modeling::RayHit& last = hits.back();
    arm.exit = {last.point,
                modeling::interpolatedNormal(surface_.mesh(), surface_.cornerNormals(),
                                             last.triangle, last.barycentric),
                last.triangle};
  }
  const Eigen::Vector3d& s = arm.exit.normal;
  const Contact contact{arm.exit.point, -s, options_.seat.mu};
  if (settle) {
    std::optional<FingertipSeat> seat =
        seatOnContact(surface_, contact, options_.seat, arm.exit.triangle);
    if (!seat) return std::nullopt;
    arm.seat = std::move(*seat);
  } else {
    arm.seat = FingertipSeat{arm.exit.point + options_.seat.tip_radius * s, -s, {contact}, -1};
  }
  arm.deviation = angleBetween(-direction, arm.seat.approach);
  if (!options_.seat.touchable(arm.exit.triangle)) ++arm.violations;
  if (sharp_edges_.anyNearerThan(arm.seat.contacts.front().position, options_.min_edge_distance))
    ++arm.violations;
  arm.violations += supportViolations(arm.seat);
  return arm;
}

std::optional<FingertipSeat> StarSearch::seatedArm(const Eigen::Vector3d& centre,
                                                   const Eigen::Vector3d& direction) const {
  const double cone = options_.cone_fraction * std::atan(options_.seat.mu);
  // The cheap placement first, as seated() does: most arms that fail, fail on it.
  const std::optional<ArmPlacement> placed = placeArm(centre, direction, false, nullptr);
  if (!placed || placed->violations > 0 || placed->deviation > cone) return std::nullopt;
  std::optional<ArmPlacement> arm = placeArm(centre, direction, true, &placed->exit);
  if (!arm || arm->violations > 0 || arm->deviation > cone) return std::nullopt;
  return std::move(arm->seat);
}

std::optional<StarSearch::Evaluation> StarSearch::evaluate(
    const GraspStar& star, const std::optional<FingertipSeat>& fixed_first, bool settle,
    const RejectedAt& rejected, const Evaluation* previous, const Evaluation* cast) const {
  Evaluation e;
  const double cone = options_.cone_fraction * std::atan(options_.seat.mu);
  const double offset = (star.centre - centre_of_gravity_).norm() / size_;
  const double gravity = options_.gravity_weight * offset * offset;
  const auto armTerm = [&](std::size_t i) {
    const double outside = std::max(0.0, e.deviation[i] - e.limit[i]);
    return 10.0 * outside * outside + 0.5 * e.deviation[i] * e.deviation[i];
  };
  // A lower bound on the cost as the arms come in: the cost's own sum in its own order with the
  // missing arms' terms as zeros (every term is non-negative and rounding is monotone), the
  // centre-of-gravity term and the violations found so far. A proposal the annealing would reject
  // anyway is dropped before its remaining rays are cast.
  std::array<bool, 3> done{};
  const auto hopeless = [&] {
    if (!rejected) return false;
    double arms = 0.0;
    for (std::size_t i = 0; i < 3; ++i) arms += done[i] ? armTerm(i) : 0.0;
    return rejected(arms + gravity + 1.0 * e.violations);
  };
  // The arm that looks worst from the previous star's seats first (after a re-aiming move its
  // contact stays put), so that the bound rises as early as it can.
  std::array<std::size_t, 3> order{0, 1, 2};
  if (rejected && previous) {
    std::array<double, 3> guess{};
    for (std::size_t i = 0; i < 3; ++i)
      guess[i] = angleBetween(-star.directions[i], previous->seats[i].approach);
    if (fixed_first) guess[0] = std::numeric_limits<double>::infinity();  // cast-free
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t l, std::size_t r) { return guess[l] > guess[r]; });
  }
  for (const std::size_t i : order) {
    if (hopeless()) return std::nullopt;
    if (i == 0 && fixed_first) {
      // A fingertip in a corner pushes along any direction its contacts' cones span; its widest
      // contact normal bounds how far from its approach that reaches.
      e.seats[0] = *fixed_first;
      double spread = 0.0;
      for (const Contact& c : fixed_first->contacts)
        spread = std::max(spread, angleBetween(c.normal, fixed_first->approach));
      e.deviation[0] = angleBetween(star.centre - fixed_first->centre, fixed_first->approach);
      e.limit[0] = spread + cone;
      e.violations += supportViolations(e.seats[0]);
    } else {
      const bool lent = cast && cast->exits[i].triangle >= 0;
      std::optional<ArmPlacement> arm =
          placeArm(star.centre, star.directions[i], settle, lent ? &cast->exits[i] : nullptr);
      if (!arm) return std::nullopt;
      e.exits[i] = arm->exit;
      e.seats[i] = std::move(arm->seat);
      e.deviation[i] = arm->deviation;
      e.limit[i] = cone;
      e.violations += arm->violations;
    }
    // The tip separations (criteria a and b) of this arm against those done.
    for (std::size_t j = 0; j < 3; ++j)
      if (done[j] && !apart(e.seats[i], e.seats[j])) ++e.violations;
    done[i] = true;
  }

  // §4's compensation criteria: a) the accumulated deviation from the normals (outside the cone
  // heavily), b) C near the centre of gravity, c) a regular PQR triangle.
  double cost = 0.0;
  for (std::size_t i = 0; i < 3; ++i) cost += armTerm(i);
  cost += gravity;
  for (std::size_t k = 0; k < 3; ++k) {
    const Eigen::Vector3d& a = e.seats[k].centre;
    const Eigen::Vector3d& b = e.seats[(k + 1) % 3].centre;
    const Eigen::Vector3d& c = e.seats[(k + 2) % 3].centre;
    const double corner = angleBetween(b - a, c - a) - kPi / 3.0;
    cost += options_.regularity_weight * corner * corner;
  }
  e.cost = cost + 1.0 * e.violations;
  return e;
}

std::optional<GraspStar> StarSearch::recentred(const GraspStar& star, const Evaluation& e) const {
  std::array<Eigen::Vector3d, 3> points, inward;
  for (std::size_t i = 0; i < 3; ++i) {
    points[i] = e.seats[i].contacts.front().position;
    inward[i] = e.seats[i].approach;
  }
  const auto centre =
      centreWithinCones(points, inward, options_.cone_fraction * std::atan(options_.seat.mu));
  if (!centre) return std::nullopt;
  GraspStar moved = star;
  moved.centre = *centre;
  for (std::size_t i = 0; i < 3; ++i) moved.directions[i] = (points[i] - *centre).normalized();
  return moved;
}

std::optional<StarGrasp> StarSearch::seated(const GraspStar& star, bool recentre) const {
  // The cheap placement first: most stars that fail, fail on it, before any fingertip is settled.
  std::optional<Evaluation> e = evaluate(star, std::nullopt, false);
  if (!e) return std::nullopt;
  GraspStar moved = star;
  if (recentre && e->violations == 0 && !e->inCones()) {
    const std::optional<GraspStar> centred = recentred(star, *e);
    if (!centred) return std::nullopt;
    moved = *centred;
    e = evaluate(moved, std::nullopt, false);
    if (!e) return std::nullopt;
  }
  if (!e->acceptable()) return std::nullopt;
  e = evaluate(moved, std::nullopt, true, {}, nullptr, &*e);
  if (!e || !e->acceptable()) return std::nullopt;
  return StarGrasp{moved, std::move(e->seats), e->cost, 0};
}

std::optional<StarGrasp> StarSearch::anneal(const GraspStar& start, std::mt19937_64& random,
                                            const std::optional<FingertipSeat>& fixed_first) const {
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  GraspStar star = start;
  const auto aimFirst = [&](GraspStar& s) {
    if (fixed_first) s.directions[0] = (fixed_first->centre - s.centre).normalized();
  };
  aimFirst(star);
  std::optional<Evaluation> current = evaluate(star, fixed_first, false);
  if (!current) return std::nullopt;
  double temperature = options_.initial_temperature;

  for (int iteration = 0; iteration <= options_.iterations; ++iteration) {
    if (current->acceptable()) {
      // Seat the fingertips for real; a star whose seats fail the criteria anneals on.
      std::optional<Evaluation> seated = evaluate(star, fixed_first, true, {}, nullptr, &*current);
      if (seated && seated->acceptable())
        return StarGrasp{star, std::move(seated->seats), seated->cost, iteration};
      if (!seated) break;
      current = std::move(seated);
    }
    if (iteration == options_.iterations) break;
    if (iteration >= options_.hopeless_after && current->violations > 0) break;
    GraspStar proposal = star;
    // Arms re-aimed at the present contacts after C moves, so that the contacts stay put while
    // the angles of the star change.
    const auto reaim = [&](GraspStar& s) {
      for (std::size_t i = 0; i < 3; ++i) {
        const Eigen::Vector3d to = current->seats[i].contacts.front().position - s.centre;
        if (to.norm() > 1e-12) s.directions[i] = to.normalized();
      }
    };
    const double move = uniform(random);
    if (move < 0.35) {
      // Compensation a): towards the point nearest every contact's force line (the line through
      // the fingertip centre along its approach), where all three arms would follow the normals.
      Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
      Eigen::Vector3d b = Eigen::Vector3d::Zero();
      for (const FingertipSeat& seat : current->seats) {
        const Eigen::Matrix3d projector =
            Eigen::Matrix3d::Identity() - seat.approach * seat.approach.transpose();
        a += projector;
        b += projector * seat.centre;
      }
      if (std::abs(a.determinant()) < 1e-9) continue;
      const Eigen::Vector3d target = a.ldlt().solve(b);
      proposal.centre += (0.3 + 0.7 * uniform(random)) * (target - star.centre);
      reaim(proposal);
    } else if (move < 0.5) {
      // Compensation b): centre-of-gravity tropism.
      proposal.centre += (0.1 + 0.4 * uniform(random)) * (centre_of_gravity_ - star.centre);
      reaim(proposal);
    } else if (move < 0.6) {
      // Compensation c): the arms back to 120° in their mean plane, arm 0 kept.
      const std::optional<Eigen::Vector3d> normal = meanPlaneNormal(star);
      if (!normal) continue;
      proposal = regularStar(star.centre, *normal, star.directions[0]);
    } else if (move < 0.9) {
      // Compensation a) by turning (§4: "the star can be rotated"): about C towards the plane that
      // holds the contact normals best (a cylinder's cross-section), where the arms can follow all
      // three normals at once.
      const std::optional<Eigen::Vector3d> normal = meanPlaneNormal(star);
      if (!normal) continue;
      const Eigen::Quaterniond full =
          Eigen::Quaterniond::FromTwoVectors(*normal, planeOfApproaches(current->seats, *normal));
      const Eigen::Quaterniond turn =
          Eigen::Quaterniond::Identity().slerp(0.5 + 0.5 * uniform(random), full);
      for (auto& d : proposal.directions) d = (turn * d).normalized();
    } else {
      // Random moves: shift C, turn the whole star, bend one arm.
      const double heat = temperature / options_.initial_temperature + 0.2;
      proposal.centre +=
          0.03 * size_ * heat * Eigen::Vector3d(gauss(random), gauss(random), gauss(random));
      const Eigen::AngleAxisd turn(0.15 * heat * gauss(random), randomUnit(random));
      for (auto& d : proposal.directions) d = turn * d;
      const auto arm = static_cast<std::size_t>(std::min(2, static_cast<int>(3 * uniform(random))));
      proposal.directions[arm] =
          (Eigen::AngleAxisd(0.1 * heat * gauss(random), randomUnit(random)) *
           proposal.directions[arm])
              .normalized();
    }
    aimFirst(proposal);
    temperature *= options_.cooling;
    // Metropolis: a proposal no cheaper than the current star is taken with probability
    // exp(−change / T), the uniform number drawn once the proposal is known to be no cheaper. From
    // a lower bound on its cost it can be known to fail before all its arms are cast.
    const double scale = std::max(temperature, 1e-12);
    std::optional<double> draw;
    const auto reject = [&](double cost_bound) {
      if (cost_bound < current->cost) return false;
      if (!draw) draw = uniform(random);
      return !(*draw < std::exp(-(cost_bound - current->cost) / scale));
    };
    std::optional<Evaluation> next = evaluate(proposal, fixed_first, false, reject, &*current);
    if (!next) continue;
    const double change = next->cost - current->cost;
    if (change >= 0.0 && !draw) draw = uniform(random);
    if (change < 0.0 || *draw < std::exp(-change / scale)) {
      star = proposal;
      current = std::move(next);
    }
  }
  return std::nullopt;
}

}  // namespace srps::grasping
