// `srps compile` and `srps run` on a high-level program as a user meets them: the low-level file
// that `srps check` accepts and `srps run` runs, the same bytes for the same seed, an expansion
// error at its line and column.
#include "tests/apps/cli_process.hpp"
#include "tests/support/test_data.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

namespace srps {
namespace {

namespace fs = std::filesystem;
using test::kSource;

const std::string kScene = kSource + "/data/scenes/table_block.yaml";

// Pick the block with GRASPIN, carry it 200 mm to the left with GOIN HELD, put it down.
constexpr const char* kPickAndPlace =
    "GRASPIN block FORCE 10\n"
    "FRAME table = 500 -150 -300 0 0 0\n"
    "GOIN HELD 100 200 30 0 0 90\n"
    "GOS HELD 100 200 0.5 0 0 90\n"
    "OPEN\n"
    "UNFRAME table\n";

TEST(SrpsCompileCli, WritesALowLevelProgramThatChecksAndRunsAndRepeats) {
  const fs::path scratch = test::scratchDir("srps_compile_pick");
  std::ofstream(scratch / "pick.srps") << kPickAndPlace;
  const std::string program = (scratch / "pick.srps").string();
  const test::ProcessResult compiled =
      test::srps("compile " + program + " --scene " + kScene + " --seed 3 --out " +
                     (scratch / "low.srps").string(),
                 scratch);
  ASSERT_EQ(compiled.exit_code, 0) << compiled.err;
  const nlohmann::json summary = nlohmann::json::parse(compiled.out);
  EXPECT_EQ(summary["expanded"].get<int>(), 2);
  const std::string low = test::slurp(scratch / "low.srps");
  // No GOIN or GRASPIN line is left; a comment names each line replaced.
  std::istringstream lines(low);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind(";", 0) == 0) continue;
    EXPECT_NE(line.rfind("GOIN", 0), 0u) << line;
    EXPECT_NE(line.rfind("GRASPIN", 0), 0u) << line;
  }
  EXPECT_NE(low.find("; " + program + ":1: GRASPIN block FORCE 10\n"), std::string::npos) << low;
  EXPECT_NE(low.find("; " + program + ":3: GOIN HELD 100 200 30 0 0 90\n"), std::string::npos)
      << low;
  EXPECT_NE(low.find("TOUCH F1.3 F2.3 F3.3"), std::string::npos) << low;

  const test::ProcessResult checked =
      test::srps("check " + (scratch / "low.srps").string() + " --scene " + kScene, scratch);
  EXPECT_EQ(checked.exit_code, 0) << checked.err;
  const test::ProcessResult ran =
      test::srps("run " + (scratch / "low.srps").string() + " --scene " + kScene, scratch);
  ASSERT_EQ(ran.exit_code, 0) << ran.err;
  const nlohmann::json result = nlohmann::json::parse(ran.out);
  // The block's frame ends where HELD put it, 200 mm to the left, back on the table.
  EXPECT_NEAR(result["objects"][0]["position"][0].get<double>(), 0.6, 1e-3);
  EXPECT_NEAR(result["objects"][0]["position"][1].get<double>(), 0.05, 1e-3);
  EXPECT_NEAR(result["objects"][0]["position"][2].get<double>(), -0.3, 1e-3);

  // srps run on the high-level program compiles it first and says so.
  const test::ProcessResult direct =
      test::srps("run " + program + " --scene " + kScene + " --seed 3", scratch);
  EXPECT_EQ(direct.exit_code, 0) << direct.err;
  EXPECT_NE(direct.err.find("compiling it first"), std::string::npos) << direct.err;

  const test::ProcessResult again =
      test::srps("compile " + program + " --scene " + kScene + " --seed 3", scratch);
  ASSERT_EQ(again.exit_code, 0);
  EXPECT_EQ(again.out, low);
  fs::remove_all(scratch);
}

TEST(SrpsCompileCli, AnUnplannableGoinIsAnErrorAtItsTarget) {
  const fs::path scratch = test::scratchDir("srps_compile_error");
  // Palm inside the block: every IK solution collides.
  std::ofstream(scratch / "into.srps") << "FRAME block = OBJECT block\nGOIN P 0 0 50 180 0 0\n";
  const test::ProcessResult r =
      test::srps("compile " + (scratch / "into.srps").string() + " --scene " + kScene, scratch);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("into.srps:2:6: GOIN: target in frame 'block' is in collision"),
            std::string::npos)
      << r.err;
  EXPECT_TRUE(r.out.empty());
  fs::remove_all(scratch);
}

}  // namespace
}  // namespace srps
