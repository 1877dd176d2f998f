// `asr evaluate` end to end: outputs, exact replay of a written variant, --jobs, resume after a
// kill, shards run by GNU parallel and merged, and every class of bad input.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "sim/render/image_io.h"
#include "tests/app/cli_runner.h"

namespace asr::testing {
namespace {

namespace fs = std::filesystem;
const std::string kC1 = std::string(ASR_SOURCE_DIR) + "/scenarios/C1.yaml";
const std::string kC2 = std::string(ASR_SOURCE_DIR) + "/scenarios/C2.yaml";

std::vector<nlohmann::json> runLines(const std::string& path) {
  std::vector<nlohmann::json> out;
  std::istringstream in(readTextFile(path));
  for (std::string line; std::getline(in, line);) out.push_back(nlohmann::json::parse(line));
  return out;
}

// runs.jsonl without the wall times, which are the only field allowed to differ between runs.
std::string withoutWallTimes(const std::string& path) {
  std::string out;
  for (auto j : runLines(path)) {
    j.erase("wall_time_s");
    out += j.dump() + "\n";
  }
  return out;
}

class EvaluateCommand : public ::testing::Test {
 protected:
  std::string dir = makeTempDir();
  void TearDown() override { fs::remove_all(dir); }
};

// Any registered strategy runs in a batch beside the others (docs/strategies.md), and the
// oracle, the bound of the scores, is added after them.
TEST_F(EvaluateCommand, RunsEveryStrategyNamed) {
  const auto r =
      runCli("evaluate " + kC1 +
             " --family shift --runs 2 --strategy asr,us,nearest-surface --out " + dir + "/s");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto lines = runLines(dir + "/s/runs.jsonl");
  ASSERT_EQ(lines.size(), 8u);  // 2 variants x (3 strategies + the oracle)
  EXPECT_EQ(lines[2]["strategy"], "nearest-surface");
  EXPECT_EQ(lines[6]["strategy"], "nearest-surface");
  EXPECT_EQ(lines[7]["strategy"], "oracle");
  for (const auto& l : lines) {
    EXPECT_GT(l["views"].get<int>(), 0) << l.dump();
    // none of the named ones saw the ground truth
    EXPECT_EQ(l["oracle"], l["strategy"] == "oracle") << l.dump();
  }
  EXPECT_NE(readTextFile(dir + "/s/report.md").find("| nearest-surface |"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir + "/s/views.png"));
}

// An oracle's runs are labelled in runs.jsonl and report.md.
TEST_F(EvaluateCommand, LabelsTheOracle) {
  const auto r = runCli("evaluate " + kC1 +
                        " --family shift --runs 1 --strategy asr,oracle --out " + dir + "/o");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto lines = runLines(dir + "/o/runs.jsonl");
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0]["oracle"], false);
  EXPECT_EQ(lines[1]["oracle"], true);
  EXPECT_NE(readTextFile(dir + "/o/report.md")
                .find("| oracle (oracle: a lower bound that saw the ground truth) |"),
            std::string::npos);
}

