// `srps pipeline` as a user meets it: a real multi-view set in, every output of every stage on
// disk, the compiled program re-run on its own files; a stage that fails says so in summary.json.
#include "tests/apps/cli_process.hpp"
#include "tests/support/test_data.hpp"

#include "modeling/world/scene_description.hpp"
#include "perception/silhouette.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace srps {
namespace {

namespace fs = std::filesystem;
using test::kSource;

nlohmann::json stage(const nlohmann::json& summary, const std::string& name) {
  for (const auto& s : summary["stages"])
    if (s["name"] == name) return s;
  ADD_FAILURE() << "no stage " << name;
  return {};
}

// Whether a line of the table starts with these words.
bool hasRow(const std::string& table, const std::vector<std::string>& words) {
  std::istringstream lines(table);
  for (std::string line; std::getline(lines, line);) {
    std::istringstream in(line);
    std::vector<std::string> found;
    for (std::string w; in >> w && found.size() < words.size();) found.push_back(w);
    if (found == words) return true;
  }
  return false;
}

void expectEveryOutput(const fs::path& out) {
  for (const char* file :
       {"model.bt", "model.ot", "model.ply", "sections.json", "carve.json", "scene.yaml",
        "grasps.json", "grasps.png", "program.srps", "program.low.srps", "trace.json",
        "overlays/contact_sheet.png", "scene.glb", "report.html", "summary.json"})
    EXPECT_TRUE(fs::exists(out / file)) << file;
}

// The Middlebury dino (16 views) stood on the table of data/scenes/pipeline_cell.yaml, 0.6 m in
// front of the robot, with the data set's −y up (the cameras' ring lies on the +y side).
TEST(SrpsPipelineCli, TheDinoRingBecomesAProgramThatPicksTheDinoUp) {
  const auto data = test::sharedDataDir();
  SRPS_REQUIRE_DATA(data, "the shared data folder (middlebury_dinoSparseRing)");
  if (!fs::exists(*data / "middlebury_dinoSparseRing"))
    GTEST_SKIP() << "middlebury_dinoSparseRing not in " << *data;
  const fs::path scratch = test::scratchDir("srps_pipeline_dino");
  const fs::path out = scratch / "dino";
  const test::ProcessResult run = test::srps(
      "pipeline " + (*data / "middlebury_dinoSparseRing").string() + " --out " + out.string() +
          " --scene " + kSource +
          "/data/scenes/pipeline_cell.yaml --object-pose 0.6 -0.1 0 -90 0 0"
          " --bbox -0.07 -0.03 -0.07 0.02 0.08 0.025 --touch-unobserved --ignore-uncleared",
      scratch);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json summary = nlohmann::json::parse(run.out);
  EXPECT_EQ(summary, nlohmann::json::parse(test::slurp(out / "summary.json")));
  ASSERT_TRUE(summary["ok"].get<bool>()) << summary.dump(1);
  for (const auto& s : summary["stages"]) EXPECT_EQ(s["status"], "ok") << s["name"];
  expectEveryOutput(out);
  // The ring leaves pockets beside the dino that no view cleared; --ignore-uncleared keeps them
  // out of the scene (by default they are its obstacle uncleared_space).
  EXPECT_GT(stage(summary, "scene")["result"]["uncleared_leaves"].get<int>(), 1000);
  EXPECT_EQ(
      modeling::loadScene(out / "scene.yaml").obstacles.size(),
      modeling::loadScene(fs::path(kSource) / "data/scenes/pipeline_cell.yaml").obstacles.size());
  // Carved from the good views (15 of 16), closed, its silhouettes matching the photographs.
  const nlohmann::json carving = stage(summary, "carving")["result"];
  EXPECT_EQ(carving["views_used"], 15);
  EXPECT_TRUE(carving["closed"].get<bool>());
  EXPECT_EQ(carving["pieces"], 1);
  // Smoothed 40 times and decimated to 4,000 triangles, the dino's model does not cross itself
  // (a decimation without the crossing test left three pairs); carve.json says the same.
  EXPECT_EQ(carving["self_intersections"], 0);
  EXPECT_EQ(nlohmann::json::parse(test::slurp(out / "carve.json"))["mesh"]["self_intersections"],
            0);
  EXPECT_GT(carving["min_iou"].get<double>(), 0.9);
  // Standing on the table: the object's frame on its top plane.
  EXPECT_NEAR(stage(summary, "scene")["result"]["object_pose"][2][3].get<double>(), -0.3, 1e-12);
  // Held, lifted, put down where the program says, by the simulator.
  const nlohmann::json simulated = stage(summary, "simulate")["result"];
  EXPECT_TRUE(simulated["held"].get<bool>());
  EXPECT_GE(simulated["lifted_m"].get<double>(), 0.05);
  EXPECT_LT(simulated["place_error_m"].get<double>(), 0.002);
  // The compiled program alone: no high-level line, accepted by srps check, and srps run on
  // the written scene holds the object again.
  const std::string low = test::slurp(out / "program.low.srps");
  for (const char* word : {"\nGOIN ", "\nGRASPIN "})
    EXPECT_EQ(low.find(word), std::string::npos) << word;
  const test::ProcessResult check = test::srps(
      "check " + (out / "program.low.srps").string() + " --scene " + (out / "scene.yaml").string(),
      scratch);
  EXPECT_EQ(check.exit_code, 0) << check.err;
  const test::ProcessResult rerun = test::srps("run " + (out / "program.low.srps").string() +
                                                   " --scene " + (out / "scene.yaml").string() +
                                                   " --trace " + (scratch / "trace.json").string(),
                                               scratch);
  ASSERT_EQ(rerun.exit_code, 0) << rerun.err;
  bool held = false;
  const nlohmann::json trace = nlohmann::json::parse(test::slurp(scratch / "trace.json"));
  for (const auto& step : trace["steps"]) held = held || step["held"].get<bool>();
  EXPECT_TRUE(held);
  // The robot over every photograph (all 16) at every key frame.
  const nlohmann::json overlays = stage(summary, "overlays")["result"];
  EXPECT_EQ(overlays["pictures"].get<std::size_t>(),
            16 * overlays["key_frames"].get<std::size_t>());
  EXPECT_TRUE(fs::exists(out / "overlays" / "dinoSR0001_k00.png"));
  fs::remove_all(scratch);
}

// report.html as a person sees it: headless Chromium renders it; every picture on the page has
// decoded (the page counts them once loaded) and the screenshot shows the status banner in the
// colour of the outcome over a page that is not blank.
struct ReportLook {
  std::string images_loaded;  // "k/n" from the page, empty when Chromium did not run
  double ink = 0.0;           // share of the screenshot's pixels that are not white
  std::size_t banner = 0;     // pixels of the banner's colour
  std::string dom;
};

ReportLook lookAtReport(const fs::path& report, const fs::path& scratch, unsigned banner_rgb) {
  ReportLook look;
  const std::string chromium = "chromium --headless --no-sandbox --disable-gpu --hide-scrollbars ";
  const fs::path dom = scratch / "dom.html", shot = scratch / "shot.png";
  if (std::system(
          (chromium + "--dump-dom file://" + report.string() + " >" + dom.string() + " 2>/dev/null")
              .c_str()) != 0)
    return look;
  look.dom = test::slurp(dom);
  const auto at = look.dom.find("data-images-loaded=\"");
  if (at != std::string::npos)
    look.images_loaded = look.dom.substr(at + 20, look.dom.find('"', at + 20) - at - 20);
  if (std::system((chromium + "--window-size=1280,1600 --screenshot=" + shot.string() + " file://" +
                   report.string() + " >/dev/null 2>&1")
                      .c_str()) != 0)
    return look;
  const perception::ColorImage picture = perception::loadColorImage(shot);
  std::size_t inked = 0;
  for (int y = 0; y < picture.height; ++y)
    for (int x = 0; x < picture.width; ++x) {
      const std::uint8_t* bgr = picture.pixel(x, y);
      inked += bgr[0] < 245 || bgr[1] < 245 || bgr[2] < 245;
      look.banner += bgr[2] == ((banner_rgb >> 16) & 255) && bgr[1] == ((banner_rgb >> 8) & 255) &&
                     bgr[0] == (banner_rgb & 255);
    }
  look.ink = static_cast<double>(inked) / (static_cast<double>(picture.width) * picture.height);
  return look;
}

bool haveChromium() { return std::system("command -v chromium >/dev/null 2>&1") == 0; }

// The demo's photographs, put through the pipeline twice with one seed: the same program, byte
// for byte. With no friction no grasp holds: the grasps stage fails, says why, and the stages
// before it keep their files.
TEST(SrpsPipelineCli, SameSeedSameProgramAndAFailedStageSaysWhy) {
  const fs::path scratch = test::scratchDir("srps_pipeline_demo_views");
  ASSERT_EQ(test::srps("demo --out " + (scratch / "demo").string(), scratch).exit_code, 0);
  const std::string views = (scratch / "demo" / "views").string();
  const std::string common =
      " --object-pose 0.57 -0.13 0 0 0 0 --bbox -0.05 -0.05 0 0.11 0.11 0.12 --seed 3";
  ASSERT_EQ(test::srps("pipeline " + views + " --out " + (scratch / "a").string() + common, scratch)
                .exit_code,
            0);
  ASSERT_EQ(test::srps("pipeline " + views + " --out " + (scratch / "b").string() + common, scratch)
                .exit_code,
            0);
  EXPECT_EQ(test::slurp(scratch / "a" / "program.low.srps"),
            test::slurp(scratch / "b" / "program.low.srps"));
  EXPECT_EQ(test::slurp(scratch / "a" / "grasps.json"), test::slurp(scratch / "b" / "grasps.json"));
  if (haveChromium()) {
    const ReportLook passed = lookAtReport(scratch / "a" / "report.html", scratch, 0xd8f0d8);
    ASSERT_FALSE(passed.images_loaded.empty()) << "chromium did not render report.html";
    const auto slash = passed.images_loaded.find('/');
    EXPECT_EQ(passed.images_loaded.substr(0, slash), passed.images_loaded.substr(slash + 1));
    EXPECT_GE(std::stoi(passed.images_loaded.substr(slash + 1)),
              12 + 10 + 12 * 10);  // views, grasps, overlays
    EXPECT_GT(passed.ink, 0.2);
    EXPECT_GT(passed.banner, 20000u);  // the green banner, 1250 × 30 pixels or so
    EXPECT_NE(passed.dom.find("Every stage passed"), std::string::npos);
    // The 3-D view: three.js (copied into viewer/) read scene.glb out of the page and drew it.
    const auto viewer = passed.dom.find("data-viewer=\"");
    ASSERT_NE(viewer, std::string::npos) << "no 3-D view in report.html";
    const std::string meshes =
        passed.dom.substr(viewer + 13, passed.dom.find('"', viewer + 13) - viewer - 13);
    EXPECT_NE(meshes.find(" meshes"), std::string::npos) << meshes;
    EXPECT_GT(std::atoi(meshes.c_str()), 100) << meshes;
  } else {
    ADD_FAILURE() << "chromium is not installed (scripts/install-deps.sh installs it): report.html "
                     "is not looked at";
  }

  const fs::path out = scratch / "frictionless";
  const test::ProcessResult failed =
      test::srps("pipeline " + views + " --out " + out.string() + common + " --mu 0", scratch);
  EXPECT_EQ(failed.exit_code, 1);
  const nlohmann::json summary = nlohmann::json::parse(test::slurp(out / "summary.json"));
  EXPECT_FALSE(summary["ok"].get<bool>());
  EXPECT_EQ(summary["failed_stage"], "grasps");
  EXPECT_NE(summary["reason"].get<std::string>().find("mu = 0"), std::string::npos)
      << summary["reason"];
  EXPECT_EQ(stage(summary, "grasps")["status"], "failed");
  for (const char* later : {"program", "compile", "simulate", "overlays", "gltf"})
    EXPECT_EQ(stage(summary, later)["status"], "not run");
  for (const char* kept : {"model.ply", "carve.json", "scene.yaml", "grasps.json"})
    EXPECT_TRUE(fs::exists(out / kept)) << kept;
  EXPECT_FALSE(fs::exists(out / "program.srps"));
  // The report of the failed run says so, in red.
  if (haveChromium()) {
    const ReportLook failed_look = lookAtReport(out / "report.html", scratch, 0xf6d5d5);
    EXPECT_GT(failed_look.banner, 20000u);
    EXPECT_NE(failed_look.dom.find("Stage grasps failed: no grasp of the carved object"),
              std::string::npos);
  }
  fs::remove_all(scratch);
}

// srps regress on a manifest of its own: a metric the demo cannot meet is a regression (exit 1,
// named in the table), a data set that is not there is skipped, and --shard I/N runs the runs
// k with k mod N = I. A bad manifest names its line.
TEST(SrpsPipelineCli, RegressTellsARegressionAndShardsSplitTheRuns) {
  const fs::path scratch = test::scratchDir("srps_regress");
  std::ofstream(scratch / "manifest.yaml")
      << "runs:\n"
         "  - name: demo\n"
         "    dataset: demo\n"
         "    object_pose: [0.57, -0.13, 0, 0, 0, 0]\n"
         "    bbox: [-0.05, -0.05, 0, 0.11, 0.11, 0.12]\n"
         "    expect: {min_iou: 0.9, min_grasps: 1000, holds: true}\n"
         "  - name: absent\n"
         "    dataset: no/such/set\n"
         "    expect: {holds: true}\n";
  const test::ProcessResult regress = test::srps("regress " + (scratch / "manifest.yaml").string() +
                                                     " --out " + (scratch / "regress").string(),
                                                 scratch);
  EXPECT_EQ(regress.exit_code, 1) << regress.err;
  EXPECT_TRUE(hasRow(regress.out, {"demo", "min_grasps", "10", "≥", "1000", "REGRESSION"}))
      << regress.out;
  EXPECT_TRUE(hasRow(regress.out, {"demo", "holds", "yes", "yes", "ok"})) << regress.out;
  EXPECT_TRUE(hasRow(regress.out, {"absent", "-", "-", "-", "skipped:", "the", "data", "set"}))
      << regress.out;
  EXPECT_NE(regress.out.find("0 passed, 1 regressed, 1 skipped"), std::string::npos) << regress.out;

  const test::ProcessResult second =
      test::srps("pipeline --manifest " + (scratch / "manifest.yaml").string() +
                     " --shard 1/2 --out " + (scratch / "shard").string(),
                 scratch);
  EXPECT_EQ(second.exit_code, 0) << second.err;
  const nlohmann::json shard = nlohmann::json::parse(second.out);
  ASSERT_EQ(shard["runs"].size(), 1u);
  EXPECT_EQ(shard["runs"][0]["name"], "absent");
  EXPECT_EQ(shard["runs"][0]["status"], "skipped");
  EXPECT_FALSE(fs::exists(scratch / "shard" / "demo"));
  EXPECT_EQ(
      test::srps("pipeline --manifest " + (scratch / "manifest.yaml").string() + " --shard 2/2",
                 scratch)
          .exit_code,
      1);

  std::ofstream(scratch / "bad.yaml")
      << "runs:\n  - name: demo\n    dataset: demo\n    expect: {min_ioo: 0.9}\n";
  const test::ProcessResult bad = test::srps("regress " + (scratch / "bad.yaml").string(), scratch);
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find("bad.yaml:4: unknown metric 'min_ioo'"), std::string::npos) << bad.err;
  fs::remove_all(scratch);
}

}  // namespace
}  // namespace srps
