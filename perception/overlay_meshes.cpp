#include "perception/overlay_meshes.hpp"

#include "modeling/geometry/primitive_meshes.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <stdexcept>

namespace srps::perception {

namespace {

// An orthonormal basis (u, v) of the plane normal to the unit vector `axis`.
std::pair<Eigen::Vector3d, Eigen::Vector3d> planeBasis(const Eigen::Vector3d& axis) {
  Eigen::Index smallest = 0;
  axis.cwiseAbs().minCoeff(&smallest);
  const Eigen::Vector3d u = axis.cross(Eigen::Vector3d::Unit(smallest)).normalized();
  return {u, axis.cross(u)};
}

}  // namespace

modeling::Mesh makeContactMarker(const Eigen::Vector3d& point, double radius) {
  return modeling::makeIcosphere(point, radius, 2);
}

modeling::Mesh makeFrictionCone(const Eigen::Vector3d& point, const Eigen::Vector3d& inward_normal,
                                double mu, double height, int segments) {
  if (!(inward_normal.norm() > 0) || !inward_normal.allFinite())
    throw std::invalid_argument("makeFrictionCone: the contact normal is zero or not finite");
  if (!(mu >= 0) || !std::isfinite(mu))
    throw std::invalid_argument("makeFrictionCone: mu must be >= 0");
  if (!(height > 0)) throw std::invalid_argument("makeFrictionCone: height must be positive");
  if (segments < 3) throw std::invalid_argument("makeFrictionCone: at least 3 segments");
  const Eigen::Vector3d axis = -inward_normal.normalized();
  const auto [u, v] = planeBasis(axis);
  const double radius = height * mu;  // tan(atan(mu)) · height
  modeling::Mesh mesh;
  mesh.vertices.push_back(point);
  const Eigen::Vector3d base = point + height * axis;
  for (int i = 0; i < segments; ++i) {
    const double a = 2 * M_PI * i / segments;
    mesh.vertices.push_back(base + radius * (std::cos(a) * u + std::sin(a) * v));
  }
  mesh.vertices.push_back(base);
  const int centre = segments + 1;
  for (int i = 0; i < segments; ++i) {
    const int a = 1 + i, b = 1 + (i + 1) % segments;
    mesh.triangles.emplace_back(0, b, a);       // side, outward
    mesh.triangles.emplace_back(centre, a, b);  // base cap, facing along the axis
  }
  return mesh;
}

modeling::Mesh makeCylinder(double radius, double length, int segments) {
  if (!(radius > 0) || !(length > 0))
    throw std::invalid_argument("makeCylinder: radius and length must be positive");
  if (segments < 3) throw std::invalid_argument("makeCylinder: at least 3 segments");
  modeling::Mesh mesh;
  for (int end = 0; end < 2; ++end) {
    const double z = (end == 0 ? -0.5 : 0.5) * length;
    for (int i = 0; i < segments; ++i) {
      const double angle = 2.0 * M_PI * i / segments;
      mesh.vertices.emplace_back(radius * std::cos(angle), radius * std::sin(angle), z);
    }
  }
  const int bottom = static_cast<int>(mesh.vertices.size());
  mesh.vertices.emplace_back(0.0, 0.0, -0.5 * length);
  mesh.vertices.emplace_back(0.0, 0.0, 0.5 * length);
  for (int i = 0; i < segments; ++i) {
    const int j = (i + 1) % segments;
    mesh.triangles.emplace_back(i, j, segments + j);  // sides, outward
    mesh.triangles.emplace_back(i, segments + j, segments + i);
    mesh.triangles.emplace_back(bottom, j, i);  // caps
    mesh.triangles.emplace_back(bottom + 1, segments + i, segments + j);
  }
  return mesh;
}

modeling::Mesh makeCapsule(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius,
                           int segments) {
  if (!(radius > 0)) throw std::invalid_argument("makeCapsule: radius must be positive");
  if (segments < 4) throw std::invalid_argument("makeCapsule: at least 4 segments");
  const double length = (b - a).norm();
  const Eigen::Vector3d axis =
      length > 0 ? Eigen::Vector3d((b - a) / length) : Eigen::Vector3d::UnitZ();
  const auto [u, v] = planeBasis(axis);
  const int rings = std::max(1, segments / 4);
  modeling::Mesh mesh;
  // Latitude rings from the pole beyond a to the pole beyond b; the two equators bound the
  // cylinder.
  mesh.vertices.push_back(a - radius * axis);
  std::vector<std::pair<Eigen::Vector3d, double>> latitudes;  // (centre, angle from the axis)
  for (int r = 1; r <= rings; ++r) latitudes.push_back({a, M_PI - M_PI / 2 * r / rings});
  for (int r = 0; r < rings; ++r) latitudes.push_back({b, M_PI / 2 - M_PI / 2 * r / rings});
  for (const auto& [centre, theta] : latitudes)
    for (int i = 0; i < segments; ++i) {
      const double phi = 2 * M_PI * i / segments;
      mesh.vertices.push_back(centre +
                              radius * (std::cos(theta) * axis +
                                        std::sin(theta) * (std::cos(phi) * u + std::sin(phi) * v)));
    }
  mesh.vertices.push_back(b + radius * axis);
  const int top = static_cast<int>(mesh.vertices.size()) - 1;
  const int ring_count = static_cast<int>(latitudes.size());
  auto at = [&](int ring, int i) { return 1 + ring * segments + (i % segments); };
  for (int i = 0; i < segments; ++i) mesh.triangles.emplace_back(0, at(0, i + 1), at(0, i));
  for (int r = 0; r + 1 < ring_count; ++r)
    for (int i = 0; i < segments; ++i) {
      mesh.triangles.emplace_back(at(r, i), at(r, i + 1), at(r + 1, i + 1));
      mesh.triangles.emplace_back(at(r, i), at(r + 1, i + 1), at(r + 1, i));
    }
  for (int i = 0; i < segments; ++i)
    mesh.triangles.emplace_back(top, at(ring_count - 1, i), at(ring_count - 1, i + 1));
  return mesh;
}

}  // namespace srps::perception
