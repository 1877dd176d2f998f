#include "core/evaluation/batch_summary.h"

#include <gtest/gtest.h>

namespace asr::evaluation {
namespace {

RunRecord run(double magnitude, const std::string& strategy, int found, int views, double time,
              bool placed = true) {
  RunRecord r;
  r.family = "shift";
  r.magnitude = magnitude;
  r.strategy = strategy;
  r.outcome = placed ? "predictions_exhausted" : kUnplaceable;
  r.objects_total = 3;
  r.objects_found = found;
  r.scenes_total = 1;
  r.scenes_complete = found == 3;
  r.views = views;
  r.sim_time_s = time;
  if (found == 3) r.recognised_scenes = {"s"};
  return r;
}

TEST(BatchSummary, CountsTheRunsThatRecognisedEachScene) {
  RunRecord other = run(1, "asr", 1, 5, 50);
  other.recognised_scenes = {"t", "s"};
  const std::vector<RunRecord> records{run(1, "asr", 3, 4, 40), run(1, "asr", 2, 6, 60), other,
                                       run(1, "asr", 3, 0, 0, false)};
  const BatchSummary s = summarise(records, "shift", {1}, {"asr"});
  ASSERT_EQ(s.cells.size(), 1u);
  EXPECT_EQ(s.cells[0].recognised_scenes,
            (std::vector<std::pair<std::string, int>>{{"s", 2}, {"t", 1}}));
}

TEST(BatchSummary, CountsRatesOverPlacedRunsAndKeepsTheOrderGiven) {
  const std::vector<RunRecord> records{run(1, "asr", 3, 4, 40),       run(1, "us", 3, 40, 400),
                                       run(1, "asr", 2, 6, 60),       run(1, "us", 3, 60, 800),
                                       run(1, "asr", 0, 0, 0, false), run(1, "us", 0, 0, 0, false),
                                       run(2, "asr", 1, 8, 90),       run(2, "us", 3, 50, 500)};
  const BatchSummary s = summarise(records, "shift", {2, 1}, {"asr", "us"});
  ASSERT_EQ(s.cells.size(), 4u);
  EXPECT_EQ(s.cells[0].magnitude, 2);
  EXPECT_EQ(s.cells[0].strategy, "asr");
  const CellSummary& asr1 = s.cells[2];
  EXPECT_EQ(asr1.magnitude, 1);
  EXPECT_EQ(asr1.runs, 2);
  EXPECT_EQ(asr1.unplaceable, 1);
  EXPECT_EQ(asr1.all_objects, 1);
  EXPECT_DOUBLE_EQ(asr1.allObjectsRate(), 0.5);
  EXPECT_DOUBLE_EQ(asr1.views.median, 5.0);
  EXPECT_DOUBLE_EQ(asr1.sim_time_s.median, 50.0);
  EXPECT_NEAR(asr1.views.p90, 5.8, 1e-12);
  EXPECT_EQ(asr1.outcomes.size(), 2u);  // predictions_exhausted and unplaceable
  EXPECT_EQ(asr1.efficiency.n, 0);      // no oracle ran: no scores
}

// Scores become medians over the runs that have them; the breaking point is the lowest
// magnitude below 90 %, whatever order the magnitudes were given in.
TEST(BatchSummary, SummarisesScoresAndFindsWhereAStrategyBreaks) {
  std::vector<RunRecord> records;
  for (int i = 0; i < 10; ++i) {
    RunRecord a = run(1, "asr", 3, 4, 40);
    a.efficiency = 0.1 * i;
    a.views_vs_coverage = 0.5;
    records.push_back(a);
    records.push_back(run(2, "asr", i < 9 ? 3 : 2, 4, 40));  // 90 %: not below
    records.push_back(run(4, "asr", i < 8 ? 3 : 2, 4, 40));  // 80 %
    records.push_back(run(1, "coverage", 3, 30, 400));
  }
  const BatchSummary s = summarise(records, "shift", {4, 1, 2}, {"asr", "coverage"});
  const CellSummary& asr1 = s.cells[2];
  ASSERT_EQ(asr1.magnitude, 1);
  ASSERT_EQ(asr1.strategy, "asr");
  EXPECT_EQ(asr1.efficiency.n, 10);
  EXPECT_NEAR(asr1.efficiency.median, 0.45, 1e-12);
  EXPECT_LE(asr1.efficiency.ci95.lo, 0.45);
  EXPECT_GE(asr1.efficiency.ci95.hi, 0.45);
  EXPECT_DOUBLE_EQ(asr1.views_vs_coverage.median, 0.5);
  ASSERT_EQ(s.breaking_points.size(), 2u);
  EXPECT_EQ(s.breaking_points[0].strategy, "asr");
  EXPECT_EQ(s.breaking_points[0].magnitude, 4.0);
  EXPECT_FALSE(s.breaking_points[1].magnitude.has_value());  // coverage ran at 1 only: 100 %
}

}  // namespace
}  // namespace asr::evaluation
