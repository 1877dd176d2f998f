// Our own trees learnt from demonstrations: the C1 scene of the paper (scenarios/C1.yaml) and the
// original story_1 recordings, recognised with the recogniser (bin size 0.1 m, 30 degrees, as
// the golden runs in tests/data/libism-golden).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <random>
#include <set>

#include "core/ism/exhaustive_predictor.h"
#include "core/ism/recognizer.h"
#include "core/ism/scene_demonstration.h"
#include "core/ism/shortest_path_predictor.h"
#include "core/ism/tree_builder.h"
#include "sim/io/ism/ism_sqlite.h"
#include "sim/io/scenario/scenario_loader.h"

namespace asr::sim {
namespace {

const std::string kStory1 = ASR_TEST_DATA_DIR "/asr-recordings/story_1/story_1.sqlite";

std::set<std::string> memberNames(const ism::SceneModelSet& set, const ism::IsmTree& tree,
                                  const ism::Ism& ism) {
  std::set<std::string> names;
  for (const ism::IsmMember& m : ism.members)
    names.insert(m.isChildIsm() ? tree.isms[m.child_ism].name : set.type_names[m.object.type]);
  return names;
}

TEST(IsmLearntTreesTest, C1GivesThePapersTree) {
  const Scenario scenario = loadScenario(ASR_SOURCE_DIR "/scenarios/C1.yaml");
  ASSERT_EQ(scenario.scenes.size(), 1u);
  ism::SceneModelSet set;
  const ism::Demonstration demo = ism::demonstrationFromScenario(scenario.scenes[0], set);
  ism::addSceneModel(set, ism::learnSceneModel(demo));
  const ism::IsmTree& tree = set.scenes[0];
  ASSERT_EQ(tree.isms.size(), 3u);
  EXPECT_EQ(tree.isms[0].name, "S1");
  EXPECT_EQ(memberNames(set, tree, tree.isms[0]), (std::set<std::string>{"S1_sub0", "S1_sub1"}));
  std::set<std::set<std::string>> pairs;
  for (std::size_t i = 1; i < tree.isms.size(); ++i)
    pairs.insert(memberNames(set, tree, tree.isms[i]));
  EXPECT_EQ(pairs, (std::set<std::set<std::string>>{{"box_big_red", "box_purple"},
                                                    {"box_small_red", "box_yellow"}}));
  EXPECT_DOUBLE_EQ(tree.isms[0].expected_max_weight, 4.0);

  // The demonstrated constellation is recognised completely.
  const ism::Recognizer recognizer(set, {});
  std::vector<ism::Observation> input;
  for (const ism::Track& t : demo.tracks) input.push_back({t.type, t.instance, *t.poses[12], 1.0});
  const auto results = recognizer.recognize(input);
  ASSERT_FALSE(results.empty());
  EXPECT_NEAR(results.front().confidence, 1.0, 1e-9);
}

// S2: the box pair and the tea box; S3: three pairs (cup + plate, cereal + milk, salt +
// pepper), each an ISM, connected by two more ISMs (paper footnote 9).
TEST(IsmLearntTreesTest, C2GivesThePapersTrees) {
  const Scenario scenario = loadScenario(ASR_SOURCE_DIR "/scenarios/C2.yaml");
  ism::SceneModelSet set;
  for (const auto& scene : scenario.scenes)
    ism::addSceneModel(set, ism::learnSceneModel(ism::demonstrationFromScenario(scene, set)));
  ASSERT_EQ(set.scenes.size(), 2u);
  std::set<std::set<std::string>> s2, s3;
  for (const auto& ism : set.scenes[0].isms) s2.insert(memberNames(set, set.scenes[0], ism));
  for (const auto& ism : set.scenes[1].isms) s3.insert(memberNames(set, set.scenes[1], ism));
  EXPECT_EQ(
      s2, (std::set<std::set<std::string>>{{"cereal_box", "milk_carton"}, {"S2_sub0", "tea_box"}}));
  ASSERT_EQ(set.scenes[1].isms.size(), 5u);
  EXPECT_TRUE(s3.count({"cup", "plate"}));
  EXPECT_TRUE(s3.count({"cereal_box", "milk_carton"}));
  EXPECT_TRUE(s3.count({"salt_shaker", "pepper_mill"}));
  EXPECT_DOUBLE_EQ(set.scenes[1].isms[0].expected_max_weight, 6.0);
}

struct Story1 {
  ism::SceneModelSet models;  // one tree per recorded scene, in recording order
  std::vector<ism::Demonstration> demos;
};

const Story1& story1() {
  static const Story1 story = [] {
    Story1 s;
    s.demos = loadRecordings(kStory1, s.models.type_names, s.models.instance_ids);
    for (const ism::Demonstration& d : s.demos)
      ism::addSceneModel(s.models, ism::learnSceneModel(d));
    return s;
  }();
  return story;
}

// The models of one scene only, so that each recognition evaluates one tree.
ism::SceneModelSet only(const ism::SceneModelSet& all, int scene) {
  ism::SceneModelSet set = all;
  set.scenes = {all.scenes[scene]};
  return set;
}

// Set t of `d` without the tracks whose indices are in `removed`.
std::vector<ism::Observation> setAt(const ism::Demonstration& d, int t,
                                    const std::vector<int>& removed = {}) {
  std::vector<ism::Observation> input;
  for (int i = 0; i < static_cast<int>(d.tracks.size()); ++i)
    if (std::find(removed.begin(), removed.end(), i) == removed.end() && d.tracks[i].poses[t])
      input.push_back({d.tracks[i].type, d.tracks[i].instance, *d.tracks[i].poses[t], 1.0});
  return input;
}

// The best instance lists exactly the removed tracks' objects as missing.
void expectMissingExactly(const ism::SceneInstance& best, const ism::Demonstration& d,
                          const std::vector<int>& removed, const std::string& where) {
  ASSERT_EQ(best.missing.size(), removed.size()) << where;
  for (int r : removed) {
    const ism::ObjectKey key{d.tracks[r].type, d.tracks[r].instance};
    EXPECT_NE(std::find(best.missing.begin(), best.missing.end(), key), best.missing.end())
        << where << ": track " << r << " not listed as missing";
  }
}

ism::RecognitionParams goldenParams() {
  ism::RecognitionParams p;
  p.sensitivity = 0.1;
  p.max_angle_deviation = 30.0 * M_PI / 180.0;
  return p;
}

TEST(IsmLearntTreesTest, Story1TreesAreBinaryWithEveryObjectOnce) {
  const Story1& s = story1();
  ASSERT_EQ(s.models.scenes.size(), 4u);
  for (std::size_t i = 0; i < s.demos.size(); ++i) {
    const ism::IsmTree& tree = s.models.scenes[i];
    const std::size_t n = s.demos[i].tracks.size();
    EXPECT_EQ(tree.isms.size(), n - 1) << tree.scene_name;
    EXPECT_DOUBLE_EQ(tree.isms[0].expected_max_weight, static_cast<double>(n)) << tree.scene_name;
    std::size_t leaves = 0;
    for (const ism::Ism& ism : tree.isms) {
      EXPECT_EQ(ism.members.size(), 2u) << ism.name;
      for (const ism::IsmMember& m : ism.members) {
        leaves += !m.isChildIsm();
        EXPECT_EQ(m.vote_count, s.demos[i].length()) << ism.name;
      }
    }
    EXPECT_EQ(leaves, n) << tree.scene_name;
  }
}

TEST(IsmLearntTreesTest, Story1WholeSetsGiveConfidenceOneAndOneOrTwoMissingObjectsCostOneLeafEach) {
  const Story1& s = story1();
  for (int scene = 0; scene < static_cast<int>(s.demos.size()); ++scene) {
    const ism::Demonstration& d = s.demos[scene];
    const ism::Recognizer recognizer(only(s.models, scene), goldenParams());
    const double n = static_cast<double>(d.tracks.size());
    for (int t = 0; t < d.length(); ++t) {
      const auto full = recognizer.recognize(setAt(d, t));
      ASSERT_FALSE(full.empty());
      EXPECT_NEAR(full.front().confidence, 1.0, 1e-9) << d.scene_name << " set " << t;
      if (t % 4 != 0) continue;  // removals on every 4th set, cycling through the objects
      const int tracks = static_cast<int>(d.tracks.size());
      const int first = (t / 4) % tracks;
      const int second = (first + 1 + (t / 4) % (tracks - 1)) % tracks;  // any other track
      for (const std::vector<int>& removed :
           {std::vector<int>{first}, std::vector<int>{first, second}}) {
        const std::string where = d.scene_name + " set " + std::to_string(t) + " without " +
                                  std::to_string(removed.size()) + " tracks";
        const auto partial = recognizer.recognize(setAt(d, t, removed));
        ASSERT_FALSE(partial.empty()) << where;
        EXPECT_NEAR(partial.front().confidence, (n - static_cast<double>(removed.size())) / n, 1e-9)
            << where;
        expectMissingExactly(partial.front(), d, removed, where);
      }
    }
  }
}

bool covers(const std::vector<ism::PredictedPose>& cloud, const ism::ObjectKey& key,
            const Pose3& X_true, double distance) {
  for (const ism::PredictedPose& p : cloud)
    if (p.type == key.type && p.instance == key.instance &&
        (p.X_WO.translation() - X_true.translation()).norm() <= distance)
      return true;
  return false;
}

TEST(IsmLearntTreesTest, Story1PredictionsCoverTheRemovedObject) {
  const Story1& s = story1();
  const ism::RecognitionParams params = goldenParams();
  for (int scene = 0; scene < static_cast<int>(s.demos.size()); ++scene) {
    const ism::Demonstration& d = s.demos[scene];
    const ism::SceneModelSet models = only(s.models, scene);
    const ism::Recognizer recognizer(models, params);
    const ism::ShortestPathPredictor shortest(models, 0, {200});
    const ism::ExhaustivePredictor exhaustive(models, 0, {10000});
    for (int removed = 0; removed < static_cast<int>(d.tracks.size()); ++removed) {
      const int t = (17 * removed + 5) % d.length();
      const auto results = recognizer.recognize(setAt(d, t, {removed}));
      ASSERT_FALSE(results.empty());
      const ism::Track& track = d.tracks[removed];
      ASSERT_EQ(results.front().missing.size(), 1u);
      EXPECT_EQ(results.front().missing[0], (ism::ObjectKey{track.type, track.instance}));
      std::mt19937_64 rng(1000 + removed);
      const auto a = shortest.predict(results.front(), rng);
      const auto b = exhaustive.predict(results.front(), rng);
      EXPECT_EQ(a.size(), 200u);
      EXPECT_TRUE(covers(a, {track.type, track.instance}, *track.poses[t], params.sensitivity))
          << d.scene_name << " shortest path, without track " << removed << " at set " << t;
      EXPECT_TRUE(covers(b, {track.type, track.instance}, *track.poses[t], params.sensitivity))
          << d.scene_name << " exhaustive, without track " << removed << " at set " << t;
    }
  }
}

}  // namespace
}  // namespace asr::sim
