#include "core/evaluation/scene_presence.h"

#include <gtest/gtest.h>

#include <limits>

namespace asr::evaluation {
namespace {

SceneResult scene(const std::string& name, double confidence, bool complete,
                  std::optional<double> presence = std::nullopt) {
  return {name, confidence, complete, presence, true, std::nullopt};
}

TEST(ScenePresence, TakesTheStrategysBeliefElseTheHardAnswer) {
  const auto p = scenePresences({scene("a", 0.9, true), scene("b", 0.7, true),
                                 scene("c", 1.0, false), scene("d", 0.0, false, 0.8)},
                                {"a", "c"}, 0.8);
  ASSERT_EQ(p.size(), 4u);
  EXPECT_EQ(p[0].predicted, 1.0);  // complete at >= 0.8
  EXPECT_FALSE(p[0].from_strategy);
  EXPECT_EQ(p[1].predicted, 0.0);  // complete but below the required confidence
  EXPECT_EQ(p[2].predicted, 0.0);  // incomplete
  EXPECT_EQ(p[3].predicted, 0.8);
  EXPECT_TRUE(p[3].from_strategy);
  EXPECT_TRUE(p[0].present);
  EXPECT_FALSE(p[1].present);
  EXPECT_TRUE(p[2].present);
  EXPECT_FALSE(p[3].present);
  EXPECT_TRUE(p[0].right());
  EXPECT_TRUE(p[1].right());
  EXPECT_FALSE(p[2].right());
  EXPECT_TRUE(p[3].decidedPresent());
  EXPECT_FALSE(p[3].right());
}

TEST(ScenePresence, DecidesPresentFromOneHalfUp) {
  const auto p = scenePresences({scene("a", 0, false, 0.5), scene("b", 0, false, 0.49)}, {}, 0.8);
  EXPECT_TRUE(p[0].decidedPresent());
  EXPECT_FALSE(p[1].decidedPresent());
}

// (1 - 0.8)^2 = 0.04, (0.3 - 0)^2 = 0.09, (0 - 1)^2 = 1: mean 1.13 / 3.
TEST(ScenePresence, BrierScoreIsTheMeanSquaredError) {
  const auto p =
      scenePresences({scene("a", 0, false, 0.8), scene("b", 0, false, 0.3), scene("c", 0, false)},
                     {"a", "c"}, 0.8);
  EXPECT_NEAR(*brierScore(p), 1.13 / 3, 1e-12);
  EXPECT_FALSE(brierScore({}));
}

TEST(ScenePresence, RefusesABeliefOutsideTheUnitInterval) {
  EXPECT_THROW(scenePresences({scene("a", 0, false, 1.2)}, {}, 0.8), std::invalid_argument);
  EXPECT_THROW(
      scenePresences({scene("a", 0, false, std::numeric_limits<double>::quiet_NaN())}, {}, 0.8),
      std::invalid_argument);
}

}  // namespace
}  // namespace asr::evaluation
