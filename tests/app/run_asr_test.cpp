// `asr run` as the ASR loop: run.json keys and values, one log.jsonl line per transition,
// --strategy us, --snapshots none, --aggregation, determinism of the seed, and bad option values.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "core/nbv/nbv_parameters.h"
#include "tests/app/cli_runner.h"

namespace asr::testing {
namespace {

const std::string kC1 = std::string(ASR_SOURCE_DIR) + "/scenarios/C1.yaml";
const std::string kC2 = std::string(ASR_SOURCE_DIR) + "/scenarios/C2.yaml";

nlohmann::json readJson(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

std::vector<nlohmann::json> readJsonLines(const std::string& path) {
  std::ifstream in(path);
  std::vector<nlohmann::json> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(nlohmann::json::parse(line));
  return lines;
}

TEST(RunAsr, WritesRunJsonAndTheTransitionLog) {
  const std::string out = makeTempDir();
  const auto r = runCli("run " + kC1 + " --snapshots none --seed 3 --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find(out + "/run.json"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(out + "/overview.png"));  // no pictures with none

  const auto j = readJson(out + "/run.json");
  for (const char* key : {"scenario", "constellation", "strategy", "seed", "outcome", "views",
                          "found", "scenes", "sim_time_s", "wall_time_s", "states", "pictures"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["scenario"], "C1");
  EXPECT_EQ(j["constellation"], 1);
  EXPECT_EQ(j["strategy"], "asr");
  EXPECT_EQ(j["seed"], 3);
  EXPECT_EQ(j["outcome"], "all_scenes_recognized");
  EXPECT_GE(j["views"].get<int>(), 2);
  EXPECT_LE(j["views"].get<int>(), 10);
  EXPECT_EQ(j["view_log"].size(), j["views"].get<std::size_t>());
  ASSERT_EQ(j["found"].size(), 4u);
  EXPECT_EQ(j["found"][0]["position"].size(), 3u);
  EXPECT_EQ(j["found"][0]["orientation"].size(), 4u);
  ASSERT_EQ(j["scenes"].size(), 1u);
  EXPECT_EQ(j["scenes"][0]["name"], "S1");
  EXPECT_EQ(j["scenes"][0]["complete"], true);
  EXPECT_DOUBLE_EQ(j["scenes"][0]["confidence"].get<double>(), 1.0);
  EXPECT_GT(j["sim_time_s"].get<double>(), 0.0);
  for (const char* state : {"OBJECT_DETECTION", "SCENE_RECOGNITION", "POSE_PREDICTION",
                            "NBV_SET_POINT_CLOUD", "NBV_CALCULATION", "MOVE_TO_VIEW"}) {
    ASSERT_TRUE(j["states"].contains(state)) << state;
    EXPECT_GE(j["states"][state]["count"].get<int>(), 1);
    EXPECT_GE(j["states"][state]["avg_wall_s"].get<double>(), 0.0);
    EXPECT_GE(j["states"][state]["avg_sim_s"].get<double>(), 0.0);
  }
  EXPECT_EQ(j["states"]["OBJECT_DETECTION"]["count"], j["views"]);

  const auto log = readJsonLines(out + "/log.jsonl");
  ASSERT_EQ(log.size(), j["transitions"].get<std::size_t>());
  int counted = 0;
  for (const auto& [name, s] : j["states"].items()) counted += s["count"].get<int>();
  EXPECT_EQ(counted, static_cast<int>(log.size()));
  EXPECT_EQ(log.front()["state"], "OBJECT_DETECTION");
  EXPECT_EQ(log.back()["next"], "all_scenes_recognized");
  for (std::size_t i = 0; i < log.size(); ++i) {
    EXPECT_EQ(log[i]["index"], i);
    for (const char* key : {"state", "machine", "outcome", "next", "sim_time_s", "wall_time_s",
                            "sim_duration_s", "wall_duration_s", "detail"})
      EXPECT_TRUE(log[i].contains(key)) << i << " " << key;
    if (i > 0) {
      EXPECT_EQ(log[i]["state"], log[i - 1]["next"]) << i;
    }
  }
  // One progress line per transition on stderr.
  std::size_t lines = 0;
  for (std::size_t p = r.err.find("asr run: ["); p != std::string::npos;
       p = r.err.find("asr run: [", p + 1))
    ++lines;
  EXPECT_EQ(lines, log.size());
  std::filesystem::remove_all(out);
}

TEST(RunAsr, RecognisesBothScenesOfConstellation3) {
  const std::string out = makeTempDir();
  const auto r = runCli("run " + kC2 + " --constellation 3 --snapshots none --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = readJson(out + "/run.json");
  EXPECT_EQ(j["outcome"], "all_scenes_recognized") << r.err;
  ASSERT_EQ(j["scenes"].size(), 2u);
  std::set<std::string> complete;
  for (const auto& s : j["scenes"])
    if (s["complete"].get<bool>()) complete.insert(s["name"].get<std::string>());
  EXPECT_EQ(complete, (std::set<std::string>{"S2", "S3"}));
  EXPECT_LE(j["views"].get<int>(), 10);
  std::filesystem::remove_all(out);
}

TEST(RunAsr, TheUninformedSearchFindsEveryObjectWithManyMoreViews) {
  const std::string out = makeTempDir();
  const auto r = runCli("run " + kC1 + " --strategy us --snapshots none --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("US_TOUR_PLANNING"), std::string::npos) << r.err;  // progress per step
  const auto j = readJson(out + "/run.json");
  EXPECT_EQ(j["strategy"], "us");
  EXPECT_EQ(j["outcome"], "all_scenes_recognized");
  EXPECT_EQ(j["found"].size(), 4u);
  EXPECT_GE(j["views"].get<int>(), 12);  // the paper's claim: at least 3x ASR's views (<= 4 here)
  EXPECT_EQ(readJsonLines(out + "/log.jsonl").front()["machine"], "US");
  std::filesystem::remove_all(out);
}

TEST(RunAsr, SameSeedSameViews) {
  const std::string a = makeTempDir(), b = makeTempDir();
  ASSERT_EQ(runCli("run " + kC1 + " -c 2 --snapshots none --out " + a).exit_code, 0);
  ASSERT_EQ(runCli("run " + kC1 + " -c 2 --snapshots none --out " + b).exit_code, 0);
  const auto x = readJson(a + "/run.json"), y = readJson(b + "/run.json");
  EXPECT_EQ(x["view_log"], y["view_log"]);
  EXPECT_EQ(x["sim_time_s"], y["sim_time_s"]);
  std::filesystem::remove_all(a);
  std::filesystem::remove_all(b);
}

// The two reward forms choose different views in C2 constellation 3 (docs/nbv.md, "Choosing the
// aggregation"), and naming the default changes nothing.
TEST(RunAsr, AggregationOptionReachesTheNbvEstimation) {
  const auto viewLog = [](const std::string& option) {
    const std::string out = makeTempDir();
    const auto r =
        runCli("run " + kC2 + " -c 3 --seed 1 --snapshots none " + option + " --out " + out);
    EXPECT_EQ(r.exit_code, 0) << option << "\n" << r.err;
    const auto log = readJson(out + "/run.json")["view_log"];
    std::filesystem::remove_all(out);
    return log;
  };
  const auto sum = viewLog("--aggregation weighted_sum");
  const auto mean = viewLog("--aggregation mean_times_inverse_cost");
  ASSERT_FALSE(sum.empty());
  ASSERT_FALSE(mean.empty());
  EXPECT_NE(sum, mean);
  const auto product = viewLog("--aggregation sum_times_inverse_cost");
  ASSERT_FALSE(product.empty());
  EXPECT_NE(product, mean);
  EXPECT_EQ(viewLog(""), viewLog(std::string("--aggregation ") +
                                 nbv::toString(nbv::NbvParameters{}.aggregation)));
}

// --paper-loop: C2 constellation 5 as the paper's loop ends with predictions_exhausted; ASR as
// asr-sim runs it goes on with widened predictions and finds all seven objects.
TEST(RunAsr, PaperLoopOptionGivesUpWhereTheDirectSearchGoesOn) {
  const auto outcome = [](const std::string& option, std::vector<nlohmann::json>& log) {
    const std::string out = makeTempDir();
    const auto r = runCli("run " + kC2 + " -c 5 --snapshots none " + option + " --out " + out);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    log = readJsonLines(out + "/log.jsonl");
    return readJson(out + "/run.json");
  };
  std::vector<nlohmann::json> paper_log, log;
  const auto paper = outcome("--paper-loop", paper_log);
  const auto ours = outcome("", log);
  EXPECT_EQ(paper["outcome"], "predictions_exhausted");
  EXPECT_EQ(ours["outcome"], "all_scenes_recognized");
  EXPECT_EQ(ours["found"].size(), 7u);
  EXPECT_LT(paper["found"].size(), 7u);
  // The parts past the paper: widened clouds and the direct search.
  const auto pastThePaper = [](const std::vector<nlohmann::json>& lines) {
    int n = 0;
    for (const auto& l : lines)
      n += l["machine"] == "DIRECT_SEARCH" ||
           l["detail"].get<std::string>().find("widened to") != std::string::npos;
    return n;
  };
  EXPECT_EQ(pastThePaper(paper_log), 0);
  EXPECT_GE(pastThePaper(log), 1);
}

TEST(RunAsr, BadOptionValuesAreInvalidInput) {
  const std::string out = makeTempDir() + "/never";
  for (const std::string opt : {"--strategy greedy", "--snapshots some", "--seed -1",
                                "--constellation x", "--aggregation median"}) {
    const auto r = runCli("run " + kC1 + " " + opt + " --out " + out);
    EXPECT_EQ(r.exit_code, 2) << opt << "\n" << r.err;
  }
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace asr::testing
