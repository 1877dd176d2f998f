// The paper's tables from made-up runs: our numbers beside the paper's, durations as simulated
// plus wall time, steps mapped to our states, every run listed, and a missing run rejected.
#include "sim/io/reports/experiment_tables.h"

#include <sstream>
#include <stdexcept>
#include <tuple>

#include <gtest/gtest.h>

namespace asr::sim {
namespace {

ExperimentRun made(const std::string& scenario, int constellation, const std::string& strategy,
                   int views, double sim_s, double wall_s) {
  ExperimentRun r{scenario, constellation, strategy, 1, 4, {}};
  r.report.outcome = RunOutcome::AllScenesRecognized;
  r.report.views.resize(static_cast<std::size_t>(views));
  r.report.found.resize(3);
  r.report.scenes = {{"S1", 1.0, true, std::nullopt, true, std::nullopt},
                     {"S2", 0.5, false, std::nullopt, true, std::nullopt}};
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
  EXPECT_EQ(csv[1], "SCE REC,SCENE_RECOGNITION,0,4,0.0000,0.0000,0.0000,0.05,,");
  EXPECT_EQ(csv[3], "NBV CAL,NBV_CALCULATION,2,6,0.0500,0.0000,0.0500,1.15,,");
  EXPECT_EQ(csv[4], "MOVE TO VIEW,MOVE_TO_VIEW,4,6,30.1000,30.0000,0.1000,37.38,,");
  EXPECT_EQ(lines(t.table3_csv)[5], "OBJ DET,OBJECT_DETECTION,0,6,0.0000,0.0000,0.0000,2.77,,");
  EXPECT_NE(t.markdown.find("| Number (asr) | 0 | 0 | 2 | 4 | 0 |"), std::string::npos);
  EXPECT_NE(t.markdown.find("| Number (paper) | 4 | 3 | 6 | 6 | 7 |"), std::string::npos);
  EXPECT_NE(t.markdown.find("| Avg [s] (paper) | 0.27 | 0.09 | 1.45 | 33.89 | 2.77 |"),
            std::string::npos);
  EXPECT_EQ(t.markdown.find("(asr-paper)"), std::string::npos);  // no asr-paper run
}

// With a run of the paper's loop, Tables II/III show its counts and averages between ours and
// the paper's.
TEST(ExperimentTables, StepTablesShowThePapersLoopBesideOursAndThePapers) {
  auto runs = paperRuns();
  ExperimentRun loop = made("C1", 1, "asr-paper", 7, 300.0, 0.0);
  loop.report.states["NBV_CALCULATION"] = {6, 0.6, 0.0};
  runs.push_back(loop);
  const ExperimentTables t = experimentTables(runs);
  EXPECT_NE(t.markdown.find("| Number (asr) | 0 | 0 | 2 | 4 | 0 |\n"
                            "| Number (asr-paper) | 0 | 0 | 6 | 4 | 0 |\n"
                            "| Number (paper) | 4 | 3 | 6 | 6 | 7 |"),
            std::string::npos)
      << t.markdown;
  EXPECT_NE(t.markdown.find("| Avg [s] (asr-paper) | 0.00 | 0.00 | 0.10 | 30.10 | 0.00 |\n"
                            "| Avg [s] (paper) | 0.05 |"),
            std::string::npos);
  EXPECT_EQ(lines(t.table2_csv)[3],
            "NBV CAL,NBV_CALCULATION,2,6,0.0500,0.0000,0.0500,1.15,6,0.1000");
  EXPECT_EQ(lines(t.table3_csv)[3], "NBV CAL,NBV_CALCULATION,2,5,0.0500,0.0000,0.0500,1.45,,");
}

TEST(ExperimentTables, ListsEveryRunWithItsSteps) {
  std::vector<ExperimentRun> all = paperRuns();
  // S1 present and recognised, S2 absent but believed present at 0.6: 1 of 2 right, Brier
  // (0 + 0.36) / 2.
  all[4].scene_presence = {{"S1", true, 1.0, false}, {"S2", false, 0.6, true}};
  const ExperimentTables t = experimentTables(all);
  const auto runs = lines(t.runs_csv);
  ASSERT_EQ(runs.size(), 6u);  // header + 5 runs
  EXPECT_EQ(runs[5],
            "C2,4,asr,1,ideal,all_scenes_recognized,3,3,4,1,2,100.0000,0.0000,1.6667,0.0000,1,"
            "0.1800");
  EXPECT_EQ(runs[1].substr(runs[1].size() - 3), ",0,");  // no presence scored: no Brier
  EXPECT_NE(
      t.markdown.find("| C2 | 4 | asr | 1 | ideal | all_scenes_recognized | 3 | 3 / 4 | 1 / 2 |"),
      std::string::npos);
  EXPECT_EQ(lines(t.steps_csv).size(), 1u + 5u * 2u);
}

// asr, asr-paper and the paper side by side per constellation with both runs: views, objects
// found and duration, the paper's where Sec. VII gives them ("-" where it does not).
TEST(ExperimentTables, ShowsAsrThePapersLoopAndThePaperSideBySide) {
  auto runs = paperRuns();
  EXPECT_EQ(experimentTables(runs).markdown.find("the paper's loop and the paper"),
            std::string::npos);
  EXPECT_EQ(lines(experimentTables(runs).loops_csv).size(), 1u);  // the header alone
  for (auto [constellation, views, found, sim_s] : {std::tuple{3, 9, 2, 420.0}, {4, 2, 1, 50.0}}) {
    ExperimentRun loop = made("C2", constellation, "asr-paper", views, sim_s, 0.0);
    loop.report.found.resize(static_cast<std::size_t>(found));
    runs.push_back(loop);
  }
  const ExperimentTables t = experimentTables(runs);
  const std::string& md = t.markdown;
  EXPECT_NE(md.find("## ASR, the paper's loop and the paper"), std::string::npos);
  EXPECT_NE(md.find("| Scenario | Constellation | Views (asr) | Views (asr-paper) | Views (paper) "
                    "| Found (asr) | Found (asr-paper) | Found (paper) | Duration [min] (asr) "
                    "| Duration [min] (asr-paper) | Duration [min] (paper) |"),
            std::string::npos)
      << md;
  // C2 3: asr 7 views, 300 s; asr-paper 9 views, 420 s; the paper 6 views, 3.52 min.
  EXPECT_NE(md.find("| C2 | 3 | 7 | 9 | 6 | 3 / 4 | 2 / 4 | 7 / 4 | 5.00 | 7.00 | 3.52 |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| C2 | 4 | 3 | 2 | - | 3 / 4 | 1 / 4 | 6 / 4 | 1.67 | 0.83 | - |"),
            std::string::npos)
      << md;
  EXPECT_EQ(md.find("| C1 | 1 | 5 |"), std::string::npos);  // no asr-paper run of C1
  const auto csv = lines(t.loops_csv);
  ASSERT_EQ(csv.size(), 3u);
  EXPECT_EQ(csv[0],
            "scenario,constellation,objects,views_asr,views_asr_paper,views_paper,found_asr,"
            "found_asr_paper,found_paper,duration_min_asr,duration_min_asr_paper,"
            "duration_min_paper");
  EXPECT_EQ(csv[1], "C2,3,4,7,9,6,3,2,7,5.0000,7.0000,3.52");
  EXPECT_EQ(csv[2], "C2,4,4,3,2,,3,1,6,1.6667,0.8333,");
}

TEST(ExperimentTables, RejectsAMissingRunOfThePapersTables) {
  auto runs = paperRuns();
  runs.erase(runs.begin() + 3);  // US in C2 constellation 3
  EXPECT_THROW(experimentTables(runs), std::invalid_argument);
}

}  // namespace
}  // namespace asr::sim