TEST_F(EvaluateCommand, WritesRunsSummaryReportAndPlots) {
  const auto r =
      runCli("evaluate " + kC1 + " --family shift --magnitude 0.5 1 --runs 3 --out " + dir + "/b");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : {"batch.json", "runs.jsonl", "summary.json", "report.md", "success-rate.png",
                        "views.png", "scores.png", "reliability.png"}) {
    EXPECT_TRUE(fs::exists(dir + "/b/" + f)) << f;
    EXPECT_NE(r.out.find(dir + "/b/" + f), std::string::npos) << f;
  }
  const auto lines = runLines(dir + "/b/runs.jsonl");
  ASSERT_EQ(lines.size(), 18u);  // 2 magnitudes x 3 variants x (asr, coverage, oracle)
  EXPECT_EQ(lines[0]["strategy"], "asr");
  EXPECT_EQ(lines[1]["strategy"], "coverage");
  EXPECT_EQ(lines[2]["strategy"], "oracle");
  EXPECT_EQ(lines[0]["magnitude"], 0.5);
  EXPECT_EQ(lines[17]["magnitude"], 1.0);
  EXPECT_EQ(lines[0]["seed"], lines[9]["seed"]);  // variant 0 at both magnitudes
  for (const auto& l : lines) EXPECT_EQ(l["objects_total"], 4);
  // Scored against the variant's oracle and coverage runs.
  ASSERT_TRUE(lines[0].contains("efficiency")) << lines[0].dump();
  EXPECT_LE(lines[0]["efficiency"].get<double>(), 1.0);
  EXPECT_EQ(lines[0]["oracle_time_s"], lines[2]["sim_time_s"]);
  EXPECT_EQ(lines[1]["views_vs_coverage"], 1.0);
  // C1's one scene, present (the constellation gives no `present`: every scene), scored.
  ASSERT_EQ(lines[0]["scene_presence"].size(), 1u) << lines[0].dump();
  EXPECT_EQ(lines[0]["scene_presence"][0]["scene"], "S1");
  EXPECT_EQ(lines[0]["scene_presence"][0]["present"], true);
  EXPECT_TRUE(lines[0].contains("brier"));
  const auto summary = nlohmann::json::parse(readTextFile(dir + "/b/summary.json"));
  ASSERT_EQ(summary["cells"].size(), 6u);
  EXPECT_EQ(summary["cells"][0]["runs"], 3);
  EXPECT_EQ(summary["cells"][0]["efficiency"]["runs"], 3);
  EXPECT_EQ(summary["breaking_points"].size(), 3u);
  EXPECT_EQ(summary["cells"][0]["presence"]["scene_decisions"], 3);
  EXPECT_EQ(summary["cells"][0]["presence"]["reliability"]["predictions"], 3);
  EXPECT_NE(readTextFile(dir + "/b/report.md").find("| 0.50 | asr | 3 |"), std::string::npos);
  const sim::Image plot = sim::readPng(dir + "/b/success-rate.png");
  int blue = 0;  // the ASR series is drawn
  for (int y = 0; y < plot.height; ++y)
    for (int x = 0; x < plot.width; ++x) {
      const auto p = plot.at(x, y);
      blue += p.b > 150 && p.r < 60;
    }
  EXPECT_GT(blue, 50);
  EXPECT_NE(r.err.find("18/18 runs"), std::string::npos) << r.err;
}

TEST_F(EvaluateCommand, AWrittenVariantReplaysExactlyWithAsrRun) {
  const auto r = runCli("evaluate " + kC2 + " -c 3 --family group --runs 2 --strategy asr --out " +
                        dir + "/b --write-scenarios " + dir + "/variants");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto lines = runLines(dir + "/b/runs.jsonl");
  ASSERT_EQ(lines.size(), 4u);  // asr and the oracle, per variant
  for (int v = 0; v < 2; ++v) {
    const std::string file = dir + "/variants/C2-group-m1-v000" + std::to_string(v) + ".yaml";
    ASSERT_EQ(runCli("validate " + file).exit_code, 0) << file;
    const auto run = runCli("run " + file + " --snapshots none --force --out " + dir + "/replay");
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const auto report = nlohmann::json::parse(readTextFile(dir + "/replay/run.json"));
    const auto& line = lines[2 * v];
    EXPECT_EQ(report["views"], line["views"]);
    EXPECT_EQ(report["sim_time_s"], line["sim_time_s"]);
    EXPECT_EQ(report["outcome"], line["outcome"]);
    EXPECT_EQ(report["seed"], line["seed"]);
  }
}

TEST_F(EvaluateCommand, JobsGiveTheSameResults) {
  const std::string args = "evaluate " + kC2 + " -c 3 --family shift --runs 4 --out ";
  ASSERT_EQ(runCli(args + dir + "/one --jobs 1").exit_code, 0);
  ASSERT_EQ(runCli(args + dir + "/three --jobs 3").exit_code, 0);
  EXPECT_EQ(withoutWallTimes(dir + "/three/runs.jsonl"), withoutWallTimes(dir + "/one/runs.jsonl"));
  EXPECT_EQ(readTextFile(dir + "/three/summary.json"), readTextFile(dir + "/one/summary.json"));
}

