#pragma once

#include "grasping/planning/fingertip_seat.hpp"

#include <Eigen/Core>

#include <array>
#include <vector>

namespace srps::grasping {

// Eq. (3): w = Σ (−0.5 − vi·vj)² over the three pairs of unit vertex normals; 0 for normals
// 120° apart in a plane (a quasi-regular triangle), up to 6.75 for three equal normals.
double tripletIrregularity(const Eigen::Vector3d& v1, const Eigen::Vector3d& v2,
                           const Eigen::Vector3d& v3);

// Three fingertip seats in concave corners, form-closure candidates of Algorithm 1.
struct CornerTriplet {
  std::array<int, 3> seats{};  // indices into the seats given
  double w = 0.0;
};

// Every triplet of distinct corner seats whose fingertip centres are at least `min_separation`
// apart, with w < w_max, sorted by ascending w (ties by indices, so the order is reproducible).
// The normals compared are the seats' approach directions (the unit vertex normals, reversed).
std::vector<CornerTriplet> cornerTriplets(const std::vector<FingertipSeat>& seats, double w_max,
                                          double min_separation);

}  // namespace srps::grasping
