#include "grasping/planning/grasp_star.hpp"

#include "modeling/geometry/vertex_normals.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace srps::grasping {

GraspStar regularStar(const Eigen::Vector3d& centre, const Eigen::Vector3d& plane_normal,
                      const Eigen::Vector3d& first) {
  const Eigen::Vector3d n = plane_normal.normalized();
  const Eigen::Vector3d u = first - first.dot(n) * n;
  if (!(u.norm() > 1e-12) || !n.allFinite())
    throw std::invalid_argument(
        "grasp star: the first arm must not be parallel to the star's plane normal");
  GraspStar star{centre, {}};
  const Eigen::Vector3d x = u.normalized(), y = n.cross(x);
  for (int k = 0; k < 3; ++k) {
    const double angle = 2.0 * std::numbers::pi * k / 3.0;
    star.directions[static_cast<std::size_t>(k)] = std::cos(angle) * x + std::sin(angle) * y;
  }
  return star;
}

std::optional<Eigen::Vector3d> meanPlaneNormal(const GraspStar& star) {
  const std::array<Eigen::Vector3d, 3>& d = star.directions;
  const Eigen::Vector3d normal = d[0].cross(d[1]) + d[1].cross(d[2]) + d[2].cross(d[0]);
  if (!(normal.norm() > 1e-9)) return std::nullopt;
  return normal.normalized();
}

std::optional<Grasp> castStar(const modeling::ContactSurface& surface, const GraspStar& star,
                              double mu, const Eigen::Vector3d& centre_of_mass) {
  Grasp grasp;
  grasp.centre_of_mass = centre_of_mass;
  grasp.star_centre = star.centre;
  for (const Eigen::Vector3d& direction : star.directions) {
    const auto hits = surface.caster().allHits(star.centre, direction);
    // Inside a closed object a ray crosses the surface an odd number of times; the last crossing
    // is where the arm leaves the object for good, the contact a fingertip can reach from outside.
    if (hits.empty() || hits.size() % 2 == 0) return std::nullopt;
    const modeling::RayHit& exit = hits.back();
    const Eigen::Vector3d s = modeling::interpolatedNormal(surface.mesh(), surface.cornerNormals(),
                                                           exit.triangle, exit.barycentric);
    grasp.contacts.push_back({exit.point, -s, mu});
  }
  return grasp;
}

}  // namespace srps::grasping
