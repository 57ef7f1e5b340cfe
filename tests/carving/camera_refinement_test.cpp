#include "carving/camera_refinement.hpp"

#include "modeling/geometry/mesh_io.hpp"
#include "tests/carving/synthetic_views.hpp"
#include "tests/support/test_data.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace srps::carving {
namespace {

// The camera a calibration a few pixels off would give: its image moved by a similarity (shift
// and a rotation about the image centre), P' = T P.
perception::Camera miscalibrated(const perception::Camera& camera, const Eigen::Vector2d& shift,
                                 double rotation) {
  const Eigen::Vector2d centre((camera.width - 1) / 2.0, (camera.height - 1) / 2.0);
  Eigen::Matrix3d T = Eigen::Matrix3d::Identity();
  T.topLeftCorner<2, 2>() << std::cos(rotation), -std::sin(rotation), std::sin(rotation),
      std::cos(rotation);
  T.topRightCorner<2, 1>() = centre - T.topLeftCorner<2, 2>() * centre + shift;
  return perception::cameraFromProjection(T * camera.projectionMatrix(), camera.width,
                                          camera.height);
}

// Mean distance between the pixels two cameras give the mesh's vertices.
double meanImageDisagreement(const perception::Camera& a, const perception::Camera& b,
                             const modeling::Mesh& mesh) {
  double sum = 0;
  for (const auto& v : mesh.vertices) sum += (*a.project(v) - *b.project(v)).norm();
  return sum / static_cast<double>(mesh.vertexCount());
}

// Silhouettes rendered with the true cameras, four of 24 cameras then given 2.7–3.6 px off: the
// refinement brings them back to about half a pixel. It moves every view a little towards where
// the other views' hull is looser than the object (measured: up to 1.4 px; the silhouettes are
// pixel masks and the hull has leaves of 3.7 px here), so the others stay within 1.5 px.
TEST(CameraRefinement, RecoversCamerasAFewPixelsOff) {
  const auto path = srps::test::cgalMesh("elephant.off");
  SRPS_REQUIRE_DATA(path, "libcgal-demo's elephant.off");
  const modeling::Mesh mesh = test::normalised(modeling::loadMesh(*path), 1.0);
  const std::vector<perception::Camera> truth = test::ringAndSphere(12, 12, 3.0, 900, 640, 480);
  std::vector<CarvingView> views = test::renderViews(mesh, truth);
  const std::vector<std::size_t> off = {1, 6, 14, 19};
  const std::vector<Eigen::Vector2d> shifts = {{3, -2}, {-2.5, 1}, {0, 3.5}, {2, 2}};
  for (std::size_t n = 0; n < off.size(); ++n)
    views[off[n]].camera = miscalibrated(truth[off[n]], shifts[n], n % 2 ? 0.004 : -0.003);

  const modeling::AlignedBox volume{Eigen::Vector3d::Constant(-0.6),
                                    Eigen::Vector3d::Constant(0.6)};
  CameraRefinementOptions options;
  options.resolution = 96;
  const CameraRefinement refined = refineCameras(views, volume, options);
  ASSERT_EQ(refined.views.size(), views.size());
  for (std::size_t v = 0; v < views.size(); ++v) {
    SCOPED_TRACE(v);
    const double before = meanImageDisagreement(views[v].camera, truth[v], mesh);
    const double after = meanImageDisagreement(refined.views[v].camera, truth[v], mesh);
    const bool was_off = std::find(off.begin(), off.end(), v) != off.end();
    if (was_off) {
      EXPECT_GT(before, 2.5);
      EXPECT_LT(after, 0.3 * before);
      EXPECT_GT(refined.corrections[v].largest_motion_px, 1.5);
      EXPECT_GT(refined.corrections[v].iou_after, refined.corrections[v].iou_before + 0.02);
    } else {
      EXPECT_LT(after, 1.5);
    }
  }
}

TEST(CameraRefinement, TwoViewsAreTooFewToRefine) {
  const std::vector<perception::Camera> cameras = test::ringAndSphere(2, 0, 3.0);
  const modeling::Mesh cube =
      modeling::makeBox(Eigen::Vector3d::Constant(-0.25), Eigen::Vector3d::Constant(0.25));
  const std::vector<CarvingView> views = test::renderViews(cube, cameras);
  EXPECT_THROW(refineCameras(views, {Eigen::Vector3d::Constant(-1), Eigen::Vector3d::Constant(1)}),
               CarvingError);
}

}  // namespace
}  // namespace srps::carving
