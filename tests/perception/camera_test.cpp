#include "perception/camera.hpp"
#include "perception/camera_yaml.hpp"

#include "tests/support/test_data.hpp"
#include "tests/support/thrown_message.hpp"

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

#include <cmath>
#include <fstream>
#include <limits>
#include <random>
#include <string>

namespace srps::perception {
namespace {

namespace fs = std::filesystem;

Eigen::Matrix3d randomRotation(std::mt19937& rng) {
  std::normal_distribution<double> n(0, 1);
  Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
  return q.normalized().toRotationMatrix();
}

Camera sampleCamera(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::Matrix3d K = Eigen::Matrix3d::Identity();
  K(0, 0) = 800 + 200 * u(rng);
  K(1, 1) = 800 + 200 * u(rng);
  K(0, 2) = 320 + 20 * u(rng);
  K(1, 2) = 240 + 20 * u(rng);
  Camera camera =
      cameraFromKRt(K, randomRotation(rng), Eigen::Vector3d(u(rng), u(rng), u(rng)), 640, 480);
  camera.distortion << 0.1 * u(rng), 0.05 * u(rng), 0.002 * u(rng), 0.002 * u(rng), 0.01 * u(rng);
  return camera;
}

// A world point in front of `camera`, inside a cone of half-angle about 30°.
Eigen::Vector3d pointInFront(const Camera& camera, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-0.6, 0.6), depth(0.5, 5);
  const double z = depth(rng);
  return camera.world_T_camera * Eigen::Vector3d(u(rng) * z, u(rng) * z, z);
}

cv::Mat toCv(const Eigen::MatrixXd& m) {
  cv::Mat out(static_cast<int>(m.rows()), static_cast<int>(m.cols()), CV_64F);
  for (int r = 0; r < out.rows; ++r)
    for (int c = 0; c < out.cols; ++c) out.at<double>(r, c) = m(r, c);
  return out;
}

TEST(Camera, ProjectionMatchesOpenCvProjectPointsWithDistortion) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 50; ++trial) {
    const Camera camera = sampleCamera(rng);
    const Eigen::Isometry3d camera_T_world = camera.cameraTWorld();
    cv::Mat rvec;
    cv::Rodrigues(toCv(camera_T_world.linear()), rvec);
    const cv::Mat tvec = toCv(camera_T_world.translation());
    std::vector<cv::Point3d> points;
    std::vector<Eigen::Vector3d> eigen_points;
    for (int i = 0; i < 20; ++i) {
      eigen_points.push_back(pointInFront(camera, rng));
      points.emplace_back(eigen_points.back().x(), eigen_points.back().y(),
                          eigen_points.back().z());
    }
    std::vector<cv::Point2d> distorted, ideal;
    cv::projectPoints(points, rvec, tvec, toCv(camera.K), toCv(camera.distortion), distorted);
    cv::projectPoints(points, rvec, tvec, toCv(camera.K), cv::Mat(), ideal);
    for (std::size_t i = 0; i < points.size(); ++i) {
      const auto pixel = camera.project(eigen_points[i]);
      const auto pinhole = camera.projectUndistorted(eigen_points[i]);
      ASSERT_TRUE(pixel && pinhole);
      EXPECT_NEAR(pixel->x(), distorted[i].x, 1e-7);
      EXPECT_NEAR(pixel->y(), distorted[i].y, 1e-7);
      EXPECT_NEAR(pinhole->x(), ideal[i].x, 1e-7);
      EXPECT_NEAR(pinhole->y(), ideal[i].y, 1e-7);
      // P = K [R t] projects homogeneously to the same pinhole pixel.
      const Eigen::Vector3d h = camera.projectionMatrix() * eigen_points[i].homogeneous();
      EXPECT_NEAR(h.x() / h.z(), pinhole->x(), 1e-7);
      EXPECT_NEAR(h.y() / h.z(), pinhole->y(), 1e-7);
    }
  }
}

