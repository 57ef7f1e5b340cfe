// The srps command line as a user meets it: real processes, real files, exit codes and messages.
#include "modeling/available_memory.hpp"
#include "modeling/world/scene_description.hpp"
#include "tests/apps/cli_process.hpp"
#include "tests/support/test_data.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <tiny_gltf.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <sstream>

#include <sys/wait.h>

namespace srps {
namespace {

namespace fs = std::filesystem;

using test::ProcessResult;
using test::slurp;
using test::srps;

void write(const fs::path& file, const std::string& text) {
  std::ofstream(file, std::ios::binary) << text;
}

const char* kCubeOff =
    "OFF\n8 6 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
    "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 2 3 7 6\n4 1 2 6 5\n4 0 4 7 3\n";

class SrpsCli : public ::testing::Test {
 protected:
  void SetUp() override {
    scratch_ = test::scratchDir(::testing::UnitTest::GetInstance()->current_test_info()->name());
  }
  void TearDown() override { fs::remove_all(scratch_); }
  fs::path scratch_;
};

TEST_F(SrpsCli, HelpAndVersion) {
  ProcessResult help = srps("--help", scratch_);
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("mesh-info"), std::string::npos);
  ProcessResult version = srps("--version", scratch_);
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_NE(version.out.find("srps "), std::string::npos);
  ProcessResult sub_help = srps("mesh-info --help", scratch_);
  EXPECT_EQ(sub_help.exit_code, 0);
  EXPECT_NE(sub_help.out.find("MESH"), std::string::npos);
}

TEST_F(SrpsCli, UsageErrorsExitWithTwo) {
  EXPECT_EQ(srps("", scratch_).exit_code, 2);
  EXPECT_EQ(srps("no-such-command", scratch_).exit_code, 2);
  // A mistyped command names the nearest and lists them all; a far-off word only lists them.
  const auto typo = srps("recognise lib in.ply", scratch_);
  EXPECT_EQ(typo.exit_code, 2);
  EXPECT_THAT(
      typo.err,
      ::testing::HasSubstr(
          "unknown command 'recognise'; did you mean 'recognize'? The commands are: mesh-info"));
  EXPECT_THAT(srps("plna", scratch_).err, ::testing::HasSubstr("did you mean 'plan'?"));
  // Numbers out of their bounds, NaN and infinity among them, are usage errors that state the rule.
  const std::string cube = (scratch_ / "cube.off").string();
  write(scratch_ / "cube.off",
        "OFF\n8 6 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
        "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n");
  for (const auto& [args, message] : std::vector<std::pair<std::string, std::string>>{
           {"plan " + cube + " --mu -1", "--mu: expected a finite number of at least 0, got -1"},
           {"plan " + cube + " --mu inf", "--mu: expected a finite number of at least 0, got inf"},
           {"plan " + cube + " --support-z nan", "--support-z: expected a finite number, got nan"},
           {"mesh-info " + cube + " --min-edge-elevation nan",
            "--min-edge-elevation: expected a number from 0 to 1.5, got nan"},
           {"carve " + cube + " --threads -1", "--threads: Value -1 not in range 0 to 1024"},
           {"recognize --library x " + cube + " --min-score nan",
            "--min-score: expected a number from 0 to 1, got nan"}}) {
    const auto run = srps(args, scratch_);
    EXPECT_EQ(run.exit_code, 2) << args;
    EXPECT_THAT(run.err, ::testing::HasSubstr(message)) << args;
  }
  const auto far = srps("xyzzy", scratch_);
  EXPECT_THAT(far.err, ::testing::HasSubstr("unknown command 'xyzzy'. The commands are:"));
  EXPECT_THAT(far.err, ::testing::Not(::testing::HasSubstr("did you mean")));
  EXPECT_EQ(srps("mesh-info", scratch_).exit_code, 2);
}

TEST_F(SrpsCli, MeshInfoOfAUnitCube) {
  write(scratch_ / "cube.off", kCubeOff);
  ProcessResult run = srps("mesh-info " + (scratch_ / "cube.off").string() + " --out " +
                               (scratch_ / "info.json").string(),
                           scratch_);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto info = nlohmann::json::parse(run.out);
  EXPECT_EQ(info["vertices"], 8);
  EXPECT_EQ(info["triangles"], 12);
  EXPECT_EQ(info["closed"], true);
  EXPECT_EQ(info["pieces"], 1);
  EXPECT_EQ(info["self_intersections"], 0);
  EXPECT_THAT(run.err,
              ::testing::HasSubstr(
                  "cube.off: closed, manifold, 1 piece, 0 pairs of self-intersecting triangles\n"));
  EXPECT_NEAR(info["volume"].get<double>(), 1.0, 1e-15);
  EXPECT_NEAR(info["area"].get<double>(), 6.0, 1e-15);
  EXPECT_EQ(info["bbox"]["min"], nlohmann::json({0.0, 0.0, 0.0}));
  EXPECT_EQ(info["bbox"]["max"], nlohmann::json({1.0, 1.0, 1.0}));
  EXPECT_TRUE(info["concave_corners"].empty());
  EXPECT_EQ(nlohmann::json::parse(slurp(scratch_ / "info.json")), info);
  for (const auto& entry : fs::directory_iterator(scratch_))
    EXPECT_EQ(entry.path().extension() == ".tmp", false)
        << "temporary file left behind: " << entry.path();
}

TEST_F(SrpsCli, OpenMeshIsReportedNotRejected) {
  std::string open = kCubeOff;
  open.replace(open.find("8 6 0"), 5, "8 5 0");
  open = open.substr(0, open.rfind("4 0 4 7 3"));
  write(scratch_ / "open.off", open);
  ProcessResult run = srps("mesh-info " + (scratch_ / "open.off").string(), scratch_);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto info = nlohmann::json::parse(run.out);
  EXPECT_EQ(info["closed"], false);
  EXPECT_TRUE(info["volume"].is_null());
  EXPECT_EQ(info["boundary_edges"], 4);
  EXPECT_NE(run.err.find("boundary edges"), std::string::npos);
}

TEST_F(SrpsCli, ConcaveCornerOfACubeWithAnOctantRemoved) {
  // Written independently of the library: a 2×2×2 cube without the octant at (1..2)³, as
  // polygons (L-shaped hexagons and squares).
  write(scratch_ / "notch.obj",
        "v 0 0 0\nv 2 0 0\nv 2 2 0\nv 0 2 0\n"                    // 1-4 bottom corners
        "v 0 0 2\nv 2 0 2\nv 2 1 2\nv 1 1 2\nv 1 2 2\nv 0 2 2\n"  // 5-10 top L
        "v 2 1 1\nv 2 2 1\nv 1 2 1\nv 1 1 1\n"                    // 11-14, 14 the inner corner
        "f 1 4 3 2\n"                                             // z = 0, facing -z
        "f 5 6 7 8 9 10\n"                                        // z = 2, L-shaped, +z
        "f 1 2 6 5\n"                                             // y = 0, -y
        "f 4 1 5 10\n"                                            // x = 0, -x
        "f 2 3 12 11 7 6\n"                                       // x = 2, L-shaped, +x
        "f 3 4 10 9 13 12\n"                                      // y = 2, L-shaped, +y
        "f 14 11 12 13\n"                                         // inner z = 1, +z
        "f 14 8 7 11\n"                                           // inner y = 1, +y
        "f 14 13 9 8\n");                                         // inner x = 1, +x
  ProcessResult run = srps("mesh-info " + (scratch_ / "notch.obj").string(), scratch_);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto info = nlohmann::json::parse(run.out);
  EXPECT_EQ(info["closed"], true) << run.out;
  EXPECT_EQ(info["flipped_triangles"], 0);  // written outward, so nothing to re-wind
  EXPECT_NEAR(info["volume"].get<double>(), 7.0, 1e-12);
  EXPECT_NEAR(info["area"].get<double>(), 24.0, 1e-12);
  ASSERT_EQ(info["concave_corners"].size(), 1u) << run.out;
  const auto& corner = info["concave_corners"][0];
  EXPECT_EQ(corner["vertex"], 13);
  EXPECT_EQ(corner["position"], nlohmann::json({1.0, 1.0, 1.0}));
  const auto n = corner["normal"].get<std::vector<double>>();
  const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  for (double c : n) EXPECT_NEAR(c / len, 1.0 / std::sqrt(3.0), 1e-12);
}

TEST_F(SrpsCli, BadInputNamesTheFileAndNeverCrashes) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"truncated.off", "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n"},
      {"nan.off", "OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n"},
      {"range.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n"},
      {"empty.ply", ""},
      {"garbage.stl", "solid x\n facet normal 0 0 1\n outer loop\n vertex 0 0 zero\n"},
      {"mesh.xyz", "0 0 0\n"},
  };
  for (const auto& [name, text] : cases) {
    write(scratch_ / name, text);
    ProcessResult run = srps("mesh-info " + (scratch_ / name).string(), scratch_);
    EXPECT_FALSE(run.signalled) << name;
    EXPECT_EQ(run.exit_code, 1) << name << ": " << run.err;
    EXPECT_NE(run.err.find(name), std::string::npos) << name << ": " << run.err;
    EXPECT_TRUE(run.out.empty()) << name;
  }
  ProcessResult missing = srps("mesh-info " + (scratch_ / "absent.off").string(), scratch_);
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.err.find("absent.off"), std::string::npos);
}

