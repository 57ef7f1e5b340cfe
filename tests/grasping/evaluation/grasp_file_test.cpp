#include "grasping/evaluation/grasp_file.hpp"

#include "tests/support/test_data.hpp"
#include "tests/support/thrown_message.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>

namespace srps::grasping {
namespace {

namespace fs = std::filesystem;

class GraspFile : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = srps::test::scratchDir("grasp-file"); }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  std::string errorOf(const std::string& text) {
    return srps::test::thrownMessage<GraspFileError>([&] { readGraspFile(write("g.json", text)); });
  }
  fs::path dir_;
};

TEST_F(GraspFile, ReadsTheDesignFormat) {
  const Grasp g =
      readGraspFile(write("g.json", R"({"contacts": [{"p": [1, 0, 0], "n": [-2, 0, 0], "mu": 0.5},
      {"p": [-1, 0, 0], "n": [1, 0, 0], "mu": 0.25}], "com": [0.1, 0.2, 0.3], "lambda": 10.0})"));
  ASSERT_EQ(g.contacts.size(), 2u);
  EXPECT_EQ(g.contacts[0].position, Eigen::Vector3d(1, 0, 0));
  EXPECT_EQ(g.contacts[0].normal, Eigen::Vector3d(-1, 0, 0));  // normalised
  EXPECT_EQ(g.contacts[1].mu, 0.25);
  EXPECT_EQ(g.centre_of_mass, Eigen::Vector3d(0.1, 0.2, 0.3));
  ASSERT_TRUE(g.lambda);
  EXPECT_EQ(*g.lambda, 10.0);
  EXPECT_FALSE(g.star_centre);
}

TEST_F(GraspFile, RoundTripsThroughJson) {
  Grasp g;
  g.contacts = {{{1, 2, 3}, {0, 0, 1}, 0.7}, {{4, 5, 6}, {0, 1, 0}, 0.1}};
  g.centre_of_mass = {0.5, 0.25, 0.125};
  g.star_centre = Eigen::Vector3d(1, 1, 1);
  const Grasp back = graspFromJson(graspToJson(g), "memory");
  ASSERT_EQ(back.contacts.size(), 2u);
  EXPECT_EQ(back.contacts[1].position, g.contacts[1].position);
  EXPECT_EQ(back.contacts[0].mu, 0.7);
  EXPECT_EQ(*back.star_centre, *g.star_centre);
  EXPECT_FALSE(back.lambda);
}

TEST_F(GraspFile, ErrorsNameTheFileAndTheField) {
  EXPECT_NE(errorOf(R"({"com": [0,0,0]})").find("g.json: contacts: missing"), std::string::npos);
  EXPECT_NE(errorOf(R"({"contacts": [{"p": [1, 0], "n": [1, 0, 0], "mu": 0.5}], "com": [0,0,0]})")
                .find("contacts[0].p: expected an array of 3 numbers"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"contacts": [{"p": [1, 0, 0], "n": [1, 0, 0]}], "com": [0,0,0]})")
                .find("contacts[0].mu: missing"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"contacts": [{"p": [1, 0, 0], "n": [1, 0, 0], "mu": -1}], "com": [0,0,0]})")
                .find("contacts[0].mu"),
            std::string::npos);
  EXPECT_NE(
      errorOf(R"({"contacts": [], "com": [0,0,0], "lambda": 0})").find("lambda: must be positive"),
      std::string::npos);
  EXPECT_NE(errorOf(R"({"contacts": []})").find("com: missing"), std::string::npos);
  // A syntax error is located by line and column.
  const std::string syntax = errorOf("{\n  \"contacts\": [\n    {\"p\": [1, 0, 0],, }\n");
  EXPECT_NE(syntax.find("g.json:3:"), std::string::npos) << syntax;
  EXPECT_NE(errorOf("").find("g.json:"), std::string::npos);
  // A number beyond a double is located too, in words of our own (found by the grasp fuzzer: it
  // left as nlohmann's raw out_of_range exception).
  const std::string overflow = errorOf("{\"com\": [0, 0,\n 1e999]}");
  EXPECT_NE(overflow.find("g.json:2:2: number overflow parsing '1e999'"), std::string::npos)
      << overflow;
  EXPECT_EQ(overflow.find("json.exception"), std::string::npos) << overflow;
  EXPECT_THAT(
      srps::test::thrownMessage<GraspFileError>([&] { readGraspFile(dir_ / "absent.json"); }),
      ::testing::HasSubstr("absent.json: cannot open"));
}

TEST_F(GraspFile, APlanFileGivesTheGraspAtItsIndex) {
  // The shape of srps plan's grasps.json: ranked grasps, each a grasp file with more fields.
  const fs::path plan = write("plan.json", R"({"mesh": "m.off", "grasps": [
      {"type": "force", "epsilon": 0.2, "contacts": [{"p": [1, 0, 0], "n": [-1, 0, 0], "mu": 0.5}], "com": [0, 0, 0]},
      {"type": "force", "epsilon": 0.1, "contacts": [{"p": [0, 2, 0], "n": [0, -1, 0], "mu": 0.4}], "com": [0, 0, 1]}]})");
  const Grasp best = readGraspFile(plan);
  EXPECT_EQ(best.contacts.at(0).position, Eigen::Vector3d(1, 0, 0));
  const Grasp second = readGraspFile(plan, 1);
  EXPECT_EQ(second.contacts.at(0).position, Eigen::Vector3d(0, 2, 0));
  EXPECT_EQ(second.contacts.at(0).mu, 0.4);
  EXPECT_EQ(second.centre_of_mass, Eigen::Vector3d(0, 0, 1));
  const auto message = [](const auto& call) {
    return srps::test::thrownMessage<GraspFileError>(call);
  };
  EXPECT_EQ(message([&] { readGraspFile(plan, 2); }),
            plan.string() + ": grasps[2]: the plan holds 2 grasps (indices 0 to 1)");
  const fs::path empty = write(
      "empty.json", R"({"grasps": [], "no_grasps_reason": "no candidate was force closure"})");
  EXPECT_EQ(message([&] { readGraspFile(empty); }),
            empty.string() + ": the plan holds no grasps (no candidate was force closure)");
  const fs::path single =
      write("single.json",
            R"({"contacts": [{"p": [1, 0, 0], "n": [-1, 0, 0], "mu": 0.5}], "com": [0, 0, 0]})");
  EXPECT_NO_THROW(readGraspFile(single, 0));
  EXPECT_EQ(message([&] { readGraspFile(single, 1); }),
            single.string() + ": a single grasp, not a plan: there is no grasp 1");
  // A broken grasp inside a plan is named by its index.
  const fs::path broken = write(
      "broken.json",
      R"({"grasps": [{"contacts": [{"p": [1, 0], "n": [-1, 0, 0], "mu": 0.5}], "com": [0, 0, 0]}]})");
  EXPECT_NE(message([&] { readGraspFile(broken); }).find("grasps[0]"), std::string::npos);
}

}  // namespace
}  // namespace srps::grasping
