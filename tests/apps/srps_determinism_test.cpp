// Every command that writes files, run twice with the same inputs and seed: the outputs (and what
// each prints on stdout) must be the same bytes, timings excepted by name.
#include "tests/apps/cli_inputs.hpp"
#include "tests/apps/cli_process.hpp"
#include "tests/support/test_data.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <map>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace srps;

namespace {

// Keys that hold a measured time: "time", "seconds", "*_time*", "*_s", "*_ms", "*_us".
bool isTiming(const std::string& key) {
  return key.find("time") != std::string::npos || key.find("seconds") != std::string::npos ||
         key.ends_with("_s") || key.ends_with("_ms") || key.ends_with("_us");
}

void dropTimings(nlohmann::json& json) {
  if (json.is_object()) {
    for (auto it = json.begin(); it != json.end();) {
      if (isTiming(it.key())) {
        it = json.erase(it);
      } else {
        dropTimings(*it);
        ++it;
      }
    }
  } else if (json.is_array()) {
    for (auto& item : json) dropTimings(item);
  }
}

// What must repeat of one output: JSON without its timings, any other file as it is; the run's
// own output folder is named alike in both runs.
std::string comparable(std::string text, bool is_json, const std::string& out_name) {
  for (std::size_t at = text.find(out_name); at != std::string::npos; at = text.find(out_name, at))
    text.replace(at, out_name.size(), "OUT");
  if (!is_json) return text;
  nlohmann::json json = nlohmann::json::parse(text, nullptr, false);
  if (json.is_discarded()) return text;
  dropTimings(json);
  return json.dump(1);
}

std::map<std::string, std::string> outputsOf(const fs::path& folder, const std::string& out_name) {
  std::map<std::string, std::string> files;
  if (!fs::exists(folder)) return files;
  for (const auto& entry : fs::recursive_directory_iterator(folder)) {
    if (!entry.is_regular_file()) continue;
    files[fs::relative(entry.path(), folder).string()] =
        comparable(test::slurp(entry.path()), entry.path().extension() == ".json", out_name);
  }
  return files;
}

TEST(Determinism, EveryCommandThatWritesFilesRepeatsItsBytes) {
  const fs::path dir = test::scratchDir("determinism");
  const fs::path inputs = dir / "inputs";
  test::writeCliInputs(inputs);
  test::write(inputs / "goin.srps", "GOIN J 10 80 -80 0 0 0\n");
  // Each command with OUT for the run's output folder.
  const std::vector<std::string> commands = {
      "mesh-info cube.off --out OUT/mesh.json",
      "plan cube.off --seed 3 --count 4 --out OUT/grasps.json --picture OUT/grasps.png",
      "eval grasp.json",
      "check data/programs/pick.srps --out OUT/check.json",
      "run data/programs/pick.srps --scene data/scenes/table_block.yaml --seed 2 --trace "
      "OUT/trace.json",
      "compile goin.srps --scene data/scenes/table_block.yaml --seed 2 --out OUT/low.srps",
      "dataset-info views --out OUT/info.json",
      "carve views --resolution 32 --out OUT/carved",
      "overlay views --bbox -0.1 -0.1 -0.1 0.1 0.1 0.1 --out OUT/drawn",
      "recognize --library library cube.off --seed 1 --out OUT/detections.json --scene-out "
      "OUT/scene.yaml",
  };
  for (const std::string& command : commands) {
    std::vector<std::map<std::string, std::string>> runs;
    std::vector<std::string> stdouts;
    for (const std::string out_name : {"run_a_out", "run_b_out"}) {
      std::string args = command;
      for (std::size_t at = args.find("OUT"); at != std::string::npos; at = args.find("OUT", at))
        args.replace(at, 3, out_name);
      fs::create_directories(inputs / out_name);
      const test::ProcessResult run = test::srps(args, dir, inputs);
      ASSERT_EQ(run.exit_code, 0) << "srps " << args << "\n" << run.err;
      runs.push_back(outputsOf(inputs / out_name, out_name));
      stdouts.push_back(comparable(run.out, true, out_name));
    }
    EXPECT_EQ(stdouts[0], stdouts[1]) << "srps " << command << ": stdout differs";
    EXPECT_FALSE(runs[0].empty() && command.find("OUT") != std::string::npos)
        << "srps " << command << " wrote nothing";
    ASSERT_EQ(runs[0].size(), runs[1].size()) << "srps " << command;
    for (const auto& [name, content] : runs[0]) {
      ASSERT_TRUE(runs[1].contains(name))
          << "srps " << command << ": " << name << " only in the first run";
      EXPECT_TRUE(content == runs[1].at(name)) << "srps " << command << ": " << name << " differs";
    }
  }
  fs::remove_all(dir);
}

}  // namespace