const char* kEquatorGrasp = R"({"contacts": [
  {"p": [1, 0, 0], "n": [-1, 0, 0], "mu": 0.5},
  {"p": [-0.5, 0.8660254037844386, 0], "n": [0.5, -0.8660254037844386, 0], "mu": 0.5},
  {"p": [-0.5, -0.8660254037844386, 0], "n": [0.5, 0.8660254037844386, 0], "mu": 0.5}],
  "com": [0, 0, 0], "star_centre": [0, 0, 0]})";

TEST_F(SrpsCli, EvalReproducesTheEquatorReference) {
  write(scratch_ / "grasp.json", kEquatorGrasp);
  ProcessResult run = srps("eval " + (scratch_ / "grasp.json").string() + " --repeat 5", scratch_);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto result = nlohmann::json::parse(run.out);
  EXPECT_EQ(result["force_closure"], true);
  EXPECT_NEAR(result["epsilon"].get<double>(), 0.246795, 5e-7);
  EXPECT_GT(result["volume"].get<double>(), 0.0);
  EXPECT_GT(result["facets"].get<int>(), 0);
  EXPECT_EQ(result["equilibrium"]["holds"], true);
  EXPECT_EQ(result["options"]["edges"], 8);
  EXPECT_EQ(result["options"]["gws"], "l1");
  EXPECT_GT(result["time_us"].get<double>(), 0.0);
  ProcessResult linf =
      srps("eval " + (scratch_ / "grasp.json").string() + " --gws linf --edges 4", scratch_);
  ASSERT_EQ(linf.exit_code, 0) << linf.err;
  EXPECT_GE(nlohmann::json::parse(linf.out)["epsilon"].get<double>(),
            result["epsilon"].get<double>());
}

TEST_F(SrpsCli, EvalLocatesErrorsInTheGraspFile) {
  write(scratch_ / "broken.json", "{\n  \"contacts\": [\n    {\"p\": [1, 0, 0],, }\n");
  ProcessResult syntax = srps("eval " + (scratch_ / "broken.json").string(), scratch_);
  EXPECT_EQ(syntax.exit_code, 1);
  EXPECT_NE(syntax.err.find("broken.json:3:"), std::string::npos) << syntax.err;
  write(scratch_ / "field.json",
        R"({"contacts": [{"p": [1, 0], "n": [1, 0, 0], "mu": 0.5}], "com": [0, 0, 0]})");
  ProcessResult field = srps("eval " + (scratch_ / "field.json").string(), scratch_);
  EXPECT_EQ(field.exit_code, 1);
  EXPECT_NE(field.err.find("field.json: contacts[0].p"), std::string::npos) << field.err;
  // A well-formed but degenerate grasp is a result, not an error.
  write(scratch_ / "one.json",
        R"({"contacts": [{"p": [1, 0, 0], "n": [-1, 0, 0], "mu": 0.5}], "com": [0, 0, 0]})");
  ProcessResult one = srps("eval " + (scratch_ / "one.json").string(), scratch_);
  ASSERT_EQ(one.exit_code, 0) << one.err;
  EXPECT_EQ(nlohmann::json::parse(one.out)["force_closure"], false);
}

