#include "perception/procedural_texture.hpp"

#include <cmath>
#include <cstdint>

namespace srps::perception {

double valueNoise(const Eigen::Vector3d& point, double cell) {
  const Eigen::Vector3d q = point / cell;
  const Eigen::Vector3d floor(std::floor(q.x()), std::floor(q.y()), std::floor(q.z()));
  const Eigen::Vector3d f = q - floor;
  const auto corner = [&](int dx, int dy, int dz) {
    std::uint32_t h =
        static_cast<std::uint32_t>(static_cast<std::int64_t>(floor.x()) + dx) * 73856093u ^
        static_cast<std::uint32_t>(static_cast<std::int64_t>(floor.y()) + dy) * 19349663u ^
        static_cast<std::uint32_t>(static_cast<std::int64_t>(floor.z()) + dz) * 83492791u;
    h ^= h >> 13;
    h *= 0x5bd1e995u;
    h ^= h >> 15;
    return static_cast<double>(h & 0xffffu) / 65535.0;
  };
  double value = 0.0;
  for (int c = 0; c < 8; ++c) {
    const int dx = c & 1, dy = (c >> 1) & 1, dz = (c >> 2) & 1;
    value += (dx ? f.x() : 1 - f.x()) * (dy ? f.y() : 1 - f.y()) * (dz ? f.z() : 1 - f.z()) *
             corner(dx, dy, dz);
  }
  return value;
}

}  // namespace srps::perception
