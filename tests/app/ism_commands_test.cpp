#include <gtest/gtest.h>

#include <sqlite3.h>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/app/cli_runner.h"

namespace asr::testing {
namespace {

const std::string kC1 = std::string(ASR_SOURCE_DIR) + "/scenarios/C1.yaml";
const std::string kObjects = std::string(ASR_TEST_DATA_DIR) + "/objects/";
const std::string kStory1 =
    std::string(ASR_TEST_DATA_DIR) + "/asr-recordings/story_1/story_1.sqlite";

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
  EXPECT_GT(j["timing"]["median_ms"].get<double>(), 0.0);
}

// Sizes on the command line are bounded (docs/scenario-format.md, "Resource bounds"): exit 2
// naming the option, before anything runs.
TEST_F(IsmCommands, OversizedRepeatsAndPoseCountsAreInvalidInput) {
  const std::string objects = kObjects + "c1_two_boxes.yaml";
  for (const std::string& args : {"recognize " + model_ + " " + objects + " --repeat 10001",
                                  "recognize " + model_ + " " + objects + " --repeat 0",
                                  "predict " + model_ + " " + objects + " --poses 100001",
                                  "predict " + model_ + " " + objects + " --poses 2000000000"}) {
    const auto r = runCli(args);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_NE(r.err.find(args.find("--repeat") != std::string::npos ? "--repeat" : "--poses"),
              std::string::npos)
        << args << "\n"
        << r.err;
  }
  EXPECT_EQ(runCli("predict " + model_ + " " + objects + " --poses 100000 --json").exit_code, 0);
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

// The model and objects files are opened and parsed as every YAML input file: a duplicate key
// or a syntax error is invalid input, named with file, line and key.
TEST_F(IsmCommands, DuplicateKeysAndSyntaxErrorsInModelAndObjectsFilesAreInvalidInput) {
  const std::string objects = kObjects + "c1_two_boxes.yaml";
  {
    std::ofstream(model_, std::ios::app) << "format: asr-sim/scene-models/1\n";
    const auto r = runCli("recognize " + model_ + " " + objects);
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find(model_ + ":"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(": format: duplicate key 'format'"), std::string::npos) << r.err;
  }
  {
    std::ofstream(model_, std::ios::trunc) << "format: [asr-sim/scene-models/1\n";
    const auto r = runCli("recognize " + model_ + " " + objects);
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find(model_ + ":2:"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("YAML syntax error"), std::string::npos) << r.err;
  }
  ASSERT_EQ(runCli("learn " + kC1 + " -o " + model_).exit_code, 0);
  const std::string bad = dir_ + "/objects.yaml";
  std::ofstream(bad) << "objects:\n  - {type: Cup, position: [1, 2, 3], type: Box}\n";
  const auto dup = runCli("recognize " + model_ + " " + bad);
  EXPECT_EQ(dup.exit_code, 2);
  EXPECT_NE(dup.err.find(bad + ":2:38: objects[0].type: duplicate key 'type'"), std::string::npos)
      << dup.err;
  std::ofstream(bad, std::ios::trunc) << "objects:\n  - {type: Cup, position: [1, 2, 3]\n";
  const auto syntax = runCli("predict " + model_ + " " + bad);
  EXPECT_EQ(syntax.exit_code, 2);
  EXPECT_NE(syntax.err.find(bad + ":3:"), std::string::npos) << syntax.err;
  EXPECT_NE(syntax.err.find("YAML syntax error"), std::string::npos) << syntax.err;
}

TEST_F(IsmCommands, UnknownSceneIsInvalidInput) {
  const auto r = runCli("recognize " + model_ + " " + kObjects + "c1_two_boxes.yaml --scene S9");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("S9"), std::string::npos) << r.err;
}

TEST_F(IsmCommands, CorruptSqliteIsInvalidInput) {
  const auto r =
      runCli("recognize " + kObjects + "corrupt.sqlite " + kObjects + "c1_two_boxes.yaml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("corrupt.sqlite"), std::string::npos) << r.err;
}

TEST_F(IsmCommands, UnwritableModelFileIsARuntimeFailure) {
  const std::string out = dir_ + "/no/such/folder/m.yaml";
  const auto r = runCli("learn " + kC1 + " -o " + out);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(out), std::string::npos) << r.err;
}

TEST(IsmCommandsOnRecordings, LearnsAndRecognisesFromTheOriginalSqlite) {
  const std::string dir = makeTempDir();
  const auto learnt = runCli("learn " + kStory1 + " --scene gedeck -o " + dir + "/gedeck.yaml");
  ASSERT_EQ(learnt.exit_code, 0) << learnt.err;
  EXPECT_NE(learnt.err.find("gedeck"), std::string::npos);
  const auto missing =
      runCli("recognize " + kStory1 + " " + kObjects + "c1_two_boxes.yaml --scene NoSuchScene");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("gedeck"), std::string::npos) << missing.err;  // lists the scenes
  std::filesystem::remove_all(dir);
}