TEST_F(SrpsCli, RobotForwardAndInverseKinematics) {
  // Corke's toolbox: at qz the PUMA 560 flange sits at (a2 + a3, −d3, d4) with the base's axes.
  ProcessResult fk = srps("robot fk 0 0 0 0 0 0", scratch_);
  ASSERT_EQ(fk.exit_code, 0) << fk.err;
  const auto pose = nlohmann::json::parse(fk.out)["pose"];
  ASSERT_EQ(pose.size(), 4u);
  const double expected[4][4] = {
      {1, 0, 0, 0.4521}, {0, 1, 0, -0.15005}, {0, 0, 1, 0.4318}, {0, 0, 0, 1}};
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      EXPECT_NEAR(pose[r][c].get<double>(), expected[r][c], 1e-12) << r << "," << c;
  // qr = (0, π/2, −π/2, 0, 0, 0) in radians, and the same in degrees.
  ProcessResult qr = srps("robot fk 0 1.5707963267948966 -1.5707963267948966 0 0 0", scratch_);
  ProcessResult qr_deg = srps("robot fk --degrees 0 90 -90 0 0 0", scratch_);
  ASSERT_EQ(qr.exit_code, 0) << qr.err;
  ASSERT_EQ(qr_deg.exit_code, 0) << qr_deg.err;
  const auto qr_pose = nlohmann::json::parse(qr.out)["pose"];
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c)
      EXPECT_NEAR(qr_pose[r][c].get<double>(),
                  nlohmann::json::parse(qr_deg.out)["pose"][r][c].get<double>(), 1e-12);
  // Straight up: the flange at (a3, −d3, a2 + d4), axes those of the base.
  EXPECT_NEAR(qr_pose[0][3].get<double>(), 0.0203, 1e-12);
  EXPECT_NEAR(qr_pose[1][3].get<double>(), -0.15005, 1e-12);
  EXPECT_NEAR(qr_pose[2][3].get<double>(), 0.8636, 1e-12);
  // IK of the qr pose as 16 numbers: every returned solution within the limits reproduces it by FK.
  std::string matrix;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) matrix += " " + qr_pose[r][c].dump();
  ProcessResult ik = srps("robot ik" + matrix + " --near 0 1.5 -1.5 0 0 0", scratch_);
  ASSERT_EQ(ik.exit_code, 0) << ik.err;
  const auto solved = nlohmann::json::parse(ik.out);
  EXPECT_EQ(solved["all_solutions"].size(), 8u);
  ASSERT_GE(solved["solutions"].size(), 1u);
  for (const auto& solution : solved["solutions"]) {
    EXPECT_EQ(solution["within_limits"], true);
    EXPECT_FALSE(solution["labels"].get<std::string>().empty());
    std::string q;
    for (const auto& v : solution["q"]) q += " " + v.dump();
    const auto back = nlohmann::json::parse(srps("robot fk" + q, scratch_).out)["pose"];
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c)
        EXPECT_NEAR(back[r][c].get<double>(), qr_pose[r][c].get<double>(), 1e-9);
  }
  EXPECT_EQ(solved["nearest"]["within_limits"], true);
  // X Y Z RX RY RZ, metres and radians.
  ProcessResult six = srps("robot ik 0.4521 -0.15005 0.4318 0 0 0", scratch_);
  ASSERT_EQ(six.exit_code, 0) << six.err;
  EXPECT_EQ(nlohmann::json::parse(six.out)["all_solutions"].size(), 8u);
  ProcessResult far = srps("robot ik 2 0 0 0 0 0", scratch_);
  EXPECT_EQ(far.exit_code, 3);
  EXPECT_EQ(nlohmann::json::parse(far.out)["reachable"], false);
  EXPECT_EQ(srps("robot fk 0 0 0", scratch_).exit_code, 2);
  ProcessResult seven = srps("robot ik 1 2 3 4 5 6 7", scratch_);
  EXPECT_EQ(seven.exit_code, 1);
  EXPECT_NE(seven.err.find("give 16 numbers"), std::string::npos) << seven.err;
}

// srps robot urdf writes one file (and a mesh per mesh obstacle) as a set; its kinematics are
// checked against urdfdom's reading in tests/modeling/world/robot_urdf_test.cpp.
TEST_F(SrpsCli, RobotUrdfWritesTheRobotAndTheScenesFixedBodies) {
  const fs::path out = scratch_ / "urdf";
  const ProcessResult bare = srps("robot urdf --out " + out.string(), scratch_);
  ASSERT_EQ(bare.exit_code, 0) << bare.err;
  const nlohmann::json summary = nlohmann::json::parse(bare.out);
  const std::string xml = slurp(out / "srps_robot.urdf");
  std::size_t links = 0;
  for (std::size_t at = xml.find("<link "); at != std::string::npos;
       at = xml.find("<link ", at + 1))
    ++links;
  EXPECT_EQ(summary["links"].get<std::size_t>(), links);
  EXPECT_EQ(links, 25u);  // world, base, six arm links, flange, palm, 3 × (base + 4 links)
  EXPECT_NE(xml.find("<joint name=\"shoulder\" type=\"revolute\">"), std::string::npos);
  EXPECT_NE(xml.find("<joint name=\"F2_flexion3\" type=\"revolute\">"), std::string::npos);

  const fs::path scene_out = scratch_ / "urdf_scene";
  const ProcessResult scene =
      srps("robot urdf --scene " +
               (fs::path(SRPS_SOURCE_DIR) / "data/scenes/cluttered_table.yaml").string() +
               " --out " + scene_out.string(),
           scratch_);
  ASSERT_EQ(scene.exit_code, 0) << scene.err;
  const std::string scene_xml = slurp(scene_out / "srps_robot.urdf");
  for (const char* link :
       {"support_table", "obstacle_lamp_arm", "obstacle_back_wall", "obstacle_shelf"})
    EXPECT_NE(scene_xml.find(std::string("<link name=\"") + link + "\">"), std::string::npos)
        << link;

  // Into a place that cannot be written: an error that names it, and nothing written.
  write(scratch_ / "a_file", "x");
  const ProcessResult blocked =
      srps("robot urdf --out " + (scratch_ / "a_file" / "urdf").string(), scratch_);
  EXPECT_NE(blocked.exit_code, 0);
  EXPECT_NE(blocked.err.find("a_file"), std::string::npos) << blocked.err;
  const ProcessResult no_scene =
      srps("robot urdf --scene nowhere.yaml --out " + out.string(), scratch_);
  EXPECT_EQ(no_scene.exit_code, 2);
  EXPECT_NE(no_scene.err.find("nowhere.yaml"), std::string::npos) << no_scene.err;
}

TEST_F(SrpsCli, CheckAcceptsTheExampleProgramAndLocatesErrors) {
  ProcessResult good =
      srps(std::string("check ") + SRPS_SOURCE_DIR + "/data/programs/pick.srps", scratch_);
  ASSERT_EQ(good.exit_code, 0) << good.err;
  const auto summary = nlohmann::json::parse(good.out);
  EXPECT_GT(summary["statements"].get<int>(), 10);
  EXPECT_EQ(summary["errors"], 0);
  write(scratch_ / "bad.srps", "; two mistakes\nUNFRAME\nGOS\n");
  ProcessResult bad = srps("check " + (scratch_ / "bad.srps").string(), scratch_);
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find("bad.srps:3:"), std::string::npos) << bad.err;
  EXPECT_FALSE(bad.signalled);
}

TEST_F(SrpsCli, DatasetInfoReadsTheMiddleburyRing) {
  const auto data = test::sharedDataDir();
  SRPS_REQUIRE_DATA(data, "shared data folder ($SRPS_DATA)");
  if (!fs::exists(*data / "middlebury_dinoSparseRing"))
    GTEST_SKIP() << "middlebury_dinoSparseRing not in " << *data;
  ProcessResult run =
      srps("dataset-info " + (*data / "middlebury_dinoSparseRing").string(), scratch_);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto info = nlohmann::json::parse(run.out);
  ASSERT_EQ(info["views"].size(), 16u);
  for (const auto& view : info["views"]) {
    EXPECT_EQ(view["K"].size(), 3u);
    EXPECT_GT(view["silhouette_fraction"].get<double>(), 0.0);
  }
  ProcessResult missing = srps("dataset-info " + (scratch_ / "nowhere").string(), scratch_);
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.err.find("nowhere"), std::string::npos) << missing.err;
}

// A data set with polygon contours is assessed on them, as `srps carve` carves with them: the
// alien's photos, thresholded, would be nearly all "object" (a bright table).
TEST_F(SrpsCli, DatasetInfoUsesTheContoursOfAContourDataSet) {
  const auto data = test::sharedDataDir();
  SRPS_REQUIRE_DATA(data, "shared data folder ($SRPS_DATA)");
  if (!fs::exists(*data / "epvh_alien")) GTEST_SKIP() << "epvh_alien not in " << *data;
  ProcessResult run = srps("dataset-info " + (*data / "epvh_alien").string(), scratch_);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto info = nlohmann::json::parse(run.out);
  ASSERT_EQ(info["views"].size(), 24u);
  // View 16's contour fills the table seen through the loop of the tail; its photo shows it.
  EXPECT_GT(info["views"][16]["backdrop_cleared_px"].get<int>(), 30000);
  for (const auto& view : info["views"]) {
    EXPECT_EQ(view["silhouette_source"], "contour");
    EXPECT_GT(view["silhouette_fraction"].get<double>(), 0.02);
    EXPECT_LT(view["silhouette_fraction"].get<double>(), 0.3);
  }
  ProcessResult thresholded =
      srps("dataset-info --silhouette threshold " + (*data / "epvh_alien").string(), scratch_);
  ASSERT_EQ(thresholded.exit_code, 0) << thresholded.err;
  EXPECT_EQ(nlohmann::json::parse(thresholded.out)["views"][0]["silhouette_source"], "threshold");
}