TEST(Camera, PointsBehindOrOnTheCameraPlaneDoNotProject) {
  std::mt19937 rng(3);
  const Camera camera = sampleCamera(rng);
  const Eigen::Vector3d behind = camera.world_T_camera * Eigen::Vector3d(0.1, 0.2, -1);
  EXPECT_FALSE(camera.project(behind));
  EXPECT_FALSE(camera.projectUndistorted(behind));
  Camera at_origin = camera;
  at_origin.world_T_camera = Eigen::Isometry3d::Identity();
  EXPECT_FALSE(at_origin.project(Eigen::Vector3d(0.1, 0.2, 0)));
  EXPECT_FALSE(camera.project(Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN())));
  // The optical centre of the camera frame lands on the principal point.
  const auto centre = camera.projectUndistorted(camera.world_T_camera * Eigen::Vector3d(0, 0, 2));
  ASSERT_TRUE(centre);
  EXPECT_NEAR(centre->x(), camera.K(0, 2), 1e-9);
  EXPECT_NEAR(centre->y(), camera.K(1, 2), 1e-9);
}

TEST(Camera, DecompositionMatchesOpenCvDecomposeProjectionMatrix) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 100; ++trial) {
    Eigen::Matrix3d K = Eigen::Matrix3d::Identity();
    K(0, 0) = 500 + 3000 * std::abs(u(rng));
    K(1, 1) = K(0, 0) * (1 + 0.1 * u(rng));
    K(0, 1) = 5 * u(rng);  // general projective cameras have skew
    K(0, 2) = 600 + 100 * u(rng);
    K(1, 2) = 400 + 100 * u(rng);
    const Eigen::Matrix3d R = randomRotation(rng);
    const Eigen::Vector3d t(u(rng), u(rng), 2 + u(rng));
    ProjectionMatrix Rt;
    Rt << R, t;
    // Any non-zero scale, negative ones included, describes the same camera.
    const double scale = (trial % 2 ? -1 : 1) * std::pow(10.0, 3 * u(rng));
    const ProjectionMatrix P = scale * K * Rt;

    const ProjectionDecomposition d = decomposeProjection(P);
    cv::Mat cvK, cvR, cvC;
    cv::decomposeProjectionMatrix(toCv(P), cvK, cvR, cvC);
    // OpenCV leaves the overall sign free; bring its answer to a positive diagonal, then det R = +1
    // (flipping R alone flips the sign of the scale, which P does not fix).
    Eigen::Matrix3d refK, refR;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) {
        refK(r, c) = cvK.at<double>(r, c);
        refR(r, c) = cvR.at<double>(r, c);
      }
    const Eigen::Vector3d d_signs = refK.diagonal().cwiseSign();
    refK = refK * d_signs.asDiagonal();
    refR = d_signs.asDiagonal() * refR;
    if (refR.determinant() < 0) refR = -refR;
    refK /= refK(2, 2);
    const Eigen::Vector3d refC =
        Eigen::Vector3d(cvC.at<double>(0), cvC.at<double>(1), cvC.at<double>(2)) /
        cvC.at<double>(3);

    EXPECT_LT((d.K - K).norm() / K.norm(), 1e-9) << "trial " << trial;
    EXPECT_LT((d.R - R).norm(), 1e-9) << "trial " << trial;
    EXPECT_LT((d.t - t).norm(), 1e-9) << "trial " << trial;
    EXPECT_NEAR(d.scale, scale, 1e-9 * std::abs(scale));
    // OpenCV's Givens-based decomposition carries a little more rounding than ours.
    EXPECT_LT((d.K - refK).norm() / K.norm(), 1e-8) << "trial " << trial;
    EXPECT_LT((d.R - refR).norm(), 1e-8) << "trial " << trial;
    EXPECT_LT((-d.R.transpose() * d.t - refC).norm(), 1e-8) << "trial " << trial;
    EXPECT_NEAR(d.R.determinant(), 1, 1e-12);
    EXPECT_GT(d.K(0, 0), 0);
    EXPECT_GT(d.K(1, 1), 0);
  }
}

