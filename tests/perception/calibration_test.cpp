#include "perception/calibration.hpp"

#include "tests/perception/opencv_images.hpp"
#include "tests/support/test_data.hpp"
#include "tests/support/thrown_message.hpp"

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <fstream>

namespace srps::perception {
namespace {

namespace fs = std::filesystem;

const fs::path kOpenCvData = "/usr/share/doc/opencv-doc/examples/data";

std::vector<fs::path> sampleImages() {
  std::vector<fs::path> images;
  for (int i : {1, 2, 3, 4, 5, 6, 7, 8, 9, 11, 12, 13, 14}) {
    char name[32];
    std::snprintf(name, sizeof name, "left%02d.jpg", i);
    images.push_back(kOpenCvData / name);
  }
  return images;
}

bool sampleImagesPresent() {
  for (const auto& image : sampleImages())
    if (!fs::exists(image)) return false;
  return fs::exists(kOpenCvData / "left_intrinsics.yml");
}

#define REQUIRE_SAMPLE_IMAGES()                                                             \
  do {                                                                                      \
    if (!sampleImagesPresent())                                                             \
      GTEST_SKIP() << "OpenCV's chessboard images (opencv-doc, left01..14.jpg) not found; " \
                      "install them with "                                                  \
                      "scripts/install-deps.sh";                                            \
  } while (0)

using test::fromMat;

cv::Mat toMat(const ColorImage& image) {
  return cv::Mat(image.height, image.width, CV_8UC3, const_cast<std::uint8_t*>(image.bgr.data()))
      .clone();
}

Eigen::Isometry3d pose(const Eigen::Vector3d& rpy, const Eigen::Vector3d& t) {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.linear() = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  p.translation() = t;
  return p;
}

double rotationAngle(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

// Board centre in its own frame, so that synthetic views look at the middle of the board.
Eigen::Vector3d boardCentre(const CalibrationBoard& board) {
  return {(board.cornersX() - 1) * board.square / 2, (board.cornersY() - 1) * board.square / 2, 0};
}

// A view of the board image through the pinhole K [r1 r2 t] (an independent homography), rendered
// at 4× resolution and area-averaged down so that the edges are anti-aliased like a real photo.
cv::Mat syntheticView(const BoardImage& board_image, const Eigen::Matrix3d& K,
                      const Eigen::Isometry3d& camera_T_board, int width, int height) {
  constexpr int kSuper = 4;
  Eigen::Matrix3d plane;
  plane << camera_T_board.linear().col(0), camera_T_board.linear().col(1),
      camera_T_board.translation();
  Eigen::Matrix3d super;  // pixel centres: x_fine = 4 x + 1.5
  super << kSuper, 0, (kSuper - 1) / 2.0, 0, kSuper, (kSuper - 1) / 2.0, 0, 0, 1;
  const Eigen::Matrix3d H = super * K * plane * board_image.pixel_T_board.inverse();
  cv::Mat Hm(3, 3, CV_64F);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) Hm.at<double>(r, c) = H(r, c);
  cv::Mat fine, out;
  cv::warpPerspective(toMat(board_image.image), fine, Hm, cv::Size(width * kSuper, height * kSuper),
                      cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(150, 150, 150));
  cv::resize(fine, out, cv::Size(width, height), 0, 0, cv::INTER_AREA);
  return out;
}

std::vector<Eigen::Isometry3d> ringOfViews(const CalibrationBoard& board, double distance) {
  const Eigen::Isometry3d centre_T_board = pose({0, 0, 0}, -boardCentre(board));
  std::vector<Eigen::Isometry3d> views;
  const double a = 0.45;
  for (const Eigen::Vector3d& rpy :
       {Eigen::Vector3d(a, 0, 0.05), Eigen::Vector3d(-a, 0, -0.1), Eigen::Vector3d(0, a, 0.1),
        Eigen::Vector3d(0, -a, 0), Eigen::Vector3d(a * 0.7, a * 0.7, 0.2),
        Eigen::Vector3d(-a * 0.7, a * 0.7, -0.2)})
    views.push_back(pose({0, 0, 0}, {0.01, -0.005, distance}) * pose(rpy, Eigen::Vector3d::Zero()) *
                    centre_T_board);
  return views;
}

TEST(Calibration, OpenCvSampleMatchesItsPublishedIntrinsics) {
  REQUIRE_SAMPLE_IMAGES();
  cv::FileStorage reference((kOpenCvData / "left_intrinsics.yml").string(), cv::FileStorage::READ);
  ASSERT_TRUE(reference.isOpened());
  cv::Mat K_ref;
  reference["camera_matrix"] >> K_ref;
  const double rms_ref = static_cast<double>(reference["avg_reprojection_error"]);
  const double fx_ref = K_ref.at<double>(0, 0), cx_ref = K_ref.at<double>(0, 2),
               cy_ref = K_ref.at<double>(1, 2);

  CalibrationBoard board;  // 9x6 inner corners, 25 mm
  const CalibrationResult result = calibrateIntrinsics(sampleImages(), board);
  EXPECT_EQ(result.views.size(), 13u);
  EXPECT_TRUE(result.rejected.empty());
  EXPECT_EQ(result.camera.width, 640);
  EXPECT_EQ(result.camera.height, 480);
  EXPECT_NEAR(result.camera.K(0, 0), fx_ref, 0.005 * fx_ref);
  EXPECT_NEAR(result.camera.K(1, 1), fx_ref, 0.005 * fx_ref);
  EXPECT_NEAR(result.camera.K(0, 2), cx_ref, 3.0);
  EXPECT_NEAR(result.camera.K(1, 2), cy_ref, 3.0);
  EXPECT_LE(result.rms_px, 0.41);
  EXPECT_NEAR(result.rms_px, rms_ref, 0.02);

  // The overall RMS is the corner-weighted mean of the per-view ones.
  double sum = 0;
  int corners = 0;
  for (const auto& view : result.views) {
    EXPECT_EQ(view.corners, 54);
    sum += view.rms_px * view.rms_px * view.corners;
    corners += view.corners;
  }
  EXPECT_NEAR(std::sqrt(sum / corners), result.rms_px, 1e-6);
  // OpenCV's own run finds left02.jpg the worst view by far (1.18 px against ≤ 0.38 px).
  EXPECT_EQ(result.views[1].image.filename(), "left02.jpg");
  for (std::size_t i = 0; i < result.views.size(); ++i)
    if (i != 1) {
      EXPECT_LT(result.views[i].rms_px, result.views[1].rms_px) << result.views[i].image;
    }

  // With the reference's own flag (fx = fy) the focal length agrees as closely.
  CalibrationOptions fixed;
  fixed.fix_aspect_ratio = true;
  const CalibrationResult square = calibrateIntrinsics(sampleImages(), board, fixed);
  EXPECT_DOUBLE_EQ(square.camera.K(0, 0), square.camera.K(1, 1));
  EXPECT_NEAR(square.camera.K(0, 0), fx_ref, 0.005 * fx_ref);
  EXPECT_LE(square.rms_px, 0.41);
}

TEST(Calibration, SyntheticChessboardGivesTheTrueCamera) {
  CalibrationBoard board;
  board.columns = 8;
  board.rows = 5;
  board.square = 0.03;
  const BoardImage board_image = renderBoardImage(board, 150, 80);
  Eigen::Matrix3d K;
  K << 620, 0, 318, 0, 615, 243, 0, 0, 1;
  std::vector<DetectedView> views;
  const auto poses = ringOfViews(board, 0.55);
  for (std::size_t v = 0; v < poses.size(); ++v) {
    const auto detection =
        detectBoard(fromMat(syntheticView(board_image, K, poses[v], 640, 480)), board);
    ASSERT_TRUE(detection) << "view " << v;
    ASSERT_EQ(detection->ids.size(), 40u);
    // Independent check of every corner against the pinhole projection of the board: 8x5 inner
    // corners (9x6 squares) are told apart from a half turn by the colour of the corner squares.
    for (std::size_t i = 0; i < detection->ids.size(); ++i) {
      const Eigen::Vector2d truth =
          (K * (poses[v] * board.corner(detection->ids[i]))).hnormalized();
      EXPECT_LT((detection->image_points[i] - truth).norm(), 0.3)
          << "view " << v << " corner " << i;
    }
    // The same view turned by half a turn in the image is found in the same board order.
    const cv::Mat turned = [&] {
      cv::Mat t;
      cv::rotate(syntheticView(board_image, K, poses[v], 640, 480), t, cv::ROTATE_180);
      return t;
    }();
    const auto again = detectBoard(fromMat(turned), board);
    ASSERT_TRUE(again);
    for (std::size_t i = 0; i < again->ids.size(); ++i) {
      const Eigen::Vector2d truth = (K * (poses[v] * board.corner(again->ids[i]))).hnormalized();
      EXPECT_LT((Eigen::Vector2d(639, 479) - again->image_points[i] - truth).norm(), 0.3)
          << "turned view " << v;
    }
    views.push_back({"view" + std::to_string(v), *detection});
  }
  CalibrationOptions options;
  options.zero_tangential = true;
  options.fix_k3 = true;
  const CalibrationResult result = calibrateFromDetections(views, board, 640, 480, options);
  EXPECT_LT(result.rms_px, 0.2);
  EXPECT_NEAR(result.camera.K(0, 0), 620, 620 * 0.005);
  EXPECT_NEAR(result.camera.K(1, 1), 615, 615 * 0.005);
  EXPECT_NEAR(result.camera.K(0, 2), 318, 2.0);
  EXPECT_NEAR(result.camera.K(1, 2), 243, 2.0);
  EXPECT_NEAR(result.camera.distortion[0], 0, 0.02);
}

TEST(Calibration, SyntheticCharucoBoardGivesTheTrueCamera) {
  CalibrationBoard board;
  board.type = BoardType::charuco;
  board.columns = 7;
  board.rows = 5;
  board.square = 0.03;
  board.marker = 0.022;
  board.dictionary = "4X4_50";
  const BoardImage board_image = renderBoardImage(board, 160, 80);
  Eigen::Matrix3d K;
  K << 640, 0, 322, 0, 640, 238, 0, 0, 1;
  std::vector<DetectedView> views;
  const auto poses = ringOfViews(board, 0.5);
  for (std::size_t v = 0; v < poses.size(); ++v) {
    const auto detection =
        detectBoard(fromMat(syntheticView(board_image, K, poses[v], 640, 480)), board);
    ASSERT_TRUE(detection) << "view " << v;
    EXPECT_GE(detection->ids.size(), 16u) << "view " << v;
    // ChArUco corners carry their identity: each must sit on its own projected corner.
    for (std::size_t i = 0; i < detection->ids.size(); ++i) {
      const Eigen::Vector2d truth =
          (K * (poses[v] * board.corner(detection->ids[i]))).hnormalized();
      EXPECT_LT((detection->image_points[i] - truth).norm(), 0.5)
          << "view " << v << " corner " << detection->ids[i] << " d "
          << (detection->image_points[i] - truth).transpose();
    }
    views.push_back({"view" + std::to_string(v), *detection});
  }
  CalibrationOptions options;
  options.zero_tangential = true;
  options.fix_k3 = true;
  const CalibrationResult result = calibrateFromDetections(views, board, 640, 480, options);
  EXPECT_LT(result.rms_px, 0.3);
  EXPECT_NEAR(result.camera.K(0, 0), 640, 640 * 0.01);
  EXPECT_NEAR(result.camera.K(1, 1), 640, 640 * 0.01);
  EXPECT_NEAR(result.camera.K(0, 2), 322, 3.0);
  EXPECT_NEAR(result.camera.K(1, 2), 238, 3.0);
  // Each view's board pose is recovered too.
  for (std::size_t v = 0; v < poses.size(); ++v) {
    EXPECT_LT((result.views[v].camera_T_board.translation() - poses[v].translation()).norm(), 0.005)
        << v;
    EXPECT_LT(rotationAngle(result.views[v].camera_T_board.linear(), poses[v].linear()), 0.01) << v;
  }
}

TEST(Calibration, PnpRecoversAKnownPose) {
  Camera camera;
  camera.K << 700, 0, 330, 0, 702, 245, 0, 0, 1;
  camera.distortion << -0.21, 0.08, 0.001, -0.0005, 0.01;
  camera.width = 640;
  camera.height = 480;
  CalibrationBoard board;
  const Eigen::Isometry3d world_T_board = pose({0.1, -0.2, 0.7}, {0.4, -0.1, 0.02});
  const Eigen::Isometry3d camera_T_board = pose({0, 0, 0}, {0.02, 0.01, 0.5}) *
                                           pose({0.35, -0.25, 0.3}, Eigen::Vector3d::Zero()) *
                                           pose({0, 0, 0}, -boardCentre(board));
  const Eigen::Isometry3d world_T_camera = world_T_board * camera_T_board.inverse();

  // Project the board with OpenCV, independently of our camera model.
  std::vector<cv::Point3d> object;
  for (int id = 0; id < board.cornersX() * board.cornersY(); ++id) {
    const Eigen::Vector3d p = board.corner(id);
    object.emplace_back(p.x(), p.y(), p.z());
  }
  cv::Mat R(3, 3, CV_64F), rvec, tvec(3, 1, CV_64F), K(3, 3, CV_64F), dist(1, 5, CV_64F);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      R.at<double>(r, c) = camera_T_board.linear()(r, c);
      K.at<double>(r, c) = camera.K(r, c);
    }
    tvec.at<double>(r) = camera_T_board.translation()[r];
  }
  for (int i = 0; i < 5; ++i) dist.at<double>(i) = camera.distortion[i];
  cv::Rodrigues(R, rvec);
  std::vector<cv::Point2d> pixels;
  cv::projectPoints(object, rvec, tvec, K, dist, pixels);
  BoardDetection detection;
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    ASSERT_GT(pixels[i].x, 0);
    ASSERT_LT(pixels[i].x, 640);
    ASSERT_GT(pixels[i].y, 0);
    ASSERT_LT(pixels[i].y, 480);
    detection.ids.push_back(static_cast<int>(i));
    detection.image_points.emplace_back(pixels[i].x, pixels[i].y);
  }
  const ExtrinsicResult result = calibrateExtrinsics(camera, detection, board, world_T_board);
  EXPECT_LT((result.world_T_camera.translation() - world_T_camera.translation()).norm(), 1e-6);
  EXPECT_LT(rotationAngle(result.world_T_camera.linear(), world_T_camera.linear()), 1e-6);
  EXPECT_LT((result.camera_T_board.translation() - camera_T_board.translation()).norm(), 1e-6);
  EXPECT_LT(result.rms_px, 1e-6);
  EXPECT_EQ(result.corners, 54);

  // Noise of 0.2 px on the corners moves the pose little and shows in the error.
  cv::RNG rng(7);
  for (auto& p : detection.image_points) p += Eigen::Vector2d(rng.gaussian(0.2), rng.gaussian(0.2));
  const ExtrinsicResult noisy = calibrateExtrinsics(camera, detection, board, world_T_board);
  EXPECT_GT(noisy.rms_px, 0.1);
  EXPECT_LT(noisy.rms_px, 0.3);
  EXPECT_LT((noisy.world_T_camera.translation() - world_T_camera.translation()).norm(), 2e-3);
}

