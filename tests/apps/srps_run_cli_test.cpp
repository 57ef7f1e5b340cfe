// `srps run` and `srps check --scene` as a user meets them: the shipped example, a collision
// error on stderr with its position, the trace file.
#include "tests/support/test_data.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include <sys/wait.h>

namespace srps {
namespace {

namespace fs = std::filesystem;

struct Outcome {
  int exit_code = -1;
  std::string out, err;
};

std::string read(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

Outcome run(const std::string& args, const fs::path& scratch) {
  const fs::path out = scratch / "stdout.txt", err = scratch / "stderr.txt";
  const std::string command = std::string(SRPS_BINARY) + " " + args + " >" + out.string() + " 2>" + err.string() + " </dev/null";
  const int status = std::system(command.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read(out), read(err)};
}

const std::string kSource = SRPS_SOURCE_DIR;

TEST(SrpsRunCli, ThePickExampleRunsAndWritesATrace) {
  const fs::path scratch = test::scratchDir("srps_run_pick");
  const Outcome r = run("run " + kSource + "/data/programs/pick.srps --scene " + kSource +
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
  const Outcome again = run("run " + kSource + "/data/programs/pick.srps --scene " + kSource +
                                "/data/scenes/table_block.yaml --trace " + (scratch / "again.json").string(),
                            scratch);
  ASSERT_EQ(again.exit_code, 0);
  EXPECT_EQ(read(scratch / "trace.json"), read(scratch / "again.json"));
  fs::remove_all(scratch);
}

TEST(SrpsRunCli, ACollisionIsReportedWithItsLineAndExitsNonZero) {
  const fs::path scratch = test::scratchDir("srps_run_collision");
  std::ofstream(scratch / "down.srps") << "; into the table\nGO P 700 0 0 180 0 0\nGOS P 700 0 -300 180 0 0\n";
  const Outcome r = run("run " + (scratch / "down.srps").string() + " --scene " + kSource + "/data/scenes/table_block.yaml", scratch);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("down.srps:3:1: GOS: collision between "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(" and table at J "), std::string::npos) << r.err;
  fs::remove_all(scratch);
}

TEST(SrpsRunCli, CheckWithASceneKnowsItsObjects) {
  const fs::path scratch = test::scratchDir("srps_check_scene");
  std::ofstream(scratch / "p.srps") << "FRAME b = OBJECT blok\nUNFRAME\n";
  const Outcome r = run("check " + (scratch / "p.srps").string() + " --scene " + kSource + "/data/scenes/table_block.yaml", scratch);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("p.srps:1:18: error: unknown object 'blok' (did you mean 'block'?)"), std::string::npos) << r.err;
  fs::remove_all(scratch);
}

}  // namespace
}  // namespace srps
