#include "modeling/world/robot_clearance.hpp"

#include "modeling/world/robot_collision.hpp"
#include "modeling/world/shape_distance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace srps::modeling {
namespace {

double boundsDistance(const AlignedBox& a, const AlignedBox& b) {
  return (a.min - b.max).cwiseMax(b.min - a.max).cwiseMax(0.0).norm();
}

// A capsule, or a sphere as a capsule of zero length; a box by the sphere around it, which holds
// it, so that the distance below stays a lower bound.
Capsule enclosingCapsule(const ProbeShape& shape) {
  if (const auto* capsule = std::get_if<Capsule>(&shape)) return *capsule;
  if (const auto* sphere = std::get_if<Sphere>(&shape))
    return Capsule{sphere->centre, sphere->centre, sphere->radius};
  const auto& box = std::get<OrientedBox>(shape);
  const Eigen::Vector3d c = box.world_T_box.translation();
  return Capsule{c, c, box.half_extents.norm()};
}

// A lower bound on the distance between two robot bodies (exact for capsules and spheres).
double bodyDistanceLowerBound(const ProbeShape& first, const ProbeShape& second) {
  const Capsule a = enclosingCapsule(first), b = enclosingCapsule(second);
  return std::max(segmentDistance(a.a, a.b, b.a, b.b) - a.radius - b.radius, 0.0);
}

}  // namespace

RobotClearance::RobotClearance(const RobotModel& robot, const CollisionWorld& world,
                               HandConfiguration hand, std::optional<CarriedObject> carried,
                               std::vector<std::size_t> hand_may_touch,
                               std::optional<std::size_t> support, double exact_below)
    : robot_(robot),
      world_(world),
      hand_(std::move(hand)),
      carried_(std::move(carried)),
      hand_may_touch_(std::move(hand_may_touch)),
      support_(support),
      exact_below_(exact_below) {
  std::map<int, std::size_t> part_of_link;
  for (const RobotBody& body : robot_.bodies(PumaJoints::Zero(), hand_)) {
    if (part_of_link.count(body.link)) continue;
    part_of_link[body.link] = parts_.size();
    const std::string name = body.link == RobotModel::kHandLink ? std::string("hand") : body.name;
    parts_.push_back({name, robot_.linkReach(body.link), body.link});
  }
  if (carried_) {
    const AlignedBox& b = carried_->bounds;
    double extent = 0.0;
    for (int corner = 0; corner < 8; ++corner) {
      const Eigen::Vector3d p(corner & 1 ? b.max.x() : b.min.x(),
                              corner & 2 ? b.max.y() : b.min.y(),
                              corner & 4 ? b.max.z() : b.min.z());
      extent = std::max(
          extent, (robot_.hand().description().flange_T_palm * carried_->palm_T_object * p).norm());
    }
    parts_.push_back({world_.name(carried_->world_body), robot_.attachedReach(extent), 0});
  }
  // The self pairs RobotCollisionChecker tests while the fingers stand still.
  for (std::size_t i = 0; i < parts_.size(); ++i)
    for (std::size_t j = i + 1; j < parts_.size(); ++j) {
      const int a = parts_[i].link, b = parts_[j].link;
      if (a == 0 || b == 0) continue;
      if (std::abs(a - b) < 2) continue;
      if ((a == RobotModel::kHandLink && b >= 4) || (b == RobotModel::kHandLink && a >= 4))
        continue;
      self_pairs_.push_back({i, j});
    }
  for (std::size_t w = 0; w < world_.size(); ++w) world_bounds_.push_back(world_.bounds(w));
}

void RobotClearance::displacements(const PumaJoints& from, const PumaJoints& to,
                                   std::vector<double>& out) const {
  out.assign(parts_.size(), 0.0);
  for (std::size_t p = 0; p < parts_.size(); ++p)
    for (int i = 0; i < 6; ++i)
      out[p] += parts_[p].reach[static_cast<std::size_t>(i)] * std::abs(to[i] - from[i]);
}