TEST(Calibration, ExtrinsicsFromASyntheticImage) {
  CalibrationBoard board;
  board.type = BoardType::charuco;
  board.columns = 6;
  board.rows = 4;
  board.square = 0.04;
  board.marker = 0.03;
  const BoardImage board_image = renderBoardImage(board, 160, 80);
  Camera camera;
  camera.K << 600, 0, 320, 0, 600, 240, 0, 0, 1;
  camera.width = 640;
  camera.height = 480;
  const Eigen::Isometry3d world_T_board = pose({0, 0, 0.3}, {0.5, 0.2, 0});
  const Eigen::Isometry3d camera_T_board = ringOfViews(board, 0.6)[2];
  const Eigen::Isometry3d world_T_camera = world_T_board * camera_T_board.inverse();
  const fs::path scratch = test::scratchDir("calibration_extrinsics");
  cv::imwrite((scratch / "board.png").string(),
              syntheticView(board_image, camera.K, camera_T_board, 640, 480));
  const ExtrinsicResult result =
      calibrateExtrinsics(camera, scratch / "board.png", board, world_T_board);
  EXPECT_LT((result.world_T_camera.translation() - world_T_camera.translation()).norm(), 2e-3);
  EXPECT_LT(rotationAngle(result.world_T_camera.linear(), world_T_camera.linear()), 5e-3);
  EXPECT_LT(result.rms_px, 0.3);
  fs::remove_all(scratch);
}

