#include "grasping/planning/palm_placement.hpp"

#include "grasping/planning/detail/unit_vectors.hpp"
#include "modeling/world/shape_distance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>

namespace srps::grasping {
namespace {

using modeling::HandBodies;
using modeling::HandConfiguration;
using modeling::HandModel;

constexpr double kPi = std::numbers::pi;

struct PoseCandidate {
  Eigen::Isometry3d world_T_palm;
  HandConfiguration configuration;
  std::vector<int> seat_of_finger;
};

// Clearances between parts of different fingers, and between the outer phalanges and the palm
// (the proximal ones start on it). The smallest, or +∞.
double selfClearance(const HandModel& hand, const HandBodies& bodies) {
  double nearest = std::numeric_limits<double>::infinity();
  const std::size_t per_finger = bodies.phalanges.size() / hand.fingerCount();
  std::vector<modeling::Capsule> parts;  // per finger: its phalanges, then its tip as a capsule
  for (std::size_t f = 0; f < hand.fingerCount(); ++f) {
    for (std::size_t k = 0; k < per_finger; ++k)
      parts.push_back(bodies.phalanges[f * per_finger + k].capsule);
    const modeling::Sphere& tip = bodies.fingertips[f].sphere;
    parts.push_back({tip.centre, tip.centre, tip.radius});
  }
  const std::size_t stride = per_finger + 1;
  for (std::size_t i = 0; i < parts.size(); ++i)
    for (std::size_t j = i + 1; j < parts.size(); ++j)
      if (i / stride != j / stride)
        nearest = std::min(nearest, modeling::clearance(parts[i], parts[j]));
  modeling::CollisionWorld palm;
  palm.addBox("palm", bodies.palm);
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (i % stride < 2) continue;  // knuckle + proximal segment and its neighbour start at the palm
    const modeling::Proximity p = palm.proximity(parts[i], 0);
    nearest = std::min(nearest, p.overlapping ? -1.0 : p.distance);
  }
  return nearest;
}

// Whether every part of the hand keeps the minimum clearance: each probe grown by it must not
// overlap anything (a box grown along its axes contains the box's rounded offset, so the test
// is conservative). Overlap tests prune far more of a mesh's hierarchy than distances do.
bool keepsClear(const HandModel& hand, const modeling::CollisionWorld& world,
                std::size_t object_body, const HandBodies& bodies, double clearance) {
  if (selfClearance(hand, bodies) < 0.0) return false;
  const auto clear = [&](modeling::ProbeShape probe, bool skip_object) {
    if (auto* capsule = std::get_if<modeling::Capsule>(&probe)) capsule->radius += clearance;
    if (auto* sphere = std::get_if<modeling::Sphere>(&probe)) sphere->radius += clearance;
    if (auto* box = std::get_if<modeling::OrientedBox>(&probe))
      box->half_extents.array() += clearance;
    for (std::size_t body = 0; body < world.size(); ++body)
      if (!(skip_object && body == object_body) && world.overlaps(probe, body)) return false;
    return true;
  };
  if (!clear(bodies.palm, false)) return false;
  for (const auto& phalanx : bodies.phalanges)
    if (!clear(phalanx.capsule, false)) return false;
  for (const auto& tip : bodies.fingertips)
    if (!clear(tip.sphere, true)) return false;
  return true;
}

// The accumulated capped clearance of the palm and phalanges to every body, as
// CollisionWorld::estimateClearance tells them (exact distances to a large mesh cost
// milliseconds per part).
double estimatedClearance(const modeling::CollisionWorld& world, const HandBodies& bodies,
                          const PalmPlacementOptions& options) {
  double score = 0.0;
  const auto add = [&](const modeling::ProbeShape& probe) {
    for (std::size_t body = 0; body < world.size(); ++body)
      score += world.estimateClearance(probe, body, options.clearance_cap);
  };
  add(bodies.palm);
  for (const auto& phalanx : bodies.phalanges) add(phalanx.capsule);
  return score;
}

// Kinematically feasible palm poses with the approach axis `axis` towards the seats' plane.
void collectPoses(const HandModel& hand, const std::vector<FingertipSeat>& seats,
                  const Eigen::Vector3d& centre, const Eigen::Vector3d& axis,
                  const PalmPlacementOptions& options, std::vector<PoseCandidate>& out) {
  const std::size_t fingers = hand.fingerCount();
  modeling::FingerIkOptions ik = options.ik;
  ik.classify_failures = false;  // only "reached or not" matters here
  std::vector<double> reach(fingers);
  for (std::size_t k = 0; k < fingers; ++k) {
    const auto& lengths = hand.finger(k).lengths;
    reach[k] = lengths[0] + lengths[1] + lengths[2] + lengths[3];
  }
  const Eigen::Vector3d e1 = anyPerpendicular(axis), e2 = axis.cross(e1);
  std::vector<double> seat_angle(seats.size());
  for (std::size_t i = 0; i < seats.size(); ++i) {
    const Eigen::Vector3d r = seats[i].centre - centre;
    seat_angle[i] = std::atan2(r.dot(e2), r.dot(e1));
  }
  std::vector<double> finger_angle(fingers);
  for (std::size_t k = 0; k < fingers; ++k) {
    const Eigen::Vector3d base = hand.finger(k).palm_T_base.translation();
    finger_angle[k] = std::atan2(base.y(), base.x());
  }
  // Both counter-clockwise: the fingers about the palm's z, the seats about the approach axis.
  std::vector<int> seat_order(seats.size()), finger_order(fingers);
  std::iota(seat_order.begin(), seat_order.end(), 0);
  std::iota(finger_order.begin(), finger_order.end(), 0);
  std::sort(seat_order.begin(), seat_order.end(), [&](int a, int b) {
    return seat_angle[static_cast<std::size_t>(a)] < seat_angle[static_cast<std::size_t>(b)];
  });
  std::sort(finger_order.begin(), finger_order.end(), [&](int a, int b) {
    return finger_angle[static_cast<std::size_t>(a)] < finger_angle[static_cast<std::size_t>(b)];
  });

  for (std::size_t shift = 0; shift < fingers; ++shift) {
    std::vector<int> seat_of_finger(fingers);
    double sin_sum = 0.0, cos_sum = 0.0;
    for (std::size_t k = 0; k < fingers; ++k) {
      const int finger = finger_order[k];
      const int seat = seat_order[(k + shift) % fingers];
      seat_of_finger[static_cast<std::size_t>(finger)] = seat;
      const double turn = seat_angle[static_cast<std::size_t>(seat)] -
                          finger_angle[static_cast<std::size_t>(finger)];
      sin_sum += std::sin(turn);
      cos_sum += std::cos(turn);
    }
    const double roll = std::atan2(sin_sum, cos_sum);
    for (const double offset : options.roll_offsets)
      for (const double standoff : options.standoffs) {
        PoseCandidate candidate;
        const double psi = roll + offset;
        Eigen::Matrix3d rotation;
        rotation.col(0) = std::cos(psi) * e1 + std::sin(psi) * e2;
        rotation.col(2) = axis;
        rotation.col(1) = axis.cross(rotation.col(0));
        candidate.world_T_palm = Eigen::Isometry3d::Identity();
        candidate.world_T_palm.linear() = rotation;
        candidate.world_T_palm.translation() = centre - standoff * axis;
        const Eigen::Isometry3d palm_T_world = candidate.world_T_palm.inverse();
        bool reached = true;
        for (std::size_t k = 0; k < fingers && reached; ++k) {
          const FingertipSeat& seat = seats[static_cast<std::size_t>(seat_of_finger[k])];
          const Eigen::Vector3d tip = palm_T_world * seat.centre;
          if ((tip - hand.finger(k).palm_T_base.translation()).norm() > reach[k]) {
            reached = false;
            break;
          }
          const modeling::FingerIkResult solution =
              modeling::solveFingerIk(hand, k, tip, palm_T_world.linear() * seat.approach, ik);
          reached = solution.status == modeling::FingerIkStatus::reached;
          candidate.configuration.fingers.push_back(solution.q);
        }
        if (!reached) continue;
        candidate.seat_of_finger = seat_of_finger;
        out.push_back(std::move(candidate));
      }
  }
}

}  // namespace

