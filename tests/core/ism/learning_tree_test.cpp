// Tree building with the direction relation heuristic (docs/original-system.md, ISM tree building)
// and the paper's Fig. 2 case: a flat ISM misses a violated relation between two non-reference
// objects, a tree of ISMs detects it (Sec. IV-B).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <tuple>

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

std::vector<ObjectKey> keysOf(const std::vector<Observation>& objects) {
  std::vector<ObjectKey> keys;
  for (const Observation& o : objects) keys.push_back({o.type, o.instance});
  std::sort(keys.begin(), keys.end(), [](const ObjectKey& a, const ObjectKey& b) {
    return std::tie(a.type, a.instance) < std::tie(b.type, b.instance);
  });
  return keys;
}

// The whole constellation moved by 5 m and turned by 90 degrees about z: the learnt two-level
// tree finds the same best instance (confidence, matched and missing objects), its reference
// pose moved with the input.
TEST(LearningTreeTest, RecognitionWithALearntTreeIsInvariantToMovingAndTurningTheInput) {
  const Demonstration demo = twoPairs();
  SceneModelSet models;
  models.type_names = {"a", "b", "c", "d"};
  models.instance_ids = {"0"};
  addSceneModel(models, learnSceneModel(demo));
  ASSERT_EQ(models.scenes[0].max_height, 1);
  const Pose3 X_VW = makePlanarPose(5.0, 0.0, std::numbers::pi / 2);
  for (const RaterType rater : {RaterType::Simple, RaterType::Apo}) {
    RecognitionParams params;
    params.rater = rater;
    const Recognizer recognizer(models, params);
    for (int t : {0, 7, 13}) {
      for (int drop = -1; drop < 4; ++drop) {
        std::vector<Observation> input, moved;
        for (int i = 0; i < 4; ++i) {
          if (i == drop) continue;
          input.push_back({i, 0, *demo.tracks[i].poses[t], 1.0});
          moved.push_back({i, 0, X_VW * *demo.tracks[i].poses[t], 1.0});
        }
        const std::string where = "set " + std::to_string(t) + " drop " + std::to_string(drop);
        const auto a = recognizer.recognize(input);
        const auto b = recognizer.recognize(moved);
        ASSERT_FALSE(a.empty()) << where;
        ASSERT_FALSE(b.empty()) << where;
        EXPECT_NEAR(a.front().confidence, drop < 0 ? 1.0 : 0.75, 1e-9) << where;
        EXPECT_NEAR(a.front().confidence, b.front().confidence, 1e-9) << where;
        EXPECT_EQ(keysOf(a.front().matched), keysOf(b.front().matched)) << where;
        EXPECT_EQ(a.front().missing, b.front().missing) << where;
        const Pose3 expected = X_VW * a.front().X_WF;
        EXPECT_LT((expected.translation() - b.front().X_WF.translation()).norm(), 1e-6) << where;
        EXPECT_LT((expected.linear() - b.front().X_WF.linear()).norm(), 1e-6) << where;
      }
    }
  }
}

// Two scenes loaded at once, both in the input (the breakfast 3 m away): each is found whole,
// each instance holds only its own scene's objects, and the results are sorted by confidence.
TEST(LearningTreeTest, SeveralScenesAreRecognisedInOneCall) {
  SceneModelSet models;
  models.type_names = {"a", "b", "c", "d", "cup", "plate", "box"};
  models.instance_ids = {"0"};
  const int pairs = addSceneModel(models, learnSceneModel(twoPairs()));
  Demonstration meal = breakfast();
  for (Track& tr : meal.tracks) tr.type += 4;
  const int breakfast_scene = addSceneModel(models, learnSceneModel(meal));
  const Recognizer recognizer(models, RecognitionParams{});

  const Pose3 X_shift = makePlanarPose(3.0, 0.0, 0.0);
  std::vector<Observation> input;
  for (const Track& tr : twoPairs().tracks) input.push_back({tr.type, 0, *tr.poses[3], 1.0});
  for (const Track& tr : meal.tracks) input.push_back({tr.type, 0, X_shift * *tr.poses[5], 1.0});
  // without the plate, the breakfast scene is partial
  std::vector<Observation> partial = input;
  partial.erase(partial.begin() + 5);

  for (const auto* objects : {&input, &partial}) {
    const auto results = recognizer.recognize(*objects);
    const SceneInstance* best[2] = {nullptr, nullptr};
    for (std::size_t i = 0; i < results.size(); ++i) {
      if (i > 0) {
        EXPECT_GE(results[i - 1].confidence, results[i].confidence);
      }
      const int scene = results[i].scene;
      ASSERT_TRUE(scene == pairs || scene == breakfast_scene);
      for (const Observation& o : results[i].matched)
        EXPECT_EQ(o.type < 4, scene == pairs) << "type " << o.type << " in scene " << scene;
      if (!best[scene]) best[scene] = &results[i];
    }
    ASSERT_NE(best[pairs], nullptr);
    ASSERT_NE(best[breakfast_scene], nullptr);
    EXPECT_NEAR(best[pairs]->confidence, 1.0, 1e-9);
    if (objects == &input) {
      EXPECT_NEAR(best[breakfast_scene]->confidence, 1.0, 1e-9);
    } else {
      EXPECT_NEAR(best[breakfast_scene]->confidence, 2.0 / 3.0, 1e-9);
      EXPECT_EQ(best[breakfast_scene]->missing, (std::vector<ObjectKey>{{5, 0}}));
    }
  }
}

}  // namespace
}  // namespace asr::ism
