#pragma once

#include <Eigen/Core>

#include <stdexcept>
#include <vector>

namespace srps::modeling {

// The convex hull of points in 3-D as the half-spaces normal · x + offset ≤ 0 of its facets
// (unit normals pointing out of the hull).
struct ConvexHull {
  std::vector<Eigen::Vector3d> normals;
  std::vector<double> offsets;
  double volume = 0.0;

  // Whether p lies in the hull or within `tolerance` outside every facet's plane.
  bool contains(const Eigen::Vector3d& p, double tolerance = 0.0) const;
};

// Thrown when the points span no solid: fewer than four, or all on a plane or a line. The
// message carries Qhull's reason.
class ConvexHullError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The hull through Qhull, one private Qhull instance per call (thread-safe, nothing printed).
// Coplanar facets are merged, so each half-space is a true face of the hull.
ConvexHull convexHull(const std::vector<Eigen::Vector3d>& points);

}  // namespace srps::modeling