MeasuredClearance measureClearance(const modeling::CollisionWorld& world, std::size_t object_body,
                                   const HandBodies& bodies) {
  struct Pair {
    double lower_bound;
    std::size_t part;
    std::size_t body;
  };
  // Caps the lower bounds (a capped lower bound is still one) far beyond any hand's reach.
  constexpr double kFar = 1e6;
  std::vector<std::pair<std::string, modeling::ProbeShape>> parts{{"PALM", bodies.palm}};
  for (const auto& phalanx : bodies.phalanges) parts.emplace_back(phalanx.segment, phalanx.capsule);
  const std::size_t first_tip = parts.size();
  for (const auto& tip : bodies.fingertips) parts.emplace_back(tip.segment, tip.sphere);
  MeasuredClearance nearest{std::numeric_limits<double>::infinity(), "", ""};
  std::vector<Pair> pairs;
  for (std::size_t part = 0; part < parts.size(); ++part)
    for (std::size_t body = 0; body < world.size(); ++body) {
      if (part >= first_tip && body == object_body) continue;  // the fingertips rest on the object
      const modeling::ProbeShape& probe = parts[part].second;
      // A box lies inside its circumscribed sphere, so the estimate for it (its centre's distance
      // less its half-diagonal) is a lower bound as well.
      const double bound = std::holds_alternative<modeling::OrientedBox>(probe)
                               ? world.estimateClearance(probe, body, kFar)
                               : world.distanceLowerBound(probe, body, kFar);
      pairs.push_back({bound, part, body});
    }
  std::sort(pairs.begin(), pairs.end(),
            [](const Pair& l, const Pair& r) { return l.lower_bound < r.lower_bound; });
  for (const Pair& pair : pairs) {
    if (pair.lower_bound >= nearest.distance) break;
    const double distance = world.proximity(parts[pair.part].second, pair.body).distance;
    if (distance < nearest.distance)
      nearest = {distance, parts[pair.part].first, world.name(pair.body)};
  }
  return nearest;
}

