#include "modeling/geometry/mesh_decimation.hpp"

#include "modeling/geometry/detail/mesh_self_intersection.hpp"
#include "modeling/geometry/mesh_from_occupancy.hpp"
#include "modeling/geometry/mesh_io.hpp"
#include "modeling/geometry/mesh_measures.hpp"
#include "modeling/geometry/mesh_topology.hpp"
#include "tests/support/test_data.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace srps::modeling {
namespace {

// Real meshes from libcgal-demo that cross nowhere, decimated to 2 % of their triangles. CGAL's
// simplification with its default Lindstrom–Turk policies and no crossing test leaves each of
// them crossing itself (measured: femur 21 pairs, couplingdown 47, elephant 11); with the test,
// none may cross, and the result stays closed and manifold, near the triangle count asked and
// near the volume.
TEST(MeshDecimation, NoCollapseMakesTheSurfaceCrossItself) {
  for (const std::string name : {"femur.off", "couplingdown.off", "elephant.off"}) {
    SCOPED_TRACE(name);
    const auto file = srps::test::cgalMesh(name);
    SRPS_REQUIRE_DATA(file, "libcgal-demo mesh " + name);
    const Mesh input = loadMesh(*file);
    ASSERT_EQ(findSelfIntersections(input, 0).count, 0u);
    const std::size_t target =
        std::max<std::size_t>(100, static_cast<std::size_t>(0.02 * input.triangleCount()));
    const Mesh output = decimateMesh(input, target);
    EXPECT_EQ(findSelfIntersections(output, 0).count, 0u);
    const MeshTopology topology = analyzeTopology(output);
    EXPECT_TRUE(topology.closed());
    EXPECT_TRUE(topology.manifold());
    EXPECT_LE(output.triangleCount(), target + target / 5);
    EXPECT_GE(output.triangleCount(), target - 2);
    EXPECT_NEAR(signedVolume(output), signedVolume(input), 0.1 * std::abs(signedVolume(input)));
  }
}

TEST(MeshDecimation, ANonManifoldMeshIsRefusedWithAClearError) {
  VoxelGrid grid(2, 2, 1, 1.0, Eigen::Vector3d::Zero());
  grid.set(0, 0, 0, true);
  grid.set(1, 1, 0, true);
  EXPECT_THROW(decimateMesh(makeVoxelSurface(grid), 4), std::invalid_argument);
}

}  // namespace
}  // namespace srps::modeling
