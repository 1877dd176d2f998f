#include "core/evaluation/reliability.h"

#include <gtest/gtest.h>

#include <cmath>

namespace asr::evaluation {
namespace {

TEST(Reliability, BinsAreHalfOpenWithTheLastClosed) {
  EXPECT_EQ(reliabilityBin(0.0), 0);
  EXPECT_EQ(reliabilityBin(0.1), 1);
  EXPECT_EQ(reliabilityBin(std::nextafter(0.9, 0.0)), 8);  // floor(x * 10) would say 9
  EXPECT_EQ(reliabilityBin(0.9), 9);
  EXPECT_EQ(reliabilityBin(1.0), 9);
  EXPECT_THROW(reliabilityBin(1.01), std::invalid_argument);
  EXPECT_THROW(reliabilityBin(-0.01), std::invalid_argument);
}

// Six predictions by hand: bin 0 holds 0.0 (absent) and 0.05 (present): mean 0.025, frequency
// 0.5; bin 7 holds 0.7 and 0.75 (both present): mean 0.725, frequency 1; bin 9 holds 0.9
// (absent) and 1.0 (present): mean 0.95, frequency 0.5. ECE = (2/6) (0.475 + 0.275 + 0.45) = 0.4.
TEST(Reliability, TableAndExpectedCalibrationErrorByHand) {
  const Reliability r = reliabilityOf(
      {{0.0, false}, {0.05, true}, {0.7, true}, {0.75, true}, {0.9, false}, {1.0, true}});
  ASSERT_EQ(r.bins.size(), 10u);
  EXPECT_EQ(r.count, 6);
  EXPECT_EQ(r.bins[0].count, 2);
  EXPECT_NEAR(r.bins[0].mean_predicted, 0.025, 1e-12);
  EXPECT_NEAR(r.bins[0].observed_frequency, 0.5, 1e-12);
  EXPECT_EQ(r.bins[7].count, 2);
  EXPECT_NEAR(r.bins[7].mean_predicted, 0.725, 1e-12);
  EXPECT_NEAR(r.bins[7].observed_frequency, 1.0, 1e-12);
  EXPECT_EQ(r.bins[9].count, 2);
  EXPECT_NEAR(r.bins[9].mean_predicted, 0.95, 1e-12);
  EXPECT_NEAR(r.bins[9].observed_frequency, 0.5, 1e-12);
  for (int b : {1, 2, 3, 4, 5, 6, 8}) EXPECT_EQ(r.bins[b].count, 0) << b;
  EXPECT_NEAR(r.bins[3].lo, 0.3, 1e-15);
  EXPECT_NEAR(r.bins[3].hi, 0.4, 1e-15);
  EXPECT_NEAR(r.ece, 0.4, 1e-12);
}

TEST(Reliability, HardAnswersThatAreAlwaysRightAreCalibrated) {
  const Reliability r = reliabilityOf({{0.0, false}, {1.0, true}, {1.0, true}});
  EXPECT_EQ(r.ece, 0.0);
  EXPECT_EQ(reliabilityOf({}).count, 0);
  EXPECT_EQ(reliabilityOf({}).ece, 0.0);
}

}  // namespace
}  // namespace asr::evaluation
