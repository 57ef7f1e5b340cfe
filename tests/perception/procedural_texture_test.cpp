#include "perception/procedural_texture.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace srps::perception {
namespace {

// Value noise is a texture: in [0, 1], the same at the same point, continuous (interpolated
// between lattice corners), varying across cells, and its corner values spread evenly.
TEST(ValueNoise, IsAContinuousRepeatableTextureOfCellSizedFeatures) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> coordinate(-1.0, 1.0);
  const double cell = 0.01;
  double sum = 0.0, largest_step = 0.0, spread = 0.0;
  const int samples = 2000;
  for (int s = 0; s < samples; ++s) {
    const Eigen::Vector3d p(coordinate(random), coordinate(random), coordinate(random));
    const double value = valueNoise(p, cell);
    EXPECT_GE(value, 0.0);
    EXPECT_LE(value, 1.0);
    EXPECT_EQ(value, valueNoise(p, cell));
    largest_step =
        std::max(largest_step,
                 std::abs(valueNoise(p + Eigen::Vector3d::Constant(cell / 1000), cell) - value));
    // A lattice corner holds its own hash value; corners a cell apart are independent draws.
    const Eigen::Vector3d corner = (p / cell).array().floor().matrix() * cell;
    const double a = valueNoise(corner, cell),
                 b = valueNoise(corner + Eigen::Vector3d(cell, 0, 0), cell);
    sum += a;
    spread += std::abs(a - b);
  }
  EXPECT_LT(largest_step, 0.01);                 // a thousandth of a cell moves it by < 1 %
  EXPECT_NEAR(sum / samples, 0.5, 0.03);         // corner values uniform on [0, 1]: mean 1/2
  EXPECT_NEAR(spread / samples, 1.0 / 3, 0.03);  // and |a − b| of two of them: mean 1/3
}

}  // namespace
}  // namespace srps::perception
