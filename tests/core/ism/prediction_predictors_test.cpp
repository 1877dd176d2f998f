// Pose prediction with a tree of ISMs (paper Sec. IV-C; docs/original-system.md, Pose prediction):
// ShortestPath and the exhaustive predictor on a learnt two-pair scene.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "core/ism/exhaustive_predictor.h"
#include "core/ism/recognizer.h"
#include "core/ism/shortest_path_predictor.h"
#include "core/ism/tree_builder.h"

namespace asr::ism {
namespace {

constexpr int kSteps = 20;

Pose3 at(double x, double y, double yaw) { return makePlanarPose(x, y, yaw, 0.8); }

// Objects 0, 1 still; objects 2, 3 circling at 1 m, 3 wobbling by 1 cm around its place beside 2
// (so that every relative pose of 2 and 3 differs). Learnt as root(sub0(0, 1), sub1(2, 3)).
Demonstration demonstration() {
  Demonstration demo;
  demo.scene_name = "pairs";
  demo.tracks.resize(4);
  for (int i = 0; i < 4; ++i) demo.tracks[i] = Track{i, 0, {}};
  for (int t = 0; t < kSteps; ++t) {
    const double phi = 2 * M_PI * t / kSteps;
    const double c = std::cos(phi), s = std::sin(phi);
    demo.tracks[0].poses.push_back(at(0, 0, 0.3));
    demo.tracks[1].poses.push_back(at(0.2, 0, -0.4));
    demo.tracks[2].poses.push_back(at(c, s, 1.0));
    demo.tracks[3].poses.push_back(
        at(c + 0.01 * std::cos(3 * phi), s + 0.3 + 0.01 * std::sin(3 * phi), 2.0 + 0.02 * s));
  }
  return demo;
}

class PredictionTest : public ::testing::Test {
 protected:
  void SetUp() override {
    models_.type_names = {"a", "b", "c", "d"};
    models_.instance_ids = {"0"};
    addSceneModel(models_, learnSceneModel(demo_));
    const IsmTree& tree = models_.scenes[0];
    ASSERT_EQ(tree.isms.size(), 3u);
    // sub1 relates objects 2 and 3; `moving_` is its non-reference member.
    const Ism& sub1 = tree.isms[tree.isms[0].members[1].child_ism];
    sub1_ = &sub1;
    moving_member_ = 1 - sub1.reference_member;
    moving_ = sub1.members[moving_member_].object.type;
    others_ = {{0, 0}, {1, 0}, {5 - moving_, 0}};
  }

  std::vector<Observation> setWithout(int t, int removed) const {
    std::vector<Observation> set;
    for (const Track& track : demo_.tracks)
      if (track.type != removed) set.push_back({track.type, 0, *track.poses[t], 1.0});
    return set;
  }

  SceneInstance recognise(const std::vector<Observation>& input) const {
    const Recognizer recognizer(models_, params_);
    const auto results = recognizer.recognize(input);
    EXPECT_FALSE(results.empty());
    return results.front();
  }

  // Whether some predicted pose of `type` is within the recognition tolerances of X_true.
  bool covers(const std::vector<PredictedPose>& cloud, int type, const Pose3& X_true) const {
    for (const PredictedPose& p : cloud) {
      if (p.type != type) continue;
      const double d = (p.X_WO.translation() - X_true.translation()).norm();
      const double angle = Eigen::AngleAxisd(p.X_WO.linear().transpose() * X_true.linear()).angle();
      if (d <= params_.sensitivity && angle <= params_.max_angle_deviation) return true;
    }
    return false;
  }