TEST_F(SrpsCli, CalibrateOpenCvsChessboardSample) {
  const fs::path data = "/usr/share/doc/opencv-doc/examples/data";
  if (!fs::exists(data / "left01.jpg"))
    GTEST_SKIP()
        << "opencv-doc chessboard images not found; install them with scripts/install-deps.sh";
  std::string images;
  for (const char* n :
       {"01", "02", "03", "04", "05", "06", "07", "08", "09", "11", "12", "13", "14"})
    images += " " + (data / ("left" + std::string(n) + ".jpg")).string();
  const fs::path yaml = scratch_ / "camera.yaml";
  ProcessResult run =
      srps("calibrate --board 9x6 --square 0.025" + images + " --out " + yaml.string(), scratch_);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto summary = nlohmann::json::parse(run.out);
  EXPECT_NEAR(summary["fx"].get<double>(), 535.9157, 0.005 * 535.9157);  // left_intrinsics.yml
  EXPECT_NEAR(summary["fy"].get<double>(), 535.9157, 0.005 * 535.9157);
  EXPECT_LE(summary["rms"].get<double>(), 0.41);
  EXPECT_EQ(summary["distortion"].size(), 5u);
  EXPECT_EQ(summary["per_view"].size(), 13u);
  EXPECT_EQ(summary["views_used"].size(), 13u);
  EXPECT_EQ(summary["views_rejected"].size(), 0u);
  const std::string text = slurp(yaml);
  EXPECT_NE(text.find("camera_matrix"), std::string::npos);
  EXPECT_NE(text.find("distortion_coefficients"), std::string::npos);
  // No pose image: nothing measured where the camera is, and the file claims no pose.
  EXPECT_EQ(text.find("world_T_camera"), std::string::npos);
  EXPECT_FALSE(summary.contains("extrinsics"));

  ProcessResult missing = srps("calibrate " + (scratch_ / "nothere.jpg").string(), scratch_);
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.err.find("nothere.jpg: image not found"), std::string::npos) << missing.err;
  ProcessResult wrong = srps("calibrate --board 7x5" + images, scratch_);
  EXPECT_EQ(wrong.exit_code, 1);
  EXPECT_NE(wrong.err.find("left14.jpg: board not found"), std::string::npos) << wrong.err;
  ProcessResult usage = srps("calibrate --board 9by6" + images, scratch_);
  EXPECT_EQ(usage.exit_code, 2);  // a usage error, found while the command line is read
  EXPECT_NE(usage.err.find("'9by6'"), std::string::npos) << usage.err;
}

TEST_F(SrpsCli, OverlayDrawsTheDinoBoxInEveryView) {
  const auto data = test::sharedDataDir();
  SRPS_REQUIRE_DATA(data, "shared data folder ($SRPS_DATA)");
  const fs::path dino = *data / "middlebury_dinoSparseRing";
  if (!fs::exists(dino)) GTEST_SKIP() << "middlebury_dinoSparseRing not in " << *data;
  // The README's tight bounding box, drawn as a box and, shifted back by --object-pose, as a mesh.
  write(scratch_ / "cube.off",
        "OFF\n8 6 0\n0 0 0\n0.05 0 0\n0.05 0.05 0\n0 0.05 0\n0 0 0.05\n0.05 0 0.05\n0.05 0.05 "
        "0.05\n0 0.05 0.05\n"
        "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 2 3 7 6\n4 1 2 6 5\n4 0 4 7 3\n");
  const fs::path out = scratch_ / "overlay";
  ProcessResult run =
      srps("overlay " + dino.string() +
               " --bbox -0.061897 -0.018874 -0.057845 0.010897 0.068227 0.015495 --object " +
               (scratch_ / "cube.off").string() + " --object-pose -0.04 0.01 -0.03 0 0 0 --out " +
               out.string(),
           scratch_);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto summary = nlohmann::json::parse(run.out);
  ASSERT_EQ(summary["views"].size(), 16u);
  for (const auto& view : summary["views"]) {
    const fs::path png = view["out"].get<std::string>();
    ASSERT_TRUE(fs::exists(png)) << png;
    EXPECT_EQ(slurp(png).substr(1, 3), "PNG");
    // The box fills a good part of every image (the object is framed in all 16 views).
    EXPECT_GT(view["fraction_drawn"].get<double>(), 0.2) << png;
    EXPECT_LT(view["fraction_drawn"].get<double>(), 0.95) << png;
  }
  EXPECT_EQ(slurp(out / "contact_sheet.png").substr(1, 3), "PNG");

  ProcessResult nothing = srps("overlay " + dino.string() + " --out " + out.string(), scratch_);
  EXPECT_EQ(nothing.exit_code, 1);
  EXPECT_NE(nothing.err.find("nothing to draw"), std::string::npos) << nothing.err;
  ProcessResult missing = srps("overlay " + dino.string() + " --object " +
                                   (scratch_ / "none.off").string() + " --out " + out.string(),
                               scratch_);
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.err.find("none.off"), std::string::npos) << missing.err;
}

