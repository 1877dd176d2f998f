#include "core/ism/ism_model.h"

#include <gtest/gtest.h>

#include <random>

#include "core/ism/recognizer.h"
#include "core/ism/rotation_invariance.h"
#include "core/ism/tree_builder.h"

namespace asr::ism {
namespace {

Pose3 randomPose(std::mt19937& rng) {
  std::uniform_real_distribution<double> pos(-3.0, 3.0);
  std::normal_distribution<double> n(0.0, 1.0);
  const Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
  return makePose(Eigen::Vector3d(pos(rng), pos(rng), pos(rng)), q.normalized());
}

void expectPoseNear(const Pose3& a, const Pose3& b, double tol) {
  EXPECT_LT((a.translation() - b.translation()).norm(), tol);
  EXPECT_LT((a.linear() - b.linear()).norm(), tol);
}

TEST(VoteTest, RoundTripOnRandomPoses) {
  std::mt19937 rng(42);
  for (int i = 0; i < 200; ++i) {
    const Pose3 X_WO = randomPose(rng);
    const Pose3 X_WF = randomPose(rng);
    const Vote vote = makeVote(X_WO, X_WF, i);
    EXPECT_EQ(vote.trackIndex, i);
    EXPECT_NEAR(vote.radius, (X_WF.translation() - X_WO.translation()).norm(), 1e-12);
    // the direction quaternions turn +X, so their axis is perpendicular to X
    // (docs/original-system.md, ISM votes)
    EXPECT_NEAR(vote.objectToRefQuat.x(), 0.0, 1e-12);
    EXPECT_NEAR(vote.refToObjectQuat.x(), 0.0, 1e-12);
    expectPoseNear(voteReference(X_WO, vote), X_WF, 1e-9);
    expectPoseNear(backProject(X_WF, vote), X_WO, 1e-9);
  }
}

TEST(VoteTest, VotesAreRigidlyInvariant) {
  std::mt19937 rng(7);
  const Pose3 X_WO = randomPose(rng);
  const Pose3 X_WF = randomPose(rng);
  const Pose3 X_VW = randomPose(rng);
  const Vote vote = makeVote(X_WO, X_WF);
  expectPoseNear(voteReference(X_VW * X_WO, vote), X_VW * X_WF, 1e-9);
}

TEST(VoteTest, RadiusZeroGivesIdentityDirectionsAndLeavesInputsUnchanged) {
  const Pose3 X_WO = makePose(Eigen::Vector3d(1, 2, 3),
                              Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY())));
  const Pose3 X_WF =
      makePose(Eigen::Vector3d(1, 2, 3),
               Eigen::Quaterniond(Eigen::AngleAxisd(-0.5, Eigen::Vector3d::UnitZ())));
  const Pose3 copy_O = X_WO;
  const Vote vote = makeVote(X_WO, X_WF);
  EXPECT_EQ(vote.radius, 0.0);
  EXPECT_TRUE(vote.objectToRefQuat.isApprox(Eigen::Quaterniond::Identity()));
  EXPECT_TRUE(vote.refToObjectQuat.isApprox(Eigen::Quaterniond::Identity()));
  EXPECT_TRUE(X_WO.isApprox(copy_O, 0.0));
  expectPoseNear(voteReference(X_WO, vote), X_WF, 1e-12);
  expectPoseNear(backProject(X_WF, vote), X_WO, 1e-12);
}

TEST(VoteTest, SelfVoteIsIdentity) {
  const Pose3 X = makePlanarPose(0.5, -1.0, 1.2, 0.8);
  const Vote vote = makeVote(X, X);
  EXPECT_EQ(vote.radius, 0.0);
  EXPECT_TRUE(vote.objectToRefPoseQuat.isApprox(Eigen::Quaterniond::Identity(), 1e-12));
}

TEST(NameTableTest, InternsOnceAndFinds) {
  std::vector<std::string> table;
  EXPECT_EQ(internName(table, "Cup"), 0);
  EXPECT_EQ(internName(table, "PlateDeep"), 1);
  EXPECT_EQ(internName(table, "Cup"), 0);
  EXPECT_EQ(findName(table, "PlateDeep"), 1);
  EXPECT_EQ(findName(table, "marker_1"), -1);
  EXPECT_EQ(table.size(), 2u);
}