// Drop placements run Bullet and the original profile draws detection errors: both the same on
// any number of threads.
TEST_F(EvaluateCommand, DropAndBlindBatchesAreTheSameOnAnyNumberOfJobs) {
  for (const std::string family : {"drop --magnitude 0.5 1 --detection original", "blind"}) {
    SCOPED_TRACE(family);
    const std::string args =
        "evaluate " + kC2 + " -c 3 --family " + family + " --runs 3 --strategy asr --out ";
    ASSERT_EQ(runCli(args + dir + "/one --jobs 1").exit_code, 0);
    ASSERT_EQ(runCli(args + dir + "/two --jobs 2").exit_code, 0);
    EXPECT_EQ(withoutWallTimes(dir + "/two/runs.jsonl"), withoutWallTimes(dir + "/one/runs.jsonl"));
    for (const auto& l : runLines(dir + "/one/runs.jsonl")) {
      EXPECT_NE(l["outcome"], "unplaceable") << l.dump();
      if (l["family"] == "blind") {
        EXPECT_EQ(l["start_object"], "") << l.dump();
      } else {
        EXPECT_EQ(l["note"].get<std::string>().rfind("dropped: ", 0), 0u) << l.dump();
      }
    }
    fs::remove_all(dir + "/one");
    fs::remove_all(dir + "/two");
  }
}

// Presence variants of C2 (two scenes on one constellation): the same on any number of threads,
// every run scored against the drawn scenes, and a written variant (its `present` the drawn
// scenes) validates and replays exactly.
TEST_F(EvaluateCommand, PresenceBatchesAreTheSameOnAnyJobsAndReplay) {
  const std::string args =
      "evaluate " + kC2 + " -c 3 --family presence --runs 3 --strategy asr --out ";
  ASSERT_EQ(runCli(args + dir + "/one --jobs 1 --write-scenarios " + dir + "/variants").exit_code,
            0);
  ASSERT_EQ(runCli(args + dir + "/two --jobs 2").exit_code, 0);
  EXPECT_EQ(withoutWallTimes(dir + "/two/runs.jsonl"), withoutWallTimes(dir + "/one/runs.jsonl"));
  const auto lines = runLines(dir + "/one/runs.jsonl");
  ASSERT_EQ(lines.size(), 6u);
  for (const auto& l : lines) {
    EXPECT_EQ(l["note"].get<std::string>().rfind("present: ", 0), 0u) << l.dump();
    ASSERT_EQ(l["scene_presence"].size(), 2u) << l.dump();
    int present = 0;
    for (const auto& p : l["scene_presence"]) {
      const bool in_note =
          l["note"].get<std::string>().find(p["scene"].get<std::string>()) != std::string::npos;
      EXPECT_EQ(in_note, p["present"].get<bool>()) << l.dump();
      present += p["present"].get<bool>();
    }
    EXPECT_GE(present, 1) << l.dump();
  }
  const std::string file = dir + "/variants/C2-presence-m0-v0000.yaml";
  ASSERT_EQ(runCli("validate " + file).exit_code, 0) << file;
  const auto run = runCli("run " + file + " --snapshots none --force --out " + dir + "/replay");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto report = nlohmann::json::parse(readTextFile(dir + "/replay/run.json"));
  EXPECT_EQ(report["views"], lines[0]["views"]);
  EXPECT_EQ(report["sim_time_s"], lines[0]["sim_time_s"]);
  EXPECT_TRUE(fs::exists(dir + "/one/reliability.png"));
}

