// `srps recognize` as a user runs it, on OpenCV's surface-matching scans (opencv-doc).

#include "modeling/geometry/mesh_io.hpp"
#include "modeling/geometry/primitive_meshes.hpp"
#include "modeling/world/scene_description.hpp"
#include "tests/apps/cli_process.hpp"
#include "tests/support/test_data.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <Eigen/Geometry>

#include <fstream>

namespace fs = std::filesystem;
using namespace srps;
using ::testing::HasSubstr;

namespace {

const fs::path kSurfaceMatching = "/usr/share/doc/opencv-doc/examples/surface_matching/data";

fs::path writeLibrary(const fs::path& folder) {
  fs::create_directories(folder);
  std::ofstream(folder / "library.yaml")
      << "units: mm\nobjects:\n  - name: parasaurolophus\n    mesh: "
      << (kSurfaceMatching / "parasaurolophus_6700.ply").string()
      << "\n    mu: 0.6\n    mass: 0.25\n";
  return folder;
}

}  // namespace

TEST(RecognizeCli, FindsTheParasaurolophusAndWritesASceneOfIt) {
  if (!fs::exists(kSurfaceMatching / "rs22_proc2.ply"))
    GTEST_SKIP() << "OpenCV's surface-matching data (opencv-doc) not found; install it with "
                    "scripts/install-deps.sh";
  const fs::path dir = test::scratchDir("recognize_cli");
  const fs::path library = writeLibrary(dir / "library");
  const std::string cell = std::string(SRPS_SOURCE_DIR) + "/data/scenes/pipeline_cell.yaml";
  const test::ProcessResult run = test::srps(
      "recognize --library " + library.string() + " " +
          (kSurfaceMatching / "rs22_proc2.ply").string() + " --units mm --out " +
          (dir / "detections.json").string() + " --scene-out " + (dir / "scene.yaml").string() +
          " --scene " + cell + " --input-pose 0.6 0 0.2 0 0 90",
      dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json result = nlohmann::json::parse(test::slurp(dir / "detections.json"));
  ASSERT_EQ(result["detections"].size(), 1u);
  const nlohmann::json& found = result["detections"][0];
  EXPECT_EQ(found["name"], "parasaurolophus");
  EXPECT_GT(found["score"].get<double>(), 0.4);
  EXPECT_EQ(result["inputs"][0]["kind"], "scan mesh");
  Eigen::Matrix4d pose;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) pose(r, c) = found["pose"][r][c].get<double>();
  const Eigen::Matrix3d rotation = pose.topLeftCorner<3, 3>();
  EXPECT_LT((rotation.transpose() * rotation - Eigen::Matrix3d::Identity()).norm(), 1e-9);
  EXPECT_NEAR(rotation.determinant(), 1.0, 1e-9);
  EXPECT_EQ(pose.row(3), Eigen::RowVector4d(0, 0, 0, 1));

  // The scene: the cell's bodies plus the detection, placed by world_T_input, with the library's
  // properties.
  const modeling::Scene scene = modeling::loadScene(dir / "scene.yaml");
  ASSERT_EQ(scene.objects.size(), 1u);
  EXPECT_EQ(scene.objects[0].name, "parasaurolophus");
  EXPECT_DOUBLE_EQ(scene.objects[0].mu, 0.6);
  EXPECT_DOUBLE_EQ(scene.objects[0].mass, 0.25);
  EXPECT_EQ(scene.obstacles.size(), 3u);
  Eigen::Isometry3d world_T_input = Eigen::Isometry3d::Identity();
  world_T_input.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  world_T_input.translation() = Eigen::Vector3d(0.6, 0, 0.2);
  EXPECT_LT((scene.objects[0].world_T_object.matrix() -
             (world_T_input * Eigen::Isometry3d(pose)).matrix())
                .norm(),
            1e-9);
}

TEST(RecognizeCli, BadInputIsAClearErrorAndNothingIsWritten) {
  const fs::path dir = test::scratchDir("recognize_cli_bad");
  const fs::path library = dir / "library";
  fs::create_directories(library);
  modeling::saveMesh(modeling::makeBox({0, 0, 0}, {1, 1, 1}), library / "cube.ply");
  std::ofstream(dir / "empty.pcd")
      << "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 0\n"
         "HEIGHT 1\nPOINTS 0\nDATA ascii\n";

  test::ProcessResult run = test::srps(
      "recognize --library " + (dir / "none").string() + " " + (dir / "empty.pcd").string(), dir);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_THAT(run.err, HasSubstr("none: no such folder (a model library is a folder of meshes)"));

  run = test::srps("recognize --library " + library.string() + " " + (dir / "empty.pcd").string(),
                   dir);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_THAT(run.err, HasSubstr("empty.pcd: the cloud has no points"));

  run = test::srps("recognize --library " + library.string() + " " + (dir / "missing.ply").string(),
                   dir);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_THAT(run.err, HasSubstr("missing.ply"));

  run =
      test::srps("recognize --library " + library.string() + " " + (library / "cube.ply").string() +
                     " --out " + (dir / "no" / "such" / "folder.json").string(),
                 dir);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_THAT(run.err, HasSubstr("folder.json: cannot write it: the folder"));

  run = test::srps("recognize --library " + library.string() + " " +
                       (library / "cube.ply").string() + " --min-score 2",
                   dir);
  EXPECT_EQ(run.exit_code, 2);
  run = test::srps("recognize --library " + library.string() + " " +
                       (library / "cube.ply").string() + " --units inch",
                   dir);
  EXPECT_EQ(run.exit_code, 2);
}