TEST_F(SrpsCli, PlanWritesRankedGraspsThatEvalConfirms) {
  write(scratch_ / "cube.off", kCubeOff);
  const std::string args =
      "plan " + (scratch_ / "cube.off").string() + " --scale 0.06 --count 3 --seed 5 --mu 0.6";
  ProcessResult run = srps(args + " --out " + (scratch_ / "a.json").string() + " --picture " +
                               (scratch_ / "grasps.png").string(),
                           scratch_);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json plan = nlohmann::json::parse(slurp(scratch_ / "a.json"));
  ASSERT_EQ(plan["grasps"].size(), 3u);
  double previous = 1e9;
  std::size_t region_points = 0;
  for (std::size_t i = 0; i < 3; ++i) {
    const nlohmann::json& grasp = plan["grasps"][i];
    EXPECT_EQ(grasp["type"], "force");
    EXPECT_EQ(grasp["joints"].size(), 12u);
    EXPECT_EQ(grasp["palm_pose"].size(), 4u);
    EXPECT_EQ(grasp["fingertips"].size(), 3u);
    // Each fingertip's region: contact points on the cube's faces (within its 60 mm).
    for (const auto& fingertip : grasp["fingertips"]) {
      ASSERT_TRUE(fingertip.contains("region")) << fingertip.dump();
      for (const auto& point : fingertip["region"]) {
        ASSERT_EQ(point.size(), 3u);
        double outside = 0.0;
        for (const auto& x : point)
          outside = std::max(outside, std::abs(x.get<double>() - 0.03) - 0.03);
        EXPECT_NEAR(outside, 0.0, 1e-9) << point.dump();
        ++region_points;
      }
    }
    EXPECT_LE(grasp["epsilon"].get<double>(), previous);
    previous = grasp["epsilon"].get<double>();
    // Each grasp is a grasp file as it is: `srps eval` confirms its force closure and ε.
    const fs::path file = scratch_ / ("grasp" + std::to_string(i) + ".json");
    write(file, grasp.dump());
    ProcessResult eval = srps("eval " + file.string(), scratch_);
    ASSERT_EQ(eval.exit_code, 0) << eval.err;
    const nlohmann::json quality = nlohmann::json::parse(eval.out);
    EXPECT_TRUE(quality["force_closure"].get<bool>());
    EXPECT_NEAR(quality["epsilon"].get<double>(), grasp["epsilon"].get<double>(), 1e-9);
    for (const auto& contact : grasp["contacts"])
      EXPECT_DOUBLE_EQ(contact["mu"].get<double>(), 0.6);
  }
  EXPECT_GT(region_points, 0u);
  // The same inputs and seed write the same bytes.
  ASSERT_EQ(srps(args + " --out " + (scratch_ / "b.json").string(), scratch_).exit_code, 0);
  EXPECT_EQ(slurp(scratch_ / "a.json"), slurp(scratch_ / "b.json"));
  // The picture is a PNG of two tiles by two (the last one empty), 480 × 360 each, over a 64-pixel
  // legend band.
  const std::string png = slurp(scratch_ / "grasps.png");
  ASSERT_GT(png.size(), 24u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  const auto be32 = [&](std::size_t at) {
    return (static_cast<unsigned char>(png[at]) << 24) |
           (static_cast<unsigned char>(png[at + 1]) << 16) |
           (static_cast<unsigned char>(png[at + 2]) << 8) | static_cast<unsigned char>(png[at + 3]);
  };
  EXPECT_EQ(be32(16), 960);
  EXPECT_EQ(be32(20), 720 + 64);
}

// libcgal-demo's pig is open at its four feet, its snout and two small places (55 boundary
// edges in 7 holes): srps plan closes them, says so, and plans on the closed pig, scaled to 10 cm.
TEST_F(SrpsCli, PlanClosesTheSmallHolesOfAnOpenMeshAndSaysSo) {
  const auto pig = srps::test::cgalMesh("pig.off");
  SRPS_REQUIRE_DATA(pig, "libcgal-demo mesh pig.off (set SRPS_CGAL_MESHES)");
  ProcessResult run = srps("plan " + pig->string() + " --scale 0.1 --count 4 --seed 1", scratch_);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_THAT(run.err, ::testing::HasSubstr(
                           "pig.off: closed 7 holes before planning (no fingertip is placed on the "
                           "patches): at vertex 0, 3 edges, perimeter 0.0157262 m; at vertex 14, "
                           "11 edges, perimeter 0.0413361 m;"));
  const nlohmann::json plan = nlohmann::json::parse(run.out);
  ASSERT_FALSE(plan["grasps"].empty()) << run.err;
  for (std::size_t i = 0; i < plan["grasps"].size(); ++i) {
    const fs::path file = scratch_ / ("pig_grasp" + std::to_string(i) + ".json");
    write(file, plan["grasps"][i].dump());
    ProcessResult eval = srps("eval " + file.string(), scratch_);
    ASSERT_EQ(eval.exit_code, 0) << eval.err;
    EXPECT_TRUE(nlohmann::json::parse(eval.out)["force_closure"].get<bool>()) << i;
  }
}

TEST_F(SrpsCli, PlanInASceneTakesTheObjectsPropertiesAndTheTable) {
  const std::string scene = std::string(SRPS_SOURCE_DIR) + "/data/scenes/table_block.yaml";
  ProcessResult run = srps("plan --scene " + scene + " --object BLOCK --count 3", scratch_);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json plan = nlohmann::json::parse(run.out);
  EXPECT_DOUBLE_EQ(plan["mu"].get<double>(), 0.8);  // the scene's, as --mu is not given
  EXPECT_DOUBLE_EQ(plan["support_z"].get<double>(), -0.3);
  ASSERT_GE(plan["grasps"].size(), 1u);
  for (const auto& grasp : plan["grasps"])
    for (const auto& contact : grasp["contacts"]) {
      EXPECT_GT(contact["p"][2].get<double>(), -0.3 + 0.015);  // off the table
      EXPECT_DOUBLE_EQ(contact["mu"].get<double>(), 0.8);
    }
  ProcessResult unknown = srps("plan --scene " + scene + " --object cup", scratch_);
  EXPECT_EQ(unknown.exit_code, 1);
  EXPECT_NE(unknown.err.find("no object 'cup' (objects: block)"), std::string::npos) << unknown.err;
  EXPECT_EQ(srps("plan --object block", scratch_).exit_code, 2);  // --object needs --scene
}

TEST_F(SrpsCli, PlanSaysWhyItFoundNoGrasps) {
  // A 60 mm cube with the table put at 50 mm: it sinks 50 mm into it, and nothing of it lies
  // 15 mm above the table to be touched.
  write(scratch_ / "cube.off", kCubeOff);
  ProcessResult run =
      srps("plan " + (scratch_ / "cube.off").string() + " --scale 0.06 --support-z 0.05", scratch_);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(
      run.err.find(
          "cube.off reaches 50 mm below the support plane z = 0.05 (its lowest point is at z = 0)"),
      std::string::npos)
      << run.err;
  const std::string reason =
      "no part of the surface may be touched: contacts keep 15 mm above the support z = 0.05";
  EXPECT_NE(run.err.find("srps: no grasps: " + reason), std::string::npos) << run.err;
  const nlohmann::json plan = nlohmann::json::parse(run.out);
  EXPECT_TRUE(plan["grasps"].empty());
  EXPECT_EQ(plan["no_grasps_reason"], reason);
  // On the table, the same cube has grasps and neither message.
  ProcessResult resting =
      srps("plan " + (scratch_ / "cube.off").string() + " --scale 0.06 --support-z 0 --count 1",
           scratch_);
  ASSERT_EQ(resting.exit_code, 0) << resting.err;
  EXPECT_EQ(resting.err.find("warning"), std::string::npos) << resting.err;
  EXPECT_FALSE(nlohmann::json::parse(resting.out).contains("no_grasps_reason"));
}

TEST_F(SrpsCli, PlanNamesMeshesItCannotUse) {
  ProcessResult missing = srps("plan " + (scratch_ / "none.off").string(), scratch_);
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.err.find("none.off"), std::string::npos) << missing.err;
  // A cube with its top missing is no solid.
  write(scratch_ / "open.off",
        "OFF\n8 5 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
        "4 0 3 2 1\n4 0 1 5 4\n4 2 3 7 6\n4 1 2 6 5\n4 0 4 7 3\n");
  ProcessResult open = srps("plan " + (scratch_ / "open.off").string() + " --scale 0.05", scratch_);
  EXPECT_EQ(open.exit_code, 1);
  EXPECT_NE(open.err.find("open.off: the mesh is not closed (4 boundary"), std::string::npos)
      << open.err;
  // Usage errors name the option and the value.
  ProcessResult negative =
      srps("plan " + (scratch_ / "open.off").string() + " --scale -1", scratch_);
  EXPECT_EQ(negative.exit_code, 2);
  EXPECT_NE(negative.err.find("--scale: expected a finite positive number, got -1"),
            std::string::npos)
      << negative.err;
  ProcessResult none = srps("plan " + (scratch_ / "open.off").string() + " --count 0", scratch_);
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_NE(none.err.find("--count: Value 0 not in range 1 to 100000"), std::string::npos)
      << none.err;
}

