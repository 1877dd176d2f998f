#include "core/evaluation/run_scores.h"

#include <gtest/gtest.h>

namespace asr::evaluation {
namespace {

RunRecord run(const std::string& strategy, int found, int views, double time) {
  RunRecord r;
  r.strategy = strategy;
  r.outcome = "all_objects_found";
  r.objects_total = 4;
  r.objects_found = found;
  r.views = views;
  r.sim_time_s = time;
  return r;
}

// Efficiency by hand: the oracle takes 60 s; ASR found all in 120 s (0.5), a run faster than the
// oracle's estimate counts 1, a failed run 0; over coverage's 30 views and 600 s.
TEST(RunScores, EfficiencyAndRatiosByHand) {
  std::vector<RunRecord> v{run("asr", 4, 6, 120), run("fast", 4, 3, 50), run("lost", 3, 9, 90),
                           run("coverage", 4, 30, 600), run("oracle", 4, 3, 60)};
  scoreVariant(v);
  EXPECT_DOUBLE_EQ(*v[0].efficiency, 0.5);
  EXPECT_DOUBLE_EQ(*v[1].efficiency, 1.0);
  EXPECT_DOUBLE_EQ(*v[2].efficiency, 0.0);
  EXPECT_DOUBLE_EQ(*v[4].efficiency, 1.0);
  EXPECT_EQ(*v[0].oracle_views, 3);
  EXPECT_DOUBLE_EQ(*v[0].oracle_time_s, 60.0);
  EXPECT_DOUBLE_EQ(*v[0].views_vs_coverage, 0.2);
  EXPECT_DOUBLE_EQ(*v[0].time_vs_coverage, 0.2);
  EXPECT_DOUBLE_EQ(*v[3].views_vs_coverage, 1.0);
}

// No yardstick, no score: an oracle or a coverage run that missed an object, an unplaced variant.
TEST(RunScores, LeavesScoresOutWithoutAReferenceThatFoundEverything) {
  std::vector<RunRecord> v{run("asr", 4, 6, 120), run("coverage", 3, 50, 900),
                           run("oracle", 3, 3, 60)};
  scoreVariant(v);
  EXPECT_FALSE(v[0].efficiency.has_value());
  EXPECT_FALSE(v[0].views_vs_coverage.has_value());
  std::vector<RunRecord> alone{run("asr", 4, 6, 120)};
  scoreVariant(alone);
  EXPECT_FALSE(alone[0].oracle_views.has_value());
  std::vector<RunRecord> unplaced{run("asr", 0, 0, 0), run("oracle", 4, 3, 60)};
  unplaced[0].outcome = kUnplaceable;
  scoreVariant(unplaced);
  EXPECT_FALSE(unplaced[0].efficiency.has_value());
}

}  // namespace
}  // namespace asr::evaluation
