#include "core/ism/recognizer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>

#include "tests/core/ism/three_object_scene.h"

namespace asr::ism {
namespace {

// A one-ISM scene of three objects (A = reference, B, C) learnt from a short demonstration in
// which B and C wobble by a few millimetres around fixed relations to A.
struct ThreeObjectScene {
  SceneModelSet models;
  std::vector<Observation> input;  // one constellation consistent with the model
};

Pose3 objectPose(int object, int t) {
  const double wobble = 0.003 * std::sin(1.7 * t + object);
  switch (object) {
    case 0:
      return makePlanarPose(1.0 + wobble, 2.0, 0.2, 0.75);
    case 1:
      return makePlanarPose(1.3, 2.1 + wobble, 0.9, 0.75);
    default:
      return makePose(
          Eigen::Vector3d(0.8, 1.7, 0.9 + wobble),
          Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Eigen::Vector3d(1, 1, 0).normalized())));
  }
}

ThreeObjectScene makeScene() {
  ThreeObjectScene s;
  constexpr int kSteps = 5;
  s.models = threeObjectModel(kSteps, objectPose);
  for (int object = 0; object < 3; ++object)
    s.input.push_back({object, 0, objectPose(object, 2), 1.0});
  return s;
}

TEST(RecognizerTest, CompleteSceneHasConfidenceOne) {
  const ThreeObjectScene s = makeScene();
  const Recognizer recognizer(s.models, RecognitionParams{});
  const std::vector<SceneInstance> results = recognizer.recognize(s.input);
  ASSERT_FALSE(results.empty());
  EXPECT_NEAR(results.front().confidence, 1.0, 1e-12);
  EXPECT_EQ(results.front().scene, 0);
  EXPECT_EQ(results.front().matched.size(), 3u);
  EXPECT_TRUE(results.front().missing.empty());
  EXPECT_LT((results.front().X_WF.translation() - s.input[0].X_WO.translation()).norm(), 0.02);
  for (std::size_t i = 1; i < results.size(); ++i)
    EXPECT_LE(results[i].confidence, results[i - 1].confidence);
}

// The original's selfVoteCheck: an origin near a reference self-vote must be one, so every
// instance that holds the reference sits exactly on it; the best confidence stays (on the 996
// golden calls it never changed; docs/scene-models.md section 3).
TEST(RecognizerTest, SelfVoteCheckPutsInstancesWithTheReferenceOnIt) {
  const ThreeObjectScene s = makeScene();
  RecognitionParams params;
  const auto free = Recognizer(s.models, params).recognize(s.input);
  params.self_vote_check = true;
  const auto checked = Recognizer(s.models, params).recognize(s.input);
  ASSERT_FALSE(free.empty());
  ASSERT_FALSE(checked.empty());
  EXPECT_NEAR(checked.front().confidence, free.front().confidence, 1e-12);
  auto offReference = [&](const std::vector<SceneInstance>& instances) {
    int off = 0;
    for (const SceneInstance& r : instances) {
      const bool holds_reference = std::any_of(r.matched.begin(), r.matched.end(),
                                               [](const Observation& o) { return o.type == 0; });
      if (holds_reference && (r.X_WF.translation() - s.input[0].X_WO.translation()).norm() > 1e-12)
        ++off;
    }
    return off;
  };
  EXPECT_EQ(offReference(checked), 0);
  EXPECT_GT(offReference(free), 0);  // without the check, other members' votes are origins too
}

TEST(RecognizerTest, MissingObjectLowersConfidenceAndIsListed) {
  const ThreeObjectScene s = makeScene();
  const Recognizer recognizer(s.models, RecognitionParams{});
  std::vector<Observation> input = s.input;
  input.pop_back();  // C
  const std::vector<SceneInstance> results = recognizer.recognize(input);
  ASSERT_FALSE(results.empty());
  EXPECT_NEAR(results.front().confidence, 2.0 / 3.0, 1e-12);
  ASSERT_EQ(results.front().missing.size(), 1u);
  EXPECT_EQ(results.front().missing.front(), (ObjectKey{2, 0}));
  EXPECT_EQ(results.front().matched.size(), 2u);
}

TEST(RecognizerTest, InconsistentObjectIsNotMatched) {
  const ThreeObjectScene s = makeScene();
  const Recognizer recognizer(s.models, RecognitionParams{});
  std::vector<Observation> input = s.input;
  input[1].X_WO.translation() += Eigen::Vector3d(0.5, 0, 0);  // B far from where A expects it
  const std::vector<SceneInstance> results = recognizer.recognize(input);
  ASSERT_FALSE(results.empty());
  EXPECT_NEAR(results.front().confidence, 2.0 / 3.0, 1e-12);
  ASSERT_EQ(results.front().missing.size(), 1u);
  EXPECT_EQ(results.front().missing.front(), (ObjectKey{1, 0}));
}

