#include "perception/multiview_dataset.hpp"
#include "perception/camera_yaml.hpp"

#include "tests/support/test_data.hpp"
#include "tests/support/thrown_message.hpp"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <array>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <string>

namespace srps::perception {
namespace {

namespace fs = std::filesystem;

std::optional<fs::path> dataFolder(const std::string& name) {
  const auto data = test::sharedDataDir();
  if (!data || !fs::is_directory(*data / name)) return std::nullopt;
  return *data / name;
}

struct Box {
  Eigen::Vector3d min, max;
  std::vector<Eigen::Vector3d> corners() const {
    std::vector<Eigen::Vector3d> out;
    for (int i = 0; i < 8; ++i)
      out.emplace_back(i & 1 ? max.x() : min.x(), i & 2 ? max.y() : min.y(),
                       i & 4 ? max.z() : min.z());
    return out;
  }
};

// The tight bounding box as the data set's own README.txt states it: two "(x y z)" lines.
std::optional<Box> readmeBox(const fs::path& readme) {
  std::ifstream in(readme);
  std::vector<Eigen::Vector3d> points;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line.front() != '(' || line.find(')') == std::string::npos) continue;
    std::istringstream numbers(line.substr(1, line.find(')') - 1));
    Eigen::Vector3d p;
    std::string rest;
    if (numbers >> p.x() >> p.y() >> p.z() && !(numbers >> rest)) points.push_back(p);
  }
  if (points.size() != 2) return std::nullopt;
  return Box{points[0], points[1]};
}

TEST(MultiViewDataset, MiddleburyDinoRingHas48ValidViewsAndTheBoxIsInEveryGoodView) {
  const auto folder = dataFolder("middlebury_dinoRing");
  SRPS_REQUIRE_DATA(folder, "middlebury_dinoRing");
  const MultiViewDataset dataset = loadDataset(*folder);
  EXPECT_EQ(dataset.format, CameraFormat::middlebury);
  ASSERT_EQ(dataset.views.size(), 48u);
  ASSERT_TRUE(dataset.good_list);
  int good = 0;
  for (const View& view : dataset.views) {
    EXPECT_NO_THROW(validateCamera(view.camera)) << view.image;
    EXPECT_EQ(view.camera.width, 640);
    EXPECT_EQ(view.camera.height, 480);
    good += view.good_silhouette;
  }
  EXPECT_EQ(good, 43);  // dinoR_good_silhouette_images.txt leaves out 10, 11, 16, 17, 18
  EXPECT_FALSE(dataset.views[9].good_silhouette);
  EXPECT_TRUE(dataset.views[0].good_silhouette);

  // The P of the file, K [R t], is reproduced.
  std::ifstream par(*folder / "dinoR_par.txt");
  std::string line;
  std::getline(par, line);
  std::getline(par, line);
  std::istringstream fields(line);
  std::string name;
  fields >> name;
  Eigen::Matrix3d K, R;
  Eigen::Vector3d t;
  for (int k = 0; k < 9; ++k) fields >> K(k / 3, k % 3);
  for (int k = 0; k < 9; ++k) fields >> R(k / 3, k % 3);
  for (int k = 0; k < 3; ++k) fields >> t(k);
  ProjectionMatrix Rt;
  Rt << R, t;
  EXPECT_EQ(dataset.views[0].image.filename(), name);
  // The file's R is orthonormal to 2e-6 only; the loader snaps it to the nearest rotation.
  EXPECT_LT((dataset.views[0].camera.projectionMatrix() - K * Rt).norm(), 1e-5 * (K * Rt).norm());

  // dinoRing's README.txt box. (The shared README quotes dinoSparseRing's box, which is in another
  // frame, every coordinate 0.04 lower: its centre falls outside several dinoRing images.) The
  // README warns that the object is partly outside the field of view in some images, and a box's
  // corners stick out beyond the object: 39 of the 48 views have a corner outside the image, by at
  // most 81 px. So: the centre projects well inside every view, every corner lies in front of the
  // camera and within 100 px of the image.
  const auto box = readmeBox(*folder / "README.txt");
  ASSERT_TRUE(box) << "no bounding box in README.txt";
  int views_with_corner_outside = 0;
  for (const View& view : dataset.views) {
    const auto centre = view.camera.project((box->min + box->max) / 2);
    ASSERT_TRUE(centre);
    EXPECT_TRUE(centre->x() > 100 && centre->x() < 540 && centre->y() > 100 && centre->y() < 380)
        << view.image << ": box centre at " << centre->transpose();
    bool outside = false;
    for (const auto& corner : box->corners()) {
      const auto pixel = view.camera.project(corner);
      ASSERT_TRUE(pixel) << view.image << ": corner behind the camera";
      outside |= !view.camera.inImage(*pixel);
      EXPECT_TRUE(pixel->x() > -100 && pixel->x() < 740 && pixel->y() > -100 && pixel->y() < 580)
          << view.image << ": corner " << corner.transpose() << " -> " << pixel->transpose();
    }
    views_with_corner_outside += outside;
  }
  EXPECT_EQ(views_with_corner_outside, 39);
  const Box shared_readme_box{{-0.061897, -0.018874, -0.057845}, {0.010897, 0.068227, 0.015495}};
  int centre_outside = 0;
  for (const View& view : dataset.views)
    centre_outside += !view.camera.inImage(
        *view.camera.project((shared_readme_box.min + shared_readme_box.max) / 2));
  EXPECT_GT(centre_outside, 0)
      << "the shared README's box was expected to be dinoSparseRing's, not dinoRing's";
}

