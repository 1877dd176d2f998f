// `asr experiments`: the paper's tables written from real runs of C1 and C2 (ASR and US in
// constellations 1-5), and invalid input rejected with exit code 2 and nothing written.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "tests/app/cli_runner.h"

namespace asr::testing {
namespace {

int lineCount(const std::string& text) {
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

using CsvRow = std::map<std::string, std::string>;

// The rows of a CSV file without quoting, by the names of its header.
std::vector<CsvRow> csvRows(const std::string& text) {
  const auto split = [](const std::string& line) {
    std::vector<std::string> cells;
    std::stringstream in(line);
    for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
    return cells;
  };
  std::stringstream in(text);
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> names = split(line);
  std::vector<CsvRow> rows;
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = split(line);
    CsvRow row;
    for (std::size_t i = 0; i < names.size() && i < cells.size(); ++i) row[names[i]] = cells[i];
    rows.push_back(row);
  }
  return rows;
}

double num(const CsvRow& row, const std::string& key) { return std::stod(row.at(key)); }

const CsvRow& runOf(const std::vector<CsvRow>& runs, const std::string& scenario,
                    const std::string& constellation, const std::string& strategy) {
  for (const auto& r : runs)
    if (r.at("scenario") == scenario && r.at("constellation") == constellation &&
        r.at("strategy") == strategy)
      return r;
  throw std::out_of_range("no run " + scenario + " " + constellation + " " + strategy);
}

// Table I from the runs: the same views, durations and outcomes; every object found; the
// paper's ratios of US to ASR views (docs/asr-loop.md, PaperClaims) and the speed-ups as printed.
void expectTableOneFromTheRuns(const std::string& out) {
  const std::vector<CsvRow> runs = csvRows(readTextFile(out + "/runs.csv"));
  for (const CsvRow& r : runs) {
    EXPECT_NEAR(num(r, "duration_min"), (num(r, "sim_time_s") + num(r, "wall_time_s")) / 60, 1e-3)
        << r.at("scenario") << r.at("constellation") << r.at("strategy");
    EXPECT_LE(num(r, "found"), num(r, "objects"));
  }
  std::map<std::string, CsvRow> column;
  for (const CsvRow& c : csvRows(readTextFile(out + "/table1.csv"))) {
    const CsvRow& r = runOf(runs, c.at("scenario"), c.at("constellation"), c.at("strategy"));
    EXPECT_EQ(c.at("views"), r.at("views")) << c.at("column");
    EXPECT_EQ(c.at("outcome"), r.at("outcome")) << c.at("column");
    EXPECT_EQ(c.at("duration_min"), r.at("duration_min")) << c.at("column");
    EXPECT_EQ(c.at("found"), c.at("objects")) << c.at("column");
    EXPECT_EQ(c.at("outcome"), "all_scenes_recognized") << c.at("column");
    column[c.at("column")] = c;
  }
  ASSERT_EQ(column.size(), 4u);
  EXPECT_GE(num(column["US - C1"], "views"), 3 * num(column["ASR - C1"], "views"));
  EXPECT_GE(num(column["US - C2"], "views"), 8 * num(column["ASR - C2"], "views"));
  const std::string md = readTextFile(out + "/experiments.md");
  const std::string views_row =
      "| Views (ours) | " + column["US - C1"].at("views") + " | " + column["ASR - C1"].at("views") +
      " | " + column["US - C2"].at("views") + " | " + column["ASR - C2"].at("views") + " |";
  EXPECT_NE(md.find(views_row), std::string::npos) << views_row;
  const auto speedup = [&](const char* us, const char* asr) {
    return num(column[us], "duration_min") / num(column[asr], "duration_min");
  };
  const std::string prefix = "Speed-up of ASR over US (duration): C1 ";
  const std::size_t at = md.find(prefix);
  ASSERT_NE(at, std::string::npos);
  double c1 = 0, c2 = 0;
  ASSERT_EQ(std::sscanf(md.c_str() + at + prefix.size(), "%lf (paper 3.73), C2 %lf (paper 11.97)",
                        &c1, &c2),
            2);
  // Printed to 2 decimals, from durations rounded to 4 here.
  EXPECT_NEAR(c1, speedup("US - C1", "ASR - C1"), 0.006);
  EXPECT_NEAR(c2, speedup("US - C2", "ASR - C2"), 0.006);
  EXPECT_GT(c1, 1.0);  // ASR is faster than US in both
  EXPECT_GT(c2, 1.0);
}

// asr, asr-paper and the paper side by side (loops.csv): one row per constellation, the views
// and objects found of both runs as runs.csv has them, the paper's views and duration for C1 1
// and C2 3 only (Table I) and its objects found in all five (Sec. VII-B/C).
void expectLoopsSideBySide(const std::string& out) {
  const std::vector<CsvRow> runs = csvRows(readTextFile(out + "/runs.csv"));
  const std::vector<CsvRow> loops = csvRows(readTextFile(out + "/loops.csv"));
  ASSERT_EQ(loops.size(), 5u);
  const std::map<std::string, std::vector<std::string>> paper{{"C1 1", {"7", "4", "4.55"}},
                                                              {"C1 2", {"", "4", ""}},
                                                              {"C2 3", {"6", "7", "3.52"}},
                                                              {"C2 4", {"", "6", ""}},
                                                              {"C2 5", {"", "3", ""}}};
  for (const CsvRow& l : loops) {
    const std::string& scenario = l.at("scenario");
    const std::string& constellation = l.at("constellation");
    const CsvRow& asr = runOf(runs, scenario, constellation, "asr");
    const CsvRow& loop = runOf(runs, scenario, constellation, "asr-paper");
    EXPECT_EQ(l.at("views_asr"), asr.at("views"));
    EXPECT_EQ(l.at("views_asr_paper"), loop.at("views"));
    EXPECT_EQ(l.at("found_asr"), asr.at("found"));
    EXPECT_EQ(l.at("found_asr_paper"), loop.at("found"));
    EXPECT_EQ(l.at("duration_min_asr_paper"), loop.at("duration_min"));
    const auto& p = paper.at(scenario + " " + constellation);
    EXPECT_EQ(l.count("views_paper") ? l.at("views_paper") : "", p[0]);
    EXPECT_EQ(l.at("found_paper"), p[1]);
    EXPECT_EQ(l.count("duration_min_paper") ? l.at("duration_min_paper") : "", p[2]);
  }
}

// Tables II/III from the ASR run's states (steps.csv): counts and averages, simulated plus wall
// time, detections = views, and simulated time only where the robot acts. Detection costs the
// sim's 2 s start-up and 3 s per searched type: the first searches all `types`, the others one
// or more.
void expectStepTableFromTheRun(const std::string& out, const std::string& file,
                               const std::string& scenario, const std::string& constellation,
                               int types) {
  const std::vector<CsvRow> runs = csvRows(readTextFile(out + "/runs.csv"));
  const CsvRow& run = runOf(runs, scenario, constellation, "asr");
  std::map<std::string, CsvRow> states;
  for (const CsvRow& s : csvRows(readTextFile(out + "/steps.csv")))
    if (s.at("scenario") == scenario && s.at("constellation") == constellation &&
        s.at("strategy") == "asr")
      states[s.at("state")] = s;
  std::map<std::string, CsvRow> steps;
  for (const CsvRow& t : csvRows(readTextFile(out + "/" + file))) {
    ASSERT_TRUE(states.count(t.at("state"))) << t.at("state");
    const CsvRow& s = states[t.at("state")];
    EXPECT_EQ(t.at("number"), s.at("count")) << t.at("step");
    EXPECT_EQ(t.at("avg_sim_s"), s.at("avg_sim_s")) << t.at("step");
    EXPECT_EQ(t.at("avg_wall_s"), s.at("avg_wall_s")) << t.at("step");
    EXPECT_NEAR(num(t, "avg_s"), num(t, "avg_sim_s") + num(t, "avg_wall_s"), 2e-4) << t.at("step");
    steps[t.at("step")] = t;
  }
  ASSERT_EQ(steps.size(), 5u);
  const double detections = num(steps["OBJ DET"], "number");
  EXPECT_EQ(detections, num(run, "views"));
  EXPECT_LE(num(steps["SCE REC"], "number"), detections);
  EXPECT_GE(num(steps["MOVE TO VIEW"], "number"), detections - 1);  // one move to each later view
  EXPECT_GE(num(steps["NBV CAL"], "number"), num(steps["MOVE TO VIEW"], "number"));
  for (const char* computing : {"SCE REC", "POS PRE", "NBV CAL"})
    EXPECT_EQ(num(steps[computing], "avg_sim_s"), 0.0) << computing;
  EXPECT_GT(num(steps["MOVE TO VIEW"], "avg_sim_s"), 0.0);
  const double detection_s = num(steps["OBJ DET"], "avg_sim_s") * detections;
  EXPECT_GE(detection_s, 2 + 3 * types + 5 * (detections - 1) - 1e-3);
  EXPECT_LE(detection_s, (2 + 3 * types) * detections + 1e-3);
}

// scores.csv: every run of every constellation against its oracle run, the oracle's own
// efficiency 1 and coverage's ratios 1; the runs' views and times as runs.csv has them.
void expectScoresAgainstTheOracle(const std::string& out) {
  const std::vector<CsvRow> runs = csvRows(readTextFile(out + "/runs.csv"));
  const std::vector<CsvRow> scores = csvRows(readTextFile(out + "/scores.csv"));
  ASSERT_EQ(scores.size(), runs.size());
  for (const CsvRow& s : scores) {
    const CsvRow& r = runOf(runs, s.at("scenario"), s.at("constellation"), s.at("strategy"));
    EXPECT_EQ(s.at("views"), r.at("views"));
    const CsvRow& oracle = runOf(runs, s.at("scenario"), s.at("constellation"), "oracle");
    EXPECT_NEAR(num(s, "oracle_time_s"), num(oracle, "sim_time_s"), 1e-3);
    const double efficiency = num(s, "efficiency");
    EXPECT_GE(efficiency, 0.0);
    EXPECT_LE(efficiency, 1.0);
    // A run that missed an object scores 0; one that found all scores more.
    EXPECT_EQ(efficiency == 0.0, num(s, "found") < num(s, "objects")) << s.at("strategy");
  }
  for (const auto& [scenario, constellation] :
       std::vector<std::pair<std::string, std::string>>{{"C1", "1"}, {"C2", "3"}, {"C2", "5"}}) {
    EXPECT_EQ(num(runOf(scores, scenario, constellation, "oracle"), "efficiency"), 1.0);
    EXPECT_EQ(num(runOf(scores, scenario, constellation, "coverage"), "time_vs_coverage"), 1.0);
  }
}

TEST(ExperimentsCommand, WritesTablesOneToThreeAndEveryRun) {
  const std::string out = makeTempDir();
  const auto r =
      runCli("experiments --scenarios " + std::string(ASR_SOURCE_DIR) + "/scenarios --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : {"experiments.md", "table1.csv", "table2.csv", "table3.csv", "loops.csv",
                        "scores.csv", "runs.csv", "steps.csv"}) {
    EXPECT_NE(r.out.find(out + "/" + f), std::string::npos) << f;
    EXPECT_TRUE(std::filesystem::exists(out + "/" + f)) << f;
  }
  const std::string md = readTextFile(out + "/experiments.md");
  EXPECT_NE(md.find("| Views (paper) | 69 | 7 | 117 | 6 |"), std::string::npos) << md;
  EXPECT_NE(md.find("## Table II"), std::string::npos);
  EXPECT_NE(md.find("## Table III"), std::string::npos);
  EXPECT_EQ(lineCount(readTextFile(out + "/table1.csv")), 1 + 4);
  EXPECT_EQ(lineCount(readTextFile(out + "/table2.csv")), 1 + 5);
  // 5 constellations x (asr, asr-paper, us, coverage, oracle)
  EXPECT_EQ(lineCount(readTextFile(out + "/runs.csv")), 1 + 5 * 5);
  const std::string runs = readTextFile(out + "/runs.csv");
  for (const char* run :
       {"C1,1,asr,", "C1,1,asr-paper,", "C1,1,us,", "C1,2,us,", "C2,3,asr,", "C2,5,us,"})
    EXPECT_NE(runs.find(run), std::string::npos) << run;
  // The paper's loop gives C2 constellation 5 up; ours finds every object.
  EXPECT_NE(runs.find("C2,5,asr-paper,1,ideal,predictions_exhausted,"), std::string::npos) << runs;
  EXPECT_NE(runs.find("C2,5,asr,1,ideal,all_scenes_recognized,"), std::string::npos) << runs;
  EXPECT_NE(md.find("## ASR, the paper's loop and the paper"), std::string::npos);
  expectLoopsSideBySide(out);
  expectScoresAgainstTheOracle(out);
  EXPECT_NE(r.err.find("asr experiments: C2 constellation 5 us: "), std::string::npos) << r.err;
  expectTableOneFromTheRuns(out);
  expectStepTableFromTheRun(out, "table2.csv", "C1", "1", 4);  // S1's four boxes
  expectStepTableFromTheRun(out, "table3.csv", "C2", "3", 7);  // S2 and S3's seven objects
}

// --detection original runs every strategy with the original's recogniser and says so per run.
TEST(ExperimentsCommand, RunsWithTheDetectionProfileNamed) {
  const std::string out = makeTempDir();
  const auto r = runCli("experiments --scenarios " + std::string(ASR_SOURCE_DIR) +
                        "/scenarios --detection original --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<CsvRow> runs = csvRows(readTextFile(out + "/runs.csv"));
  ASSERT_EQ(runs.size(), 25u);
  for (const CsvRow& run : runs) EXPECT_EQ(run.at("detection"), "original");
  EXPECT_EQ(runCli("experiments --detection perfect --out " + out).exit_code, 2);
}

TEST(ExperimentsCommand, RejectsAFolderWithoutTheScenarios) {
  const std::string out = makeTempDir() + "/tables";
  const auto r = runCli("experiments --scenarios " + makeTempDir() + " --out " + out);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("C1.yaml"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(ExperimentsCommand, RejectsAnUnknownAggregation) {
  const std::string out = makeTempDir() + "/tables";
  const auto r = runCli("experiments --scenarios " + std::string(ASR_SOURCE_DIR) +
                        "/scenarios --aggregation median --out " + out);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--aggregation"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace asr::testing
