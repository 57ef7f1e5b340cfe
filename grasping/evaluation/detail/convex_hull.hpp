#pragma once

#include "grasping/evaluation/wrench.hpp"

#include <string>
#include <vector>

namespace srps::grasping {

// One facet of a 6-D convex hull: the hyperplane normal·x + offset = 0 with the unit normal
// pointing out of the hull, and the input points that span it.
struct HullFacet {
  Wrench normal = Wrench::Zero();
  double offset = 0.0;
  std::vector<int> vertices;
};

struct ConvexHull6 {
  enum class Status {
    ok,
    too_few_points,   // fewer than 7 points: no full-dimensional hull
    flat,             // the points span less than R⁶ (Qhull: singular input)
    precision_error,  // Qhull could not build a consistent hull
    failed,           // any other Qhull failure (memory, internal)
  };
  Status status = Status::failed;
  std::string message;  // Qhull's reason when status != ok
  std::vector<HullFacet> facets;
  double volume = 0.0;  // only when asked for
};

// The convex hull of points in R⁶ through Qhull, with no global state, no output and no
// exception on degenerate input: thread-safe, one private Qhull instance per call.
ConvexHull6 convexHull6(const std::vector<Wrench>& points, bool compute_volume);

}  // namespace srps::grasping