  Demonstration demo_ = demonstration();
  SceneModelSet models_;
  RecognitionParams params_;
  const Ism* sub1_ = nullptr;
  int moving_member_ = -1;
  int moving_ = -1;                // type of sub1's non-reference object (2 or 3)
  std::vector<ObjectKey> others_;  // every object but that one
};

TEST_F(PredictionTest, ShortestPathsAreShortestAndPredictOnlyMissingObjects) {
  const ShortestPathPredictor predictor(models_, 0, {50});
  ASSERT_EQ(predictor.paths().size(), 4u);
  for (const PredictionPath& path : predictor.paths()) EXPECT_EQ(path.edges.size(), 2u);

  std::mt19937_64 rng(1);
  const auto cloud = predictor.predict(Pose3::Identity(), {{0, 0}, {2, 0}}, rng);
  ASSERT_EQ(cloud.size(), 100u);
  for (std::size_t i = 0; i < cloud.size(); ++i) EXPECT_EQ(cloud[i].type, i < 50 ? 1 : 3);
  EXPECT_TRUE(predictor.predict(Pose3::Identity(), {{0, 0}, {1, 0}, {2, 0}, {3, 0}}, rng).empty());
}

TEST_F(PredictionTest, PredictedPosesChainTheBackProjections) {
  // One pose per edge combination: poseAlong equals backProject applied level by level.
  const ExhaustivePredictor predictor(models_, 0, {});
  const IsmTree& tree = models_.scenes[0];
  const Pose3 X_WF = at(1.0, -2.0, 0.7);
  const Ism& root = tree.isms[0];
  const Vote& v_root = root.votes[root.members[1].vote_begin + 7];
  const Vote& v_sub = sub1_->votes[sub1_->members[moving_member_].vote_begin + 3];
  const Pose3 expected = backProject(backProject(X_WF, v_root), v_sub);
  std::mt19937_64 rng(1);
  const auto cloud = predictor.predict(X_WF, others_, rng);
  ASSERT_EQ(cloud.size(), static_cast<std::size_t>(kSteps * kSteps));
  const Pose3& got = cloud[7 * kSteps + 3].X_WO;  // last edge fastest
  EXPECT_LT((got.translation() - expected.translation()).norm(), 1e-12);
  EXPECT_TRUE(got.linear().isApprox(expected.linear(), 1e-12));
}

TEST_F(PredictionTest, TrueMissingPoseIsCoveredByBothPredictors) {
  for (int removed = 0; removed < 4; ++removed)
    for (int t = 0; t < kSteps; t += 3) {
      const SceneInstance instance = recognise(setWithout(t, removed));
      EXPECT_NEAR(instance.confidence, 0.75, 1e-9);
      const Pose3& X_true = *demo_.tracks[removed].poses[t];
      std::mt19937_64 rng(42 + t);
      const auto shortest = ShortestPathPredictor(models_, 0, {200}).predict(instance, rng);
      EXPECT_EQ(shortest.size(), 200u);
      EXPECT_TRUE(covers(shortest, removed, X_true))
          << "shortest path, object " << removed << ", t " << t;
      const auto exhaustive = ExhaustivePredictor(models_, 0, {}).predict(instance, rng);
      EXPECT_TRUE(covers(exhaustive, removed, X_true))
          << "exhaustive, object " << removed << ", t " << t;
    }
}

TEST_F(PredictionTest, SameSeedSameCloudOtherSeedOtherCloud) {
  const ShortestPathPredictor predictor(models_, 0, {200});
  const SceneInstance instance = recognise(setWithout(5, moving_));
  std::mt19937_64 a(7), b(7), c(8);
  const auto ca = predictor.predict(instance, a);
  const auto cb = predictor.predict(instance, b);
  const auto cc = predictor.predict(instance, c);
  ASSERT_EQ(ca.size(), cb.size());
  ASSERT_EQ(ca.size(), cc.size());
  bool all_equal = true, any_different = false;
  for (std::size_t i = 0; i < ca.size(); ++i) {
    all_equal = all_equal && ca[i].X_WO.matrix() == cb[i].X_WO.matrix();
    any_different = any_different || ca[i].X_WO.matrix() != cc[i].X_WO.matrix();
  }
  EXPECT_TRUE(all_equal);
  EXPECT_TRUE(any_different);
}

std::set<std::vector<double>> distinctPositions(const std::vector<PredictedPose>& cloud) {
  std::set<std::vector<double>> out;
  for (const PredictedPose& p : cloud)
    out.insert({p.X_WO.translation().x(), p.X_WO.translation().y(), p.X_WO.translation().z()});
  return out;
}

TEST_F(PredictionTest, ExhaustiveCountsAndCap) {
  const ExhaustivePredictor uncapped(models_, 0, {});
  // sub1's non-reference object: 20 x 20 combinations; its reference's self-votes count once,
  // 20 x 1 (leaves in the order 0, 1, 2, 3).
  EXPECT_EQ(uncapped.combinationCount(moving_), 400.0);
  EXPECT_EQ(uncapped.combinationCount(5 - moving_), 20.0);
  std::mt19937_64 rng(3);
  const auto all = uncapped.predict(Pose3::Identity(), others_, rng);
  EXPECT_EQ(all.size(), 400u);
  EXPECT_EQ(distinctPositions(all).size(), 400u);

  for (const int cap : {50, 150}) {  // far above the cap (rejection) and near it (shuffle)
    const ExhaustivePredictor capped(models_, 0, {cap});
    std::mt19937_64 r1(5), r2(5), r3(6);
    const auto c1 = capped.predict(Pose3::Identity(), others_, r1);
    const auto c2 = capped.predict(Pose3::Identity(), others_, r2);
    const auto c3 = capped.predict(Pose3::Identity(), others_, r3);
    ASSERT_EQ(c1.size(), static_cast<std::size_t>(cap));
    EXPECT_EQ(distinctPositions(c1).size(), static_cast<std::size_t>(cap));  // no repeats
    EXPECT_EQ(distinctPositions(c1), distinctPositions(c2));
    EXPECT_NE(distinctPositions(c1), distinctPositions(c3));
    // Every sampled pose is one of the exhaustive ones.
    const auto everything = distinctPositions(all);
    for (const auto& p : distinctPositions(c1)) EXPECT_TRUE(everything.count(p));
  }
}

TEST_F(PredictionTest, InvalidArgumentsAreRejected) {
  EXPECT_THROW(ShortestPathPredictor(models_, 1, {}), std::invalid_argument);
  EXPECT_THROW(ShortestPathPredictor(models_, 0, {0}), std::invalid_argument);
  EXPECT_THROW(ExhaustivePredictor(models_, 0, {0}), std::invalid_argument);
  SceneInstance other;
  other.scene = 3;
  std::mt19937_64 rng(1);
  EXPECT_THROW(ShortestPathPredictor(models_, 0, {}).predict(other, rng), std::invalid_argument);
}

TEST_F(PredictionTest, OriginalPoseCount) {
  // Every ISM's lexicographically first member has 20 votes: ceil(0.05 * 20 * 1) = 1.
  EXPECT_EQ(originalPoseCount(models_, 1.0, 1.0), 20);
  EXPECT_EQ(originalPoseCount(models_, 0.05, 1.0), 1);
  EXPECT_EQ(originalPoseCount(models_, 0.5, 1.5), 15);
  EXPECT_THROW(originalPoseCount(models_, 0.0, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace asr::ism
