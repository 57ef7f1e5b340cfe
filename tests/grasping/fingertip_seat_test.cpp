#include "grasping/fingertip_seat.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <vector>

namespace srps::grasping {
namespace {

std::vector<FingertipSeat> seatsAt(const std::vector<Eigen::Vector3d>& centres) {
  std::vector<FingertipSeat> seats;
  for (const Eigen::Vector3d& c : centres) seats.push_back(FingertipSeat{c, Eigen::Vector3d::UnitZ(), {}, -1});
  return seats;
}

TEST(FingertipPlaces, DistanceIsTheFarthestFingertipFromItsNearestCounterpart) {
  const auto a = seatsAt({{0, 0, 0}, {0.1, 0, 0}, {0, 0.1, 0}});
  // The same places in another order, one of them moved by 3-4-5.
  const auto b = seatsAt({{0, 0.1, 0}, {0.003, 0.004, 0}, {0.1, 0, 0}});
  EXPECT_NEAR(fingertipPlacesDistance(a, b), 0.005, 1e-15);
  EXPECT_NEAR(fingertipPlacesDistance(b, a), 0.005, 1e-15);
  EXPECT_TRUE(sameFingertipPlaces(a, b, 0.005));
  EXPECT_FALSE(sameFingertipPlaces(a, b, 0.0049));
  EXPECT_EQ(fingertipPlacesDistance(a, a), 0.0);
}

TEST(FingertipPlaces, DistanceIsDirected) {
  // Two of a's fingertips on one of b's: every one of a's is near b, b's third is 10 cm from a.
  const auto a = seatsAt({{0, 0, 0}, {0, 0, 0.001}, {0.1, 0, 0}});
  const auto b = seatsAt({{0, 0, 0}, {0.1, 0, 0}, {0, 0.1, 0}});
  EXPECT_NEAR(fingertipPlacesDistance(a, b), 0.001, 1e-15);
  EXPECT_NEAR(fingertipPlacesDistance(b, a), 0.1, 1e-15);  // (0, 0.1, 0) to (0, 0, 0)
}

TEST(FingertipPlaces, DifferentFingertipCountsAreNeverTheSamePlaces) {
  const auto a = seatsAt({{0, 0, 0}, {0.1, 0, 0}, {0, 0.1, 0}});
  const auto b = seatsAt({{0, 0, 0}, {0.1, 0, 0}});
  EXPECT_EQ(fingertipPlacesDistance(a, b), std::numeric_limits<double>::infinity());
  EXPECT_FALSE(sameFingertipPlaces(a, b, 1.0));
}

}  // namespace
}  // namespace srps::grasping