TEST(MultiViewDataset, MiddleburyDinoSparseRingMatchesTheSharedReadmeBox) {
  const auto folder = dataFolder("middlebury_dinoSparseRing");
  SRPS_REQUIRE_DATA(folder, "middlebury_dinoSparseRing");
  const MultiViewDataset dataset = loadDataset(*folder / "dinoSR_par.txt");
  ASSERT_EQ(dataset.views.size(), 16u);
  int good = 0;
  for (const View& view : dataset.views) good += view.good_silhouette;
  EXPECT_EQ(good, 15);
  // The box quoted in ../shared/data/README.md and in this folder's README.txt: its centre is
  // inside every view, its corners within 100 px of the image (partly outside, as the README
  // warns).
  const Box box{{-0.061897, -0.018874, -0.057845}, {0.010897, 0.068227, 0.015495}};
  const auto own = readmeBox(*folder / "README.txt");
  ASSERT_TRUE(own);
  EXPECT_LT((own->min - box.min).norm() + (own->max - box.max).norm(), 1e-12);
  for (const View& view : dataset.views) {
    const auto centre = view.camera.project((box.min + box.max) / 2);
    ASSERT_TRUE(centre);
    EXPECT_TRUE(view.camera.inImage(*centre)) << view.image;
    for (const auto& corner : box.corners()) {
      const auto pixel = view.camera.project(corner);
      ASSERT_TRUE(pixel);
      EXPECT_TRUE(pixel->x() > -100 && pixel->x() < 740 && pixel->y() > -100 && pixel->y() < 580)
          << view.image << ": " << pixel->transpose();
    }
  }
}

