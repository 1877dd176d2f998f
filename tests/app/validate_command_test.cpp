#include <gtest/gtest.h>

#include <filesystem>

#include "tests/app/cli_runner.h"

namespace asr::testing {
namespace {

const std::string kSource = ASR_SOURCE_DIR;

TEST(ValidateCommand, AcceptsTheShippedScenarios) {
  for (const char* name : {"C1.yaml", "C2.yaml"}) {
    const auto r = runCli("validate " + kSource + "/scenarios/" + name);
    EXPECT_EQ(r.exit_code, 0) << name << "\n" << r.err;
    EXPECT_NE(r.out.find("valid"), std::string::npos) << r.out;
  }
}

// Every fixture in tests/data/scenarios/bad/ is one class of bad input; each must be rejected with
// exit code 2 and a message that names the file and a line.
TEST(ValidateCommand, RejectsEveryBadInputFixtureWithExitCode2AndAPosition) {
  const auto dir = std::filesystem::path(ASR_TEST_DATA_DIR) / "scenarios" / "bad";
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".yaml") continue;
    ++count;
    const std::string file = entry.path().string();
    const auto r = runCli("validate " + file);
    EXPECT_EQ(r.exit_code, 2) << file << "\n" << r.out << r.err;
    EXPECT_NE(r.err.find(file + ":"), std::string::npos) << file << "\n" << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
  EXPECT_GE(count, 10);
}

TEST(ValidateCommand, RejectsAMissingFile) {
  const auto r = runCli("validate /nonexistent/scenario.yaml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("/nonexistent/scenario.yaml"), std::string::npos) << r.err;
}

TEST(ValidateCommand, RejectsGeometryProblemsWithTheKeyAndLine) {
  const auto dir = std::string(ASR_TEST_DATA_DIR) + "/scenarios/geometry/";
  const auto robot = runCli("validate " + dir + "robot_start_in_table.yaml");
  EXPECT_EQ(robot.exit_code, 2);
  EXPECT_NE(robot.err.find("robot_start_in_table.yaml:"), std::string::npos) << robot.err;
  EXPECT_NE(robot.err.find("constellations[0].robot_start"), std::string::npos) << robot.err;

  const auto sunk = runCli("validate " + dir + "object_inside_table.yaml");
  EXPECT_EQ(sunk.exit_code, 2);
  EXPECT_NE(sunk.err.find("constellations[0].objects[0]"), std::string::npos) << sunk.err;
  EXPECT_NE(sunk.err.find("inside table"), std::string::npos) << sunk.err;

  const auto mesh = runCli("validate " + dir + "corrupt_mesh.yaml");
  EXPECT_EQ(mesh.exit_code, 2);
  EXPECT_NE(mesh.err.find("object_types[0].mesh"), std::string::npos) << mesh.err;
}

// `asr validate` runs every check `asr run` would: an NBV weight the estimator rejects is
// reported with file, line, column and key, exit 2 (not a failure of the run, exit 1).
TEST(ValidateCommand, RejectsTheNbvParametersTheEstimatorWouldReject) {
  const std::string file = std::string(ASR_TEST_DATA_DIR) + "/scenarios/bad/nbv_parameters.yaml";
  for (const char* command : {"validate ", "run "}) {
    const auto r = runCli(command + file);
    EXPECT_EQ(r.exit_code, 2) << command << r.err;
    EXPECT_NE(r.err.find(file + ":14:20: parameters.nbv.omega_utility: must be > 0, got 0"),
              std::string::npos)
        << command << r.err;
  }
}

TEST(ValidateCommand, UnknownOptionIsAUsageErrorWithExitCode2) {
  EXPECT_EQ(runCli("validate --frobnicate x.yaml").exit_code, 2);
  EXPECT_EQ(runCli("").exit_code, 2);
}

}  // namespace
}  // namespace asr::testing
