#include "core/evaluation/shard.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace asr::evaluation {
namespace {

TEST(Shard, ParsesIndexAndCount) {
  EXPECT_EQ(parseShard("0/1"), (Shard{0, 1}));
  EXPECT_EQ(parseShard("3/8"), (Shard{3, 8}));
  EXPECT_EQ(toString(parseShard("7/8")), "7/8");
}

TEST(Shard, RejectsBadSpecs) {
  for (const char* bad : {"8/8", "3/0", "a/b", "1", "", "/", "1/", "/2", "-1/2", "1/2/3", "1.5/4",
                          " 1/2", "0/100001", "9999999/99999999"})
    EXPECT_THROW(parseShard(bad), std::invalid_argument) << bad;
}

TEST(Shard, SplitsVariantsRoundRobin) {
  const Shard s{1, 4};
  EXPECT_FALSE(s.holds(0));
  EXPECT_TRUE(s.holds(1));
  EXPECT_TRUE(s.holds(5));
  EXPECT_FALSE(s.holds(6));
}

}  // namespace
}  // namespace asr::evaluation
