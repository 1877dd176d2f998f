// View-count regression (README.md, docs/asr-loop.md): every row of the
// golden table tests/regression/view_counts.csv re-run in-process with the simulated robot and
// compared exactly; beside it, bounds that encode the paper's claims (Sec. VII-B/C/D, Table I).
// scripts/update-golden rewrites the table (ASR_UPDATE_GOLDEN=1, test GoldenTable.Update).
#include <cstdlib>
#include <string>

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

std::string rowName(const ::testing::TestParamInfo<GoldenRow>& info) {
  const GoldenRow& g = info.param;
  return g.scenario + "_c" + std::to_string(g.constellation) + "_" + g.strategy + "_seed" +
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
