// Learning one ISM: the reference rule, the votes and the reference track (docs/original-system.md,
// ISM votes, ISM reference choice).
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "core/ism/ism_learner.h"

namespace asr::ism {
namespace {

Pose3 at(double x, double y, double yaw = 0.0) { return makePlanarPose(x, y, yaw, 0.8); }

MemberTrack object(int type, PoseSequence poses) { return {{type, 0}, -1, std::move(poses), 1}; }

TEST(LearningReferenceTest, HighestPresenceFractionWins) {
  // The second track moves a lot but is always present; the first is still but absent once.
  const std::vector<MemberTrack> members = {
      object(0, {at(0, 0), std::nullopt, at(0, 0)}),
      object(1, {at(1, 0), at(2, 0), at(3, 0)}),
  };
  EXPECT_EQ(chooseReference(members), 1);
}

TEST(LearningReferenceTest, TiesGoToTheLeastMovement) {
  const std::vector<MemberTrack> members = {
      object(0, {at(0, 0), at(0.5, 0), at(1.0, 0)}),
      object(1, {at(1, 0), at(1.1, 0), at(1.0, 0)}),
      object(2, {at(2, 0), at(2.3, 0), at(2.0, 0)}),
  };
  EXPECT_EQ(chooseReference(members), 1);
}

TEST(LearningReferenceTest, FurtherTiesGoToTheFirstMember) {
  // Lockstep motion from different places: the sums differ only by rounding.
  PoseSequence a, b;
  for (int t = 0; t < 25; ++t) {
    a.push_back(at(2.25 + 0.025 * (t % 5), 3.05 + 0.025 * (t / 5)));
    b.push_back(at(2.50 + 0.025 * (t % 5), 2.90 + 0.025 * (t / 5)));
  }
  EXPECT_EQ(chooseReference({object(0, a), object(1, b)}), 0);
  EXPECT_EQ(chooseReference({object(1, b), object(0, a)}), 0);
}

TEST(LearningReferenceTest, RejectsBadInput) {
  EXPECT_THROW(chooseReference({}), std::invalid_argument);
  EXPECT_THROW(chooseReference({object(0, {at(0, 0)}), object(1, {at(0, 0), at(1, 0)})}),
               std::invalid_argument);
}

TEST(LearningIsmTest, OneVotePerMemberAndTimeStepThatReproducesTheReference) {
  std::vector<MemberTrack> members;
  for (int m = 0; m < 3; ++m) {
    PoseSequence poses;
    for (int t = 0; t < 7; ++t)
      poses.push_back(at(m + 0.1 * t * (m + 1), 0.3 * m - 0.05 * t, 0.2 * m + 0.1 * t));
    members.push_back(object(m, poses));
  }
  const LearntIsm learnt = learnIsm("scene", members);
  const Ism& ism = learnt.ism;
  EXPECT_EQ(ism.name, "scene");
  EXPECT_EQ(ism.reference_member, 0);  // moves least
  ASSERT_EQ(ism.votes.size(), 3u * 7u);
  EXPECT_DOUBLE_EQ(ism.expected_max_weight, 3.0);
  for (int m = 0; m < 3; ++m) {
    const IsmMember& member = ism.members[m];
    EXPECT_EQ(member.object.type, m);
    EXPECT_FALSE(member.isChildIsm());
    EXPECT_EQ(member.vote_begin, 7 * m);
    ASSERT_EQ(member.vote_count, 7);
    for (int t = 0; t < 7; ++t) {
      const Vote& v = ism.votes[member.vote_begin + t];
      EXPECT_EQ(v.trackIndex, t);
      const Pose3 X_WF = voteReference(*members[m].poses[t], v);
      EXPECT_LT((X_WF.translation() - members[0].poses[t]->translation()).norm(), 1e-12);
      EXPECT_TRUE(X_WF.linear().isApprox(members[0].poses[t]->linear(), 1e-12));
    }
  }
  // The reference's own votes are self-votes.
  for (int t = 0; t < 7; ++t) EXPECT_EQ(ism.votes[t].radius, 0.0);
  ASSERT_EQ(learnt.reference_track.size(), 7u);
  for (int t = 0; t < 7; ++t)
    EXPECT_TRUE(learnt.reference_track[t]->isApprox(*members[0].poses[t]));
}

TEST(LearningIsmTest, StepsWithoutTheReferenceAreSkippedNotFilledIn) {
  // Member 0 is the reference (present 3 of 4 steps, member 1 only 2 of 4).
  const std::vector<MemberTrack> members = {
      object(0, {at(0, 0), std::nullopt, at(0, 0), at(0, 0)}),
      object(1, {at(1, 0), at(1, 0), std::nullopt, std::nullopt}),
  };
  const LearntIsm learnt = learnIsm("s", members);
  EXPECT_EQ(learnt.ism.reference_member, 0);
  EXPECT_EQ(learnt.ism.members[0].vote_count, 3);
  ASSERT_EQ(learnt.ism.members[1].vote_count, 1);  // only t = 0 has both
  EXPECT_EQ(learnt.ism.votes[learnt.ism.members[1].vote_begin].trackIndex, 0);
  EXPECT_FALSE(learnt.reference_track[1].has_value());  // no fallback to another object
}

TEST(LearningIsmTest, ChildIsmMembersCountTheirLeaves) {
  const std::vector<MemberTrack> members = {
      {{}, 4, {at(0, 0), at(0, 0)}, 3},
      object(2, {at(1, 0), at(1.2, 0)}),
  };
  const LearntIsm learnt = learnIsm("s", members);
  EXPECT_DOUBLE_EQ(learnt.ism.expected_max_weight, 4.0);
  EXPECT_TRUE(learnt.ism.members[0].isChildIsm());
  EXPECT_EQ(learnt.ism.members[0].child_ism, 4);
  EXPECT_EQ(learnt.ism.members[0].object, ObjectKey{});
}

TEST(LearningIsmTest, AMemberNeverSeenWithTheReferenceIsAnError) {
  const std::vector<MemberTrack> members = {
      object(0, {at(0, 0), at(0, 0), std::nullopt}),
      object(1, {std::nullopt, std::nullopt, at(1, 0)}),
  };
  EXPECT_THROW(learnIsm("s", members), std::invalid_argument);
}

}  // namespace
}  // namespace asr::ism
