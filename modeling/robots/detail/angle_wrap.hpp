#pragma once

#include <cmath>
#include <numbers>

namespace srps::modeling {

// An angle brought into (−π, π]. Kinematics' angles are sums of a few angles within ±π: one
// subtraction of 2π brings them back, exactly (Sterbenz: the two are within a factor of two of
// each other), to the value std::remainder gives; it is the fallback for anything else.
// remainder was a seventh of a palm placement search's time.
inline double wrapAngle(double angle) {
  constexpr double kPi = std::numbers::pi;
  constexpr double kTurn = 2.0 * kPi;
  if (angle > kPi && angle < 3.0 * kPi) {
    angle -= kTurn;
  } else if (angle < -kPi && angle > -3.0 * kPi) {
    angle += kTurn;
  } else if (!(angle >= -kPi && angle <= kPi)) {
    angle = std::remainder(angle, kTurn);
  }
  return angle <= -kPi ? angle + kTurn : angle;
}

}  // namespace srps::modeling
