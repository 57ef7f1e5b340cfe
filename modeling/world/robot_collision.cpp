#include "modeling/world/robot_collision.hpp"

#include "modeling/world/shape_distance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace srps::modeling {
namespace {

bool boundsOverlap(const AlignedBox& a, const AlignedBox& b) {
  return (a.min.array() <= b.max.array()).all() && (b.min.array() <= a.max.array()).all();
}

double pointSegmentDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                            const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double length2 = ab.squaredNorm();
  const double t = length2 > 0.0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

double pointBoxDistance(const Eigen::Vector3d& box_point, const Eigen::Vector3d& half) {
  return (box_point.cwiseAbs() - half).cwiseMax(0.0).norm();
}

// The distance from a segment to a box is convex along the segment: a golden-section search
// finds its minimum to well under a micrometre on robot-sized segments.
double segmentBoxDistance(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                          const OrientedBox& box) {
  const Eigen::Isometry3d box_T_world = box.world_T_box.inverse();
  const Eigen::Vector3d pa = box_T_world * a, pb = box_T_world * b;
  const auto at = [&](double t) { return pointBoxDistance(pa + t * (pb - pa), box.half_extents); };
  constexpr double kRatio = 0.6180339887498949;
  double lo = 0.0, hi = 1.0;
  double x1 = hi - kRatio * (hi - lo), x2 = lo + kRatio * (hi - lo);
  double f1 = at(x1), f2 = at(x2);
  for (int i = 0; i < 48; ++i) {
    if (f1 <= f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - kRatio * (hi - lo);
      f1 = at(x1);
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + kRatio * (hi - lo);
      f2 = at(x2);
    }
  }
  return std::min({f1, f2, at(0.0), at(1.0)});
}

// Separating-axis test of two boxes (15 axes).
bool boxesOverlap(const OrientedBox& first, const OrientedBox& second) {
  const Eigen::Matrix3d& ra = first.world_T_box.linear();
  const Eigen::Matrix3d& rb = second.world_T_box.linear();
  const Eigen::Vector3d d = second.world_T_box.translation() - first.world_T_box.translation();
  std::vector<Eigen::Vector3d> axes;
  for (int i = 0; i < 3; ++i) {
    axes.push_back(ra.col(i));
    axes.push_back(rb.col(i));
    for (int j = 0; j < 3; ++j) {
      const Eigen::Vector3d c = ra.col(i).cross(rb.col(j));
      if (c.squaredNorm() > 1e-12) axes.push_back(c.normalized());
    }
  }
  for (const Eigen::Vector3d& axis : axes) {
    const double extent_a = (ra.transpose() * axis).cwiseAbs().dot(first.half_extents);
    const double extent_b = (rb.transpose() * axis).cwiseAbs().dot(second.half_extents);
    if (std::abs(d.dot(axis)) > extent_a + extent_b) return false;
  }
  return true;
}

}  // namespace

AlignedBox boundsOf(const ProbeShape& shape) {
  if (const auto* capsule = std::get_if<Capsule>(&shape)) {
    const Eigen::Vector3d r = Eigen::Vector3d::Constant(capsule->radius);
    return {capsule->a.cwiseMin(capsule->b) - r, capsule->a.cwiseMax(capsule->b) + r};
  }
  if (const auto* sphere = std::get_if<Sphere>(&shape)) {
    const Eigen::Vector3d r = Eigen::Vector3d::Constant(sphere->radius);
    return {sphere->centre - r, sphere->centre + r};
  }
  const auto& box = std::get<OrientedBox>(shape);
  const Eigen::Vector3d extent = box.world_T_box.linear().cwiseAbs() * box.half_extents;
  return {box.world_T_box.translation() - extent, box.world_T_box.translation() + extent};
}

bool handPartsMustStayApart(const RobotBody& u, const RobotBody& v) {
  const bool fingers = u.finger >= 0 && v.finger >= 0 && u.finger != v.finger;
  const bool palm = (u.finger < 0 && v.finger >= 0 && v.phalanx >= 2) ||
                    (v.finger < 0 && u.finger >= 0 && u.phalanx >= 2);
  return fingers || palm;
}

bool shapesOverlap(const ProbeShape& first, const ProbeShape& second) {
  if (first.index() > second.index())
    return shapesOverlap(second, first);  // Capsule < Sphere < Box
  if (const auto* a = std::get_if<Capsule>(&first)) {
    if (const auto* b = std::get_if<Capsule>(&second)) return clearance(*a, *b) <= 0.0;
    if (const auto* b = std::get_if<Sphere>(&second))
      return pointSegmentDistance(b->centre, a->a, a->b) <= a->radius + b->radius;
    return segmentBoxDistance(a->a, a->b, std::get<OrientedBox>(second)) <= a->radius;
  }
  if (const auto* a = std::get_if<Sphere>(&first)) {
    if (const auto* b = std::get_if<Sphere>(&second))
      return (a->centre - b->centre).norm() <= a->radius + b->radius;
    const auto& box = std::get<OrientedBox>(second);
    return pointBoxDistance(box.world_T_box.inverse() * a->centre, box.half_extents) <= a->radius;
  }
  return boxesOverlap(std::get<OrientedBox>(first), std::get<OrientedBox>(second));
}