// summary.json, report.md and run.json name the profile; a written variant carries it, so that
// `asr run` replays the run; a folder of the batch with another profile is refused.
TEST_F(EvaluateCommand, TheDetectionProfileIsRecordedAndWrittenVariantsReplayIt) {
  const std::string args = "evaluate " + kC1 + " --family start --runs 2 --strategy asr --out ";
  const auto r =
      runCli(args + dir + "/b --detection original --write-scenarios " + dir + "/variants");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto summary = nlohmann::json::parse(readTextFile(dir + "/b/summary.json"));
  EXPECT_EQ(summary["batch"]["detection"]["profile"], "original");
  EXPECT_TRUE(summary["batch"]["detection"]["keys_off_profile"].empty());
  EXPECT_NE(readTextFile(dir + "/b/report.md").find("detection profile `original`"),
            std::string::npos);
  std::vector<nlohmann::json> lines;  // ASR's, beside the oracle's
  for (const auto& l : runLines(dir + "/b/runs.jsonl"))
    if (l["strategy"] == "asr") lines.push_back(l);
  ASSERT_EQ(lines.size(), 2u);
  for (int v = 0; v < 2; ++v) {
    const std::string file = dir + "/variants/C1-start-m0-v000" + std::to_string(v) + ".yaml";
    EXPECT_NE(readTextFile(file).find("profile: original"), std::string::npos);
    const auto run = runCli("run " + file + " --snapshots none --force --out " + dir + "/replay");
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const auto report = nlohmann::json::parse(readTextFile(dir + "/replay/run.json"));
    EXPECT_EQ(report["detection"]["profile"], "original");
    EXPECT_EQ(report["views"], lines[v]["views"]);
    EXPECT_EQ(report["sim_time_s"], lines[v]["sim_time_s"]);
    EXPECT_EQ(report["outcome"], lines[v]["outcome"]);
  }

  const auto other = runCli(args + dir + "/b --detection ideal");
  EXPECT_EQ(other.exit_code, 2);
  EXPECT_NE(other.err.find("the detection settings differ"), std::string::npos) << other.err;
  ASSERT_EQ(runCli(args + dir + "/ideal").exit_code, 0);
  const auto ideal = nlohmann::json::parse(readTextFile(dir + "/ideal/summary.json"));
  EXPECT_EQ(ideal["batch"]["detection"]["profile"], "ideal");
}

TEST_F(EvaluateCommand, AKilledBatchResumesWhereItStopped) {
  const std::string args =
      "evaluate " + kC2 + " -c 3 --family rotate --runs 30 --strategy us --out ";
  ASSERT_EQ(runCli(args + dir + "/whole").exit_code, 0);
  // Kill the same batch (SIGKILL: nothing is cleaned up) once a few runs are in.
  const std::string killed = dir + "/killed";
  const std::string script = "( " + std::string(ASR_CLI_PATH) + " " + args + killed +
                             " >/dev/null 2>&1 & pid=$!; "
                             "for i in $(seq 1 600); do "
                             "[ -f " +
                             killed +
                             "/runs.jsonl ] && "
                             "[ $(wc -l < " +
                             killed +
                             "/runs.jsonl) -ge 3 ] && break; "
                             "sleep 0.02; done; kill -9 $pid; wait $pid 2>/dev/null; true )";
  ASSERT_EQ(std::system(script.c_str()), 0);
  const auto partial = runLines(killed + "/runs.jsonl");
  ASSERT_GE(partial.size(), 3u);
  ASSERT_LT(partial.size(), 60u) << "the batch finished before it was killed";
  EXPECT_FALSE(fs::exists(killed + "/summary.json"));
  const auto again = runCli(args + killed);
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.err.find("resuming"), std::string::npos) << again.err;
  EXPECT_EQ(withoutWallTimes(killed + "/runs.jsonl"), withoutWallTimes(dir + "/whole/runs.jsonl"));
  EXPECT_EQ(readTextFile(killed + "/summary.json"), readTextFile(dir + "/whole/summary.json"));
  // Run once more: nothing left to do, the same files.
  ASSERT_EQ(runCli(args + killed).exit_code, 0);
  EXPECT_EQ(runLines(killed + "/runs.jsonl").size(), 60u);  // us and the oracle
}

