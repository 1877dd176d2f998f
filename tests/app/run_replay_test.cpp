// `asr run --replay on|off` and `asr evaluate --write-replays`: the replay page of a run (its
// content is sim/replay's tests', the page in a browser tests/app/replay_browser_test.py's).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "tests/app/cli_runner.h"

namespace asr::testing {
namespace {

namespace fs = std::filesystem;

const std::string kC1 = std::string(ASR_SOURCE_DIR) + "/scenarios/C1.yaml";

std::string bytesOf(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class RunReplay : public ::testing::Test {
 protected:
  std::string dir = makeTempDir();
  void TearDown() override { fs::remove_all(dir); }
};

TEST_F(RunReplay, IsWrittenByDefaultListedAndTheSameForTheSameRun) {
  const auto r = runCli("run " + kC1 + " --snapshots none --out " + dir + "/a");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string page = dir + "/a/replay.html";
  EXPECT_NE(r.out.find(page + "\n"), std::string::npos) << r.out;
  const std::string html = bytesOf(page);
  EXPECT_EQ(html.rfind("<!doctype html>", 0), 0u);
  EXPECT_LT(html.size(), 5u << 20);
  const auto summary = nlohmann::json::parse(readTextFile(dir + "/a/summary.json"));
  EXPECT_EQ(summary["outputs"]["replay"], "replay.html");
  ASSERT_EQ(runCli("run " + kC1 + " --snapshots none --out " + dir + "/b").exit_code, 0);
  EXPECT_EQ(bytesOf(dir + "/b/replay.html"), html);
}

TEST_F(RunReplay, OffWritesNone) {
  const auto r = runCli("run " + kC1 + " --snapshots none --replay off --out " + dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/replay.html"));
  EXPECT_EQ(r.out.find("replay.html"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir + "/run.json"));
}

TEST_F(RunReplay, AStrategyWithoutStepsGetsOneToo) {
  const auto r = runCli("run " + kC1 + " --strategy us --snapshots none --out " + dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir + "/replay.html"));
}

TEST_F(RunReplay, AWrongValueIsBadInputAndWritesNothing) {
  const auto r = runCli("run " + kC1 + " --replay maybe --out " + dir + "/x");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--replay"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("maybe"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/x"));
}

// runs.jsonl's (variant, strategy) pairs of the runs that did not find every object.
std::set<std::string> failedRuns(const std::string& jsonl) {
  std::set<std::string> out;
  std::istringstream in(readTextFile(jsonl));
  for (std::string line; std::getline(in, line);) {
    const auto j = nlohmann::json::parse(line);
    if (j["objects_found"] != j["objects_total"])
      out.insert(std::to_string(j["variant"].get<int>()) + "-" + j["strategy"].get<std::string>());
  }
  return out;
}

std::set<std::string> replayFiles(const std::string& dir) {
  std::set<std::string> names;
  if (!fs::exists(dir + "/replays")) return names;
  for (const auto& e : fs::directory_iterator(dir + "/replays"))
    names.insert(e.path().filename().string());
  return names;
}

TEST_F(RunReplay, EvaluateWritesThoseOfTheChosenRuns) {
  const std::string batch = "evaluate " + kC1 + " --family start --runs 3 --strategy coverage ";
  const auto listed = runCli(batch + "--write-replays 1 --write-scenarios " + dir +
                             "/variants --out " + dir + "/listed");
  ASSERT_EQ(listed.exit_code, 0) << listed.err;
  EXPECT_EQ(replayFiles(dir + "/listed"),
            (std::set<std::string>{"m0-v0001-coverage.html", "m0-v0001-oracle.html"}));
  EXPECT_NE(listed.out.find(dir + "/listed/replays/m0-v0001-coverage.html\n"), std::string::npos)
      << listed.out;
  // The page of a batch's run is the page `asr run` writes for its variant's scenario file.
  const auto single =
      runCli("run " + dir + "/variants/C1-start-m0-v0001.yaml --strategy coverage " +
             "--snapshots none --out " + dir + "/single");
  ASSERT_EQ(single.exit_code, 0) << single.err;
  EXPECT_EQ(bytesOf(dir + "/listed/replays/m0-v0001-coverage.html"),
            bytesOf(dir + "/single/replay.html"));

  const auto none = runCli(batch + "--out " + dir + "/none");
  ASSERT_EQ(none.exit_code, 0) << none.err;
  EXPECT_TRUE(replayFiles(dir + "/none").empty());

  ASSERT_EQ(runCli(batch + "--write-replays all --out " + dir + "/all").exit_code, 0);
  EXPECT_EQ(replayFiles(dir + "/all").size(), 6u);  // 3 variants x (coverage, oracle)
  EXPECT_EQ(bytesOf(dir + "/all/replays/m0-v0001-coverage.html"),
            bytesOf(dir + "/listed/replays/m0-v0001-coverage.html"));

  ASSERT_EQ(runCli(batch + "--write-replays failed --out " + dir + "/failed").exit_code, 0);
  std::set<std::string> expected;
  for (const std::string& run : failedRuns(dir + "/failed/runs.jsonl")) {
    const std::size_t dash = run.find('-');
    char name[64];
    std::snprintf(name, sizeof name, "m0-v%04d-%s.html", std::stoi(run.substr(0, dash)),
                  run.substr(dash + 1).c_str());
    expected.insert(name);
  }
  EXPECT_EQ(replayFiles(dir + "/failed"), expected);
}

TEST_F(RunReplay, EvaluateRejectsAWrongChoiceSayingWhatItTakes) {
  const auto r = runCli("evaluate " + kC1 + " --family start --runs 1 --write-replays 1,x --out " +
                        dir + "/x");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("none, failed, all or variant numbers"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/x"));
}

}  // namespace
}  // namespace asr::testing
