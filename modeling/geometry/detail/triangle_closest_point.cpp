#include "modeling/geometry/detail/triangle_closest_point.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <limits>
#include <utility>

namespace srps::modeling::detail {
namespace {

using Eigen::Vector3d;

// Barycentric weights of the point of segment pq nearest x, as (weight of p, weight of q).
std::pair<double, double> closestOnSegment(const Vector3d& x, const Vector3d& p,
                                           const Vector3d& q) {
  const Vector3d pq = q - p;
  const double lengthSquared = pq.squaredNorm();
  if (!(lengthSquared > 0.0)) return {1.0, 0.0};
  const double s = std::clamp((x - p).dot(pq) / lengthSquared, 0.0, 1.0);
  return {1.0 - s, s};
}

// Nearest point of a (near-)degenerate triangle: it is a segment or a point, so its boundary is
// all of it.
Vector3d closestWeightsOnEdges(const Vector3d& x, const Vector3d& a, const Vector3d& b,
                               const Vector3d& c) {
  const auto [ab0, ab1] = closestOnSegment(x, a, b);
  const auto [bc0, bc1] = closestOnSegment(x, b, c);
  const auto [ca0, ca1] = closestOnSegment(x, c, a);
  const Vector3d candidates[3] = {{ab0, ab1, 0.0}, {0.0, bc0, bc1}, {ca1, 0.0, ca0}};
  Vector3d best = candidates[0];
  double bestDistance = std::numeric_limits<double>::infinity();
  for (const Vector3d& w : candidates) {
    const double d = (w[0] * a + w[1] * b + w[2] * c - x).squaredNorm();
    if (d < bestDistance) {
      bestDistance = d;
      best = w;
    }
  }
  return best;
}

}  // namespace

// Barycentric weights of the point of triangle abc nearest x. Ericson's region method (Real-Time
// Collision Detection, §5.1.5): the plane of the triangle is split into the Voronoi regions of its
// three corners, three edges and its face; the dot products below locate x in one of them, testing
// the cheap corner regions first, and only the face region needs the full projection.
Vector3d closestTriangleWeights(const Vector3d& x, const Vector3d& a, const Vector3d& b,
                                const Vector3d& c) {
  const Vector3d ab = b - a;
  const Vector3d ac = c - a;
  const double longestSquared =
      std::max({ab.squaredNorm(), ac.squaredNorm(), (c - b).squaredNorm()});
  if (!(ab.cross(ac).norm() > kDegenerateTriangleRatio * longestSquared)) {
    return closestWeightsOnEdges(x, a, b, c);
  }

  const Vector3d ax = x - a;
  const double abAx = ab.dot(ax);
  const double acAx = ac.dot(ax);
  if (abAx <= 0.0 && acAx <= 0.0) return {1.0, 0.0, 0.0};

  const Vector3d bx = x - b;
  const double abBx = ab.dot(bx);
  const double acBx = ac.dot(bx);
  if (abBx >= 0.0 && acBx <= abBx) return {0.0, 1.0, 0.0};

  // Each "area" below is the signed doubled area (times |n|) of the sub-triangle opposite one
  // corner; a non-positive one means x lies outside the corresponding edge.
  const double areaC = abAx * acBx - abBx * acAx;
  if (areaC <= 0.0 && abAx >= 0.0 && abBx <= 0.0) {
    const double s = abAx / (abAx - abBx);
    return {1.0 - s, s, 0.0};
  }

  const Vector3d cx = x - c;
  const double abCx = ab.dot(cx);
  const double acCx = ac.dot(cx);
  if (acCx >= 0.0 && abCx <= acCx) return {0.0, 0.0, 1.0};

  const double areaB = abCx * acAx - abAx * acCx;
  if (areaB <= 0.0 && acAx >= 0.0 && acCx <= 0.0) {
    const double s = acAx / (acAx - acCx);
    return {1.0 - s, 0.0, s};
  }

  const double areaA = abBx * acCx - abCx * acBx;
  const double alongB = acBx - abBx;
  const double alongC = abCx - acCx;
  if (areaA <= 0.0 && alongB >= 0.0 && alongC >= 0.0) {
    const double s = alongB / (alongB + alongC);
    return {0.0, 1.0 - s, s};
  }

  const double total = areaA + areaB + areaC;
  const Vector3d weights(areaA / total, areaB / total, areaC / total);
  // Cancellation in nearly flat triangles can push the face-region weights out of [0, 1]; the
  // edge search is exact enough there because the face is then almost an edge anyway.
  if (!(weights.minCoeff() >= 0.0 && weights.maxCoeff() <= 1.0)) {
    return closestWeightsOnEdges(x, a, b, c);
  }
  return weights;
}

}  // namespace srps::modeling::detail