TEST_F(SrpsCli, DemoRunsThePipelineOnItsEmbeddedData) {
  const fs::path out = scratch_ / "demo";
  ProcessResult run = srps("demo --out " + out.string(), scratch_);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto summary = nlohmann::json::parse(run.out);
  EXPECT_EQ(summary, nlohmann::json::parse(slurp(out / "summary.json")));
  EXPECT_TRUE(summary["ok"].get<bool>());
  // Twelve photographs with their cameras and masks: a data set as any other.
  EXPECT_EQ(summary["demo"]["views"], 12);
  for (int v = 0; v < 12; ++v) {
    const std::string stem = std::string("view_") + (v < 10 ? "0" : "") + std::to_string(v);
    EXPECT_TRUE(fs::exists(out / "views" / (stem + ".png"))) << stem;
    EXPECT_TRUE(fs::exists(out / "views" / (stem + ".yaml"))) << stem;
    EXPECT_TRUE(fs::exists(out / "views" / "masks" / (stem + ".png"))) << stem;
  }
  ProcessResult info = srps("dataset-info " + (out / "views").string(), scratch_);
  ASSERT_EQ(info.exit_code, 0) << info.err;
  EXPECT_EQ(nlohmann::json::parse(info.out)["views"].size(), 12u);
  // The carved model: a closed solid containing the L-shaped block (a visual hull is never
  // smaller than the object) and not much larger, its silhouettes matching the photographs.
  const nlohmann::json carve = nlohmann::json::parse(slurp(out / "carve.json"));
  EXPECT_EQ(carve["mesh"]["closed"], true);
  EXPECT_EQ(carve["mesh"]["manifold"], true);
  EXPECT_EQ(carve["mesh"]["pieces"], 1);
  EXPECT_EQ(carve["mesh"]["self_intersections"], 0);
  const double true_volume = summary["demo"]["true_volume"].get<double>();
  EXPECT_NEAR(true_volume, 3 * 0.03 * 0.03 * 0.06, 1e-15);
  EXPECT_GT(summary["demo"]["model_volume"].get<double>(), 0.97 * true_volume);
  EXPECT_LT(summary["demo"]["model_volume"].get<double>(), 1.35 * true_volume);
  EXPECT_GT(carve["min_iou"].get<double>(), 0.9);
  // Against the true block (carving::compareWithReference): the silhouettes carve none of the
  // solid, and the volumes are those of the two meshes as the summary measures them.
  const nlohmann::json& reference = carve["reference"];
  EXPECT_EQ(reference["solid_carved_share"].get<double>(), 0.0);
  EXPECT_NEAR(reference["volume_ratio"].get<double>(),
              summary["demo"]["model_volume"].get<double>() / true_volume, 1e-9);
  EXPECT_NEAR(reference["reference_volume_m3"].get<double>(), true_volume, 1e-12);
  EXPECT_GT(reference["completeness"].get<double>(), 0.5);
  EXPECT_LT(reference["accuracy_m"].get<double>(), 0.006);  // of a 6 cm block, leaves of 1.25 mm
  // The notch: the L-block's convex hull less the block, a 3 × 3 × 6 cm prism less the leaf
  // centres on the hull's faces.
  ASSERT_EQ(reference["concavities"].size(), 1u);
  EXPECT_NEAR(reference["concavity_volume_m3"].get<double>(), 0.03 * 0.03 * 0.06 / 2, 0.3e-5);
  EXPECT_EQ(summary["stages"][1]["result"]["reference_volume_ratio"], reference["volume_ratio"]);
  // The block's underside stands on the table: no view sees it, nor the hull's skirt beside it
  // (the underside alone is 14 % of the block's area).
  EXPECT_LT(carve["mesh"]["observed_faces"].get<std::size_t>(),
            carve["mesh"]["triangles"].get<std::size_t>());
  EXPECT_GT(carve["mesh"]["unobserved_area_share"].get<double>(), 0.12);
  EXPECT_LT(carve["mesh"]["unobserved_area_share"].get<double>(), 0.3);
  // By default the carved object's touchable faces in scene.yaml are the observed ones (whether a
  // grasp then holds is the later stages' business); --touch-unobserved makes every face
  // touchable.
  const auto touchableFaces = [](const fs::path& scene) {
    const modeling::Scene loaded = modeling::loadScene(scene);
    const modeling::SceneObject* carved_object = loaded.findObject("carved");
    return carved_object
               ? static_cast<std::size_t>(std::count(carved_object->touchable.begin(),
                                                     carved_object->touchable.end(), true))
               : std::size_t{0};
  };
  for (const bool touch_unobserved : {false, true}) {
    const fs::path run = scratch_ / (touch_unobserved ? "demo-touching" : "demo-observed");
    srps("pipeline " + (out / "views").string() +
             " --resolution 48 --bbox -0.05 -0.05 0.0 0.11 0.11 0.12 --out " + run.string() +
             (touch_unobserved ? " --touch-unobserved" : ""),
         scratch_);
    const nlohmann::json mesh = nlohmann::json::parse(slurp(run / "carve.json"))["mesh"];
    EXPECT_EQ(touchableFaces(run / "scene.yaml"),
              (touch_unobserved ? mesh["triangles"] : mesh["observed_faces"]).get<std::size_t>())
        << run;
  }
  // The data set carries its true solid: carve compares with it when asked, and refuses, before
  // carving and writing anything, a reference that has no inside.
  const fs::path coarse = scratch_ / "demo-carve";
  ProcessResult against =
      srps("carve " + (out / "views").string() + " --resolution 32 --reference " +
               (out / "views" / "reference.ply").string() + " --out " + coarse.string(),
           scratch_);
  ASSERT_EQ(against.exit_code, 0) << against.err;
  const nlohmann::json coarse_reference = nlohmann::json::parse(against.out)["reference"];
  EXPECT_EQ(coarse_reference["file"], (out / "views" / "reference.ply").string());
  EXPECT_EQ(coarse_reference["solid_carved_share"].get<double>(), 0.0);
  EXPECT_NEAR(coarse_reference["completeness_distance_m"].get<double>(),
              1.25 * nlohmann::json::parse(against.out)["leaf_size"].get<double>(), 1e-15);
  // The block is printed with a texture: with --photo, stereo carves the hull's excess that the
  // views see (measured at 128: volume ratio 1.195 → 1.163) and none of the block. The ring's 36°
  // between views is too far for it to match inside the notch (65 % carved either way).
  const fs::path stereo = scratch_ / "demo-stereo";
  ProcessResult photo =
      srps("carve " + (out / "views").string() +
               " --photo --bbox -0.05 -0.05 0.0 0.11 0.11 0.12 --smoothing 40 --faces 4000 "
               "--largest-component --reference " +
               (out / "views" / "reference.ply").string() + " --out " + stereo.string(),
           scratch_);
  ASSERT_EQ(photo.exit_code, 0) << photo.err;
  const nlohmann::json stereo_reference = nlohmann::json::parse(photo.out)["reference"];
  EXPECT_GE(stereo_reference["concavity_carved_share"].get<double>(),
            reference["concavity_carved_share"].get<double>());
  EXPECT_LT(stereo_reference["volume_ratio"].get<double>(),
            reference["volume_ratio"].get<double>() - 0.02);
  EXPECT_LE(stereo_reference["solid_carved_share"].get<double>(), 0.001);
  const fs::path open = scratch_ / "open.off";
  write(open, "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n3 0 1 3\n");
  ProcessResult refused = srps("carve " + (out / "views").string() + " --reference " +
                                   open.string() + " --out " + (scratch_ / "refused").string(),
                               scratch_);
  EXPECT_EQ(refused.exit_code, 1);
  EXPECT_NE(refused.err.find(open.string() + ": the reference mesh is not closed"),
            std::string::npos)
      << refused.err;
  EXPECT_EQ(refused.err.find("visual_hull"), std::string::npos) << "carved before refusing";
  EXPECT_FALSE(fs::exists(scratch_ / "refused"));
  ProcessResult mesh = srps("mesh-info " + (out / "model.ply").string(), scratch_);
  ASSERT_EQ(mesh.exit_code, 0) << mesh.err;
  EXPECT_EQ(nlohmann::json::parse(mesh.out)["closed"], true);
  // Grasps of the hand on the carved model where it stands in the cell, each confirmed by
  // srps eval; nothing touches the table (its top at z = -0.3).
  const auto grasps = nlohmann::json::parse(slurp(out / "grasps.json"))["grasps"];
  ASSERT_GE(grasps.size(), 1u);
  for (std::size_t i = 0; i < grasps.size(); ++i) {
    const fs::path file = scratch_ / ("demo-grasp" + std::to_string(i) + ".json");
    write(file, grasps[i].dump());
    ProcessResult eval = srps("eval " + file.string(), scratch_);
    ASSERT_EQ(eval.exit_code, 0) << eval.err;
    EXPECT_TRUE(nlohmann::json::parse(eval.out)["force_closure"].get<bool>());
    for (const auto& contact : grasps[i]["contacts"])
      EXPECT_GT(contact["p"][2].get<double>(), -0.3);
  }
  EXPECT_TRUE(fs::exists(out / "grasps.png"));
  // The rest of the chain: the program, compiled, run (srps run again, on the files alone), and
  // the robot drawn over every photograph at every key frame.
  for (const char* file : {"scene.yaml", "program.srps", "program.low.srps", "trace.json",
                           "overlays/contact_sheet.png"})
    EXPECT_TRUE(fs::exists(out / file)) << file;
  ProcessResult rerun = srps(
      "run " + (out / "program.low.srps").string() + " --scene " + (out / "scene.yaml").string(),
      scratch_);
  ASSERT_EQ(rerun.exit_code, 0) << rerun.err;
  EXPECT_TRUE(nlohmann::json::parse(rerun.out)["ok"].get<bool>());

  // scene.glb, read back by TinyGLTF's own loader: the carved object's mesh as scene_carved.ply
  // holds it, at the object's pose; a group per grasp and per key frame.
  tinygltf::Model glb;
  std::string error, warning;
  tinygltf::TinyGLTF loader;
  ASSERT_TRUE(loader.LoadBinaryFromFile(&glb, &error, &warning, (out / "scene.glb").string()))
      << error;
  EXPECT_EQ(glb.asset.version, "2.0");
  ASSERT_EQ(glb.scenes.size(), 1u);
  std::size_t grasp_groups = 0, frame_groups = 0;
  const tinygltf::Node* carved = nullptr;
  ASSERT_EQ(glb.scenes[0].nodes.size(), 1u);  // the root, turning srps's z up into glTF's y up
  for (const int child : glb.nodes[static_cast<std::size_t>(glb.scenes[0].nodes[0])].children) {
    const tinygltf::Node& node = glb.nodes[static_cast<std::size_t>(child)];
    grasp_groups += node.name.rfind("grasp ", 0) == 0;
    frame_groups += node.name.rfind("robot at key frame ", 0) == 0;
    if (node.name == "carved object") carved = &node;
  }
  EXPECT_EQ(grasp_groups, grasps.size());
  const nlohmann::json& stages = summary["stages"];
  EXPECT_EQ(frame_groups, stages[7]["result"]["key_frames"].get<std::size_t>());
  ASSERT_NE(carved, nullptr);
  ASSERT_EQ(carved->children.size(), 1u);
  const tinygltf::Node& object = glb.nodes[static_cast<std::size_t>(carved->children[0])];
  const nlohmann::json object_pose = stages[2]["result"]["object_pose"];
  for (int r = 0; r < 3; ++r)
    EXPECT_NEAR(object.matrix[12 + r], object_pose[r][3].get<double>(), 1e-12);  // column-major
  const tinygltf::Accessor& positions = glb.accessors[static_cast<std::size_t>(
      glb.meshes[static_cast<std::size_t>(object.mesh)].primitives[0].attributes.at("POSITION"))];
  ProcessResult placed = srps("mesh-info " + (out / "scene_carved.ply").string(), scratch_);
  ASSERT_EQ(placed.exit_code, 0) << placed.err;
  const nlohmann::json placed_info = nlohmann::json::parse(placed.out);
  EXPECT_EQ(positions.count, placed_info["vertices"].get<std::size_t>());
  for (std::size_t a = 0; a < 3; ++a) {
    EXPECT_NEAR(positions.minValues[a], placed_info["bbox"]["min"][a].get<double>(), 1e-6);
    EXPECT_NEAR(positions.maxValues[a], placed_info["bbox"]["max"][a].get<double>(), 1e-6);
  }
}