std::string calibrationErrorOf(const std::function<void()>& f) {
  return srps::test::thrownMessage<CalibrationError>(f);
}

TEST(Calibration, BadInputsNameTheFile) {
  const fs::path scratch = test::scratchDir("calibration_bad_inputs");
  CalibrationBoard board;
  const fs::path missing = scratch / "missing.png";
  std::string message = calibrationErrorOf([&] { calibrateIntrinsics({missing}, board); });
  EXPECT_NE(message.find(missing.string()), std::string::npos) << message;
  EXPECT_NE(message.find("not found"), std::string::npos) << message;

  // No board in any image: every file is listed with its reason.
  const fs::path blank = scratch / "blank.png", noise = scratch / "noise.png",
                 text = scratch / "text.png";
  cv::imwrite(blank.string(), cv::Mat(120, 160, CV_8UC3, cv::Scalar(200, 200, 200)));
  cv::Mat random(120, 160, CV_8UC3);
  cv::RNG(3).fill(random, cv::RNG::UNIFORM, 0, 255);
  cv::imwrite(noise.string(), random);
  std::ofstream(text) << "not an image\n";
  message = calibrationErrorOf([&] { calibrateIntrinsics({blank, noise, text}, board); });
  EXPECT_NE(message.find("no 9x6 chessboard"), std::string::npos) << message;
  EXPECT_NE(message.find(blank.string() + ": board not found"), std::string::npos) << message;
  EXPECT_NE(message.find(noise.string() + ": board not found"), std::string::npos) << message;
  EXPECT_NE(message.find(text.string() + ": cannot read image"), std::string::npos) << message;

  // Nonsense boards are refused before any image is read.
  CalibrationBoard tiny;
  tiny.columns = 1;
  EXPECT_NE(calibrationErrorOf([&] { calibrateIntrinsics({blank}, tiny); }).find("at least 2x2"),
            std::string::npos);
  CalibrationBoard flat;
  flat.square = 0;
  EXPECT_NE(calibrationErrorOf([&] { validateBoard(flat); }).find("square size"),
            std::string::npos);
  CalibrationBoard charuco;
  charuco.type = BoardType::charuco;
  charuco.marker = 0.03;  // larger than the 25 mm square
  EXPECT_NE(calibrationErrorOf([&] { validateBoard(charuco); }).find("marker size"),
            std::string::npos);
  charuco.marker = 0.02;
  charuco.dictionary = "5X5_7";
  EXPECT_NE(
      calibrationErrorOf([&] { validateBoard(charuco); }).find("unknown ArUco dictionary '5X5_7'"),
      std::string::npos);
  charuco.dictionary = "4x4_50";
  charuco.columns = 12;
  charuco.rows = 12;  // 72 markers, the dictionary has 50
  EXPECT_NE(calibrationErrorOf([&] { validateBoard(charuco); }).find("has 50 markers"),
            std::string::npos);

  EXPECT_EQ(parseBoardSize("9x6"), std::make_pair(9, 6));
  EXPECT_NE(calibrationErrorOf([] { parseBoardSize("9*6"); }).find("'9*6'"), std::string::npos);
  EXPECT_NE(calibrationErrorOf([] { parseBoardSize("x6"); }).find("COLUMNSxROWS"),
            std::string::npos);

  // Extrinsics: an image without the board is named.
  Camera camera;
  camera.K << 150, 0, 80, 0, 150, 60, 0, 0, 1;
  camera.width = 160;
  camera.height = 120;
  message = calibrationErrorOf(
      [&] { calibrateExtrinsics(camera, blank, board, Eigen::Isometry3d::Identity()); });
  EXPECT_NE(message.find(blank.string() + ": board not found"), std::string::npos) << message;
  BoardDetection three;
  three.ids = {0, 1, 2};
  three.image_points.assign(3, Eigen::Vector2d(1, 1));
  EXPECT_NE(calibrationErrorOf([&] {
              calibrateExtrinsics(camera, three, board, Eigen::Isometry3d::Identity());
            }).find("at least 4"),
            std::string::npos);
  BoardDetection out_of_range;
  out_of_range.ids = {0, 1, 2, 54};
  out_of_range.image_points.assign(4, Eigen::Vector2d(1, 1));
  EXPECT_NE(calibrationErrorOf([&] {
              calibrateExtrinsics(camera, out_of_range, board, Eigen::Isometry3d::Identity());
            }).find("corner id 54"),
            std::string::npos);
  fs::remove_all(scratch);
}

