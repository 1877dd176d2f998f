// View-count regression (README.md, docs/asr-loop.md): every row of the
// golden table tests/regression/view_counts.csv re-run in-process with the simulated robot and
// compared exactly; beside it, bounds that encode the paper's claims (Sec. VII-B/C/D, Table I).
// scripts/update-golden rewrites the table (ASR_UPDATE_GOLDEN=1, test GoldenTable.Update).
#include <algorithm>
#include <cstdlib>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "sim/io/atomic_file.h"
#include "tests/regression/golden_table.h"
#include "tests/regression/scenario_runs.h"

namespace asr::regression {
namespace {

int objectsFound(const RunReport& r) { return static_cast<int>(r.found.size()); }

class ViewCounts : public ::testing::TestWithParam<GoldenRow> {};

TEST_P(ViewCounts, MatchTheGoldenTableExactly) {
  const GoldenRow& g = GetParam();
  const RunReport r = runScenario(g.scenario, g.constellation, g.strategy, g.seed);
  EXPECT_EQ(static_cast<int>(r.views.size()), g.views) << "views changed: scripts/update-golden";
  EXPECT_EQ(objectsFound(r), g.found) << "objects found changed: scripts/update-golden";
  EXPECT_EQ(outcomeName(r.outcome), g.outcome) << "outcome changed: scripts/update-golden";
}

// A test name from the row; GoogleTest allows letters, digits and '_' only (asr-paper ->
// asr_paper).
std::string rowName(const ::testing::TestParamInfo<GoldenRow>& info) {
  const GoldenRow& g = info.param;
  std::string strategy = g.strategy;
  std::replace(strategy.begin(), strategy.end(), '-', '_');
  return g.scenario + "_c" + std::to_string(g.constellation) + "_" + strategy + "_seed" +
         std::to_string(g.seed);
}

INSTANTIATE_TEST_SUITE_P(Golden, ViewCounts,
                         ::testing::ValuesIn(readGoldenTable(goldenTablePath())), rowName);

// Rewrites the table's numbers from fresh runs, keeping its rows (scripts/update-golden).
TEST(GoldenTable, Update) {
  if (std::getenv("ASR_UPDATE_GOLDEN") == nullptr) GTEST_SKIP() << "set ASR_UPDATE_GOLDEN=1";
  std::vector<GoldenRow> rows = readGoldenTable(goldenTablePath());
  for (GoldenRow& g : rows) {
    const RunReport r = runScenario(g.scenario, g.constellation, g.strategy, g.seed);
    g.views = static_cast<int>(r.views.size());
    g.found = objectsFound(r);
    g.outcome = outcomeName(r.outcome);
  }
  sim::writeFileAtomically(goldenTablePath(), formatGoldenTable(rows));
}

// Paper Sec. VII-B/C: ASR recognises every scene of constellations 1, 2 and 3 completely, in at
// most 10 views each (Table I: 7 in C1, 6 in C2).
void expectAsrRecognisesEverySceneInAtMost10Views(const std::string& scenario, int constellation) {
  const RunReport r = runScenario(scenario, constellation, "asr", 1);
  for (const SceneResult& s : r.scenes) EXPECT_TRUE(s.complete) << s.name;
  EXPECT_FALSE(r.scenes.empty());
  EXPECT_LE(r.views.size(), 10u);
}

TEST(PaperClaims, AsrRecognisesC1Constellation1InAtMost10Views) {
  expectAsrRecognisesEverySceneInAtMost10Views("C1", 1);
}
TEST(PaperClaims, AsrRecognisesC1Constellation2InAtMost10Views) {
  expectAsrRecognisesEverySceneInAtMost10Views("C1", 2);
}
TEST(PaperClaims, AsrRecognisesC2Constellation3InAtMost10Views) {
  expectAsrRecognisesEverySceneInAtMost10Views("C2", 3);
}

// The types of `view` (searched, or those of its detections), by name, sorted.
std::vector<std::string> searchedNames(const RunReport& r, const ViewRecord& view) {
  std::vector<std::string> names;
  for (TypeId t : view.searched_types) names.push_back(r.catalogue->typeName(t));
  std::sort(names.begin(), names.end());
  return names;
}
std::vector<std::string> detectedNames(const RunReport& r, const ViewRecord& view) {
  std::vector<std::string> names;
  for (const Detection& d : view.detections)
    names.push_back(r.catalogue->typeName(r.catalogue->typeOf(d.object)));
  std::sort(names.begin(), names.end());
  return names;
}

// Paper Sec. VII-B: after the purple box, the NBV searches the small-red/yellow pair in one view
// and finds both there (the view after the start's).
TEST(PaperClaims, C1Constellation1SearchesAndFindsThePairInOneView) {
  const RunReport r = runScenario("C1", 1, "asr", 1);
  ASSERT_GE(r.views.size(), 2u);
  const std::vector<std::string> pair{"box_small_red", "box_yellow"};
  EXPECT_EQ(searchedNames(r, r.views[1]), pair);
  EXPECT_EQ(detectedNames(r, r.views[1]), pair);
}

// Paper Table III: C2 constellation 3 needs 4 scene recognitions and 3 pose predictions (both
// pairs found in one view each) in 6 views.
TEST(PaperClaims, C2Constellation3RunsTheStatesAsOftenAsTableIII) {
  const RunReport r = runScenario("C2", 3, "asr", 1);
  ASSERT_TRUE(r.states.count("SCENE_RECOGNITION") && r.states.count("POSE_PREDICTION"));
  EXPECT_LE(r.states.at("SCENE_RECOGNITION").count, 4);
  EXPECT_LE(r.states.at("POSE_PREDICTION").count, 3);
  EXPECT_LE(r.views.size(), 6u);
  for (const SceneResult& s : r.scenes) EXPECT_TRUE(s.complete) << s.name;
}

// Paper Sec. VII-D, Table I: US needs 69 vs 7 views in C1 and 117 vs 6 in C2; we require at
// least 3 and 8 times as many.
void expectUsNeedsAtLeast(double factor, const std::string& scenario, int constellation) {
  const RunReport asr = runScenario(scenario, constellation, "asr", 1);
  const RunReport us = runScenario(scenario, constellation, "us", 1);
  EXPECT_GE(static_cast<double>(us.views.size()), factor * static_cast<double>(asr.views.size()))
      << "US " << us.views.size() << " views, ASR " << asr.views.size();
}

TEST(PaperClaims, UsNeedsAtLeast3TimesTheViewsOfAsrOnC1) { expectUsNeedsAtLeast(3, "C1", 1); }
TEST(PaperClaims, UsNeedsAtLeast8TimesTheViewsOfAsrOnC2) { expectUsNeedsAtLeast(8, "C2", 3); }

}  // namespace
}  // namespace asr::regression
