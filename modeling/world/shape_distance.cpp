#include "modeling/world/shape_distance.hpp"

#include <algorithm>
#include <cmath>

namespace srps::modeling {

double segmentDistance(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1,
                       const Eigen::Vector3d& b0, const Eigen::Vector3d& b1) {
  // Minimise |a0 + s u − (b0 + t v)| over s, t ∈ [0, 1]: the unconstrained optimum clamped, then
  // each parameter re-optimised against the other's clamped value.
  const Eigen::Vector3d u = a1 - a0, v = b1 - b0, w = a0 - b0;
  const double uu = u.squaredNorm(), vv = v.squaredNorm(), uv = u.dot(v), uw = u.dot(w),
               vw = v.dot(w);
  const double denominator = uu * vv - uv * uv;
  double s = 0.0;
  if (uu > 0.0 && denominator > 1e-14 * uu * vv)
    s = std::clamp((uv * vw - vv * uw) / denominator, 0.0, 1.0);
  double t = vv > 0.0 ? std::clamp((uv * s + vw) / vv, 0.0, 1.0) : 0.0;
  if (uu > 0.0) s = std::clamp((uv * t - uw) / uu, 0.0, 1.0);
  return (a0 + s * u - b0 - t * v).norm();
}

double clearance(const Capsule& first, const Capsule& second) {
  return segmentDistance(first.a, first.b, second.a, second.b) - first.radius - second.radius;
}

}  // namespace srps::modeling