// The shared README calls them all 1900×1600; the files come in three crops, one per intrinsic
// calibration (8 views each), and the loader takes the size from each file.
TEST(MultiViewDataset, EpvhAlienProjectionMatricesGive24ValidViews) {
  const auto folder = dataFolder("epvh_alien");
  SRPS_REQUIRE_DATA(folder, "epvh_alien");
  const MultiViewDataset dataset = loadDataset(*folder);
  EXPECT_EQ(dataset.format, CameraFormat::projection_matrices);
  EXPECT_EQ(dataset.camera_file.filename(), "alien-camera.txt");
  ASSERT_EQ(dataset.views.size(), 24u);
  std::ifstream in(dataset.camera_file);
  CameraCheck check;
  check.allow_skew = true;
  for (std::size_t v = 0; v < dataset.views.size(); ++v) {
    const View& view = dataset.views[v];
    EXPECT_EQ(view.image.filename().string(),
              (std::ostringstream() << std::setw(4) << std::setfill('0') << v << ".jpg").str());
    const std::array<int, 3> widths{1900, 1600, 1400}, heights{1600, 1400, 1400};
    EXPECT_EQ(view.camera.width, widths[v / 8]) << view.image;
    EXPECT_EQ(view.camera.height, heights[v / 8]) << view.image;
    EXPECT_TRUE(view.camera.inImage(view.camera.K.block<2, 1>(0, 2)))
        << view.image << ": principal point";
    EXPECT_NO_THROW(validateCamera(view.camera, check));
    ProjectionMatrix P;
    for (int k = 0; k < 12; ++k) in >> P(k / 4, k % 4);
    const ProjectionMatrix back = view.camera.projectionMatrix();
    const double scale = back.cwiseProduct(P).sum() / back.squaredNorm();
    EXPECT_LT((scale * back - P).norm() / P.norm(), 1e-9) << view.image;
  }
}

// ---- broken data sets, written into a scratch folder ----

class BrokenDataset : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::scratchDir("broken-dataset"); }
  void TearDown() override { fs::remove_all(dir_); }

  void image(const std::string& name, int width = 8, int height = 6) {
    fs::create_directories((dir_ / name).parent_path());
    cv::imwrite((dir_ / name).string(), cv::Mat(height, width, CV_8UC3, cv::Scalar(10, 200, 30)));
  }
  fs::path text(const std::string& name, const std::string& content) {
    fs::create_directories((dir_ / name).parent_path());
    std::ofstream(dir_ / name) << content;
    return dir_ / name;
  }
  // Expects loadDataset to fail with a message starting "<file>:<line>:" (line 0: no line).
  void expectError(const std::string& file, int line, const std::string& needle) {
    const std::string what = srps::test::thrownMessage<DatasetError>([&] { loadDataset(dir_); });
    const fs::path named = file.empty() ? dir_ : dir_ / file;
    const std::string where = named.string() + (line > 0 ? ":" + std::to_string(line) + ":" : ":");
    EXPECT_EQ(what.rfind(where, 0), 0u) << what << "\n  expected to start with " << where;
    EXPECT_NE(what.find(needle), std::string::npos) << what << "\n  expected to contain " << needle;
  }

  fs::path dir_;
};

const std::string kK = "800 0 4 0 800 3 0 0 1";
const std::string kR = "1 0 0 0 1 0 0 0 1";
const std::string kT = "0 0 1";
std::string parLine(const std::string& name, const std::string& K = kK, const std::string& R = kR,
                    const std::string& t = kT) {
  return name + " " + K + " " + R + " " + t + "\n";
}

TEST_F(BrokenDataset, AGoodMiddleburyFolderLoads) {
  image("a.png");
  image("b.png");
  text("x_par.txt", "2\n" + parLine("a.png") + parLine("b.png"));
  text("x_good_silhouette_images.txt", "b.png\n");
  image("masks/a.png");
  const MultiViewDataset dataset = loadDataset(dir_);
  ASSERT_EQ(dataset.views.size(), 2u);
  EXPECT_FALSE(dataset.views[0].good_silhouette);
  EXPECT_TRUE(dataset.views[1].good_silhouette);
  EXPECT_TRUE(dataset.views[0].mask);
  EXPECT_FALSE(dataset.views[1].mask);
  EXPECT_EQ(dataset.views[0].camera.width, 8);
  EXPECT_EQ(dataset.views[0].camera.height, 6);
}

TEST_F(BrokenDataset, MiddleburyCountMismatch) {
  image("a.png");
  text("x_par.txt", "2\n" + parLine("a.png"));
  expectError("x_par.txt", 1, "header says 2 views but 1 camera lines follow");
}