TEST(RotationInvarianceTest, KeepsYAxisAndPositionAndRemovesSpin) {
  const Eigen::Quaterniond tilt(Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 0, 1).normalized()));
  const Pose3 a = makePose(Eigen::Vector3d(1, 2, 3), tilt);
  const Pose3 b =
      makePose(Eigen::Vector3d(1, 2, 3),
               tilt * Eigen::Quaterniond(Eigen::AngleAxisd(2.0, Eigen::Vector3d::UnitY())));
  const Pose3 na = normalizeRotationInvariant(a);
  const Pose3 nb = normalizeRotationInvariant(b);
  EXPECT_LT((na.linear().col(1) - a.linear().col(1)).norm(), 1e-12);
  EXPECT_LT((na.translation() - a.translation()).norm(), 1e-12);
  expectPoseNear(na, nb, 1e-9);
  // in the map frame the canonical rotation has no Y component (story_1: qy = 0)
  EXPECT_NEAR(Eigen::Quaterniond(na.linear()).y(), 0.0, 1e-12);
}

TEST(RotationInvarianceTest, FollowsTheReferenceFrame) {
  const Pose3 X_WR = makePlanarPose(0, 0, 0.7);
  const Pose3 X_WO = makePose(Eigen::Vector3d(0.2, 0, 0.9),
                              Eigen::Quaterniond(Eigen::AngleAxisd(1.1, Eigen::Vector3d::UnitY())));
  // an upright object (Y along the reference Y) takes the reference orientation
  const Pose3 upright = makePose(
      X_WO.translation(), Eigen::Quaterniond(X_WR.linear()) *
                              Eigen::Quaterniond(Eigen::AngleAxisd(1.1, Eigen::Vector3d::UnitY())));
  EXPECT_LT((normalizeRotationInvariant(upright, X_WR).linear() - X_WR.linear()).norm(), 1e-9);
  EXPECT_LT((normalizeRotationInvariant(X_WO).linear() - Eigen::Matrix3d::Identity()).norm(), 1e-9);
}

// A symmetric cup beside a box, demonstrated normalised: observed with another spin about its
// symmetry axis (what a detector of a symmetric object may report), it matches only once its
// observation is normalised as the demonstrations were (docs/original-system.md, Rotation-invariant
// objects).
TEST(RotationInvarianceTest, NormalisedObservationsOfASymmetricObjectMatchTheirScene) {
  const Eigen::Quaterniond upright(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()));
  Demonstration demo{"table", {Track{0, 0, {}}, Track{1, 0, {}}}};
  for (int t = 0; t < 10; ++t) {
    demo.tracks[0].poses.push_back(makePlanarPose(0.05 * t, 0, 0.3, 0.8));  // box
    demo.tracks[1].poses.push_back(makePose(Eigen::Vector3d(0.05 * t + 0.4, 0.1, 0.8), upright));
  }
  const std::vector<int> cup = {1};
  normalizeRotationInvariant(demo, cup);
  SceneModelSet models;
  models.type_names = {"box", "cup"};
  models.instance_ids = {"0"};
  addSceneModel(models, learnSceneModel(demo));
  const Recognizer recognizer(models, RecognitionParams{});

  const Eigen::Quaterniond spun =
      upright * Eigen::Quaterniond(Eigen::AngleAxisd(1.2, Eigen::Vector3d::UnitY()));
  std::vector<Observation> seen = {
      {0, 0, *demo.tracks[0].poses[4], 1.0},
      {1, 0, makePose(demo.tracks[1].poses[4]->translation(), spun), 1.0}};
  EXPECT_LT(recognizer.recognize(seen).front().confidence, 0.99);
  normalizeRotationInvariant(seen, cup);
  EXPECT_NEAR(recognizer.recognize(seen).front().confidence, 1.0, 1e-9);
  // normalising again changes nothing, and the box is left alone
  std::vector<Observation> again = seen;
  normalizeRotationInvariant(again, cup);
  expectPoseNear(again[1].X_WO, seen[1].X_WO, 1e-12);
  EXPECT_TRUE(again[0].X_WO.isApprox(*demo.tracks[0].poses[4]));
}

}  // namespace
}  // namespace asr::ism
