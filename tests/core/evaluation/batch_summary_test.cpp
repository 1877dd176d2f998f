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

namespace asr::evaluation {
namespace {

RunRecord withScenes(const std::string& strategy, double time,
                     std::vector<std::pair<double, bool>> scenes) {
  RunRecord r = run(0, strategy, 3, 1, time);
  r.family = "presence";
  for (const auto& [p, present] : scenes) r.scene_presence.push_back({"s", present, p, true});
  return r;
}

// Three runs, two scenes each, by hand: decisions right 5 of 6 (0.6 says present for an absent
// scene); Brier per run ((0.2)^2 + 0^2) / 2 = 0.02, ((0.6)^2 + 0^2) / 2 = 0.18, (0 + 0) / 2 = 0:
// mean 0.2 / 3; bins: 0 holds {0 absent, 0 absent}, 6 holds {0.6 absent}, 8 holds {0.8 present},
// 9 holds {1 present, 1 present}: ECE = (1/6) 0.6 + (1/6) 0.2 = 0.8 / 6. Time to answer: the
// median of 10, 20 and 30 s.
TEST(BatchSummary, ScoresScenePresenceByHand) {
  const std::vector<RunRecord> records{withScenes("asr", 20, {{0.8, true}, {0.0, false}}),
                                       withScenes("asr", 10, {{0.6, false}, {1.0, true}}),
                                       withScenes("asr", 30, {{1.0, true}, {0.0, false}}),
                                       run(0, "asr", 0, 0, 0, false)};
  const BatchSummary s = summarise(records, "presence", {0}, {"asr"});
  const PresenceSummary& p = s.cells.at(0).presence;
  EXPECT_EQ(p.decisions, 6);
  EXPECT_EQ(p.right, 5);
  EXPECT_NEAR(p.rightRate(), 5.0 / 6, 1e-12);
  ASSERT_TRUE(p.brier_mean);
  EXPECT_NEAR(*p.brier_mean, 0.2 / 3, 1e-12);
  EXPECT_EQ(p.time_to_answer_s.n, 3);
  EXPECT_EQ(p.time_to_answer_s.median, 20.0);
  EXPECT_EQ(p.reliability.count, 6);
  EXPECT_EQ(p.reliability.bins[0].count, 2);
  EXPECT_EQ(p.reliability.bins[6].count, 1);
  EXPECT_EQ(p.reliability.bins[8].count, 1);
  EXPECT_EQ(p.reliability.bins[9].count, 2);
  EXPECT_NEAR(p.reliability.ece, 0.8 / 6, 1e-12);
}

TEST(BatchSummary, ACellWithoutPlacedRunsHasNoPresenceScores) {
  const BatchSummary s = summarise({run(0, "asr", 0, 0, 0, false)}, "shift", {0}, {"asr"});
  const PresenceSummary& p = s.cells.at(0).presence;
  EXPECT_EQ(p.decisions, 0);
  EXPECT_FALSE(p.brier_mean);
  EXPECT_EQ(p.time_to_answer_s.n, 0);
  EXPECT_EQ(p.reliability.count, 0);
}

}  // namespace
}  // namespace asr::evaluation
