#include "modeling/geometry/surface_samples.hpp"
#include "modeling/geometry/mesh_measures.hpp"
#include "modeling/geometry/primitive_meshes.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

using namespace srps;

// A unit cube sampled every 1 cm: six faces of 1 m² at 1e-4 m² a sample give 60,000 points,
// spread evenly: each face gets its area's share, and each half-cube its volume's share.
TEST(SurfaceSamples, CountAndSpreadFollowTheArea) {
  const modeling::Mesh cube = modeling::makeBox({0, 0, 0}, {1, 1, 1});
  const auto samples = modeling::sampleSurface(cube, 0.01, 7);
  EXPECT_NEAR(static_cast<double>(samples.size()), 60000.0, 1.0);
  int top = 0, left_half = 0;
  for (const auto& s : samples) {
    // On the surface: one coordinate at 0 or 1, the normal that face's outward axis.
    const Eigen::Vector3d distance_to_faces = s.point.cwiseMin(Eigen::Vector3d::Ones() - s.point);
    EXPECT_NEAR(distance_to_faces.minCoeff(), 0.0, 1e-12);
    EXPECT_NEAR(s.normal.norm(), 1.0, 1e-12);
    top += s.normal.z() > 0.5;
    left_half += s.point.x() < 0.5;
  }
  EXPECT_NEAR(top, 10000, 2);
  // Uniform positions: the share in x < 0.5 is binomial about 1/2 (σ ≈ 122 of 60,000).
  EXPECT_NEAR(left_half, 30000, 600);
}

TEST(SurfaceSamples, SameSeedSameSamplesAndBoundsAreChecked) {
  const modeling::Mesh cube = modeling::makeBox({0, 0, 0}, {0.1, 0.1, 0.1});
  const auto a = modeling::sampleSurface(cube, 0.005, 3),
             b = modeling::sampleSurface(cube, 0.005, 3),
             c = modeling::sampleSurface(cube, 0.005, 4);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].point, b[i].point);
  EXPECT_NE(a.front().point, c.front().point);
  EXPECT_THROW(modeling::sampleSurface(cube, 0.0, 1), std::invalid_argument);
  EXPECT_THROW(modeling::sampleSurface(cube, 1e-9, 1), std::invalid_argument);
}
