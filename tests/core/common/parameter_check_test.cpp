#include <gtest/gtest.h>

#include <stdexcept>

#include "core/common/parameter_check.h"
#include "core/geometry/angles.h"

namespace asr {
namespace {

TEST(ParameterCheck, EachCheckReportsItsKeyWithTheFilesWords) {
  ParameterCheck c;
  c.positive("a", 0);
  c.positive("ok", 1);
  c.nonNegative("b", -1e-9);
  c.unitInterval("c", 1.5);
  c.inRange("d", 0, 0, 0.5, true, false);
  c.degreesInRange("e", degToRad(181), 0, 180, true, false);
  c.degreesInRange("right_at_the_bound", degToRad(180), 0, 180, true, false);
  c.positiveCount("f", 0);
  c.positive("g", std::numeric_limits<double>::quiet_NaN());
  const ParameterErrors e = std::move(c).errors();
  ASSERT_EQ(e.size(), 7u);
  EXPECT_EQ(e[0].key, "a");
  EXPECT_EQ(e[0].message, "must be > 0");
  EXPECT_EQ(e[1].message, "must be >= 0");
  EXPECT_EQ(e[2].message, "must be in [0, 1]");
  EXPECT_EQ(e[3].message, "must be in (0, 0.5]");
  EXPECT_EQ(e[4].message, "must be in (0, 180] degrees");
  EXPECT_EQ(e[5].message, "must be a positive integer");
  EXPECT_EQ(e[6].key, "g");
}

// Resource bounds hold at the bound itself; below zero, NaN and other lower-bound failures are
// the other checks' to report, so atLeast and atMost add nothing for them.
TEST(ParameterCheck, ResourceBoundsIncludeTheBound) {
  ParameterCheck c;
  c.atMost("at_the_bound", 100, 100, "why");
  c.atMost("above", 100.5, 100, "grows");
  c.atLeast("at_the_bound", 0.01, 0.01, "why");
  c.atLeast("below", 0.009, 0.01, "shrinks");
  c.atLeast("not_positive", -1, 0.01, "why");
  c.atMost("nan", std::numeric_limits<double>::quiet_NaN(), 100, "why");
  const ParameterErrors e = std::move(c).errors();
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(e[0].key, "above");
  EXPECT_EQ(e[0].message, "must be <= 100 (grows)");
  EXPECT_EQ(e[1].key, "below");
  EXPECT_EQ(e[1].message, "must be >= 0.01 (shrinks)");
}

TEST(ParameterCheck, PrefixDescribeAndThrow) {
  const ParameterErrors e = prefixed("nbv", {{"epsilon", "must be >= 0"}, {"threads", "x"}});
  EXPECT_EQ(describe(e), "nbv.epsilon: must be >= 0; nbv.threads: x");
  EXPECT_NO_THROW(throwIfInvalid({}, "NBV"));
  try {
    throwIfInvalid(e, "NBV");
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& x) {
    EXPECT_STREQ(x.what(), "invalid NBV parameters: nbv.epsilon: must be >= 0; nbv.threads: x");
  }
}

}  // namespace
}  // namespace asr
