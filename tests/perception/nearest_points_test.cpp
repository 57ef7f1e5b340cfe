// NearestPoints against a brute-force search written here: every distance computed, sorted.
#include "perception/detail/nearest_points.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <utility>
#include <vector>

namespace srps::perception {
namespace {

std::vector<std::pair<float, int>> byDistance(const std::vector<float>& values, std::size_t dims,
                                              const std::vector<float>& q) {
  std::vector<std::pair<float, int>> all;
  for (std::size_t r = 0; r * dims < values.size(); ++r) {
    float d = 0.0f;
    bool finite = true;
    for (std::size_t c = 0; c < dims; ++c) {
      finite = finite && std::isfinite(values[r * dims + c]);
      d += (values[r * dims + c] - q[c]) * (values[r * dims + c] - q[c]);
    }
    if (finite) all.emplace_back(d, static_cast<int>(r));
  }
  std::sort(all.begin(), all.end());
  return all;
}

TEST(NearestPoints, FindsWhatABruteForceSearchFindsIn3DAndIn33D) {
  std::mt19937 random(11);
  std::uniform_real_distribution<float> coordinate(-1.0f, 1.0f);
  for (const std::size_t dims : {std::size_t{3}, std::size_t{33}}) {
    std::vector<float> values(500 * dims);
    for (float& v : values) v = coordinate(random);
    // Rows that are not finite are left out; the others keep their given index.
    values[7 * dims] = std::numeric_limits<float>::quiet_NaN();
    values[20 * dims + 1] = std::numeric_limits<float>::infinity();
    const NearestPoints tree(values, dims);
    EXPECT_EQ(tree.size(), 498u);
    for (int query = 0; query < 50; ++query) {
      std::vector<float> q(dims);
      for (float& v : q) v = coordinate(random);
      const auto truth = byDistance(values, dims, q);
      int indices[4];
      float squared[4];
      ASSERT_EQ(tree.nearest(q.data(), 4, indices, squared), 4);
      for (int k = 0; k < 4; ++k) {
        EXPECT_EQ(indices[k], truth[static_cast<std::size_t>(k)].second) << dims << "-D, k " << k;
        EXPECT_FLOAT_EQ(squared[k], truth[static_cast<std::size_t>(k)].first);
      }
      // Within the distance of the tenth nearest: the ten nearest, nearest first.
      const float radius = std::sqrt(truth[9].first) * 1.0001f;
      std::vector<int> within;
      std::vector<float> within_squared;
      tree.within(q.data(), radius, within, within_squared);
      ASSERT_EQ(within.size(), 10u) << dims << "-D";
      for (std::size_t k = 0; k < 10; ++k) {
        EXPECT_EQ(within[k], truth[k].second);
        EXPECT_FLOAT_EQ(within_squared[k], truth[k].first);
      }
    }
  }
}

TEST(NearestPoints, AnEmptySetFindsNothing) {
  const NearestPoints empty;
  const float q[3] = {0.0f, 0.0f, 0.0f};
  int index = -1;
  float squared = 0.0f;
  EXPECT_EQ(empty.nearest(q, 1, &index, &squared), 0);
  std::vector<int> within{1};
  std::vector<float> within_squared{1.0f};
  empty.within(q, 1.0f, within, within_squared);
  EXPECT_TRUE(within.empty());
  // Fewer rows than asked for: all of them.
  const NearestPoints two({0.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f}, 3);
  int indices[3];
  float distances[3];
  EXPECT_EQ(two.nearest(q, 3, indices, distances), 2);
  EXPECT_EQ(indices[0], 0);
  EXPECT_EQ(indices[1], 1);
}

}  // namespace
}  // namespace srps::perception
