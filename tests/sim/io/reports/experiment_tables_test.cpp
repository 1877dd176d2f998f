// The paper's tables from made-up runs: our numbers beside the paper's, durations as simulated
// plus wall time, steps mapped to our states, every run listed, and a missing run rejected.
#include "sim/io/reports/experiment_tables.h"

#include <sstream>
#include <stdexcept>

#include <gtest/gtest.h>

namespace asr::sim {
namespace {

ExperimentRun made(const std::string& scenario, int constellation, const std::string& strategy,
                   int views, double sim_s, double wall_s) {
  ExperimentRun r{scenario, constellation, strategy, 1, 4, {}};
  r.report.outcome = RunOutcome::AllScenesRecognized;
  r.report.views.resize(static_cast<std::size_t>(views));
  r.report.found.resize(3);
  r.report.scenes = {{"S1", 1.0, true, std::nullopt}, {"S2", 0.5, false, std::nullopt}};
  r.report.sim_time_s = sim_s;
  r.report.wall_time_s = wall_s;
  r.report.states["MOVE_TO_VIEW"] = {4, 0.4, 120.0};  // 4 moves: 30.1 s each on average
  r.report.states["NBV_CALCULATION"] = {2, 0.1, 0.0};
  return r;
}

std::vector<ExperimentRun> paperRuns() {
  return {made("C1", 1, "asr", 5, 240.0, 6.0), made("C1", 1, "us", 40, 1200.0, 0.0),
          made("C2", 3, "asr", 7, 300.0, 0.0), made("C2", 3, "us", 200, 3000.0, 0.0),
          made("C2", 4, "asr", 3, 100.0, 0.0)};
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

TEST(ExperimentTables, TableOneHasOursBesideThePapers) {
  const ExperimentTables t = experimentTables(paperRuns());
  EXPECT_NE(t.markdown.find("| Views (ours) | 40 | 5 | 200 | 7 |"), std::string::npos)
      << t.markdown;
  EXPECT_NE(t.markdown.find("| Views (paper) | 69 | 7 | 117 | 6 |"), std::string::npos);
  // 246 s = 4.10 min for ASR in C1; 1200 s = 20.00 min for US.
  EXPECT_NE(t.markdown.find("| Duration [min] (ours) | 20.00 | 4.10 | 50.00 | 5.00 |"),
            std::string::npos);
  EXPECT_NE(t.markdown.find("| Duration [min] (paper) | 17.00 | 4.55 | 42.15 | 3.52 |"),
            std::string::npos);
  EXPECT_NE(t.markdown.find("C1 4.88 (paper 3.73), C2 10.00 (paper 11.97)"), std::string::npos);
  const auto csv = lines(t.table1_csv);
  ASSERT_EQ(csv.size(), 5u);
  EXPECT_EQ(csv[0],
            "column,scenario,constellation,strategy,views,views_paper,duration_min,"
            "duration_min_paper,outcome,found,objects");
  EXPECT_EQ(csv[1], "US - C1,C1,1,us,40,69,20.0000,17.00,all_scenes_recognized,3,4");
}

TEST(ExperimentTables, StepTablesMapOurStatesToThePapersSteps) {
  const ExperimentTables t = experimentTables(paperRuns());
  const auto csv = lines(t.table2_csv);
  ASSERT_EQ(csv.size(), 6u);
  EXPECT_EQ(csv[1], "SCE REC,SCENE_RECOGNITION,0,4,0.0000,0.0000,0.0000,0.05");
  EXPECT_EQ(csv[3], "NBV CAL,NBV_CALCULATION,2,6,0.0500,0.0000,0.0500,1.15");
  EXPECT_EQ(csv[4], "MOVE TO VIEW,MOVE_TO_VIEW,4,6,30.1000,30.0000,0.1000,37.38");
  EXPECT_EQ(lines(t.table3_csv)[5], "OBJ DET,OBJECT_DETECTION,0,6,0.0000,0.0000,0.0000,2.77");
  EXPECT_NE(t.markdown.find("| Number (paper) | 4 | 3 | 6 | 6 | 7 |"), std::string::npos);
  EXPECT_NE(t.markdown.find("| Avg [s] (paper) | 0.27 | 0.09 | 1.45 | 33.89 | 2.77 |"),
            std::string::npos);
}

TEST(ExperimentTables, ListsEveryRunWithItsSteps) {
  const ExperimentTables t = experimentTables(paperRuns());
  const auto runs = lines(t.runs_csv);
  ASSERT_EQ(runs.size(), 6u);  // header + 5 runs
  EXPECT_EQ(runs[5], "C2,4,asr,1,all_scenes_recognized,3,3,4,1,2,100.0000,0.0000,1.6667,0.0000");
  EXPECT_NE(t.markdown.find("| C2 | 4 | asr | 1 | all_scenes_recognized | 3 | 3 / 4 | 1 / 2 |"),
            std::string::npos);
  EXPECT_EQ(lines(t.steps_csv).size(), 1u + 5u * 2u);
}

// asr against asr-paper per constellation with both runs, beside the paper's objects found.
TEST(ExperimentTables, ComparesOurLoopWithThePapers) {
  auto runs = paperRuns();
  EXPECT_EQ(experimentTables(runs).markdown.find("ASR against the paper's loop"),
            std::string::npos);
  ExperimentRun paper_loop = made("C2", 4, "asr-paper", 2, 50.0, 0.0);
  paper_loop.report.found.resize(1);
  runs.push_back(paper_loop);
  const std::string md = experimentTables(runs).markdown;
  EXPECT_NE(md.find("## ASR against the paper's loop"), std::string::npos);
  EXPECT_NE(md.find("| C2 | 4 | 3 / 4 | 3 | 1 / 4 | 2 | 6 / 7 |"), std::string::npos) << md;
  EXPECT_EQ(md.find("| C1 | 1 | 3 / 4"), std::string::npos);  // no asr-paper run of C1
}

TEST(ExperimentTables, RejectsAMissingRunOfThePapersTables) {
  auto runs = paperRuns();
  runs.erase(runs.begin() + 3);  // US in C2 constellation 3
  EXPECT_THROW(experimentTables(runs), std::invalid_argument);
}

}  // namespace
}  // namespace asr::sim