TEST(Camera, DecompositionRefusesSingularAndNonFiniteMatrices) {
  ProjectionMatrix P = ProjectionMatrix::Zero();
  P(0, 0) = P(1, 1) = 1;  // third row zero: a camera at infinity
  EXPECT_THROW(decomposeProjection(P), CameraError);
  P(2, 2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(decomposeProjection(P), CameraError);
}

std::string cameraErrorOf(const std::function<void()>& f) {
  return srps::test::thrownMessage<CameraError>(f);
}

TEST(Camera, InconsistentCamerasAreRefusedWithTheReason) {
  const Eigen::Matrix3d K = (Eigen::Matrix3d() << 800, 0, 320, 0, 810, 240, 0, 0, 1).finished();
  const Eigen::Vector3d t(0, 0, 1);
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  EXPECT_NO_THROW(cameraFromKRt(K, I, t, 640, 480));

  Eigen::Matrix3d scaled = I;
  scaled(0, 0) = 1.001;
  EXPECT_NE(
      cameraErrorOf([&] { cameraFromKRt(K, scaled, t, 640, 480); }).find("R is not a rotation"),
      std::string::npos);
  const Eigen::Matrix3d reflection = Eigen::Vector3d(1, 1, -1).asDiagonal();
  EXPECT_NE(cameraErrorOf([&] { cameraFromKRt(K, reflection, t, 640, 480); }).find("det R = -1"),
            std::string::npos);

  Eigen::Matrix3d skewed = K;
  skewed(0, 1) = 0.5;
  EXPECT_NE(cameraErrorOf([&] { cameraFromKRt(skewed, I, t, 640, 480); }).find("skew"),
            std::string::npos);
  CameraCheck allow;
  allow.allow_skew = true;
  EXPECT_NO_THROW(cameraFromKRt(skewed, I, t, 640, 480, allow));

  Eigen::Matrix3d negative = K;
  negative(1, 1) = -810;
  EXPECT_NE(cameraErrorOf([&] {
              cameraFromKRt(negative, I, t, 640, 480);
            }).find("non-positive focal length"),
            std::string::npos);
  Eigen::Matrix3d nan = K;
  nan(0, 2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(cameraErrorOf([&] { cameraFromKRt(nan, I, t, 640, 480); }).find("non-finite"),
            std::string::npos);
  Eigen::Matrix3d unnormalised = 2 * K;
  EXPECT_NE(cameraErrorOf([&] { cameraFromKRt(unnormalised, I, t, 640, 480); }).find("K(2,2)"),
            std::string::npos);
  EXPECT_NE(cameraErrorOf([&] { cameraFromKRt(K, I, t, 0, 480); }).find("image size"),
            std::string::npos);

  Camera camera = cameraFromKRt(K, I, t, 640, 480);
  camera.distortion[1] = std::numeric_limits<double>::infinity();
  EXPECT_NE(cameraErrorOf([&] { validateCamera(camera); }).find("distortion"), std::string::npos);
}

TEST(CameraYaml, RoundTripKeepsEveryNumberAndIsReadableByOpenCv) {
  std::mt19937 rng(5);
  const fs::path dir = test::scratchDir("camera-yaml");
  const Camera camera = sampleCamera(rng);
  const fs::path file = dir / "view.yaml";
  saveCameraYaml(camera, file);
  const Camera loaded = loadCameraYaml(file);
  EXPECT_EQ(loaded.width, 640);
  EXPECT_EQ(loaded.height, 480);
  EXPECT_LT((loaded.K - camera.K).norm(), 1e-12 * camera.K.norm());
  EXPECT_LT((loaded.distortion - camera.distortion).norm(), 1e-15);
  EXPECT_LT((loaded.world_T_camera.matrix() - camera.world_T_camera.matrix()).norm(), 1e-14);

  // OpenCV itself reads the file with the usual key names.
  cv::FileStorage fs(file.string(), cv::FileStorage::READ);
  ASSERT_TRUE(fs.isOpened());
  cv::Mat K, dist, pose;
  fs["camera_matrix"] >> K;
  fs["distortion_coefficients"] >> dist;
  fs["world_T_camera"] >> pose;
  EXPECT_EQ(static_cast<int>(fs["image_width"]), 640);
  EXPECT_DOUBLE_EQ(K.at<double>(0, 0), camera.K(0, 0));
  EXPECT_EQ(dist.total(), 5u);
  EXPECT_DOUBLE_EQ(pose.at<double>(1, 3), camera.world_T_camera.translation().y());
  fs::remove_all(dir);
}

TEST(CameraYaml, APoseNobodyMeasuredIsNeitherWrittenNorAssumed) {
  std::mt19937 rng(6);
  const fs::path dir = test::scratchDir("camera-yaml-pose");
  const Camera camera = sampleCamera(rng);
  const fs::path file = dir / "intrinsics.yaml";
  saveCameraYaml(camera, file, SavedPose::left_out);
  cv::FileStorage fs(file.string(), cv::FileStorage::READ);
  ASSERT_TRUE(fs.isOpened());
  EXPECT_TRUE(fs["world_T_camera"].empty());
  EXPECT_FALSE(fs["camera_matrix"].empty());
  // Read for its intrinsics it says it has no pose; placed in the world it is refused by name.
  const CameraFile intrinsics = readCameraYaml(file);
  EXPECT_FALSE(intrinsics.has_pose);
  EXPECT_LT((intrinsics.camera.K - camera.K).norm(), 1e-12 * camera.K.norm());
  // A camera without a pose is not placed at the world origin.
  const std::string no_pose =
      srps::test::thrownMessage<CameraFileError>([&] { loadCameraYaml(file); });
  EXPECT_EQ(no_pose.rfind(file.string() + ": no 'world_T_camera'", 0), 0u) << no_pose;
  saveCameraYaml(camera, file);
  EXPECT_TRUE(readCameraYaml(file).has_pose);
  fs::remove_all(dir);
}

TEST(CameraYaml, BrokenFilesNameTheFileAndTheProblem) {
  const fs::path dir = test::scratchDir("camera-yaml-bad");
  const auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir / name) << text;
    return dir / name;
  };
  const std::string good_K =
      "camera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n   data: [ 800., 0., "
      "320., 0., 800., 240., "
      "0., 0., 1. ]\n";
  const auto expectError = [&](const fs::path& file, const std::string& needle) {
    const std::string what =
        srps::test::thrownMessage<CameraFileError>([&] { loadCameraYaml(file); });
    EXPECT_EQ(what.rfind(file.string(), 0), 0u) << what;
    EXPECT_NE(what.find(needle), std::string::npos) << file << ": " << what;
  };
  expectError(dir / "absent.yaml", "cannot open");
  expectError(write("no_k.yaml", "%YAML:1.0\nimage_width: 640\nimage_height: 480\n"),
              "missing 'camera_matrix'");
  expectError(write("no_size.yaml", "%YAML:1.0\n" + good_K), "missing 'image_width'");
  expectError(write("garbage.yaml", "%YAML:1.0\nimage_width: [1, 2\n"), "cannot parse");
  expectError(
      write("skew.yaml",
            "%YAML:1.0\nimage_width: 640\nimage_height: 480\ncamera_matrix: !!opencv-matrix\n"
            "   rows: 3\n   cols: 3\n   dt: d\n   data: [ 800., 3., 320., 0., 800., 240., 0., "
            "0., 1. ]\n"),
      "skew");
  expectError(
      write("pose.yaml",
            "%YAML:1.0\nimage_width: 640\nimage_height: 480\n" + good_K +
                "world_T_camera: !!opencv-matrix\n   rows: 4\n   cols: 4\n   dt: d\n   data: [ "
                "2., 0., 0., 0., 0., 1., 0., 0., 0., 0., 1., 0., 0., 0., 0., 1. ]\n"),
      "not a rotation");
  // A matrix size is checked before anything is allocated (found by the camera fuzzer: OpenCV's
  // reader sized a 2 GB buffer from a corrupt `cols`).
  expectError(
      write("huge.yaml",
            "%YAML:1.0\nimage_width: 640\nimage_height: 480\n" + good_K +
                "distortion_coefficients: !!opencv-matrix\n   rows: 1\n   cols: 200000000\n"
                "   dt: d\n   data: [ 0.1, -0.2, 0., 0., 0. ]\n"),
      "'distortion_coefficients' is 1x200000000, not a camera's matrix (at most 16 entries)");
  expectError(
      write("short.yaml",
            "%YAML:1.0\nimage_width: 640\nimage_height: 480\ncamera_matrix: !!opencv-matrix\n"
            "   rows: 3\n   cols: 3\n   dt: d\n   data: [ 800., 0., 320. ]\n"),
      "'camera_matrix' has 3 entries in 'data', but rows x cols = 9");
  // OpenCV's reader threw std::length_error on this one (found by the camera fuzzer).
  expectError(
      write("length.yaml",
            "%YAML:1.0\n---\nimage_width: 640\nimage_height: 480\ncamera_matrix: "
            "!!opeicv-matrix\n   rows: 6\n   cols: 3\n   dt: cols: 4\n   dt: d\n   :ata: [ 1., 0., "
            "0.,, 1. ]"),
      "cannot parse");
  // OpenCV 4.6's reader loops for ever on this one (found by the camera fuzzer's smoke run);
  // yaml-cpp refuses it and names where it breaks.
  expectError(write("endless.yaml", "%YAML:1.\n -N\n:\n-"), "cannot parse: line 3");
  // OpenCV 4.6's reader loops for ever on this one too, which is valid YAML (found by the camera
  // fuzzer's long run): the file is read without OpenCV's parser.
  expectError(write("endless2.yaml", "%YAML:1.\n---h:0\nim--\n "), "not an OpenCV YAML file");
  expectError(write("list.yaml", "%YAML:1.0\n- 1\n- 2\n"), "not an OpenCV YAML file");
  expectError(write("width.yaml", "%YAML:1.0\nimage_width: 6.5\nimage_height: 480\n" + good_K),
              "line 2, column 14: 'image_width' is not an integer");
  expectError(
      write("wide.yaml", "%YAML:1.0\nimage_width: 41222222222222222\nimage_height: 480\n" + good_K),
      "'image_width' is 41222222222222222, out of range");
  expectError(
      write("word.yaml",
            "%YAML:1.0\nimage_width: 640\nimage_height: 480\ncamera_matrix: !!opencv-matrix\n"
            "   rows: 3\n   cols: 3\n   dt: d\n   data: [ 800., 0., 320., 0., x, 240., 0., "
            "0., 1. ]\n"),
      "line 8, column 32: 'camera_matrix': 'data' entry 4 is not a number");
  fs::remove_all(dir);
}

