#include "core/evaluation/batch_statistics.h"

#include <gtest/gtest.h>

namespace asr::evaluation {
namespace {

TEST(WilsonInterval, MatchesHandValues) {
  // 2 of 10 at z = 1.96: centre (0.2 + 0.19208) / 1.38416, half width 0.22646.
  const Interval a = wilsonInterval(2, 10);
  EXPECT_NEAR(a.lo, 0.0567, 1e-4);
  EXPECT_NEAR(a.hi, 0.5098, 1e-4);
  const Interval none = wilsonInterval(0, 10);
  EXPECT_DOUBLE_EQ(none.lo, 0.0);
  EXPECT_NEAR(none.hi, 0.2775, 1e-4);
  const Interval all = wilsonInterval(10, 10);
  EXPECT_NEAR(all.lo, 0.7225, 1e-4);
  EXPECT_DOUBLE_EQ(all.hi, 1.0);
  const Interval half = wilsonInterval(50, 100);
  EXPECT_NEAR(half.lo, 0.4038, 1e-4);
  EXPECT_NEAR(half.hi, 0.5962, 1e-4);
}

TEST(WilsonInterval, NoRunsIsTheWholeRange) {
  const Interval i = wilsonInterval(0, 0);
  EXPECT_EQ(i.lo, 0.0);
  EXPECT_EQ(i.hi, 1.0);
}

TEST(Quantile, InterpolatesBetweenOrderStatistics) {
  EXPECT_DOUBLE_EQ(quantile({4, 1, 3, 2}, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(quantile({1, 2, 3, 4, 5}, 0.5), 3.0);
  EXPECT_DOUBLE_EQ(quantile({1, 2, 3, 4, 5, 6, 7, 8, 9, 10}, 0.9), 9.1);
  EXPECT_DOUBLE_EQ(quantile({7}, 0.9), 7.0);
  EXPECT_DOUBLE_EQ(quantile({1, 9}, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(quantile({1, 9}, 1.0), 9.0);
  EXPECT_DOUBLE_EQ(quantile({}, 0.5), 0.0);
}

// For n = 100 the 95 % interval of the median lies between the 40th and 61st order statistics
// (the binomial table's ranks); the values' order does not matter.
TEST(MedianEstimate, TakesTheOrderStatisticsOfTheBinomialRanks) {
  std::vector<double> v;
  for (int i = 100; i >= 1; --i) v.push_back(i);
  const MedianEstimate e = medianEstimate(v);
  EXPECT_EQ(e.n, 100);
  EXPECT_DOUBLE_EQ(e.median, 50.5);
  EXPECT_DOUBLE_EQ(e.ci95.lo, 40.0);
  EXPECT_DOUBLE_EQ(e.ci95.hi, 61.0);
  const MedianEstimate one = medianEstimate({3.0});
  EXPECT_DOUBLE_EQ(one.ci95.lo, 3.0);
  EXPECT_DOUBLE_EQ(one.ci95.hi, 3.0);
  EXPECT_EQ(medianEstimate({}).n, 0);
}

}  // namespace
}  // namespace asr::evaluation
