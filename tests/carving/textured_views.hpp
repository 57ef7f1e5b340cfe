#pragma once

// Textured synthetic scenes for the photo-consistency and accuracy tests: a block with a pit that
// no silhouette shows, a view-independent albedo, and colour images ray-cast from known cameras.

#include "modeling/geometry/primitive_meshes.hpp"
#include "modeling/geometry/ray_caster.hpp"
#include "perception/camera.hpp"
#include "perception/procedural_texture.hpp"
#include "perception/silhouette.hpp"

#include <Eigen/Core>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

namespace srps::carving::test {

// A 0.6 m block with a 0.24 m square pit 0.18 m deep in its top: a concavity no silhouette shows.
inline modeling::Mesh pittedBlock() {
  modeling::VoxelGrid grid(10, 10, 6, 0.06, Eigen::Vector3d(-0.3, -0.3, -0.18));
  for (int k = 0; k < 6; ++k)
    for (int j = 0; j < 10; ++j)
      for (int i = 0; i < 10; ++i)
        grid.set(i, j, k, !(k >= 3 && i >= 3 && i <= 6 && j >= 3 && j <= 6));
  return modeling::makeVoxelSurface(grid);
}

inline bool inPit(const Eigen::Vector3d& p) {
  return std::abs(p.x()) < 0.12 && std::abs(p.y()) < 0.12 && p.z() > 0.0;
}

// A smooth albedo that differs from place to place (view-independent: a Lambertian object lit
// evenly).
inline Eigen::Vector3d albedo(const Eigen::Vector3d& p) {
  const double k = 2 * std::numbers::pi / 1.0;
  return {128 + 100 * std::sin(k * (p.x() + 0.3 * p.z())),
          128 + 100 * std::sin(k * (p.y() - 0.5 * p.z()) + 1.0),
          128 + 100 * std::sin(k * (0.7 * p.x() + 0.7 * p.y() + p.z()) + 2.0)};
}

// The smooth albedo with value noise of 3 cm cells over it (±60 grey levels).
inline Eigen::Vector3d speckledAlbedo(const Eigen::Vector3d& p) {
  const double speckle = 120 * (perception::valueNoise(p, 0.03) - 0.5);
  return (0.6 * albedo(p) + Eigen::Vector3d::Constant(51 + speckle)).cwiseMax(0.0).cwiseMin(255.0);
}

// Ray-cast colour image; pixels of the (grown) mask that no ray hits take a hit neighbour's colour,
// the way a real lens mixes the rim with the object.
inline perception::ColorImage renderColour(
    const modeling::RayCaster& caster, const perception::Camera& camera,
    const perception::Mask& mask,
    Eigen::Vector3d (*surface_albedo)(const Eigen::Vector3d&) = albedo) {
  perception::ColorImage image(camera.width, camera.height, 0);
  std::vector<bool> hit(static_cast<std::size_t>(camera.width) * camera.height, false);
  const Eigen::Matrix3d world_R_camera = camera.world_T_camera.linear();
  const Eigen::Vector3d eye = camera.world_T_camera.translation();
  const Eigen::Matrix3d K_inv = camera.K.inverse();
  for (int y = 0; y < camera.height; ++y)
    for (int x = 0; x < camera.width; ++x) {
      const auto h = caster.firstHit(eye, world_R_camera * (K_inv * Eigen::Vector3d(x, y, 1)));
      if (!h) continue;
      const Eigen::Vector3d c = surface_albedo(h->point);
      const std::size_t p = static_cast<std::size_t>(y) * camera.width + x;
      image.bgr[3 * p] = static_cast<std::uint8_t>(std::lround(c.z()));
      image.bgr[3 * p + 1] = static_cast<std::uint8_t>(std::lround(c.y()));
      image.bgr[3 * p + 2] = static_cast<std::uint8_t>(std::lround(c.x()));
      hit[p] = true;
    }
  const auto copy = image.bgr;
  for (int y = 1; y + 1 < camera.height; ++y)
    for (int x = 1; x + 1 < camera.width; ++x) {
      const std::size_t p = static_cast<std::size_t>(y) * camera.width + x;
      if (hit[p] || !mask.at(x, y)) continue;
      for (int d = 0; d < 9; ++d) {
        const std::size_t q =
            p + static_cast<std::size_t>((d / 3 - 1) * camera.width + (d % 3 - 1));
        if (!hit[q]) continue;
        for (int c = 0; c < 3; ++c) image.bgr[3 * p + c] = copy[3 * q + c];
        break;
      }
    }
  return image;
}

}  // namespace srps::carving::test