// The alien's contours fill the holes through its loops (view 16: the table seen through the
// tail), and its cameras are a few pixels off each other: carve clears the backdrop the photos
// show inside the contours, and --refine-cameras reports each camera's correction.
TEST_F(SrpsCli, CarveClearsTheBackdropAndRefinesTheAliensCameras) {
  const auto data = test::sharedDataDir();
  SRPS_REQUIRE_DATA(data, "shared data folder ($SRPS_DATA)");
  if (!fs::exists(*data / "epvh_alien")) GTEST_SKIP() << "epvh_alien not in " << *data;
  ProcessResult run = srps("carve " + (*data / "epvh_alien").string() +
                               " --resolution 64 --faces 2000 --refine-cameras --out " +
                               (scratch_ / "alien").string(),
                           scratch_);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto report = nlohmann::json::parse(run.out);
  EXPECT_TRUE(report["cameras_refined"].get<bool>());
  ASSERT_EQ(report["views"].size(), 24u);
  EXPECT_GT(report["views"][16]["backdrop_cleared_px"].get<int>(), 30000);
  for (const auto& view : report["views"]) {
    const auto& correction = view["camera_correction"];
    EXPECT_GE(correction["iou_after"].get<double>(), correction["iou_before"].get<double>());
    EXPECT_LT(correction["largest_motion_px"].get<double>(), 10) << view["image"];
    EXPECT_GT(view["iou"].get<double>(), 0.8) << view["image"];
  }
  EXPECT_TRUE(report["timings_s"].contains("camera_refinement"));

  ProcessResult raw = srps("carve " + (*data / "epvh_alien").string() +
                               " --resolution 32 --faces 500 --raw-contours --out " +
                               (scratch_ / "alien-raw").string(),
                           scratch_);
  ASSERT_EQ(raw.exit_code, 0) << raw.err;
  const nlohmann::json raw_report = nlohmann::json::parse(raw.out);
  for (const auto& view : raw_report["views"]) {
    EXPECT_EQ(view["backdrop_cleared_px"].get<int>(), 0);
    EXPECT_FALSE(view.contains("camera_correction"));
  }
}

