#pragma once

#include <Eigen/Core>

namespace srps::perception {

// Value noise in [0, 1]: a grey level drawn per corner of a cubic lattice of edge `cell` (a hash
// of the corner's integer coordinates) and interpolated trilinearly, so that features are about a
// cell wide, as on a printed or natural texture. For rendering textured synthetic views (the
// demo's data set, the stereo tests): the same point always gets the same value.
double valueNoise(const Eigen::Vector3d& point, double cell);

}  // namespace srps::perception
