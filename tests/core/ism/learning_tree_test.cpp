// Tree building with the direction relation heuristic (ism-original.md 3.1) and the paper's
// Fig. 2 case: a flat ISM misses a violated relation between two non-reference objects, a tree
// of ISMs detects it (Sec. IV-B).
#include <gtest/gtest.h>

#include <cmath>

#include "core/ism/recognizer.h"
#include "core/ism/relation_heuristic.h"
#include "core/ism/tree_builder.h"

namespace asr::ism {
namespace {

Pose3 at(double x, double y, double yaw = 0.0) { return makePlanarPose(x, y, yaw, 0.8); }

Track track(int type, std::vector<Pose3> poses) {
  Track t;
  t.type = type;
  t.instance = 0;
  t.poses.assign(poses.begin(), poses.end());
  return t;
}

// Objects 0, 1 rigidly paired and still; objects 2, 3 rigidly paired and circling around them
// at 1 m, so that the direction between the pairs turns by 18 degrees per step.
Demonstration twoPairs() {
  std::vector<Pose3> a, b, c, d;
  for (int t = 0; t < 20; ++t) {
    const double phi = 2 * M_PI * t / 20;
    a.push_back(at(0, 0, 0.3));
    b.push_back(at(0.2, 0, -0.4));
    c.push_back(at(std::cos(phi), std::sin(phi), 1.0));
    d.push_back(at(std::cos(phi), std::sin(phi) + 0.3, 2.0));
  }
  Demonstration demo;
  demo.scene_name = "pairs";
  demo.tracks = {track(0, a), track(1, b), track(2, c), track(3, d)};
  return demo;
}

TEST(LearningTreeTest, TwoRigidPairsGiveTwoSubIsmsAndARoot) {
  const IsmTree tree = learnSceneModel(twoPairs());
  EXPECT_EQ(tree.scene_name, "pairs");
  ASSERT_EQ(tree.isms.size(), 3u);
  EXPECT_EQ(tree.root, 0);
  EXPECT_EQ(tree.max_height, 1);

  const Ism& root = tree.isms[0];
  EXPECT_EQ(root.name, "pairs");
  EXPECT_EQ(root.parent, -1);
  EXPECT_EQ(root.height, 0);
  ASSERT_EQ(root.members.size(), 2u);
  EXPECT_EQ(root.children, (std::vector<int>{1, 2}));
  EXPECT_DOUBLE_EQ(root.expected_max_weight, 4.0);
  EXPECT_EQ(root.reference_member, 0);  // the still pair

  // sub0 is the closer pair (0.2 m), sub1 the other; breadth-first order from the root.
  const Ism& sub0 = tree.isms[root.members[0].child_ism];
  const Ism& sub1 = tree.isms[root.members[1].child_ism];
  EXPECT_EQ(sub0.name, "pairs_sub0");
  EXPECT_EQ(sub1.name, "pairs_sub1");
  for (const Ism* sub : {&sub0, &sub1}) {
    EXPECT_EQ(sub->parent, 0);
    EXPECT_EQ(sub->height, 1);
    EXPECT_TRUE(sub->children.empty());
    EXPECT_DOUBLE_EQ(sub->expected_max_weight, 2.0);
    EXPECT_EQ(sub->votes.size(), 2u * 20u);
  }
  EXPECT_EQ(sub0.members[0].object.type, 0);
  EXPECT_EQ(sub0.members[1].object.type, 1);
  EXPECT_EQ(sub1.members[0].object.type, 2);
  EXPECT_EQ(sub1.members[1].object.type, 3);
  EXPECT_EQ(sub0.reference_member, 0);  // both still: the first
  EXPECT_EQ(root.votes.size(), 2u * 20u);
  EXPECT_EQ(root.members[0].vote_begin, 0);
  EXPECT_EQ(root.members[1].vote_begin, 20);
}

TEST(LearningTreeTest, LearningIsDeterministic) {
  const IsmTree a = learnSceneModel(twoPairs());
  const IsmTree b = learnSceneModel(twoPairs());
  ASSERT_EQ(a.isms.size(), b.isms.size());
  for (std::size_t i = 0; i < a.isms.size(); ++i) {
    EXPECT_EQ(a.isms[i].name, b.isms[i].name);
    ASSERT_EQ(a.isms[i].votes.size(), b.isms[i].votes.size());
    for (std::size_t v = 0; v < a.isms[i].votes.size(); ++v)
      EXPECT_EQ(a.isms[i].votes[v].radius, b.isms[i].votes[v].radius);
  }
}

TEST(LearningTreeTest, FlatModeLearnsOneIsm) {
  LearningParams flat;
  flat.mode = LearningParams::Flat;
  const IsmTree tree = learnSceneModel(twoPairs(), flat);
  ASSERT_EQ(tree.isms.size(), 1u);
  EXPECT_EQ(tree.max_height, 0);
  EXPECT_EQ(tree.isms[0].members.size(), 4u);
  EXPECT_EQ(tree.isms[0].votes.size(), 4u * 20u);
  EXPECT_EQ(tree.isms[0].reference_member, 0);
  EXPECT_DOUBLE_EQ(tree.isms[0].expected_max_weight, 4.0);
}

TEST(LearningTreeTest, NoStableRelationGivesOneRootIsm) {
  // One still object, two circling it in opposite directions: every pair breaks its direction.
  std::vector<Pose3> a, b, c;
  for (int t = 0; t < 40; ++t) {
    const double phi = 2 * M_PI * t / 20;
    a.push_back(at(0, 0));
    b.push_back(at(std::cos(phi), std::sin(phi)));
    c.push_back(at(2 * std::cos(-2 * phi), 2 * std::sin(-2 * phi)));
  }
  Demonstration demo{"loose", {track(0, a), track(1, b), track(2, c)}};
  const IsmTree tree = learnSceneModel(demo);
  ASSERT_EQ(tree.isms.size(), 1u);
  EXPECT_EQ(tree.isms[0].members.size(), 3u);
}

TEST(LearningTreeTest, DirectionBreaksCountTurnsAboveTheThreshold) {
  PoseSequence a, b;
  for (int t = 0; t < 20; ++t) {
    const double phi = 2 * M_PI * t / 20;  // 18 degrees per step
    a.push_back(at(0, 0));
    b.push_back(at(std::cos(phi), std::sin(phi)));
  }
  const DirectionBreaks r = directionBreaks(a, b, M_PI / 4);
  EXPECT_EQ(r.common, 20);
  EXPECT_EQ(r.breaks, 6);  // every third step exceeds 45 degrees (54 > 45)
  EXPECT_NEAR(r.mean_distance, 1.0, 1e-12);
  EXPECT_EQ(directionBreaks(a, b, M_PI / 2 - 0.01).breaks, 3);  // every fifth: 90 > 89.4
}

TEST(LearningTreeTest, InvalidInputIsRejected) {
  EXPECT_THROW(learnSceneModel(Demonstration{"empty", {}}), std::invalid_argument);
  Demonstration twice = twoPairs();
  twice.tracks[1].type = 0;
  EXPECT_THROW(learnSceneModel(twice), std::invalid_argument);
  LearningParams bad;
  bad.together_ratio = 1.5;
  EXPECT_THROW(learnSceneModel(twoPairs(), bad), std::invalid_argument);
}

TEST(LearningTreeTest, AddSceneModelChecksNamesAndIds) {
  SceneModelSet set;
  set.type_names = {"a", "b", "c", "d"};
  set.instance_ids = {"0"};
  EXPECT_EQ(addSceneModel(set, learnSceneModel(twoPairs())), 0);
  EXPECT_THROW(addSceneModel(set, learnSceneModel(twoPairs())), std::invalid_argument);
  SceneModelSet few;
  few.type_names = {"a"};
  few.instance_ids = {"0"};
  EXPECT_THROW(addSceneModel(few, learnSceneModel(twoPairs())), std::invalid_argument);
}

// Paper Fig. 2: a box (still) with a cup and a plate that move together along the table.
Demonstration breakfast() {
  std::vector<Pose3> box, cup, plate;
  for (int t = 0; t < 11; ++t) {
    const double x = 0.5 + 0.1 * t;
    box.push_back(at(0, 0, 0.2));
    cup.push_back(at(x, 0.5, 0.0));
    plate.push_back(at(x + 0.15, 0.5, 0.5));
  }
  return Demonstration{"breakfast", {track(0, cup), track(1, plate), track(2, box)}};
}

SceneModelSet breakfastModels(LearningParams::Mode mode) {
  SceneModelSet set;
  set.type_names = {"cup", "plate", "box"};
  set.instance_ids = {"0"};
  LearningParams params;
  params.mode = mode;
  addSceneModel(set, learnSceneModel(breakfast(), params));
  return set;
}

double bestConfidence(const SceneModelSet& models, const std::vector<Observation>& input) {
  const Recognizer recognizer(models, RecognitionParams{});
  const auto results = recognizer.recognize(input);
  return results.empty() ? 0.0 : results.front().confidence;
}

TEST(LearningFigure2Test, TreeRelatesCupAndPlateFlatIsmOnlyTheBox) {
  const IsmTree tree = breakfastModels(LearningParams::Tree).scenes[0];
  ASSERT_EQ(tree.isms.size(), 2u);
  const Ism& sub = tree.isms[1];
  EXPECT_EQ(sub.members[0].object.type, 0);
  EXPECT_EQ(sub.members[1].object.type, 1);
  const Ism& root = tree.isms[0];
  EXPECT_EQ(root.members[root.reference_member].object.type, 2);  // the box

  const IsmTree flat = breakfastModels(LearningParams::Flat).scenes[0];
  ASSERT_EQ(flat.isms.size(), 1u);
  EXPECT_EQ(flat.isms[0].members[flat.isms[0].reference_member].object.type, 2);
}

TEST(LearningFigure2Test, ViolatedCupPlateRelationIsAFalsePositiveOnlyForTheFlatIsm) {
  const Demonstration demo = breakfast();
  // Cup from the first time step, plate from the last: each agrees with the box, but they are
  // 1 m further apart than ever demonstrated.
  const std::vector<Observation> violated = {
      {0, 0, *demo.tracks[0].poses[0], 1.0},
      {1, 0, *demo.tracks[1].poses[10], 1.0},
      {2, 0, *demo.tracks[2].poses[0], 1.0},
  };
  const std::vector<Observation> demonstrated = {
      {0, 0, *demo.tracks[0].poses[4], 1.0},
      {1, 0, *demo.tracks[1].poses[4], 1.0},
      {2, 0, *demo.tracks[2].poses[4], 1.0},
  };
  const SceneModelSet flat = breakfastModels(LearningParams::Flat);
  const SceneModelSet tree = breakfastModels(LearningParams::Tree);
  EXPECT_NEAR(bestConfidence(flat, violated), 1.0, 1e-9);  // the false positive of Fig. 2
  EXPECT_LT(bestConfidence(tree, violated), 1.0 - 1e-6);
  EXPECT_NEAR(bestConfidence(tree, violated), 2.0 / 3.0, 1e-9);
  EXPECT_NEAR(bestConfidence(tree, demonstrated), 1.0, 1e-9);
  EXPECT_NEAR(bestConfidence(flat, demonstrated), 1.0, 1e-9);
}

}  // namespace
}  // namespace asr::ism
