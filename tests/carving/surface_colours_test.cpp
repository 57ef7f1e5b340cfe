#include "carving/surface_colours.hpp"

#include "tests/carving/synthetic_views.hpp"

#include <gtest/gtest.h>

namespace srps::carving {
namespace {

// A box of leaves: lattice indices lo..hi inclusive.
void fillBox(modeling::VoxelGrid& grid, const Eigen::Vector3i& lo, const Eigen::Vector3i& hi) {
  for (int k = lo.z(); k <= hi.z(); ++k)
    for (int j = lo.y(); j <= hi.y(); ++j)
      for (int i = lo.x(); i <= hi.x(); ++i) grid.set(i, j, k, true);
}

perception::ColorImage uniform(const perception::Camera& camera, std::uint8_t r, std::uint8_t g,
                               std::uint8_t b) {
  perception::ColorImage image(camera.width, camera.height);
  for (std::size_t p = 0; p < image.bgr.size(); p += 3) {
    image.bgr[p] = b;
    image.bgr[p + 1] = g;
    image.bgr[p + 2] = r;
  }
  return image;
}

// Two boxes on the x axis, the smaller one wholly behind the larger as the +x camera sees them:
// the +x camera's image is red, the −x camera's blue. A leaf gets a view's colour only where that
// view sees it.
TEST(SurfaceColours, ALeafTakesOnlyTheColoursOfTheViewsThatSeeIt) {
  const LeafLattice lattice =
      makeLattice({Eigen::Vector3d::Constant(-1), Eigen::Vector3d::Constant(1)}, 40);
  modeling::VoxelGrid grid = lattice.emptyGrid();
  const auto index = [&](double x) {
    return static_cast<int>(std::lround((x + 1.0) / lattice.leaf_size));
  };
  // Front box A: x 0.2..0.6, y, z −0.3..0.3; back box B: x −0.6..−0.2, y, z −0.1..0.1.
  fillBox(grid, {index(0.2), index(-0.3), index(-0.3)},
          {index(0.6) - 1, index(0.3) - 1, index(0.3) - 1});
  fillBox(grid, {index(-0.6), index(-0.1), index(-0.1)},
          {index(-0.2) - 1, index(0.1) - 1, index(0.1) - 1});
  const perception::Camera plus = test::lookAt({3, 0, 0}, {0, 0, 0}, 400, 320, 240);
  const perception::Camera minus = test::lookAt({-3, 0, 0}, {0, 0, 0}, 400, 320, 240);
  std::vector<CarvingView> views{{plus, {}}, {minus, {}}};
  const std::vector<perception::ColorImage> colours{uniform(plus, 255, 0, 0),
                                                    uniform(minus, 0, 0, 255)};

  const std::vector<LeafColour> result = surfaceColours(grid, lattice, views, colours);
  const int split = index(0.0);
  std::size_t red_front = 0, blue_back = 0, blue_front = 0;
  for (const LeafColour& c : result) {
    const int i = static_cast<int>(c.leaf % static_cast<std::size_t>(grid.nx));
    const int j = static_cast<int>((c.leaf / static_cast<std::size_t>(grid.nx)) %
                                   static_cast<std::size_t>(grid.ny));
    const int k = static_cast<int>(c.leaf / (static_cast<std::size_t>(grid.nx) * grid.ny));
    ASSERT_TRUE(grid.at(i, j, k));
    const bool front = i >= split;
    const bool red = c.rgb == std::array<std::uint8_t, 3>{255, 0, 0};
    const bool blue = c.rgb == std::array<std::uint8_t, 3>{0, 0, 255};
    ASSERT_TRUE(red || blue) << "each leaf faces only one of the cameras";
    EXPECT_FALSE(!front && red) << "leaf " << i << " " << j << " " << k
                                << " of the back box is hidden from the +x camera";
    red_front += front && red;
    blue_back += !front && blue;
    if (front && blue) {
      ++blue_front;
      // The −x camera sees the front box's back face only around the back box.
      const Eigen::Vector3d centre = lattice.leafCentre(i, j, k);
      EXPECT_GT(std::max(std::abs(centre.y()), std::abs(centre.z())), 0.1)
          << "hidden behind the back box";
    }
  }
  EXPECT_GT(red_front, 100u);
  EXPECT_GE(blue_back, 16u);  // its −x face
  EXPECT_GT(blue_front, 20u);
}

}  // namespace
}  // namespace srps::carving
