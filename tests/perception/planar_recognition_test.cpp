// 2-D recognition on OpenCV's own feature-matching example (opencv-doc): box.png, the face of a
// biscuit box, in box_in_scene.png, a cluttered photograph in which the box lies tilted and half
// covered by another box.

#include "perception/planar_recognition.hpp"
#include "perception/silhouette.hpp"
#include "tests/perception/opencv_images.hpp"

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <filesystem>

namespace fs = std::filesystem;
using namespace srps;

namespace {

const fs::path kData = "/usr/share/doc/opencv-doc/examples/data";

#define SRPS_REQUIRE_BOX_IMAGES()                                                           \
  do {                                                                                      \
    if (!fs::exists(kData / "box_in_scene.png"))                                            \
      GTEST_SKIP() << "opencv-doc's box.png / box_in_scene.png not found; install it with " \
                      "scripts/install-deps.sh";                                            \
  } while (0)

}  // namespace

// Checked by hand: points read off 8-16× enlargements of both images with a pixel grid, where
// both images show them plainly: the box's top-left corner, and three corners of the photograph
// window printed on the box (its top-right corner lies under the other box). Their positions in
// box.png and in the scene:
//   box corner (3.5, 2.5) at (119.5, 161.5); window top-left (140.5, 18.8) at (185.0, 177.5);
//   window bottom-left (139.5, 203.5) at (166.0, 271.5); window bottom-right (279.5, 203.5) at
//   (243.5, 282.5).
// The found homography must carry each to within 2.5 px of the hand reading. box.png's corners
// (0, 0) (324, 0) (324, 223) (0, 223) through the homography of those four points fall at
// (118.1, 160.2) (278.2, 180.6) (267.4, 297.5) (87.4, 271.6); three of them lie near the points
// read and must agree to 5 px. The top-right one is hidden, and 150 px from every point read an
// extrapolation by hand is not good to 5 px: it is printed, not held.
TEST(PlanarRecognition, FindsTheBoxInTheClutteredScene) {
  SRPS_REQUIRE_BOX_IMAGES();
  const auto reference = perception::loadColorImage(kData / "box.png");
  const auto scene = perception::loadColorImage(kData / "box_in_scene.png");
  const auto found = perception::findPlanarTarget(reference, scene);
  ASSERT_TRUE(found.has_value());
  const Eigen::Vector2d in_box[4] = {{3.5, 2.5}, {140.5, 18.8}, {139.5, 203.5}, {279.5, 203.5}};
  const Eigen::Vector2d in_scene[4] = {
      {119.5, 161.5}, {185.0, 177.5}, {166.0, 271.5}, {243.5, 282.5}};
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector2d mapped =
        (found->scene_H_reference * in_box[k].homogeneous()).hnormalized();
    EXPECT_LT((mapped - in_scene[k]).norm(), 2.5)
        << "point " << k << " maps to " << mapped.transpose();
  }
  const Eigen::Vector2d corners_by_hand[4] = {
      {118.1, 160.2}, {278.2, 180.6}, {267.4, 297.5}, {87.4, 271.6}};
  for (int k = 0; k < 4; ++k) {
    const double off = (found->corners[static_cast<std::size_t>(k)] - corners_by_hand[k]).norm();
    std::cout << "corner " << k << ": " << found->corners[static_cast<std::size_t>(k)].transpose()
              << ", " << off << " px from the hand extrapolation\n";
    if (k != 1) {
      EXPECT_LT(off, 5.0) << "corner " << k;
    }
  }
  std::cout << found->matches << " matches, " << found->inliers << " inliers, RMS "
            << found->inlier_rms_px << " px\n";
  EXPECT_GE(found->inliers, 20u);
  EXPECT_LT(found->inlier_rms_px, 2.0);
}

TEST(PlanarRecognition, AbsentTargetIsNotFound) {
  SRPS_REQUIRE_BOX_IMAGES();
  const auto reference = perception::loadColorImage(kData / "box.png");
  // OpenCV's graffiti wall photograph: texture everywhere, no box.
  const auto scene = perception::loadColorImage(kData / "graf1.png");
  EXPECT_FALSE(perception::findPlanarTarget(reference, scene).has_value());
}

// The box face 10 cm wide, seen by a known camera 40 cm away and turned 35° about a tilted axis:
// the image drawn here by warping box.png through K [r1 r2 t] (independent of the code under
// test). The recovered pose matches to a millimetre and a degree.
TEST(PlanarRecognition, RecoversTheTargetPoseWithACalibratedCamera) {
  SRPS_REQUIRE_BOX_IMAGES();
  const cv::Mat box = cv::imread((kData / "box.png").string(), cv::IMREAD_COLOR);
  perception::Camera camera;
  camera.K << 600, 0, 319.5, 0, 600, 239.5, 0, 0, 1;
  camera.width = 640;
  camera.height = 480;
  const double width_m = 0.10, metres_per_px = width_m / box.cols;
  Eigen::Isometry3d truth = Eigen::Isometry3d::Identity();
  truth.linear() = Eigen::AngleAxisd(35.0 * M_PI / 180, Eigen::Vector3d(1, 0.5, 0.2).normalized())
                       .toRotationMatrix();
  truth.translation() = Eigen::Vector3d(-0.04, -0.02, 0.40);
  Eigen::Matrix3d plane;
  plane.col(0) = truth.linear().col(0) * metres_per_px;
  plane.col(1) = truth.linear().col(1) * metres_per_px;
  plane.col(2) = truth.translation();
  const Eigen::Matrix3d H = camera.K * plane;
  cv::Mat Hcv(3, 3, CV_64F);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) Hcv.at<double>(r, c) = H(r, c);
  cv::Mat scene(480, 640, CV_8UC3, cv::Scalar(90, 110, 120));
  cv::warpPerspective(box, scene, Hcv, scene.size(), cv::INTER_LINEAR, cv::BORDER_TRANSPARENT);

  const auto found =
      perception::findPlanarTarget(test::fromMat(box), test::fromMat(scene), {}, &camera, width_m);
  ASSERT_TRUE(found.has_value());
  ASSERT_TRUE(found->camera_T_target.has_value());
  const Eigen::Isometry3d error = truth.inverse() * *found->camera_T_target;
  std::cout << "pose error " << 1000 * error.translation().norm() << " mm, "
            << Eigen::AngleAxisd(error.linear()).angle() * 180 / M_PI << " deg, RMS "
            << found->pose_rms_px << " px\n";
  EXPECT_LT(error.translation().norm(), 0.001);
  EXPECT_LT(Eigen::AngleAxisd(error.linear()).angle(), M_PI / 180);
  EXPECT_LT(found->pose_rms_px, 1.0);
}
