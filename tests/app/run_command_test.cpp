#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "sim/render/image_io.h"
#include "tests/app/cli_runner.h"

namespace asr::testing {
namespace {

const std::string kC1 = std::string(ASR_SOURCE_DIR) + "/scenarios/C1.yaml";

nlohmann::json readJson(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

std::string readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(RunCommand, WritesOverviewAndSummaryOfC1) {
  const std::string out = makeTempDir() + "/c1";
  const auto r = runCli("run " + kC1 + " --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find(out + "/overview.png"), std::string::npos) << r.out;

  const sim::Image png = sim::readPng(out + "/overview.png");
  EXPECT_EQ(png.width, 1280);
  EXPECT_EQ(png.height, 720);
  // The picture is not blank: the purple box's hue shows up somewhere.
  int purple = 0;
  for (int y = 0; y < png.height; ++y)
    for (int x = 0; x < png.width; ++x) {
      const auto p = png.at(x, y);
      if (p.b > 1.15 * p.g + 20 && p.r > 1.15 * p.g + 20) ++purple;
    }
  EXPECT_GT(purple, 20);

  const auto j = readJson(out + "/summary.json");
  EXPECT_EQ(j["scenario"], "C1");
  EXPECT_EQ(j["constellation"], 1);
  EXPECT_EQ(j["world"]["objects"], 4);
  EXPECT_EQ(j["objects"].size(), 4u);
  EXPECT_EQ(j["outputs"]["overview"], "overview.png");
  EXPECT_FALSE(j["renderer"]["gl_version"].get<std::string>().empty());
  std::filesystem::remove_all(std::filesystem::path(out).parent_path());
}

// Every registered strategy runs through asr run; run.json names it and says it is no oracle.
TEST(RunCommand, RunsTheExampleStrategy) {
  const std::string out = makeTempDir() + "/nearest";
  const auto r = runCli("run " + kC1 + " --strategy nearest-surface --snapshots none --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto run = readJson(out + "/run.json");
  EXPECT_EQ(run["strategy"], "nearest-surface");
  EXPECT_EQ(run["oracle"], false);
  EXPECT_EQ(run["outcome"], "all_scenes_recognized");
  EXPECT_EQ(run["found"].size(), 4u);
  EXPECT_GT(run["views"].get<int>(), 1);
  // Scored against the constellation: every answered object is a true one, where it stands.
  EXPECT_EQ(run["score"]["objects_total"], 4);
  EXPECT_EQ(run["score"]["objects_found"], 4);
  EXPECT_EQ(run["score"]["objects_false"], 0);
}

// The oracle sees the ground truth: run.json says so.
TEST(RunCommand, LabelsTheOracle) {
  const std::string out = makeTempDir() + "/oracle";
  const auto r = runCli("run " + kC1 + " --strategy oracle --snapshots none --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto run = readJson(out + "/run.json");
  EXPECT_EQ(run["oracle"], true);
  EXPECT_EQ(run["score"]["objects_found"], 4);
}

TEST(RunCommand, PaperLoopIsTheAsrPaperStrategy) {
  const std::string out = makeTempDir() + "/paper";
  const auto flag = runCli("run " + kC1 + " --paper-loop --snapshots none --out " + out + "/flag");
  const auto named =
      runCli("run " + kC1 + " --strategy asr-paper --snapshots none --out " + out + "/named");
  ASSERT_EQ(flag.exit_code, 0) << flag.err;
  ASSERT_EQ(named.exit_code, 0) << named.err;
  const auto a = readJson(out + "/flag/run.json"), b = readJson(out + "/named/run.json");
  EXPECT_EQ(a["strategy"], "asr-paper");
  EXPECT_EQ(a["view_log"], b["view_log"]);
  const auto clash = runCli("run " + kC1 + " --paper-loop --strategy us --out " + out + "/x");
  EXPECT_EQ(clash.exit_code, 2);
  EXPECT_NE(clash.err.find("--paper-loop"), std::string::npos) << clash.err;
}

TEST(RunCommand, UnknownStrategyIsInvalidInput) {
  const auto r = runCli("run " + kC1 + " --strategy greedy --out " + makeTempDir() + "/x");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("nearest-surface"), std::string::npos) << r.err;
}

// --find asks for some scenes: the kitchen's constellation 1 holds Gedeck_Ende (and gedeck, whose
// arrangement is the same); asked for Gedeck_Ende alone, the run stops when it is recognised and
// the other scenes are not asked. Asked for every scene, the others are judged absent.
TEST(RunCommand, FindAsksForScenesAndTheRunAnswersThem) {
  const std::string kitchen = std::string(ASR_SOURCE_DIR) + "/scenarios/kitchen.yaml";
  const std::string out = makeTempDir();
  const auto one =
      runCli("run " + kitchen + " --find Gedeck_Ende --snapshots none --out " + out + "/one");
  ASSERT_EQ(one.exit_code, 0) << one.err;
  const auto asked = readJson(out + "/one/run.json");
  EXPECT_EQ(asked["outcome"], "all_scenes_recognized");
  EXPECT_EQ(asked["question"]["scenes"], nlohmann::json::array({"Gedeck_Ende"}));
  EXPECT_TRUE(asked["question"]["answered"]);
  EXPECT_EQ(asked["scenes"][0]["verdict"], "present");
  EXPECT_FALSE(asked["scenes"][2]["asked"]);
  EXPECT_NE(one.err.find("asr run: answer: Gedeck_Ende present"), std::string::npos) << one.err;

  ASSERT_EQ(runCli("run " + kitchen + " --snapshots none --out " + out + "/all").exit_code, 0);
  const auto all = readJson(out + "/all/run.json");
  EXPECT_EQ(all["outcome"], "question_answered");
  EXPECT_EQ(all["scenes"][2]["verdict"], "absent");
  EXPECT_EQ(all["scenes"][3]["verdict"], "absent");
  EXPECT_LE(all["scenes"][3]["presence"].get<double>(), 0.02);
  const auto summary = readJson(out + "/all/summary.json");
  EXPECT_EQ(summary["answer"][3]["verdict"], "absent");
  EXPECT_EQ(summary["answer"][0]["verdict"], "present");

  const auto bad = runCli("run " + kitchen + " --find Gedeck --out " + out + "/x");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("no scene 'Gedeck'"), std::string::npos) << bad.err;
  EXPECT_FALSE(std::filesystem::exists(out + "/x"));
  std::filesystem::remove_all(out);
}

// run.json names the detector's profile: the scenario's (ideal), or --detection's.
TEST(RunCommand, DetectionProfileIsTheScenariosOrTheOptions) {
  const std::string out = makeTempDir();
  ASSERT_EQ(runCli("run " + kC1 + " --snapshots none --out " + out + "/i").exit_code, 0);
  EXPECT_EQ(readJson(out + "/i/run.json")["detection"]["profile"], "ideal");
  const auto r =
      runCli("run " + kC1 + " --snapshots none --detection original --out " + out + "/o");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(readJson(out + "/o/run.json")["detection"]["profile"], "original");
  const auto bad = runCli("run " + kC1 + " --detection perfect --out " + out + "/x");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("{ideal,original}"), std::string::npos) << bad.err;
  EXPECT_FALSE(std::filesystem::exists(out + "/x"));
  std::filesystem::remove_all(out);
}

TEST(RunCommand, SameScenarioGivesTheSameImage) {
  const std::string a = makeTempDir(), b = makeTempDir();
  ASSERT_EQ(runCli("run " + kC1 + " -c 2 --out " + a).exit_code, 0);
  ASSERT_EQ(runCli("run " + kC1 + " -c 2 --out " + b).exit_code, 0);
  EXPECT_EQ(readBytes(a + "/overview.png"), readBytes(b + "/overview.png"));
  std::filesystem::remove_all(a);
  std::filesystem::remove_all(b);
}

// Ctrl-C (SIGINT) to a real `asr run` process: it stops after the state it is in, exit 130 with
// a message, and writes no run.json, log.jsonl or summary.json; the step pictures it wrote are
// whole PNGs.
TEST(RunCommand, AnInterruptedRunStopsCleanly) {
  const std::string dir = makeTempDir();
  const std::string c2 = std::string(ASR_SOURCE_DIR) + "/scenarios/C2.yaml";
  const std::string script = "( " + std::string(ASR_CLI_PATH) + " run " + c2 + " -c 5 --out " +
                             dir + "/out >/dev/null 2>" + dir +
                             "/err & pid=$!; "
                             "for i in $(seq 1 1500); do [ -f " +
                             dir +
                             "/out/snapshots/step-03-caption.txt ] && break; sleep 0.02; done; "
                             "kill -INT $pid; wait $pid; echo $? > " +
                             dir + "/rc )";
  ASSERT_EQ(std::system(script.c_str()), 0);
  const std::string err = readBytes(dir + "/err");
  EXPECT_EQ(readBytes(dir + "/rc"), "130\n") << err;
  EXPECT_NE(err.find("asr run: interrupted"), std::string::npos) << err;
  for (const char* f : {"run.json", "log.jsonl", "summary.json", "contact-sheet-1.png"})
    EXPECT_FALSE(std::filesystem::exists(dir + "/out/" + f)) << f;
  int pictures = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir + "/out/snapshots")) {
    if (e.path().extension() != ".png") continue;
    ++pictures;
    EXPECT_GT(sim::readPng(e.path().string()).width, 0) << e.path();  // whole, decodable
  }
  EXPECT_GE(pictures, 3);
}

// A folder that holds another run is refused before anything is done (exit 2, naming it), its
// files untouched; --force clears that run's outputs (an old step 24 among them) and nothing else.
TEST(RunCommand, AFolderHoldingAnotherRunIsRefusedUnlessForced) {
  const std::string out = makeTempDir() + "/out";
  std::filesystem::create_directories(out + "/snapshots");
  std::ofstream(out + "/run.json") << "an earlier run's run.json\n";
  std::ofstream(out + "/snapshots/step-24-top.png") << "old";
  std::ofstream(out + "/notes.txt") << "mine\n";
  const auto refused = runCli("run " + kC1 + " --snapshots none --out " + out);
  EXPECT_EQ(refused.exit_code, 2) << refused.err;
  EXPECT_NE(refused.err.find(out + " holds another run"), std::string::npos) << refused.err;
  EXPECT_NE(refused.err.find("--force"), std::string::npos) << refused.err;
  EXPECT_EQ(refused.err.find("-->"), std::string::npos) << "refused after searching";
  EXPECT_EQ(readBytes(out + "/run.json"), "an earlier run's run.json\n");

  const auto forced = runCli("run " + kC1 + " --force --out " + out);
  ASSERT_EQ(forced.exit_code, 0) << forced.err;
  EXPECT_FALSE(std::filesystem::exists(out + "/snapshots/step-24-top.png"));
  EXPECT_TRUE(std::filesystem::exists(out + "/snapshots/step-01-top.png"));
  EXPECT_NE(readBytes(out + "/run.json"), "an earlier run's run.json\n");
  EXPECT_EQ(readBytes(out + "/notes.txt"), "mine\n");
  // The same run again into its own folder is refused too.
  EXPECT_EQ(runCli("run " + kC1 + " --snapshots none --out " + out).exit_code, 2);
}

// An output folder that cannot be made is reported before the search, exit 2, naming it.
TEST(RunCommand, AnUnwritableOutputFolderIsReportedBeforeTheSearch) {
  const std::string dir = makeTempDir();
  std::ofstream(dir + "/a-file") << "x";
  for (const std::string& out : {dir + "/a-file/out", std::string("/proc/asr-sim-out")}) {
    const auto r = runCli("run " + kC1 + " --out " + out);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find(out + ": cannot"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("-->"), std::string::npos) << "reported after searching: " << r.err;
  }
}

// A strategy that records no NBV steps says why it leaves no step pictures.
TEST(RunCommand, AStrategyWithoutStepsSaysWhyThereAreNoStepPictures) {
  const std::string out = makeTempDir() + "/out";
  const auto r = runCli("run " + kC1 + " --strategy us --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("us records no NBV steps"), std::string::npos) << r.err;
  EXPECT_TRUE(std::filesystem::exists(out + "/overview.png"));
  EXPECT_FALSE(std::filesystem::exists(out + "/contact-sheet-1.png"));
}

// Every NBV estimation's problem is written, one per NBV_CALCULATION of the log, and `asr nbv`
// replays it: the same object set as the run's NBV chose.
TEST(RunCommand, NbvProblemsReplayEveryEstimate) {
  const std::string out = makeTempDir() + "/c1";
  const auto r = runCli("run " + kC1 + " --snapshots none --nbv-problems --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::vector<std::string> chosen;  // the "for A, B" of each NBV_CALCULATION note
  std::ifstream log(out + "/log.jsonl");
  for (std::string line; std::getline(log, line);) {
    const auto t = nlohmann::json::parse(line);
    if (t["state"] != "NBV_CALCULATION") continue;
    const std::string detail = t["detail"];
    const auto from = detail.find(" for ") + 5;
    chosen.push_back(detail.substr(from, detail.find(", utility") - from));
  }
  ASSERT_GE(chosen.size(), 2u);
  const auto problemFile = [&](std::size_t estimate) {
    char name[48];
    std::snprintf(name, sizeof name, "/estimate-%03zu.yaml", estimate);
    return out + "/nbv-problems" + name;
  };
  for (std::size_t k = 0; k < chosen.size(); ++k) {
    const std::string problem = problemFile(k + 1);
    ASSERT_TRUE(std::filesystem::exists(problem)) << problem;
    const auto replay = runCli("nbv " + problem + " --json");
    ASSERT_EQ(replay.exit_code, 0) << replay.err;
    const auto objects = nlohmann::json::parse(replay.out)["objects"];
    std::vector<std::string> replayed = objects.get<std::vector<std::string>>();
    std::sort(replayed.begin(), replayed.end());
    std::vector<std::string> logged;
    std::stringstream names(chosen[k]);
    for (std::string n; std::getline(names, n, ',');) logged.push_back(n.substr(n[0] == ' '));
    std::sort(logged.begin(), logged.end());
    EXPECT_EQ(replayed, logged) << problem;
  }
  EXPECT_FALSE(std::filesystem::exists(problemFile(chosen.size() + 1)));
  std::filesystem::remove_all(std::filesystem::path(out).parent_path());
}

TEST(RunCommand, InvalidScenarioWritesNothing) {
  const std::string out = makeTempDir() + "/never";
  const auto bad = std::string(ASR_TEST_DATA_DIR) + "/scenarios/geometry/robot_start_in_table.yaml";
  const auto r = runCli("run " + bad + " --out " + out);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(RunCommand, UnknownConstellationIsInvalidInput) {
  const std::string out = makeTempDir() + "/never";
  const auto r = runCli("run " + kC1 + " --constellation 9 --out " + out);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no constellation 9"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace asr::testing
