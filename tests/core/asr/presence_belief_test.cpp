// The presence belief's Bayes updates against hand-computed values (docs/asr-loop.md,
// "Presence and absence").
#include "core/asr/presence_belief.h"

#include <gtest/gtest.h>

#include "core/asr/scene_place_prior.h"

namespace asr {
namespace {

constexpr TypeId kT0{0}, kT1{1}, kT2{2}, kT9{9};

// Scene A: objects 0 (type 0) and 1 (type 1), its own, standing on samples 0 and 1 with equal
// prior. Scene B: object 2 (type 2), its own, and object 5 (type 1) shared with scene C.
// Scene C: object 5 and object 6 (type 9).
PresenceBelief threeScenes() {
  SceneEvidenceModel a{{ObjectId{0}, ObjectId{1}}, {kT0, kT1}, {0.5, 0.5, 0, 0}};
  SceneEvidenceModel b{{ObjectId{2}, ObjectId{5}}, {kT2, kT1}, {0, 0, 0.5, 0.5}};
  SceneEvidenceModel c{{ObjectId{5}, ObjectId{6}}, {kT1, kT9}, {0.25, 0.25, 0.25, 0.25}};
  return PresenceBelief({a, b, c}, 4, {0.5, 0.3, 0.1});
}

TEST(PresenceBelief, StartsAtThePrior) {
  const PresenceBelief belief = threeScenes();
  for (int s = 0; s < 3; ++s) EXPECT_DOUBLE_EQ(belief.presence(s), 0.5);
  EXPECT_FALSE(belief.decided(0, 0.05));
}

TEST(PresenceBelief, LooksThatMissLowerThePresenceByBayesRule) {
  PresenceBelief belief = threeScenes();
  belief.look({0}, {kT0});
  // q = 0.5 * 0.3 + 0.5 * 1 = 0.65; P = 0.5 q / (0.5 q + 0.5) = 0.65 / 1.65.
  EXPECT_NEAR(belief.presence(0), 0.65 / 1.65, 1e-12);
  belief.look({0, 1}, {kT1});
  // q = 0.5 * 0.09 + 0.5 * 0.3 = 0.195.
  EXPECT_NEAR(belief.presence(0), 0.195 / 1.195, 1e-12);
  EXPECT_NEAR(belief.unexplained(0, 0), 0.045, 1e-12);
  // Scene C was searched too (type 1 of its object 5) at samples 0 and 1: q = 0.25 (0.3 + 0.3)
  // + 0.5.
  EXPECT_NEAR(belief.presence(2), 0.65 / 1.65, 1e-12);
  // Scene B's object 5 has type 1 as well: the same look held none of its samples.
  EXPECT_DOUBLE_EQ(belief.presence(1), 0.5);
}

TEST(PresenceBelief, LooksForOtherTypesSayNothing) {
  PresenceBelief belief = threeScenes();
  belief.look({0, 1, 2, 3}, {kT9});
  EXPECT_DOUBLE_EQ(belief.presence(0), 0.5);
  EXPECT_DOUBLE_EQ(belief.presence(1), 0.5);
  EXPECT_NEAR(belief.presence(2), 0.3 / 1.3, 1e-12);  // q = 0.3 on every sample
}

TEST(PresenceBelief, AnObjectOfItsOwnFoundMakesAScenePresent) {
  PresenceBelief belief = threeScenes();
  belief.look({0, 1}, {kT0, kT1});
  belief.update({ObjectId{0}}, {{false, {ObjectId{0}}}, {}, {}});
  EXPECT_DOUBLE_EQ(belief.presence(0), 1.0);
  EXPECT_FALSE(belief.decided(0, 0.05));  // present, but not recognised: not decided
  EXPECT_EQ(belief.missing(0), std::vector<ObjectId>{ObjectId{1}});
  EXPECT_DOUBLE_EQ(belief.unexplained(0, 1), 0.0);
}

TEST(PresenceBelief, ASharedObjectOutsideTheInstanceCountsAgainstTheScene) {
  PresenceBelief belief = threeScenes();
  // Object 5 found; scene B's best instance matched it, scene C's did not.
  belief.update({ObjectId{5}}, {{}, {false, {ObjectId{5}}}, {false, {}}});
  EXPECT_DOUBLE_EQ(belief.presence(1), 0.5);
  // L1 = 0.1 * q, q = 1: P = 0.05 / (0.05 + 0.5).
  EXPECT_NEAR(belief.presence(2), 0.05 / 0.55, 1e-12);
  EXPECT_TRUE(belief.decided(2, 0.1));
  EXPECT_FALSE(belief.decided(2, 0.05));
  // A look for type 1 now searches no missing object of B or C (object 5 is found).
  belief.look({2, 3}, {kT1});
  EXPECT_DOUBLE_EQ(belief.presence(1), 0.5);
}

TEST(PresenceBelief, ARecognisedSceneIsDecidedPresent) {
  PresenceBelief belief = threeScenes();
  belief.update({ObjectId{0}, ObjectId{1}}, {{true, {ObjectId{0}, ObjectId{1}}}, {}, {}});
  EXPECT_TRUE(belief.recognised(0));
  EXPECT_TRUE(belief.decided(0, 1e-9));
  EXPECT_DOUBLE_EQ(belief.presence(0), 1.0);
}

TEST(PresenceBelief, AWorldWithoutSamplesNeverRulesAScenesOut) {
  PresenceBelief belief({{{ObjectId{0}}, {kT0}, {}}}, 0, {0.5, 0.3, 0.1});
  belief.look({}, {kT0});
  EXPECT_DOUBLE_EQ(belief.presence(0), 0.5);
}

TEST(PresenceBelief, RejectsBadSettingsAndSamples) {
  EXPECT_THROW(PresenceBelief({}, 0, {1.0, 0.3, 0.1}), std::invalid_argument);
  EXPECT_THROW(PresenceBelief({}, 0, {0.5, 1.5, 0.1}), std::invalid_argument);
  EXPECT_THROW(PresenceBelief({{{ObjectId{0}}, {kT0}, {1.0}}}, 2, {}), std::invalid_argument);
  PresenceBelief belief = threeScenes();
  EXPECT_THROW(belief.look({4}, {kT0}), std::out_of_range);
}

TEST(ScenePlacePrior, MixesTheDemonstratedPlacesWithAUniformPrior) {
  const std::vector<Eigen::Vector3d> samples{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  // Two positions at sample 0, one half-way between samples 1 and 2, one far from every sample.
  const std::vector<Eigen::Vector3d> shown{{0, 0, 0}, {0.1, 0, 0}, {1.5, 0, 0}, {10, 0, 0}};
  const std::vector<double> prior = scenePlacePrior(samples, shown, 0.6, 0.8);
  ASSERT_EQ(prior.size(), 3U);
  // D = (2/3, 1/6, 1/6) over the 3 positions near samples.
  EXPECT_NEAR(prior[0], 0.2 / 3 + 0.8 * 2.0 / 3, 1e-12);
  EXPECT_NEAR(prior[1], 0.2 / 3 + 0.8 / 6, 1e-12);
  EXPECT_NEAR(prior[2], 0.2 / 3 + 0.8 / 6, 1e-12);
}

TEST(ScenePlacePrior, IsUniformWhenNoDemonstratedPositionIsNearASample) {
  const std::vector<double> prior = scenePlacePrior({{0, 0, 0}, {1, 0, 0}}, {{5, 5, 5}}, 0.3, 0.9);
  EXPECT_DOUBLE_EQ(prior[0], 0.5);
  EXPECT_DOUBLE_EQ(prior[1], 0.5);
  EXPECT_TRUE(scenePlacePrior({}, {{0, 0, 0}}, 0.3, 0.9).empty());
  EXPECT_THROW(scenePlacePrior({}, {}, 0, 0.5), std::invalid_argument);
  EXPECT_THROW(scenePlacePrior({}, {}, 0.3, 1.5), std::invalid_argument);
}

}  // namespace
}  // namespace asr