TEST(Calibration, WrongBoardSizeOnTheSampleIsRejectedPerFile) {
  REQUIRE_SAMPLE_IMAGES();
  CalibrationBoard wrong;
  wrong.columns = 7;
  wrong.rows = 5;
  std::vector<fs::path> images = sampleImages();
  images.resize(4);
  const std::string message = calibrationErrorOf([&] { calibrateIntrinsics(images, wrong); });
  EXPECT_NE(message.find("no 7x5 chessboard"), std::string::npos) << message;
  for (const auto& image : images)
    EXPECT_NE(message.find(image.string() + ": board not found"), std::string::npos) << message;

  // A mix: the unreadable and the board-less images are reported, the rest calibrate.
  const fs::path scratch = test::scratchDir("calibration_mixed");
  std::ofstream(scratch / "broken.jpg") << "truncated";
  cv::imwrite((scratch / "small.png").string(), cv::Mat(240, 320, CV_8UC3, cv::Scalar(0, 0, 0)));
  std::vector<fs::path> mixed = sampleImages();
  mixed.insert(mixed.begin() + 2, scratch / "broken.jpg");
  mixed.push_back(scratch / "small.png");
  const CalibrationResult result = calibrateIntrinsics(mixed, CalibrationBoard{});
  EXPECT_EQ(result.views.size(), 13u);
  ASSERT_EQ(result.rejected.size(), 2u);
  EXPECT_EQ(result.rejected[0].image, scratch / "broken.jpg");
  EXPECT_EQ(result.rejected[0].reason, "cannot read image");
  EXPECT_EQ(result.rejected[1].image, scratch / "small.png");
  EXPECT_NE(result.rejected[1].reason.find("320x240"), std::string::npos)
      << result.rejected[1].reason;
  fs::remove_all(scratch);
}

}  // namespace
}  // namespace srps::perception
