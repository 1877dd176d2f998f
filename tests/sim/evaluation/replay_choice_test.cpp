// `asr evaluate --write-replays`: which runs of a batch get a replay page, and its file name.
#include "sim/evaluation/replay_choice.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace asr::sim {
namespace {

evaluation::RunRecord run(int variant, int found, int total, const char* outcome = "x") {
  evaluation::RunRecord r;
  r.variant = variant;
  r.objects_found = found;
  r.objects_total = total;
  r.outcome = outcome;
  return r;
}

TEST(ReplayChoice, NoneFailedAllOrListedVariants) {
  const auto ok = run(3, 4, 4), failed = run(5, 2, 4);
  const auto unplaced = run(6, 0, 4, evaluation::kUnplaceable);
  EXPECT_FALSE(parseReplayChoice("none").any());
  EXPECT_FALSE(parseReplayChoice("none").wants(failed));
  const ReplayChoice f = parseReplayChoice("failed");
  EXPECT_FALSE(f.wants(ok));
  EXPECT_TRUE(f.wants(failed));
  EXPECT_FALSE(f.wants(unplaced));  // no run to replay
  const ReplayChoice all = parseReplayChoice("all");
  EXPECT_TRUE(all.wants(ok) && all.wants(failed));
  EXPECT_FALSE(all.wants(unplaced));
  const ReplayChoice listed = parseReplayChoice("5,0,5");
  EXPECT_EQ(listed.variants, (std::vector<int>{0, 5}));
  EXPECT_FALSE(listed.wants(ok));
  EXPECT_TRUE(listed.wants(failed));
}

TEST(ReplayChoice, AnythingElseIsRejectedSayingWhatItTakes) {
  for (const char* bad : {"", "some", "1,", ",1", "1,,2", "-1", "1.5", "all,1", "1234567890"}) {
    SCOPED_TRACE(bad);
    try {
      parseReplayChoice(bad);
      ADD_FAILURE() << "accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("none, failed, all or variant numbers"),
                std::string::npos);
    }
  }
}

TEST(ReplayChoice, FilesAreNamedByMagnitudeVariantAndStrategy) {
  EXPECT_EQ(replayFileName(1, 3, "asr"), "m1-v0003-asr.html");
  EXPECT_EQ(replayFileName(0.5, 12, "coverage"), "m0.5-v0012-coverage.html");
}

}  // namespace
}  // namespace asr::sim
