#include "modeling/geometry/surface_samples.hpp"

#include "modeling/geometry/mesh_measures.hpp"

#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>

namespace srps::modeling {

std::vector<SurfaceSample> sampleSurface(const Mesh& mesh, double spacing, std::uint32_t seed,
                                         std::size_t max_samples) {
  if (!(spacing > 0.0) || !std::isfinite(spacing)) {
    std::ostringstream message;
    message << "surface sampling needs a positive spacing, got " << spacing;
    throw std::invalid_argument(message.str());
  }
  const double expected = surfaceArea(mesh) / (spacing * spacing);
  if (!(expected <= static_cast<double>(max_samples))) {
    std::ostringstream message;
    message << "sampling the surface every " << spacing << " would take " << expected
            << " points, more than the limit of " << max_samples;
    throw std::invalid_argument(message.str());
  }
  std::vector<SurfaceSample> samples;
  samples.reserve(static_cast<std::size_t>(expected) + 1);
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  double carried = unit(random);  // a random phase, so that the first triangle is not favoured
  for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
    const Eigen::Vector3d area_normal = mesh.areaNormal(t);
    const double area = 0.5 * area_normal.norm();
    if (!(area > 0.0)) continue;
    carried += area / (spacing * spacing);
    const auto count = static_cast<std::size_t>(std::floor(carried));
    carried -= static_cast<double>(count);
    const Eigen::Vector3d normal = area_normal.normalized();
    for (std::size_t k = 0; k < count; ++k) {
      // Uniform in the triangle: fold the unit square's upper half back onto the lower.
      double u = unit(random), v = unit(random);
      if (u + v > 1.0) {
        u = 1.0 - u;
        v = 1.0 - v;
      }
      const Eigen::Vector3d& a = mesh.corner(t, 0);
      samples.push_back({a + u * (mesh.corner(t, 1) - a) + v * (mesh.corner(t, 2) - a), normal,
                         static_cast<int>(t)});
    }
  }
  return samples;
}

}  // namespace srps::modeling