// EPVH's alien: 24 general 3×4 projection matrices, skew included.
TEST(Camera, AlienProjectionMatricesDecomposeIntoCamerasThatReproduceThem) {
  const auto data = test::sharedDataDir();
  SRPS_REQUIRE_DATA(data, "shared data folder");
  const fs::path file = *data / "epvh_alien" / "alien-camera.txt";
  SRPS_REQUIRE_DATA(fs::exists(file) ? std::optional<fs::path>(file) : std::nullopt, file.string());
  // Read independently of the loader: 12 numbers per matrix, blank lines ignored.
  std::ifstream in(file);
  std::vector<ProjectionMatrix> matrices;
  ProjectionMatrix P;
  int k = 0;
  for (double value; in >> value;) {
    P(k / 4, k % 4) = value;
    if (++k == 12) {
      matrices.push_back(P);
      k = 0;
    }
  }
  ASSERT_EQ(matrices.size(), 24u);
  for (std::size_t v = 0; v < matrices.size(); ++v) {
    const Camera camera = cameraFromProjection(matrices[v], 1900, 1600);
    CameraCheck check;
    check.allow_skew = true;
    EXPECT_NO_THROW(validateCamera(camera, check));
    const ProjectionMatrix back = camera.projectionMatrix();
    // Up to scale: compare after the least-squares scale.
    const double scale = back.cwiseProduct(matrices[v]).sum() / back.squaredNorm();
    EXPECT_LT((scale * back - matrices[v]).norm() / matrices[v].norm(), 1e-9) << "view " << v;
  }
}

}  // namespace
}  // namespace srps::perception