TEST_F(BrokenDataset, MiddleburyMissingImage) {
  image("a.png");
  text("x_par.txt", "2\n" + parLine("a.png") + parLine("gone.png"));
  expectError("x_par.txt", 3, "gone.png' not found");
}

TEST_F(BrokenDataset, MiddleburyNonRotation) {
  image("a.png");
  text("x_par.txt", "1\n" + parLine("a.png", kK, "1 0 0 0 1 0 0 0.1 1"));
  expectError("x_par.txt", 2, "R is not a rotation");
}

TEST_F(BrokenDataset, MiddleburyReflection) {
  image("a.png");
  text("x_par.txt", "1\n" + parLine("a.png", kK, "1 0 0 0 1 0 0 0 -1"));
  expectError("x_par.txt", 2, "det R = -1");
}

TEST_F(BrokenDataset, MiddleburySkew) {
  image("a.png");
  text("x_par.txt", "1\n\n" + parLine("a.png", "800 2 4 0 800 3 0 0 1"));
  expectError("x_par.txt", 3, "skew");
}

TEST_F(BrokenDataset, MiddleburyNegativeFocalLength) {
  image("a.png");
  text("x_par.txt", "1\n" + parLine("a.png", "-800 0 4 0 800 3 0 0 1"));
  expectError("x_par.txt", 2, "non-positive focal length");
}

TEST_F(BrokenDataset, MiddleburyUnparsableNumber) {
  image("a.png");
  text("x_par.txt", "1\n" + parLine("a.png", "800 0 4 0 8x0 3 0 0 1"));
  expectError("x_par.txt", 2, "field 6 (k22) '8x0' is not a finite number");
}

TEST_F(BrokenDataset, MiddleburyNaN) {
  image("a.png");
  text("x_par.txt", "1\n" + parLine("a.png", kK, kR, "0 nan 1"));
  expectError("x_par.txt", 2, "field 21 (t2) 'nan'");
}

TEST_F(BrokenDataset, MiddleburyWrongFieldCount) {
  image("a.png");
  text("x_par.txt", "1\na.png 1 2 3\n");
  expectError("x_par.txt", 2, "expected 22 fields");
}

TEST_F(BrokenDataset, MiddleburyBadHeader) {
  image("a.png");
  text("x_par.txt", "two\n" + parLine("a.png"));
  expectError("x_par.txt", 1, "view count 'two'");
}

TEST_F(BrokenDataset, MiddleburyGoodListNamesAnUnknownImage) {
  image("a.png");
  text("x_par.txt", "1\n" + parLine("a.png"));
  text("x_good_silhouette_images.txt", "a.png\nz.png\n");
  expectError("x_good_silhouette_images.txt", 2, "'z.png' is not in x_par.txt");
}

TEST_F(BrokenDataset, AnUnreadableImage) {
  text("a.png", "not a png");
  text("x_par.txt", "1\n" + parLine("a.png"));
  expectError("x_par.txt", 2, "not a readable image");
}

TEST_F(BrokenDataset, MaskOfTheWrongSize) {
  image("a.png");
  image("masks/a.png", 4, 4);
  text("x_par.txt", "1\n" + parLine("a.png"));
  expectError("masks/a.png", 0, "mask is 4x4 but image 'a.png' is 8x6");
}

const std::string kP = "800 0 4 1\n0 800 3 2\n0 0 1 3\n";

TEST_F(BrokenDataset, AGoodProjectionMatrixFolderLoads) {
  image("images/0.jpg");
  image("images/1.jpg");
  text("obj-camera.txt", kP + "\n" + "-800 0 -4 1\n0 -800 -3 2\n0 0 -1 3\n");
  const MultiViewDataset dataset = loadDataset(dir_);
  ASSERT_EQ(dataset.views.size(), 2u);
  EXPECT_EQ(dataset.views[1].image.filename(), "1.jpg");
  EXPECT_NEAR(dataset.views[1].camera.K(0, 0), 800, 1e-9);
  EXPECT_NEAR(dataset.views[1].camera.cameraTWorld().translation().z(), -3, 1e-9);
}