// Ctrl-C (SIGINT) stops the batch after the variants running: exit 130, whole lines only, no
// summary; the same command then finishes it as if nothing had happened.
TEST_F(EvaluateCommand, AnInterruptedBatchStopsCleanlyAndResumes) {
  const std::string args =
      "evaluate " + kC2 + " -c 3 --family shift --runs 30 --strategy us --out ";
  ASSERT_EQ(runCli(args + dir + "/whole").exit_code, 0);
  const std::string stopped = dir + "/stopped";
  const std::string script = "( " + std::string(ASR_CLI_PATH) + " " + args + stopped +
                             " >/dev/null 2>" + dir +
                             "/err & pid=$!; "
                             "for i in $(seq 1 600); do "
                             "[ -f " +
                             stopped +
                             "/runs.jsonl ] && "
                             "[ $(wc -l < " +
                             stopped +
                             "/runs.jsonl) -ge 3 ] && break; "
                             "sleep 0.02; done; kill -INT $pid; wait $pid; echo $? > " +
                             dir + "/rc )";
  ASSERT_EQ(std::system(script.c_str()), 0);
  EXPECT_EQ(readTextFile(dir + "/rc"), "130\n") << readTextFile(dir + "/err");
  EXPECT_NE(readTextFile(dir + "/err").find("interrupted with"), std::string::npos);
  const std::string text = readTextFile(stopped + "/runs.jsonl");
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n');  // whole lines only
  const auto partial = runLines(stopped + "/runs.jsonl");
  EXPECT_GE(partial.size(), 3u);
  EXPECT_LT(partial.size(), 60u) << "the batch finished before it was interrupted";
  EXPECT_FALSE(fs::exists(stopped + "/summary.json"));
  ASSERT_EQ(runCli(args + stopped).exit_code, 0);
  EXPECT_EQ(withoutWallTimes(stopped + "/runs.jsonl"), withoutWallTimes(dir + "/whole/runs.jsonl"));
  EXPECT_EQ(readTextFile(stopped + "/summary.json"), readTextFile(dir + "/whole/summary.json"));
}

TEST_F(EvaluateCommand, FourShardsUnderGnuParallelMergeIntoTheUnshardedRun) {
  const std::string args = "evaluate " + kC1 + " --family rotate --magnitude 0.5 1 --runs 5 ";
  ASSERT_EQ(runCli(args + "--out " + dir + "/whole").exit_code, 0);
  const std::string cmd = "parallel --will-cite --halt now,fail=1 " + std::string(ASR_CLI_PATH) +
                          " " + args + "--shard {}/4 --out " + dir +
                          "/shard{} '>/dev/null' '2>&1' ::: 0 1 2 3";
  ASSERT_EQ(std::system(cmd.c_str()), 0)
      << "GNU parallel (Debian package parallel) must run: " << cmd;
  for (int k = 0; k < 4; ++k) EXPECT_TRUE(fs::exists(dir + "/shard" + std::to_string(k)));
  const auto merged = runCli("evaluate merge " + dir + "/shard3 " + dir + "/shard1 " + dir +
                             "/shard0 " + dir + "/shard2 --out " + dir + "/merged");
  ASSERT_EQ(merged.exit_code, 0) << merged.err;
  EXPECT_EQ(withoutWallTimes(dir + "/merged/runs.jsonl"),
            withoutWallTimes(dir + "/whole/runs.jsonl"));
  for (const char* f : {"batch.json", "summary.json", "report.md", "success-rate.png", "views.png"})
    EXPECT_EQ(readTextFile(dir + "/merged/" + f), readTextFile(dir + "/whole/" + f)) << f;
}

