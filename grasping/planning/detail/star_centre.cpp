#include "grasping/planning/detail/star_centre.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

namespace srps::grasping {
namespace {

using Point = Eigen::Vector2d;

// How far from the centroid to the region's border C goes when the best point lies beyond it.
constexpr double kBorderShare = 0.7;

// The part of the convex polygon `polygon` where (x − origin)·inward ≥ 0 (Sutherland–Hodgman).
std::vector<Point> clip(const std::vector<Point>& polygon, const Point& origin,
                        const Point& inward) {
  std::vector<Point> kept;
  const std::size_t n = polygon.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Point& a = polygon[k];
    const Point& b = polygon[(k + 1) % n];
    const double da = (a - origin).dot(inward), db = (b - origin).dot(inward);
    if (da >= 0.0) kept.push_back(a);
    if ((da >= 0.0) != (db >= 0.0)) kept.push_back(a + (da / (da - db)) * (b - a));
  }
  return kept;
}

Point rotated(const Point& v, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

}  // namespace

std::optional<Eigen::Vector3d> centreWithinCones(
    const std::array<Eigen::Vector3d, 3>& points,
    const std::array<Eigen::Vector3d, 3>& inward_normals, double half_angle) {
  const Eigen::Vector3d side = points[1] - points[0];
  const Eigen::Vector3d area = side.cross(points[2] - points[0]);
  const double scale = side.norm();
  if (!(scale > 0.0) || !(area.norm() > 1e-9 * scale * scale) || !(half_angle > 0.0))
    return std::nullopt;
  const Eigen::Vector3d normal = area.normalized();
  const Eigen::Vector3d e1 = side / scale;
  const Eigen::Vector3d e2 = normal.cross(e1);
  const auto inPlane = [&](const Eigen::Vector3d& v) { return Point(v.dot(e1), v.dot(e2)); };
  const auto lift = [&](const Point& x) -> Eigen::Vector3d {
    return points[0] + x.x() * e1 + x.y() * e2;
  };

  // Counter-clockwise about `normal`, so that every inward side is on the left of its edge.
  std::vector<Point> polygon;
  std::array<Point, 3> origins, axes;
  std::vector<std::pair<Point, Point>> bounds;  // (a point on it, inward normal)
  for (std::size_t i = 0; i < 3; ++i) {
    origins[i] = inPlane(points[i] - points[0]);
    polygon.push_back(origins[i]);
  }
  for (std::size_t i = 0; i < 3; ++i) {
    const Point edge = origins[(i + 1) % 3] - origins[i];
    bounds.emplace_back(origins[i], Point(-edge.y(), edge.x()));
  }
  const double cos_half = std::cos(half_angle);
  for (std::size_t i = 0; i < 3; ++i) {
    const Point m = inPlane(inward_normals[i].normalized());
    const double cos_beta = m.norm();
    if (!(cos_beta > cos_half)) return std::nullopt;
    const double gamma = std::acos(cos_half / cos_beta);  // < π/2
    axes[i] = m / cos_beta;
    // The wedge's two sides at ±γ from the axis; the inside of each is towards the axis.
    bounds.emplace_back(origins[i], rotated(axes[i], gamma - 0.5 * std::numbers::pi));
    bounds.emplace_back(origins[i], rotated(axes[i], 0.5 * std::numbers::pi - gamma));
  }
  for (std::size_t k = 3; k < bounds.size() && polygon.size() >= 3; ++k)
    polygon = clip(polygon, bounds[k].first, bounds[k].second);
  if (polygon.size() < 3) return std::nullopt;

  double twice_area = 0.0;
  Point weighted = Point::Zero();
  for (std::size_t k = 0; k < polygon.size(); ++k) {
    const Point& a = polygon[k];
    const Point& b = polygon[(k + 1) % polygon.size()];
    const double cross = a.x() * b.y() - a.y() * b.x();
    twice_area += cross;
    weighted += cross * (a + b);
  }
  // A sliver this thin is rounding, not room for C.
  if (!(twice_area > 1e-12 * scale * scale)) return std::nullopt;
  const Point centroid = weighted / (3.0 * twice_area);

  // Where the forces follow the normals best: the point nearest the three normals' lines in the
  // plane (least squares). Taken when it is inside the region; otherwise C goes from the centroid
  // towards it, most of the way to the region's border, keeping a margin for the seats.
  Eigen::Matrix2d a = Eigen::Matrix2d::Zero();
  Eigen::Vector2d b = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < 3; ++i) {
    const Point axis = axes[i];
    const Eigen::Matrix2d across = Eigen::Matrix2d::Identity() - axis * axis.transpose();
    a += across;
    b += across * origins[i];
  }
  if (!(std::abs(a.determinant()) > 1e-9)) return lift(centroid);
  const Point best = a.inverse() * b;
  // The largest t in [0, 1] with centroid + t (best − centroid) inside every bound.
  const Point way = best - centroid;
  double reach = 1.0;
  for (const auto& [origin, inward] : bounds) {
    const double rate = way.dot(inward);
    if (rate < 0.0) reach = std::min(reach, (centroid - origin).dot(inward) / -rate);
  }
  return lift(centroid + (reach >= 1.0 ? 1.0 : kBorderShare * reach) * way);
}

}  // namespace srps::grasping
