#include "grasping/evaluation/wrench_space.hpp"

#include <cstdio>
#include <stdexcept>
#include <string>

namespace srps::grasping {

WrenchSpacePoints wrenchSpacePoints(const std::vector<std::vector<Wrench>>& primitive,
                                    WrenchSpaceKind kind, std::size_t max_points) {
  WrenchSpacePoints space;
  if (kind == WrenchSpaceKind::l1) {
    for (std::size_t i = 0; i < primitive.size(); ++i)
      for (const Wrench& w : primitive[i]) {
        space.points.push_back(w);
        space.contacts_of_point.push_back({static_cast<int>(i)});
      }
    return space;
  }
  // L∞: every choice of one element of {0} ∪ W_i per contact, counted like an odometer.
  double count = 1.0;
  for (const auto& w : primitive) count *= static_cast<double>(w.size() + 1);
  if (count > static_cast<double>(max_points)) {
    char sums[32];
    std::snprintf(sums, sizeof sums, "%.3g", count);
    throw std::length_error(std::string("the L-infinity wrench space would have ") + sums +
                            " Minkowski sums (limit " + std::to_string(max_points) + ")");
  }
  std::vector<std::size_t> choice(primitive.size(), 0);  // 0 = no force, j = primitive j − 1
  for (;;) {
    Wrench sum = Wrench::Zero();
    std::vector<int> contacts;
    for (std::size_t i = 0; i < primitive.size(); ++i)
      if (choice[i] > 0) {
        sum += primitive[i][choice[i] - 1];
        contacts.push_back(static_cast<int>(i));
      }
    space.points.push_back(sum);
    space.contacts_of_point.push_back(std::move(contacts));
    std::size_t i = 0;
    for (; i < choice.size(); ++i) {
      if (++choice[i] <= primitive[i].size()) break;
      choice[i] = 0;
    }
    if (i == choice.size()) break;
  }
  return space;
}

}  // namespace srps::grasping
