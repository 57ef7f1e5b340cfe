#pragma once

#include <numbers>

namespace srps::test {

// One degree in radians: programs, poses and joint limits are written in degrees.
inline constexpr double kDeg = std::numbers::pi / 180.0;

}  // namespace srps::test