double fingertipSpan(const HandModel& hand) {
  std::vector<std::vector<Eigen::Vector3d>> tips(hand.fingerCount());
  for (std::size_t f = 0; f < hand.fingerCount(); ++f) {
    const modeling::FingerDescription& finger = hand.finger(f);
    for (int code = 0; code < 81; ++code) {
      modeling::FingerJoints q;
      for (int k = 0, rest = code; k < 4; ++k, rest /= 3) {
        const auto j = static_cast<std::size_t>(k);
        const double choices[3] = {
            finger.q_min[j], std::clamp(0.0, finger.q_min[j], finger.q_max[j]), finger.q_max[j]};
        q[k] = choices[rest % 3];
      }
      tips[f].push_back(hand.tipCentre(f, q));
    }
  }
  double span = 0.0;
  for (std::size_t a = 0; a < tips.size(); ++a)
    for (std::size_t b = a + 1; b < tips.size(); ++b)
      for (const Eigen::Vector3d& p : tips[a])
        for (const Eigen::Vector3d& q : tips[b]) span = std::max(span, (p - q).norm());
  return span;
}

std::optional<HandPlacement> placeHand(const HandModel& hand, const modeling::CollisionWorld& world,
                                       std::size_t object_body,
                                       const std::vector<FingertipSeat>& seats,
                                       const PalmPlacementOptions& options) {
  if (seats.size() != hand.fingerCount() || seats.empty()) return std::nullopt;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const FingertipSeat& seat : seats) centre += seat.centre / static_cast<double>(seats.size());
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  if (seats.size() >= 3)
    normal = (seats[1].centre - seats[0].centre).cross(seats[2].centre - seats[0].centre);
  if (!(normal.norm() > 1e-12)) {
    // Fingertips in a line: any plane through it; face it along the mean approach's normal part.
    const Eigen::Vector3d line = (seats.back().centre - seats.front().centre).normalized();
    normal = anyPerpendicular(line);
  }
  normal.normalize();

  std::optional<HandPlacement> best;
  // Rank an even spread of the feasible poses by a quick clearance estimate, then check them
  // exactly in that order: the first that passes has the largest accumulated clearance the
  // estimate can tell apart, at the price of a few exact checks instead of one per pose.
  const auto evaluate = [&](std::vector<PoseCandidate>& poses) {
    if (options.arm_accepts)
      poses.erase(std::remove_if(poses.begin(), poses.end(),
                                 [&](const PoseCandidate& pose) {
                                   return !options.arm_accepts(pose.world_T_palm);
                                 }),
                  poses.end());
    if (poses.empty()) return;
    const std::size_t count = std::min(poses.size(), options.max_collision_checks);
    std::vector<std::pair<double, std::size_t>> ranked;
    for (std::size_t i = 0; i < count; ++i) {
      const std::size_t index = i * poses.size() / count;
      const HandBodies bodies = hand.bodies(poses[index].world_T_palm, poses[index].configuration);
      ranked.emplace_back(-estimatedClearance(world, bodies, options), index);
    }
    std::sort(ranked.begin(), ranked.end());
    if (ranked.size() > options.max_exact_checks) ranked.resize(options.max_exact_checks);
    for (const auto& [negative_estimate, index] : ranked) {
      const PoseCandidate& pose = poses[index];
      const HandBodies bodies = hand.bodies(pose.world_T_palm, pose.configuration);
      if (!keepsClear(hand, world, object_body, bodies, options.min_clearance)) continue;
      const MeasuredClearance measured = measureClearance(world, object_body, bodies);
      best = HandPlacement{pose.world_T_palm,   pose.configuration,
                           pose.seat_of_finger, estimatedClearance(world, bodies, options),
                           measured.distance,   measured.part,
                           measured.body};
      return;
    }
  };

  std::vector<PoseCandidate> poses;
  for (const double side : {1.0, -1.0})
    collectPoses(hand, seats, centre, side * normal, options, poses);
  evaluate(poses);
  if (best) return best;
  for (const double tilt : options.tilts) {
    poses.clear();
    for (const double side : {1.0, -1.0})
      for (int azimuth = 0; azimuth < 4; ++azimuth) {
        const Eigen::Vector3d axis0 = side * normal;
        const Eigen::Vector3d e1 = anyPerpendicular(axis0), e2 = axis0.cross(e1);
        const double a = kPi / 2.0 * azimuth;
        const Eigen::Vector3d pivot = std::cos(a) * e1 + std::sin(a) * e2;
        collectPoses(hand, seats, centre, Eigen::AngleAxisd(tilt, pivot) * axis0, options, poses);
      }
    evaluate(poses);
    if (best) return best;
  }
  return best;
}

}  // namespace srps::grasping
