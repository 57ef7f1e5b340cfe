// `srps run` and `srps check --scene` as a user meets them: the shipped example, a collision
// error on stderr with its position, the trace file.
#include "tests/apps/cli_process.hpp"
#include "tests/support/test_data.hpp"

#include <gtest/gtest.h>
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

#include <sys/wait.h>

namespace srps {
namespace {

namespace fs = std::filesystem;
using test::kSource;

using Outcome = test::ProcessResult;

std::string read(const fs::path& file) { return test::slurp(file); }
Outcome run(const std::string& args, const fs::path& scratch) { return test::srps(args, scratch); }

TEST(SrpsRunCli, ThePickExampleRunsAndWritesATrace) {
  const fs::path scratch = test::scratchDir("srps_run_pick");
  const Outcome r =
      run("run " + kSource + "/data/programs/pick.srps --scene " + kSource +
              "/data/scenes/table_block.yaml --trace " + (scratch / "trace.json").string(),
          scratch);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json summary = nlohmann::json::parse(r.out);
  EXPECT_TRUE(summary["ok"].get<bool>());
  const nlohmann::json trace = nlohmann::json::parse(read(scratch / "trace.json"));
  ASSERT_GT(trace["steps"].size(), 10u);
  bool held = false;
  for (const auto& step : trace["steps"]) {
    ASSERT_EQ(step["arm"].size(), 6u);
    ASSERT_EQ(step["hand"].size(), 12u);
    held = held || step["held"].get<bool>();
  }
  EXPECT_TRUE(held);
  // The same program and scene again: the same trace, byte for byte.
  const Outcome again =
      run("run " + kSource + "/data/programs/pick.srps --scene " + kSource +
              "/data/scenes/table_block.yaml --trace " + (scratch / "again.json").string(),
          scratch);
  ASSERT_EQ(again.exit_code, 0);
  EXPECT_EQ(read(scratch / "trace.json"), read(scratch / "again.json"));
  fs::remove_all(scratch);
}

// A folder or a device given as a program or a grasp file is an error at once (check and run
// exited 0 on a folder; check and eval read /dev/zero without end).
TEST(SrpsRunCli, FoldersAndDevicesAreNeitherProgramsNorGraspFiles) {
  const fs::path scratch = test::scratchDir("srps_not_files");
  for (const std::string& command :
       {std::string("check ") + scratch.string(), std::string("check /dev/zero"),
        "run " + scratch.string() + " --scene " + kSource + "/data/scenes/table_block.yaml"}) {
    const Outcome r = run(command, scratch);
    EXPECT_EQ(r.exit_code, 1) << command;
    EXPECT_NE(r.err.find(": not a program file (a folder or a device)"), std::string::npos)
        << command << ": " << r.err;
  }
  for (const std::string& command : {"eval " + scratch.string(), std::string("eval /dev/zero")}) {
    const Outcome r = run(command, scratch);
    EXPECT_EQ(r.exit_code, 1) << command;
    EXPECT_NE(r.err.find(": not a grasp file (a folder or a device)"), std::string::npos)
        << command << ": " << r.err;
  }
  fs::remove_all(scratch);
}

TEST(SrpsRunCli, ACollisionIsReportedWithItsLineAndExitsNonZero) {
  const fs::path scratch = test::scratchDir("srps_run_collision");
  std::ofstream(scratch / "down.srps")
      << "; into the table\nGO P 700 0 0 180 0 0\nGOS P 700 0 -300 180 0 0\n";
  const Outcome r = run("run " + (scratch / "down.srps").string() + " --scene " + kSource +
                            "/data/scenes/table_block.yaml",
                        scratch);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("down.srps:3:1: GOS: collision between "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(" and table at J "), std::string::npos) << r.err;
  fs::remove_all(scratch);
}

TEST(SrpsRunCli, CheckWithASceneKnowsItsObjects) {
  const fs::path scratch = test::scratchDir("srps_check_scene");
  std::ofstream(scratch / "p.srps") << "FRAME b = OBJECT blok\nUNFRAME\n";
  const Outcome r = run("check " + (scratch / "p.srps").string() + " --scene " + kSource +
                            "/data/scenes/table_block.yaml",
                        scratch);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("p.srps:1:18: error: unknown object 'blok' (did you mean 'block'?)"),
            std::string::npos)
      << r.err;
  fs::remove_all(scratch);
}

// A camera YAML as srps writes them (perception/camera_yaml): 640×480, f = 500 px, looking from
// `eye` at `target` with the image's y pointing down the world's z.
std::string cameraYaml(const Eigen::Vector3d& eye, const Eigen::Vector3d& target) {
  const Eigen::Vector3d forward = (target - eye).normalized();
  const Eigen::Vector3d down = (-Eigen::Vector3d::UnitZ() + forward.z() * forward).normalized();
  Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
  pose.block<3, 1>(0, 0) = down.cross(forward);
  pose.block<3, 1>(0, 1) = down;
  pose.block<3, 1>(0, 2) = forward;
  pose.block<3, 1>(0, 3) = eye;
  std::ostringstream yaml;
  yaml.precision(17);
  yaml << "%YAML:1.0\n---\nimage_width: 640\nimage_height: 480\n"
       << "camera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n   data: [ 500., 0., "
          "319.5, 0., 500., 239.5, 0., 0., 1. ]\n"
       << "distortion_coefficients: !!opencv-matrix\n   rows: 1\n   cols: 5\n   dt: d\n   data: [ "
          "0., 0., 0., 0., 0. ]\n"
       << "world_T_camera: !!opencv-matrix\n   rows: 4\n   cols: 4\n   dt: d\n   data: [ ";
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) yaml << pose(r, c) << (r == 3 && c == 3 ? " ]\n" : ", ");
  return yaml.str();
}