RobotCollisionChecker::RobotCollisionChecker(const RobotModel& robot, CollisionWorld& world,
                                             std::optional<std::size_t> support,
                                             const Eigen::Vector3d& support_up,
                                             double support_height)
    : robot_(robot),
      world_(world),
      support_(support),
      support_up_(support_up.normalized()),
      support_height_(support_height) {
  refreshBounds();
}

void RobotCollisionChecker::refreshBounds() {
  world_bounds_.clear();
  for (std::size_t i = 0; i < world_.size(); ++i) world_bounds_.push_back(world_.bounds(i));
}

bool RobotCollisionChecker::overlaps(const RobotBody& body, std::size_t world_body) const {
  if (!boundsOverlap(boundsOf(body.shape), world_bounds_[world_body])) return false;
  return world_.overlaps(body.shape, world_body);
}

std::optional<CollisionPair> RobotCollisionChecker::check(const PumaJoints& q,
                                                          const HandConfiguration& hand,
                                                          const CollisionQuery& query) {
  robot_.bodies(q, hand, bodies_);
  body_bounds_.resize(bodies_.size());
  for (std::size_t i = 0; i < bodies_.size(); ++i) body_bounds_[i] = boundsOf(bodies_[i].shape);

  if (query.held) {
    world_.setPose(*query.held, query.world_T_held);
    world_bounds_[*query.held] = world_.bounds(*query.held);
  }
  const auto hand_may_touch = [&](std::size_t world_body) {
    return std::find(query.hand_may_touch.begin(), query.hand_may_touch.end(), world_body) !=
               query.hand_may_touch.end() ||
           (query.held && *query.held == world_body);
  };

  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    const RobotBody& body = bodies_[i];
    const bool is_hand = body.link == RobotModel::kHandLink;
    for (std::size_t w = 0; w < world_.size(); ++w) {
      if (is_hand && hand_may_touch(w)) continue;
      if (!boundsOverlap(body_bounds_[i], world_bounds_[w])) continue;
      if (world_.overlaps(body.shape, w)) return CollisionPair{body.name, world_.name(w)};
    }
  }

  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    for (std::size_t j = i + 1; j < bodies_.size(); ++j) {
      const int a = bodies_[i].link, b = bodies_[j].link;
      if (a == RobotModel::kHandLink && b == RobotModel::kHandLink) {
        const RobotBody& u = bodies_[i];
        const RobotBody& v = bodies_[j];
        if (!handPartsMustStayApart(u, v)) continue;
        if (!boundsOverlap(body_bounds_[i], body_bounds_[j])) continue;
        if (shapesOverlap(u.shape, v.shape)) return CollisionPair{u.name, v.name};
        continue;
      }
      if (std::abs(a - b) < 2) continue;
      if ((a == RobotModel::kHandLink && b >= 4) || (b == RobotModel::kHandLink && a >= 4))
        continue;
      if (!boundsOverlap(body_bounds_[i], body_bounds_[j])) continue;
      if (shapesOverlap(bodies_[i].shape, bodies_[j].shape))
        return CollisionPair{bodies_[i].name, bodies_[j].name};
    }
  }
  return checkHeld(query);
}

std::optional<CollisionPair> RobotCollisionChecker::checkHeld(const CollisionQuery& query) {
  if (!query.held) return std::nullopt;
  const std::size_t held = *query.held;
  for (std::size_t w = 0; w < world_.size(); ++w) {
    if (w == held) continue;
    if (support_ && w == *support_ && query.held_mesh) {
      // Resting on the support is not a collision; sinking into it is.
      double lowest = std::numeric_limits<double>::infinity();
      for (const Eigen::Vector3d& v : query.held_mesh->vertices)
        lowest = std::min(lowest, support_up_.dot(query.world_T_held * v) - support_height_);
      if (lowest < -kRestTolerance) {
        if (world_.isHalfSpace(w) || boundsOverlap(world_bounds_[held], world_bounds_[w]))
          if (world_.bodiesOverlap(held, w) || world_.isHalfSpace(w))
            return CollisionPair{world_.name(held), world_.name(w)};
      }
      continue;
    }
    if (!boundsOverlap(world_bounds_[held], world_bounds_[w])) continue;
    if (world_.bodiesOverlap(held, w)) return CollisionPair{world_.name(held), world_.name(w)};
  }
  return std::nullopt;
}

}  // namespace srps::modeling