TEST_F(BrokenDataset, ProjectionMatricesMoreThanImages) {
  image("images/0.jpg");
  text("obj-camera.txt", kP + "\n" + kP);
  expectError("obj-camera.txt", 5, "2 projection matrices but 1 images");
}

TEST_F(BrokenDataset, ProjectionMatricesFewerThanImages) {
  image("images/0.jpg");
  image("images/1.jpg");
  text("obj-camera.txt", kP);
  expectError("obj-camera.txt", 3, "1 projection matrices but 2 images");
}

TEST_F(BrokenDataset, ProjectionMatrixWithABlankLineInside) {
  image("images/0.jpg");
  image("images/1.jpg");
  text("obj-camera.txt", "800 0 4 1\n0 800 3 2\n\n0 0 1 3\n" + kP);
  expectError("obj-camera.txt", 4, "separated from its row 2 by a blank line");
}

TEST_F(BrokenDataset, ProjectionMatrixRowWithFiveNumbers) {
  image("images/0.jpg");
  text("obj-camera.txt", "800 0 4 1 9\n0 800 3 2\n0 0 1 3\n");
  expectError("obj-camera.txt", 1, "expected 4 numbers in row 1 of projection matrix 1");
}

TEST_F(BrokenDataset, ProjectionMatrixIncomplete) {
  image("images/0.jpg");
  image("images/1.jpg");
  text("obj-camera.txt", kP + "\n800 0 4 1\n");
  expectError("obj-camera.txt", 5, "projection matrix 2 has only 1 of 3 rows");
}

TEST_F(BrokenDataset, ProjectionMatrixUnparsable) {
  image("images/0.jpg");
  text("obj-camera.txt", "800 0 4 1\n0 800 3 2\n0 0 1 3,5\n");
  expectError("obj-camera.txt", 3, "field 4 (p34) '3,5'");
}

TEST_F(BrokenDataset, ProjectionMatrixSingular) {
  image("images/0.jpg");
  text("obj-camera.txt", "800 0 4 1\n0 800 3 2\n0 0 0 3\n");
  expectError("obj-camera.txt", 1, "singular");
}

TEST_F(BrokenDataset, YamlCamerasLoadAndMismatchesAreNamed) {
  image("v0.png");
  image("v1.png");
  Camera camera;
  camera.K << 800, 0, 4, 0, 800, 3, 0, 0, 1;
  camera.width = 8;
  camera.height = 6;
  saveCameraYaml(camera, dir_ / "v0.yaml");
  camera.world_T_camera.translation() << 0.1, 0.2, 0.3;
  saveCameraYaml(camera, dir_ / "v1.yaml");
  const MultiViewDataset dataset = loadDataset(dir_);
  EXPECT_EQ(dataset.format, CameraFormat::opencv_yaml);
  ASSERT_EQ(dataset.views.size(), 2u);
  EXPECT_NEAR(dataset.views[1].camera.world_T_camera.translation().z(), 0.3, 1e-15);

  camera.width = 9;
  saveCameraYaml(camera, dir_ / "v1.yaml");
  expectError("v1.yaml", 0, "image_width x image_height = 9x6 but 'v1.png' is 8x6");
  camera.width = 8;
  saveCameraYaml(camera, dir_ / "v1.yaml");
  saveCameraYaml(camera, dir_ / "v2.yaml");
  expectError("v2.yaml", 0, "no image 'v2.");
}

TEST_F(BrokenDataset, AFolderWithoutCameras) {
  image("a.png");
  expectError("", 0, "no cameras found");
}

TEST(MultiViewDatasetErrors, AMissingPath) {
  EXPECT_THROW(loadDataset("/nonexistent/srps/dataset"), DatasetError);
}

}  // namespace
}  // namespace srps::perception