// scripts/evaluate-slurm.sh as a job array of three tasks would run it (Slurm's variables set by
// hand), merged, equals the unsharded batch.
TEST_F(EvaluateCommand, TheSlurmExampleRunsShardsThatMerge) {
  const std::string batch =
      "EVAL_SCENARIO=scenarios/C1.yaml EVAL_CONSTELLATION=1 "
      "EVAL_FAMILY=start EVAL_MAGNITUDES=0 EVAL_RUNS=4 EVAL_SEED=3 "
      "EVAL_OUT=" +
      dir + "/slurm ";
  for (int task = 0; task < 3; ++task) {
    const std::string cmd =
        "cd " + std::string(ASR_SOURCE_DIR) + " && SLURM_ARRAY_TASK_ID=" + std::to_string(task) +
        " SLURM_ARRAY_TASK_COUNT=3 " + batch + "bash scripts/evaluate-slurm.sh >/dev/null 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  }
  const auto merged = runCli("evaluate merge " + dir + "/slurm/shard-0 " + dir + "/slurm/shard-1 " +
                             dir + "/slurm/shard-2 --out " + dir + "/merged");
  ASSERT_EQ(merged.exit_code, 0) << merged.err;
  // The same path as the tasks were given (the tests run in the source folder), as summary.json
  // names it.
  ASSERT_EQ(
      runCli("evaluate scenarios/C1.yaml --family start --runs 4 --seed 3 --out " + dir + "/whole")
          .exit_code,
      0);
  EXPECT_EQ(withoutWallTimes(dir + "/merged/runs.jsonl"),
            withoutWallTimes(dir + "/whole/runs.jsonl"));
  EXPECT_EQ(readTextFile(dir + "/merged/summary.json"), readTextFile(dir + "/whole/summary.json"));
}

// Bad input: exit 2, a message, and no output folder.
void expectRejected(const std::string& args, const std::string& message, const std::string& out) {
  const auto r = runCli(args + " --out " + out);
  EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
  EXPECT_NE(r.err.find(message), std::string::npos) << args << "\n" << r.err;
  EXPECT_FALSE(fs::exists(out)) << args;
}

TEST_F(EvaluateCommand, BadInputIsRejectedAndWritesNothing) {
  const std::string c1 = "evaluate " + kC1 + " ";
  const std::string out = dir + "/never";
  expectRejected(c1 + "--family shuffle --runs 2", "unknown family 'shuffle'", out);
  expectRejected(c1 + "--family shift --runs 2 --format png,gif",
                 "--format: unknown figure format 'gif'", out);
  expectRejected(c1 + "--family shift --magnitude 5 --runs 2", "within [0, 4]", out);
  expectRejected(c1 + "--family shift --magnitude -1 --runs 2", "within [0, 4]", out);
  expectRejected(c1 + "--family start --magnitude 1 --runs 2", "must be 0 for the start", out);
  expectRejected(c1 + "--family blind --magnitude 1 --runs 2", "must be 0 for the blind", out);
  expectRejected(c1 + "--family presence --magnitude 1 --runs 2", "must be 0 for the presence",
                 out);
  expectRejected(c1 + "--family drop --magnitude 1.5 --runs 2", "within [0, 1] (the share", out);
  expectRejected(c1 + "--family shift --runs 2 --detection perfect", "{ideal,original}", out);
  expectRejected(c1 + "--family shift --magnitude 1 1 --runs 2", "given twice", out);
  expectRejected(c1 + "--family shift --runs 0", "--runs must be within [1, 100000]", out);
  expectRejected(c1 + "--family shift", "--runs is required", out);
  expectRejected(c1 + "--runs 2", "--family is required", out);
  expectRejected(c1 + "--family shift --runs 2 --jobs 0", "--jobs must be", out);
  expectRejected(c1 + "--family shift --runs 2 --strategy asr,xs", "unknown strategy 'xs'", out);
  for (const char* shard : {"8/8", "3/0", "a/b"})
    expectRejected(c1 + "--family shift --runs 2 --shard " + shard, "--shard", out);
  expectRejected(c1 + "--family shift --runs 2 -c 9", "no constellation 9", out);
  expectRejected("evaluate " + std::string(ASR_TEST_DATA_DIR) +
                     "/scenarios/no_objects_constellation.yaml -c 3 --family start --runs 2",
                 "has no object to start in front of", out);
  expectRejected("evaluate " + std::string(ASR_TEST_DATA_DIR) +
                     "/scenarios/bad/non_positive.yaml --family start --runs 2",
                 "non_positive.yaml:", out);
}

TEST_F(EvaluateCommand, AFolderOfAnotherBatchIsRefused) {
  const std::string b = dir + "/b";
  ASSERT_EQ(runCli("evaluate " + kC1 + " --family shift --runs 2 --out " + b).exit_code, 0);
  const std::string before = readTextFile(b + "/runs.jsonl");
  const auto r = runCli("evaluate " + kC1 + " --family shift --runs 2 --seed 5 --out " + b);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("holds another batch (the seeds differ)"), std::string::npos) << r.err;
  EXPECT_EQ(readTextFile(b + "/runs.jsonl"), before);
}