// A sqlite database that is none of the original's: no recorded_* or model_* tables.
TEST(IsmCommandsOnSqlite, ForeignDatabaseIsInvalidInput) {
  const std::string dir = makeTempDir();
  const std::string db = dir + "/foreign.sqlite";
  sqlite3* h = nullptr;
  ASSERT_EQ(sqlite3_open(db.c_str(), &h), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(h, "CREATE TABLE inventory (item TEXT, count INTEGER);", nullptr, nullptr,
                         nullptr),
            SQLITE_OK);
  sqlite3_close(h);
  const auto r = runCli("recognize " + db + " " + kObjects + "story1_cup_plate.yaml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(db), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("missing table"), std::string::npos) << r.err;
  const auto l = runCli("learn " + db + " -o " + dir + "/m.yaml");
  EXPECT_EQ(l.exit_code, 2);
  EXPECT_NE(l.err.find("missing table"), std::string::npos) << l.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/m.yaml"));
  std::filesystem::remove_all(dir);
}

class IsmCommandsOnStory1 : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = makeTempDir(); }
  void TearDown() override {
    if (!dir_.empty()) std::filesystem::remove_all(dir_);
  }
  // A copy of story_1.sqlite changed by `sql`.
  std::string modifiedCopy(const std::string& name, const std::string& sql) {
    const std::string path = dir_ + "/" + name;
    std::filesystem::copy_file(kStory1, path);
    std::filesystem::permissions(
        path, std::filesystem::perms::owner_read | std::filesystem::perms::owner_write);
    sqlite3* h = nullptr;
    EXPECT_EQ(sqlite3_open(path.c_str(), &h), SQLITE_OK);
    EXPECT_EQ(sqlite3_exec(h, sql.c_str(), nullptr, nullptr, nullptr), SQLITE_OK);
    sqlite3_close(h);
    return path;
  }
  std::string dir_;
};