TEST(SrpsRunCli, OverlayDrawsTheRobotOfATraceInEveryViewAndKeyFrame) {
  const fs::path scratch = test::scratchDir("overlay-trace");
  // Photographs: two of the demo's 640×480 images, with cameras of our own on the pick scene.
  ASSERT_EQ(run("demo --out " + (scratch / "demo").string(), scratch).exit_code, 0);
  const fs::path views = scratch / "cell";
  fs::create_directories(views);
  const Eigen::Vector3d block(0.6, -0.15, -0.25);
  const std::pair<const char*, Eigen::Vector3d> cameras[] = {{"left", {1.6, -1.4, 0.6}},
                                                             {"right", {1.7, 1.0, 0.5}}};
  for (const auto& [name, eye] : cameras) {
    fs::copy_file(scratch / "demo" / "views" / "view_00.png", views / (std::string(name) + ".png"));
    std::ofstream(views / (std::string(name) + ".yaml"))
        << cameraYaml(eye, block + Eigen::Vector3d(-0.2, 0, 0.3));
  }
  const std::string scene = kSource + "/data/scenes/table_block.yaml";
  const fs::path trace = scratch / "trace.json";
  ASSERT_EQ(run("run " + kSource + "/data/programs/pick.srps --scene " + scene + " --trace " +
                    trace.string(),
                scratch)
                .exit_code,
            0);
  Outcome overlay = run("overlay " + views.string() + " --scene " + scene + " --trace " +
                            trace.string() + " --out " + (scratch / "out").string(),
                        scratch);
  ASSERT_EQ(overlay.exit_code, 0) << overlay.err;
  const auto result = nlohmann::json::parse(overlay.out);
  // One picture per view and key frame (the first step of every program line that moved, and
  // the last), each with the robot on it.
  const auto steps = nlohmann::json::parse(read(trace))["steps"];
  std::set<int> lines;
  for (const auto& step : steps) lines.insert(step["line"].get<int>());
  ASSERT_GE(result["views"].size(), 2 * lines.size());
  for (const auto& view : result["views"]) {
    EXPECT_TRUE(fs::exists(view["out"].get<std::string>())) << view["out"];
    EXPECT_GT(view["pixels_drawn"].get<long>(), 1000) << view["out"];
  }
  EXPECT_TRUE(fs::exists(scratch / "out" / "left_k00.png"));
  EXPECT_TRUE(fs::exists(scratch / "out" / "contact_sheet.png"));
  // One configuration given in degrees: one picture per view, and a different one from the start.
  Outcome still = run("overlay " + views.string() + " --scene " + scene +
                          " --config 20 60 -70 0 30 0 --out " + (scratch / "still").string(),
                      scratch);
  ASSERT_EQ(still.exit_code, 0) << still.err;
  EXPECT_EQ(nlohmann::json::parse(still.out)["views"].size(), 2u);
  EXPECT_NE(read(scratch / "still" / "left.png"), read(scratch / "out" / "left_k00.png"));
  EXPECT_EQ(
      run("overlay " + views.string() + " --config 0 0 0 0 0 0 --out " + (scratch / "x").string(),
          scratch)
          .exit_code,
      2);  // --config needs --scene
  fs::remove_all(scratch);
}

}  // namespace
}  // namespace srps