TEST_F(EvaluateCommand, MergingShardsOfDifferentCommandsIsRefused) {
  const std::string base = "evaluate " + kC1 + " --family shift --runs 2 --shard ";
  ASSERT_EQ(runCli(base + "0/2 --out " + dir + "/a").exit_code, 0);
  ASSERT_EQ(runCli(base + "1/2 --seed 9 --out " + dir + "/b").exit_code, 0);
  ASSERT_EQ(runCli("evaluate " + kC1 + " --family shift --magnitude 2 --runs 2 --shard 1/2 --out " +
                   dir + "/c")
                .exit_code,
            0);
  ASSERT_EQ(
      runCli("evaluate " + kC2 + " -c 3 --family shift --runs 2 --shard 1/2 --out " + dir + "/d")
          .exit_code,
      0);
  const std::string out = dir + "/merged";
  for (const auto& [other, why] :
       std::vector<std::pair<std::string, std::string>>{{"b", "the seeds differ"},
                                                        {"c", "the magnitudes differ"},
                                                        {"d", "the scenario names differ"}}) {
    const auto r = runCli("evaluate merge " + dir + "/a " + dir + "/" + other + " --out " + out);
    EXPECT_EQ(r.exit_code, 2) << other;
    EXPECT_NE(r.err.find(why), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out));
  }
  const auto missing = runCli("evaluate merge " + dir + "/a --out " + out);
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("shard 1/2 is missing"), std::string::npos) << missing.err;
  const auto not_batch = runCli("evaluate merge " + dir + " --out " + out);
  EXPECT_EQ(not_batch.exit_code, 2);
  EXPECT_NE(not_batch.err.find("no batch.json"), std::string::npos) << not_batch.err;
}

// --format png,svg,pdf writes every plot three times; the PDF renders (pdftoppm, as a reader
// would) to the PNG's size in points, and the SVG is an SVG of that size.
TEST_F(EvaluateCommand, PlotsAreWrittenAsPngSvgAndPdf) {
  const auto r = runCli("evaluate " + kC1 +
                        " --family start --runs 2 --strategy coverage "
                        "--format png,svg,pdf --out " +
                        dir + "/v");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* plot : {"success-rate", "views", "scores", "reliability"})
    for (const char* ext : {"png", "svg", "pdf"}) {
      const std::string path = dir + "/v/" + plot + "." + ext;
      EXPECT_TRUE(fs::exists(path)) << path;
      EXPECT_NE(r.out.find(path), std::string::npos) << path;
    }
  const sim::Image png = sim::readPng(dir + "/v/views.png");
  ASSERT_EQ(std::system(("pdftoppm -png -r 72 -singlefile " + dir + "/v/views.pdf " + dir +
                         "/v/views-from-pdf")
                            .c_str()),
            0);
  const sim::Image from_pdf = sim::readPng(dir + "/v/views-from-pdf.png");
  EXPECT_EQ(from_pdf.width, png.width);
  EXPECT_EQ(from_pdf.height, png.height);
  int dark = 0;
  for (std::size_t i = 0; i < from_pdf.rgba.size(); i += 4) dark += from_pdf.rgba[i] < 128;
  EXPECT_GT(dark, 2000);  // axes, boxes and text, not a blank page
  const std::string svg = readTextFile(dir + "/v/views.svg");
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("width=\"" + std::to_string(png.width) + "pt\""), std::string::npos)
      << svg.substr(0, 300);
}

}  // namespace
}  // namespace asr::testing