TEST_F(IsmCommandsOnStory1, MissingModelTableIsInvalidInput) {
  const std::string db = modifiedCopy("no_votes.sqlite", "DROP TABLE model_votes;");
  const auto r = runCli("recognize " + db + " " + kObjects + "story1_cup_plate.yaml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("missing table model_votes"), std::string::npos) << r.err;
}

TEST_F(IsmCommandsOnStory1, NanRecordedPoseIsInvalidInputAndWritesNoModel) {
  const std::string db =
      modifiedCopy("nan.sqlite", "UPDATE recorded_poses SET px = NULL WHERE id = 1761;");
  const auto r = runCli("learn " + db + " -o " + dir_ + "/m.yaml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("recorded_poses, row id 1761"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir_ + "/m.yaml"));
}

TEST_F(IsmCommandsOnStory1, PredictorsAndSeeds) {
  const std::string base =
      "predict " + kStory1 + " " + kObjects + "story1_cup_plate.yaml --scene gedeck --json";
  const auto first = runCli(base + " --seed 3");
  const auto again = runCli(base + " --seed 3");
  const auto other = runCli(base + " --seed 4");
  ASSERT_EQ(first.exit_code, 0) << first.err;
  EXPECT_EQ(first.out, again.out);  // the seed decides every draw
  EXPECT_NE(first.out, other.out);
  const auto j = nlohmann::json::parse(first.out);
  ASSERT_EQ(j["predictions"].size(), 1u);
  // 6 missing objects of the gedeck, 100 poses each (the --poses default)
  EXPECT_EQ(j["predictions"][0]["poses"].size(), 600u);

  const auto exhaustive = runCli(base + " --predictor exhaustive --poses 50 --seed 3");
  ASSERT_EQ(exhaustive.exit_code, 0) << exhaustive.err;
  const auto e = nlohmann::json::parse(exhaustive.out);
  ASSERT_EQ(e["predictions"].size(), 1u);
  EXPECT_GT(e["predictions"][0]["poses"].size(), 0u);
  EXPECT_LE(e["predictions"][0]["poses"].size(), 6u * 50u);  // the cap per missing object
  EXPECT_EQ(exhaustive.out, runCli(base + " --predictor exhaustive --poses 50 --seed 3").out);
}

// The Cup seen with another spin about its symmetry (Y) axis: only with --rotation-invariant does
// it match as the normalised recording does (docs/original-system.md, Rotation-invariant objects).
TEST_F(IsmCommandsOnStory1, RotationInvariantTypesAreNormalisedBeforeRecognition) {
  const std::string spun = dir_ + "/spun.yaml";
  // the Cup's orientation times 70 degrees about its own Y axis
  std::ofstream(spun)
      << "objects:\n"
         "  - {type: Cup, id: \"011021054100\", position: [-1.3093, 0.7549, 0.7567], "
         "orientation: [0.634497, -0.511708, 0.444280, -0.371730]}\n"
         "  - {type: PlateDeep, id: \"018054024100\", position: [-1.5169, 0.5627, 0.7507], "
         "orientation: [0.7259, -0.6878, 0.0, 0.0031]}\n";
  auto confidence = [&](const std::string& objects, const std::string& extra) {
    const auto r =
        runCli("recognize " + kStory1 + " " + objects + " --scene gedeck --json" + extra);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return nlohmann::json::parse(r.out)["instances"][0]["confidence"].get<double>();
  };
  const std::string recorded = kObjects + "story1_cup_plate.yaml";
  const double as_recorded = confidence(recorded, "");
  EXPECT_NEAR(confidence(recorded, " --rotation-invariant Cup,PlateDeep"), as_recorded, 1e-9);
  EXPECT_LT(confidence(spun, ""), as_recorded - 1e-3);
  EXPECT_NEAR(confidence(spun, " --rotation-invariant Cup,PlateDeep"), as_recorded, 1e-9);

  const auto unknown = runCli("recognize " + kStory1 + " " + spun + " --rotation-invariant Cupp");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.err.find("'Cupp'"), std::string::npos) << unknown.err;
}

TEST_F(IsmCommandsOnStory1, SelfVoteCheckKeepsTheBestAndDropsInstancesOffTheReference) {
  const std::string base =
      "recognize " + kStory1 + " " + kObjects + "story1_cup_plate.yaml --scene gedeck --json";
  const auto free = runCli(base);
  const auto checked = runCli(base + " --self-vote-check");
  ASSERT_EQ(free.exit_code, 0) << free.err;
  ASSERT_EQ(checked.exit_code, 0) << checked.err;
  const auto a = nlohmann::json::parse(free.out)["instances"];
  const auto b = nlohmann::json::parse(checked.out)["instances"];
  ASSERT_FALSE(b.empty());
  EXPECT_DOUBLE_EQ(a[0]["confidence"].get<double>(), b[0]["confidence"].get<double>());
  EXPECT_LT(b.size(), a.size());
}

}  // namespace
}  // namespace asr::testing
