#include "carving/detail/pinhole.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <cmath>

namespace srps::carving {

Pinhole::Pinhole(const perception::Camera& camera)
    : K(camera.K),
      K_inv(camera.K.inverse()),
      camera_R_world(camera.world_T_camera.linear().transpose()),
      world_R_camera(camera.world_T_camera.linear()),
      eye(camera.world_T_camera.translation()),
      width(camera.width),
      height(camera.height),
      world_to_image_(K * camera_R_world),
      image_offset_(-(world_to_image_ * eye)) {}

bool Pinhole::toImage(const Eigen::Vector3d& world, double& depth, double& u, double& v) const {
  // K's last row is (0, 0, 1): the homogeneous pixel's third coordinate is the depth.
  const Eigen::Vector3d p = world_to_image_ * world + image_offset_;
  if (!(p.z() > 0)) return false;
  depth = p.z();
  u = p.x() / p.z();
  v = p.y() / p.z();
  return true;
}

bool Pinhole::project(const Eigen::Vector3d& world, double& depth, int& x, int& y) const {
  double u = 0, v = 0;
  if (!toImage(world, depth, u, v)) return false;
  if (!(u >= -0.5 && v >= -0.5 && u < width - 0.5 && v < height - 0.5)) return false;
  x = static_cast<int>(std::floor(u + 0.5));
  y = static_cast<int>(std::floor(v + 0.5));
  return true;
}

Eigen::Vector3d Pinhole::cameraPoint(double u, double v, double depth) const {
  return depth * (K_inv.col(0) * u + K_inv.col(1) * v + K_inv.col(2));
}

Eigen::Vector3d Pinhole::point(double u, double v, double depth) const {
  return eye + world_R_camera * cameraPoint(u, v, depth);
}

}  // namespace srps::carving