// 2-D: box.png as the reference image of a library object, found in box_in_scene.png (opencv-doc).
TEST(RecognizeCli, FindsAPlanarTargetInAPhotograph) {
  const fs::path data = "/usr/share/doc/opencv-doc/examples/data";
  if (!fs::exists(data / "box_in_scene.png"))
    GTEST_SKIP() << "opencv-doc's box images not found; install them with scripts/install-deps.sh";
  const fs::path dir = test::scratchDir("recognize_cli_image");
  const fs::path library = dir / "library";
  fs::create_directories(library);
  modeling::saveMesh(modeling::makeBox({0, 0, 0}, {1, 1, 1}), library / "biscuits.ply");
  std::ofstream(library / "library.yaml")
      << "objects:\n  - name: biscuits\n    mesh: biscuits.ply\n    scale: 0.1\n"
         "    image: {file: "
      << (data / "box.png").string() << ", width: 0.1}\n";
  const test::ProcessResult run = test::srps(
      "recognize --library " + library.string() + " " + (data / "box_in_scene.png").string(), dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json result = nlohmann::json::parse(run.out);
  ASSERT_EQ(result["detections"].size(), 1u);
  const nlohmann::json& found = result["detections"][0];
  EXPECT_EQ(found["name"], "biscuits");
  EXPECT_GE(found["inliers"].get<int>(), 20);
  // The box's top-left corner, read by hand (tests/perception/planar_recognition_test.cpp).
  EXPECT_NEAR(found["corners_px"][0][0].get<double>(), 118.1, 5.0);
  EXPECT_NEAR(found["corners_px"][0][1].get<double>(), 160.2, 5.0);
  EXPECT_FALSE(found.contains("pose"));  // no --camera
  EXPECT_THAT(run.err, HasSubstr("no --camera"));
}

// A data set folder is carved and its hull recognised, by `srps recognize` and inside
// `srps pipeline`. The demo's L-shaped block comes out of the visual hull with its notch filled
// and a centimetre of roof, nearly a cube, so this checks the wiring (every library object scored,
// the input carved, the winner placed in the scene and the program), not which object should
// win: a hull cannot tell an L from a cube until concavities are carved.
TEST(RecognizeCli, CarvesADataSetFolderAndScoresEveryObject) {
  const fs::path dir = test::scratchDir("recognize_cli_dataset");
  ASSERT_EQ(test::srps("demo --out " + (dir / "demo").string(), dir).exit_code, 0);
  const fs::path library = dir / "library";
  fs::create_directories(library);
  modeling::saveMesh(modeling::makeBox({0, 0, 0}, {0.06, 0.06, 0.06}), library / "cube.ply");
  modeling::saveMesh(modeling::makeBox({0, 0, 0}, {0.01, 0.01, 0.2}), library / "rod.ply");
  const test::ProcessResult run = test::srps(
      "recognize --library " + library.string() + " " + (dir / "demo" / "views").string(), dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json result = nlohmann::json::parse(run.out);
  ASSERT_EQ(result["inputs"].size(), 1u);
  EXPECT_EQ(result["inputs"][0]["kind"], "data set (carved)");
  EXPECT_EQ(result["inputs"][0]["candidates"].size(), 2u);
  ASSERT_FALSE(result["detections"].empty());
  // A 20 cm rod does not fit a 6 cm hull: whatever wins, the rod does not.
  EXPECT_NE(result["detections"][0]["name"], "rod");

  // The pipeline with the library: the recognised object takes the carved model's place in the
  // scene and the program, and the program still compiles, runs and holds.
  const test::ProcessResult pipeline = test::srps(
      "pipeline " + (dir / "demo" / "views").string() + " --library " + library.string() +
          " --object-pose 0.57 -0.13 0 0 0 0 --out " + (dir / "pipeline").string(),
      dir);
  const nlohmann::json summary =
      nlohmann::json::parse(test::slurp(dir / "pipeline" / "summary.json"));
  ASSERT_EQ(pipeline.exit_code, 0) << summary.dump(2);
  const std::string recognised = result["detections"][0]["name"];
  ASSERT_NE(recognised, "unknown");
  bool found_stage = false;
  for (const nlohmann::json& stage : summary["stages"])
    if (stage["name"] == "recognition") {
      found_stage = true;
      EXPECT_EQ(stage["result"]["object"], recognised);
    }
  EXPECT_TRUE(found_stage);
  const modeling::Scene scene = modeling::loadScene(dir / "pipeline" / "scene.yaml");
  ASSERT_EQ(scene.objects.size(), 1u);
  EXPECT_EQ(scene.objects[0].name, recognised);
  EXPECT_THAT(test::slurp(dir / "pipeline" / "program.srps"),
              HasSubstr("GRASPIN " + recognised + "\n"));
}