void RobotClearance::selfPairDisplacements(const PumaJoints& from, const PumaJoints& to,
                                           std::vector<double>& out) const {
  out.assign(self_pairs_.size(), 0.0);
  for (std::size_t k = 0; k < self_pairs_.size(); ++k) {
    const Part& a = parts_[self_pairs_[k].first];
    const Part& b = parts_[self_pairs_[k].second];
    const Part& near = a.link < b.link ? a : b;
    const Part& far = a.link < b.link ? b : a;
    // Link L is turned by joints 1..L (the hand by all six); joints 1..near.link move both.
    for (int i = near.link; i < std::min(far.link, 6); ++i)
      out[k] += far.reach[static_cast<std::size_t>(i)] * std::abs(to[i] - from[i]);
  }
}

std::optional<Eigen::Isometry3d> RobotClearance::carriedPose(const PumaJoints& q) const {
  if (!carried_) return std::nullopt;
  return robot_.world_T_palm(q) * carried_->palm_T_object;
}

void RobotClearance::clearance(const PumaJoints& q, ClearanceReport& out) const {
  const double infinity = std::numeric_limits<double>::infinity();
  out.part.assign(parts_.size(), infinity);
  out.nearest_body.assign(parts_.size(), 0);
  out.self_pair.assign(self_pairs_.size(), infinity);

  const auto against_world = [&](std::size_t part, const ProbeShape& shape, bool is_hand,
                                 bool is_carried) {
    const AlignedBox bounds = boundsOf(shape);
    for (std::size_t w = 0; w < world_.size(); ++w) {
      if (carried_ && w == carried_->world_body) continue;
      if (is_hand &&
          std::find(hand_may_touch_.begin(), hand_may_touch_.end(), w) != hand_may_touch_.end())
        continue;
      if (is_carried && carried_->ignore_support && support_ && w == *support_) continue;
      double d = world_.isHalfSpace(w) ? 0.0 : boundsDistance(bounds, world_bounds_[w]);
      if (d >= out.part[part]) continue;  // cannot lower this part's least clearance
      // Less a micrometre for the distance solver's slack, so that they stay bounds.
      if (d < exact_below_ || world_.isHalfSpace(w))
        d = std::max(world_.distanceLowerBound(shape, w, out.part[part]) - 1e-6, 0.0);
      if (d < out.part[part]) {
        out.part[part] = d;
        out.nearest_body[part] = w;
      }
    }
  };

  const std::vector<RobotBody> bodies = robot_.bodies(q, hand_);
  std::vector<std::size_t> part_of_body(bodies.size());
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const auto found = std::find_if(parts_.begin(), parts_.end(),
                                    [&](const Part& p) { return p.link == bodies[b].link; });
    part_of_body[b] = static_cast<std::size_t>(found - parts_.begin());
    against_world(part_of_body[b], bodies[b].shape, bodies[b].link == RobotModel::kHandLink, false);
  }
  if (carried_) {
    const Eigen::Isometry3d world_T_object = *carriedPose(q);
    OrientedBox box;
    box.world_T_box =
        world_T_object * Eigen::Translation3d(0.5 * (carried_->bounds.min + carried_->bounds.max));
    box.half_extents = 0.5 * (carried_->bounds.max - carried_->bounds.min);
    against_world(parts_.size() - 1, box, false, true);
  }
  for (std::size_t k = 0; k < self_pairs_.size(); ++k) {
    const auto [first, second] = self_pairs_[k];
    for (std::size_t a = 0; a < bodies.size(); ++a) {
      if (part_of_body[a] != first) continue;
      for (std::size_t b = 0; b < bodies.size(); ++b)
        if (part_of_body[b] == second)
          out.self_pair[k] =
              std::min(out.self_pair[k], bodyDistanceLowerBound(bodies[a].shape, bodies[b].shape));
    }
  }
}

}  // namespace srps::modeling
