#include "grasping/planning/detail/corner_triplets.hpp"

#include <algorithm>
#include <tuple>

namespace srps::grasping {

double tripletIrregularity(const Eigen::Vector3d& v1, const Eigen::Vector3d& v2,
                           const Eigen::Vector3d& v3) {
  const auto term = [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    const double d = -0.5 - a.dot(b);
    return d * d;
  };
  return term(v1, v2) + term(v2, v3) + term(v3, v1);
}

std::vector<CornerTriplet> cornerTriplets(const std::vector<FingertipSeat>& seats, double w_max,
                                          double min_separation) {
  std::vector<CornerTriplet> triplets;
  const int n = static_cast<int>(seats.size());
  const auto apart = [&](int i, int j) {
    return (seats[static_cast<std::size_t>(i)].centre - seats[static_cast<std::size_t>(j)].centre)
               .norm() >= min_separation;
  };
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      if (!apart(i, j)) continue;
      for (int k = j + 1; k < n; ++k) {
        if (!apart(i, k) || !apart(j, k)) continue;
        // Reversing all three normals leaves every dot product, and so w, unchanged.
        const double w = tripletIrregularity(seats[static_cast<std::size_t>(i)].approach,
                                             seats[static_cast<std::size_t>(j)].approach,
                                             seats[static_cast<std::size_t>(k)].approach);
        if (w < w_max) triplets.push_back({{i, j, k}, w});
      }
    }
  std::sort(triplets.begin(), triplets.end(), [](const CornerTriplet& l, const CornerTriplet& r) {
    return std::tie(l.w, l.seats) < std::tie(r.w, r.seats);
  });
  return triplets;
}

}  // namespace srps::grasping
