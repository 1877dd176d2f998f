#include "sim/clock/sim_clock.h"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>

namespace asr::sim {
namespace {

TEST(SimClock, AdvancesAndKeepsTotalsPerActivity) {
  SimClock clock;
  EXPECT_EQ(clock.now(), 0.0);
  clock.advance(Activity::Driving, 4.5);
  clock.advance(Activity::Ptu, 0.5);
  clock.advance(Activity::Detection, 14.0);
  clock.advance(Activity::Driving, 1.0);
  EXPECT_DOUBLE_EQ(clock.now(), 20.0);
  EXPECT_DOUBLE_EQ(clock.total(Activity::Driving), 5.5);
  EXPECT_DOUBLE_EQ(clock.total(Activity::Ptu), 0.5);
  EXPECT_DOUBLE_EQ(clock.total(Activity::Detection), 14.0);
}

TEST(SimClock, RejectsNegativeAndNonFiniteDurations) {
  SimClock clock;
  EXPECT_THROW(clock.advance(Activity::Driving, -0.1), std::invalid_argument);
  EXPECT_THROW(clock.advance(Activity::Ptu, std::numeric_limits<double>::quiet_NaN()),
               std::invalid_argument);
  EXPECT_EQ(clock.now(), 0.0);
}

}  // namespace
}  // namespace asr::sim