// A lattice whose dense structures alone pass the memory left is refused before carving, naming
// the bound and what is available, and leaves no output.
TEST_F(SrpsCli, CarveRefusesALatticeBeyondTheAvailableMemory) {
  const auto data = test::sharedDataDir();
  SRPS_REQUIRE_DATA(data, "shared data folder ($SRPS_DATA)");
  if (!fs::exists(*data / "middlebury_dinoSparseRing"))
    GTEST_SKIP() << "middlebury_dinoSparseRing not in " << *data;
  // 4096 leaves along the dino's box: 3278 x 4097 x 3287 leaves, at least 1.27 bytes each.
  const std::optional<std::uint64_t> available = modeling::availableMemoryBytes();
  if (!available || *available > (std::uint64_t{50} << 30))
    GTEST_SKIP() << "this machine has the memory for the lattice";
  const fs::path out = scratch_ / "too-fine";
  ProcessResult run = srps("carve " + (*data / "middlebury_dinoSparseRing").string() +
                               " --resolution 4096 --out " + out.string(),
                           scratch_);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("resolution 4096 makes a lattice of 3278 x 4097 x 3287 leaves, which "
                         "needs at least 52.1 GiB to carve; "),
            std::string::npos)
      << run.err;
  EXPECT_NE(run.err.find("of memory is available (lower --resolution)"), std::string::npos)
      << run.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(SrpsCli, CarveWritesTheModelFilesForTheMiddleburyRing) {
  const auto data = test::sharedDataDir();
  SRPS_REQUIRE_DATA(data, "shared data folder ($SRPS_DATA)");
  if (!fs::exists(*data / "middlebury_dinoSparseRing"))
    GTEST_SKIP() << "middlebury_dinoSparseRing not in " << *data;
  const fs::path out = scratch_ / "carved";
  ProcessResult run = srps("carve " + (*data / "middlebury_dinoSparseRing").string() +
                               " --resolution 48 --faces 1500 --photo --out " + out.string(),
                           scratch_);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  // stderr is a file here, not a terminal: a plain line per stage, no bar redrawn with \r.
  EXPECT_NE(run.err.find("carve: visual_hull...\n"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("carve: depth_maps...\n"), std::string::npos) << run.err;
  EXPECT_EQ(run.err.find('\r'), std::string::npos) << "a progress bar in a log";
  const auto report = nlohmann::json::parse(run.out);
  EXPECT_EQ(report, nlohmann::json::parse(slurp(out / "carve.json")));
  EXPECT_EQ(report["views_used"].get<int>(), 15);
  EXPECT_TRUE(report["mesh"]["closed"].get<bool>());
  EXPECT_LE(report["mesh"]["triangles"].get<int>(), 1500);
  EXPECT_LE(report["voxels"]["model"].get<int>(), report["voxels"]["visual_hull"].get<int>());
  EXPECT_EQ(report["voxels"]["unseen"].get<int>(), 0)
      << "the volume found from the views is all seen";
  // The lattice's leaves in three states: what the carving removed is free, the model's surface
  // the views saw is occupied, and the rest of the model (its inside at least) unknown.
  const auto& leaves = report["lattice"]["leaves"];
  const long lattice_leaves = leaves[0].get<long>() * leaves[1].get<long>() * leaves[2].get<long>();
  EXPECT_EQ(report["voxels"]["free"].get<long>(),
            lattice_leaves - report["voxels"]["model"].get<long>());
  EXPECT_EQ(report["voxels"]["occupied"].get<long>() + report["voxels"]["unknown"].get<long>(),
            report["voxels"]["model"].get<long>());
  EXPECT_GT(report["voxels"]["occupied"].get<long>(), 0);
  EXPECT_GT(report["voxels"]["unknown"].get<long>(), 0);
  EXPECT_EQ(report["views"].size(), 15u);
  // Stereo is --photo's method: depth maps of the 15 views, fused.
  EXPECT_EQ(report["stereo"]["views_with_depth"].get<int>(), 15);
  EXPECT_GT(report["stereo"]["consistent_depths"].get<int>(), 0);
  EXPECT_LE(report["stereo"]["consistent_depths"].get<int>(),
            report["stereo"]["depths"].get<int>());
  EXPECT_FALSE(report.contains("photo_hull"));
  // The dino's views agree: even the coarse photo hull leaves only a band a few pixels wide of
  // each silhouette uncovered (measured at most 4.0 px), never a region.
  for (const auto& view : report["views"]) {
    EXPECT_GE(view["uncovered_band_px"].get<double>(), 0) << view["image"];
    EXPECT_LT(view["uncovered_band_px"].get<double>(), 8) << view["image"];
  }
  for (const char* stage : {"visual_hull", "depth_maps", "depth_fusion", "mesh", "sections"})
    EXPECT_TRUE(report["timings_s"].contains(stage)) << stage;
  for (const char* file : {"model.bt", "model.ot", "model.ply", "sections.json"})
    EXPECT_TRUE(fs::exists(out / file)) << file;
  EXPECT_EQ(slurp(out / "model.bt").rfind("# Octomap OcTree binary file", 0), 0u);
  EXPECT_FALSE(nlohmann::json::parse(slurp(out / "sections.json"))["slices"].empty());

  ProcessResult variance = srps("carve " + (*data / "middlebury_dinoSparseRing").string() +
                                    " --resolution 32 --photo --photo-method variance --out " +
                                    (scratch_ / "variance").string(),
                                scratch_);
  ASSERT_EQ(variance.exit_code, 0) << variance.err;
  EXPECT_NE(variance.err.find("carve: photo_hull...\n"), std::string::npos) << variance.err;
  EXPECT_TRUE(nlohmann::json::parse(variance.out).contains("photo_hull"));
  ProcessResult unknown_method =
      srps("carve " + (*data / "middlebury_dinoSparseRing").string() +
               " --photo --photo-method sharpie --out " + (scratch_ / "sharpie").string(),
           scratch_);
  EXPECT_EQ(unknown_method.exit_code, 2) << unknown_method.err;
  EXPECT_FALSE(fs::exists(scratch_ / "sharpie"));

  ProcessResult bad_box = srps("carve " + (*data / "middlebury_dinoSparseRing").string() +
                                   " --bbox 0 0 0 0 1 1 --out " + (scratch_ / "bad").string(),
                               scratch_);
  EXPECT_EQ(bad_box.exit_code, 1);
  EXPECT_NE(bad_box.err.find("working volume"), std::string::npos) << bad_box.err;
  ProcessResult missing = srps(
      "carve " + (scratch_ / "nowhere").string() + " --out " + (scratch_ / "x").string(), scratch_);
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.err.find("nowhere"), std::string::npos) << missing.err;
}

}  // namespace
}  // namespace srps
