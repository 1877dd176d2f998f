#include "core/episode/score.h"

#include <gtest/gtest.h>

namespace asr {
namespace {

Detection at(int object, double x) {
  return {ObjectId{object}, Pose3(Eigen::Translation3d(x, 0, 0))};
}

TEST(Score, CountsFoundMisplacedAndFalseObjects) {
  GroundTruth truth;
  truth.objects = {at(0, 1.0), at(1, 2.0), at(2, 3.0)};
  Answer answer;
  answer.found = {at(0, 1.0 + 0.9 * kScoreDistance),  // found, just inside the distance
                  at(1, 2.0 + 1.1 * kScoreDistance),  // of the truth, but too far away
                  at(7, 0.0)};                        // no such object in the truth
  answer.scenes = {{"a", 1.0, true, std::nullopt, true, std::nullopt},
                   {"b", 0.4, false, std::nullopt, true, std::nullopt}};
  const Score s = scoreAnswer(answer, truth);
  EXPECT_EQ(s.objects_total, 3);
  EXPECT_EQ(s.objects_found, 1);
  EXPECT_EQ(s.objects_misplaced, 1);
  EXPECT_EQ(s.objects_false, 1);
  EXPECT_EQ(s.scenes_complete, 1);
}

TEST(Score, AnEmptyAnswerFindsNothing) {
  GroundTruth truth;
  truth.objects = {at(0, 1.0)};
  const Score s = scoreAnswer(Answer{}, truth);
  EXPECT_EQ(s.objects_total, 1);
  EXPECT_EQ(s.objects_found + s.objects_misplaced + s.objects_false, 0);
}

}  // namespace
}  // namespace asr