TEST(RecognizerTest, ConfidenceIsInvariantToMovingTheWholeInput) {
  const ThreeObjectScene s = makeScene();
  const Pose3 X_VW = makePlanarPose(5.0, 0.0, std::numbers::pi / 2);
  for (const RaterType rater : {RaterType::Simple, RaterType::Apo}) {
    RecognitionParams params;
    params.rater = rater;
    const Recognizer recognizer(s.models, params);
    for (int drop = -1; drop < 3; ++drop) {
      std::vector<Observation> input, moved;
      for (int i = 0; i < 3; ++i) {
        if (i == drop) continue;
        input.push_back(s.input[i]);
        moved.push_back(s.input[i]);
        moved.back().X_WO = X_VW * s.input[i].X_WO;
      }
      const auto a = recognizer.recognize(input);
      const auto b = recognizer.recognize(moved);
      ASSERT_FALSE(a.empty());
      ASSERT_FALSE(b.empty());
      EXPECT_NEAR(a.front().confidence, b.front().confidence, 1e-9) << "dropped " << drop;
      EXPECT_GT(a.front().confidence, drop < 0 ? 0.99 : 0.66);
    }
  }
}

TEST(RecognizerTest, TwoLevelTreeFeedsSubResultsUpwards) {
  // root {A, sub} with sub {B (reference), C}: W_root = 3 leaves, W_sub = 2
  SceneModelSet models;
  models.type_names = {"A", "B", "C"};
  models.instance_ids = {"0"};
  IsmTree tree;
  tree.scene_name = "root";
  Ism root, sub;
  root.name = "root";
  sub.name = "root_sub0";
  root.expected_max_weight = 3;
  sub.expected_max_weight = 2;
  sub.parent = 0;
  sub.height = 1;
  root.children = {1};
  tree.max_height = 1;
  constexpr int kSteps = 4;
  auto addMember = [&](Ism& ism, IsmMember m, auto pose_of, int ref) {
    m.vote_begin = static_cast<int>(ism.votes.size());
    m.vote_count = kSteps;
    for (int t = 0; t < kSteps; ++t)
      ism.votes.push_back(makeVote(pose_of(t), objectPose(ref, t), t));
    ism.members.push_back(m);
  };
  sub.reference_member = 0;
  addMember(
      sub, IsmMember{{1, 0}, -1, 0, 0}, [](int t) { return objectPose(1, t); }, 1);
  addMember(
      sub, IsmMember{{2, 0}, -1, 0, 0}, [](int t) { return objectPose(2, t); }, 1);
  root.reference_member = 0;
  addMember(
      root, IsmMember{{0, 0}, -1, 0, 0}, [](int t) { return objectPose(0, t); }, 0);
  addMember(
      root, IsmMember{{-1, -1}, 1, 0, 0}, [](int t) { return objectPose(1, t); }, 0);
  tree.isms = {root, sub};
  models.scenes.push_back(tree);

  const Recognizer recognizer(models, RecognitionParams{});
  std::vector<Observation> input;
  for (int i = 0; i < 3; ++i) input.push_back({i, 0, objectPose(i, 1), 1.0});
  RecognitionStats stats;
  auto results = recognizer.recognize(input, &stats);
  ASSERT_FALSE(results.empty());
  EXPECT_NEAR(results.front().confidence, 1.0, 1e-12);
  EXPECT_EQ(results.front().matched.size(), 3u);
  EXPECT_GT(stats.voters, 3);

  input.pop_back();  // C: the sub-ISM result now weighs 1
  results = recognizer.recognize(input);
  ASSERT_FALSE(results.empty());
  EXPECT_NEAR(results.front().confidence, 2.0 / 3.0, 1e-12);
  ASSERT_EQ(results.front().missing.size(), 1u);
  EXPECT_EQ(results.front().missing.front(), (ObjectKey{2, 0}));
}

TEST(RecognizerTest, RejectsInvalidModelsAndParameters) {
  ThreeObjectScene s = makeScene();
  RecognitionParams bad;
  bad.sensitivity = -1;
  EXPECT_THROW(Recognizer(s.models, bad), std::invalid_argument);
  s.models.scenes[0].isms[0].expected_max_weight = 0;
  EXPECT_THROW(Recognizer(s.models, RecognitionParams{}), std::invalid_argument);
}

TEST(RecognizerTest, UnknownObjectsAreIgnored) {
  const ThreeObjectScene s = makeScene();
  const Recognizer recognizer(s.models, RecognitionParams{});
  std::vector<Observation> input = s.input;
  input.push_back({7, 3, makePlanarPose(0, 0, 0), 1.0});
  const auto results = recognizer.recognize(input);
  ASSERT_FALSE(results.empty());
  EXPECT_NEAR(results.front().confidence, 1.0, 1e-12);
  EXPECT_TRUE(recognizer.recognize({}).empty());
}

}  // namespace
}  // namespace asr::ism
