// The median of the commands' `--repeat` times (app/median.h).
#include "app/median.h"

#include <gtest/gtest.h>

namespace asr::app {
namespace {

TEST(Median, MiddleValueOfAnOddCountInAnyOrder) {
  EXPECT_EQ(median({7.0}), 7.0);
  EXPECT_EQ(median({30.0, 10.0, 20.0}), 20.0);
  EXPECT_EQ(median({5.0, 1.0, 100.0, 2.0, 3.0}), 3.0);  // an outlier does not move it
}

TEST(Median, MeanOfTheTwoMiddleValuesOfAnEvenCount) {
  EXPECT_EQ(median({4.0, 1.0}), 2.5);
  EXPECT_EQ(median({8.0, 1.0, 2.0, 4.0}), 3.0);
}

}  // namespace
}  // namespace asr::app
