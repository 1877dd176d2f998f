#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/app/cli_runner.h"

namespace asr::testing {
namespace {

const std::string kC1 = std::string(ASR_SOURCE_DIR) + "/scenarios/C1.yaml";
const std::string kObjects = std::string(ASR_TEST_DATA_DIR) + "/objects/";
const std::string kStory1 =
    std::string(ASR_SOURCE_DIR) + "/../shared/data/asr-recordings/story_1/story_1.sqlite";

class IsmCommands : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = makeTempDir();
    model_ = dir_ + "/c1.yaml";
    const auto r = runCli("learn " + kC1 + " -o " + model_);
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string dir_, model_;
};

TEST_F(IsmCommands, LearnWritesATreeOfThreeIsmsForS1) {
  EXPECT_TRUE(std::filesystem::exists(model_));
  const auto r = runCli("learn " + kC1 + " -o " + dir_ + "/again.yaml");
  EXPECT_NE(r.err.find("S1: 3 ISMs"), std::string::npos) << r.err;
}

TEST_F(IsmCommands, RecognizeReportsThePartialSceneAsJson) {
  const auto r = runCli("recognize " + model_ + " " + kObjects +
                        "c1_two_boxes.yaml --sensitivity 0.5 --max-angle 45 --json --repeat 3");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_FALSE(j["instances"].empty());
  const auto& best = j["instances"][0];
  EXPECT_EQ(best["scene"], "S1");
  EXPECT_NEAR(best["confidence"].get<double>(), 0.5, 1e-9);
  EXPECT_EQ(best["matched"].size(), 2u);
  EXPECT_EQ(best["missing"].size(), 2u);
  EXPECT_EQ(j["timing"]["calls"], 3);
  EXPECT_GE(j["timing"]["median_ms"].get<double>(), 0.0);
}

TEST_F(IsmCommands, PredictGivesPosesForEveryMissingObject) {
  const auto r = runCli("predict " + model_ + " " + kObjects +
                        "c1_two_boxes.yaml --sensitivity 0.5 --max-angle 45 --poses 5 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["predictions"].size(), 1u);
  EXPECT_EQ(j["predictions"][0]["poses"].size(), 10u);
  // The yellow box's predictions lie at its demonstrated pose (lockstep demonstration).
  for (const auto& p : j["predictions"][0]["poses"])
    if (p["type"] == "box_yellow") {
      EXPECT_NEAR(p["position"][0].get<double>(), 2.25, 0.06);
      EXPECT_NEAR(p["position"][1].get<double>(), 3.05, 0.06);
    }
}

TEST_F(IsmCommands, BadObjectsFilesAreInvalidInputWithTheLine) {
  for (const char* file : {"nan_quaternion.yaml", "non_unit_quaternion.yaml"}) {
    const auto r = runCli("recognize " + model_ + " " + kObjects + file);
    EXPECT_EQ(r.exit_code, 2) << file;
    EXPECT_NE(r.err.find(std::string(file) + ":2:"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("orientation"), std::string::npos) << r.err;
  }
}

TEST_F(IsmCommands, UnknownSceneIsInvalidInput) {
  const auto r = runCli("recognize " + model_ + " " + kObjects + "c1_two_boxes.yaml --scene S9");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("S9"), std::string::npos) << r.err;
}

TEST_F(IsmCommands, CorruptSqliteIsInvalidInput) {
  const auto r = runCli("recognize " + kObjects + "corrupt.sqlite " + kObjects + "c1_two_boxes.yaml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("corrupt.sqlite"), std::string::npos) << r.err;
}

TEST(IsmCommandsOnRecordings, LearnsAndRecognisesFromTheOriginalSqlite) {
  if (!std::filesystem::exists(kStory1)) GTEST_SKIP() << "story_1.sqlite not found at " << kStory1;
  const std::string dir = makeTempDir();
  const auto learnt = runCli("learn " + kStory1 + " --scene gedeck -o " + dir + "/gedeck.yaml");
  ASSERT_EQ(learnt.exit_code, 0) << learnt.err;
  EXPECT_NE(learnt.err.find("gedeck"), std::string::npos);
  const auto missing = runCli("recognize " + kStory1 + " " + kObjects +
                              "c1_two_boxes.yaml --scene NoSuchScene");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("gedeck"), std::string::npos) << missing.err;  // lists the scenes
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace asr::testing
