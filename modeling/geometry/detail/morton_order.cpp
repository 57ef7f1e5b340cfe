#include "modeling/geometry/detail/morton_order.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <utility>

namespace srps::modeling::detail {
namespace {

using Eigen::Vector3d;

// The bits of a 21-bit integer spread to every third bit of a 64-bit one.
std::uint64_t spreadBits(std::uint64_t v) {
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffULL;
  v = (v | v << 16) & 0x1f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}

}  // namespace

std::vector<unsigned> mortonOrder(const Mesh& mesh, const Vector3d& lower, const Vector3d& upper) {
  constexpr double kCells = 2097151.0;  // 2^21 - 1
  const Vector3d extent = (upper - lower).cwiseMax(std::numeric_limits<double>::min());
  std::vector<std::pair<std::uint64_t, unsigned>> keyed(mesh.triangles.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const Vector3d centroid = (mesh.corner(t, 0) + mesh.corner(t, 1) + mesh.corner(t, 2)) / 3.0;
    const Vector3d unit = ((centroid - lower).cwiseQuotient(extent)).cwiseMax(0.0).cwiseMin(1.0);
    std::uint64_t code = 0;
    for (int k = 0; k < 3; ++k)
      code |= spreadBits(static_cast<std::uint64_t>(unit[k] * kCells)) << k;
    keyed[t] = {code, static_cast<unsigned>(t)};
  }
  std::sort(keyed.begin(), keyed.end());
  std::vector<unsigned> order(keyed.size());
  for (std::size_t i = 0; i < keyed.size(); ++i) order[i] = keyed[i].second;
  return order;
}

}  // namespace srps::modeling::detail
