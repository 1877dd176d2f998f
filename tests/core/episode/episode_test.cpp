#include "core/episode/episode.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include "core/episode/run_episode.h"
#include "core/scenario/scenario_catalogue.h"
#include "tests/core/asr/fake_robot.h"
#include "tests/core/asr/test_world.h"

namespace asr::testing {
namespace {

struct EpisodeSetup {
  Scenario scenario = tableScenario();
  std::shared_ptr<const IdentityCatalogue> ids =
      std::make_shared<const IdentityCatalogue>(catalogueOf(scenario));
  FakeRobot robot{scenario, scenario.constellations.front(), ids};
  std::vector<TypeId> allTypes() const {
    std::vector<TypeId> types;
    for (int t = 0; t < ids->typeCount(); ++t) types.push_back(TypeId{t});
    return types;
  }
};

TEST(Episode, ALookFromWhereTheRobotStandsDetectsWithoutMoving) {
  EpisodeSetup e;
  Episode episode(e.robot, e.ids, Budget{});
  const RobotConfiguration start = episode.configuration();
  const LookResult* look = episode.look({std::nullopt, e.allTypes()});
  ASSERT_NE(look, nullptr);
  EXPECT_TRUE(look->detected);
  EXPECT_EQ(look->move.distance_m, 0.0);
  EXPECT_EQ(look->reached.x, start.x);
  EXPECT_FALSE(look->detection.detections.empty());  // the start faces the table
  EXPECT_GT(look->time_after_detection_s, look->time_after_move_s);
  EXPECT_EQ(look->time_after_detection_s, episode.time());
  EXPECT_EQ(episode.views(), 1);
  EXPECT_EQ(episode.worldModel().size(), look->detection.detections.size());
  EXPECT_FALSE(episode.ended());
}

TEST(Episode, ALookWithAGoalDrivesThereAndRecordsIt) {
  EpisodeSetup e;
  Episode episode(e.robot, e.ids, Budget{});
  RobotConfiguration goal = episode.configuration();
  goal.x += 0.5;
  const LookResult* look = episode.look({goal, e.allTypes()});
  ASSERT_NE(look, nullptr);
  EXPECT_NEAR(look->move.distance_m, 0.5, 1e-9);
  EXPECT_NEAR(episode.distance(), 0.5, 1e-9);
  EXPECT_GT(look->time_after_move_s, 0.0);
  EXPECT_NEAR(look->reached.x, goal.x, 1e-9);
  ASSERT_EQ(episode.looks().size(), 1u);
  EXPECT_EQ(episode.lastLook(), &episode.looks().back());
}

TEST(Episode, ThePathIsTheStartThenEveryMovesTraceEndingWhereTheRobotStands) {
  EpisodeSetup e;
  e.robot.trace_spacing_m = 0.1;
  Episode episode(e.robot, e.ids, Budget{});
  const RobotConfiguration start = episode.configuration();
  ASSERT_EQ(episode.path().size(), 1u);
  EXPECT_EQ(episode.path()[0], Eigen::Vector2d(start.x, start.y));
  RobotConfiguration goal = start;
  goal.x += 0.5;
  const LookResult* first = episode.look({goal, e.allTypes()});
  ASSERT_NE(first, nullptr);
  ASSERT_EQ(episode.path().size(), 6u);  // the start and five points of the trace
  EXPECT_EQ(first->path_end, 6u);
  EXPECT_NEAR((episode.path()[1] - episode.path()[0]).norm(), 0.1, 1e-9);
  EXPECT_EQ(episode.path().back(), Eigen::Vector2d(goal.x, goal.y));
  episode.look({std::nullopt, e.allTypes()});  // no move: nothing driven
  EXPECT_EQ(episode.looks().back().path_end, 6u);

  episode.stop(Answer{});
  const RunReport report = reportOf(episode, {}, 0);
  EXPECT_EQ(report.path_W, episode.path());
  ASSERT_EQ(report.views.size(), 2u);
  EXPECT_EQ(report.views[0].path_end, 6u);
  EXPECT_EQ(report.views[1].path_end, 6u);
}

TEST(Episode, ARobotWithoutATraceStillEndsThePathWhereItStands) {
  EpisodeSetup e;
  Episode episode(e.robot, e.ids, Budget{});
  RobotConfiguration goal = episode.configuration();
  goal.y -= 0.3;
  ASSERT_NE(episode.look({goal, e.allTypes()}), nullptr);
  ASSERT_EQ(episode.path().size(), 2u);
  EXPECT_EQ(episode.path().back(), Eigen::Vector2d(goal.x, goal.y));
}

TEST(Episode, AFailedMoveDetectsNothingAndUsesNoView) {
  EpisodeSetup e;
  e.robot.refuse_moves = true;
  Episode episode(e.robot, e.ids, Budget{});
  RobotConfiguration goal = episode.configuration();
  goal.x += 0.5;
  const LookResult* look = episode.look({goal, e.allTypes()});
  ASSERT_NE(look, nullptr);
  EXPECT_FALSE(look->detected);
  EXPECT_TRUE(look->detection.detections.empty());
  EXPECT_EQ(episode.views(), 0);
  EXPECT_TRUE(e.robot.searches.empty());
  EXPECT_EQ(episode.path().size(), 1u);  // the robot did not move
}

TEST(Episode, TheBudgetEndsItInsteadOfALook) {
  EpisodeSetup e;
  Episode episode(e.robot, e.ids, Budget{1, 3600});
  ASSERT_NE(episode.look({std::nullopt, e.allTypes()}), nullptr);
  EXPECT_EQ(episode.look({std::nullopt, e.allTypes()}), nullptr);
  EXPECT_EQ(episode.outcome(), RunOutcome::ViewLimit);
  EXPECT_EQ(e.robot.searches.size(), 1u);  // the second look never reached the robot
  EXPECT_THROW(episode.look({std::nullopt, e.allTypes()}), std::logic_error);
  episode.setAnswer(Answer{});
  EXPECT_TRUE(episode.answer().has_value());
}

TEST(Episode, TheTimeLimitEndsIt) {
  EpisodeSetup e;
  Episode episode(e.robot, e.ids, Budget{50, 1e-3});
  ASSERT_NE(episode.look({std::nullopt, e.allTypes()}), nullptr);  // at time 0
  EXPECT_EQ(episode.look({std::nullopt, e.allTypes()}), nullptr);
  EXPECT_EQ(episode.outcome(), RunOutcome::TimeLimit);
}

TEST(Episode, RejectsBadLooksAndBudgetsWithoutTouchingTheRobot) {
  EpisodeSetup e;
  EXPECT_THROW(Episode(e.robot, e.ids, Budget{0, 10}), std::invalid_argument);
  EXPECT_THROW(Episode(e.robot, e.ids, Budget{5, 0}), std::invalid_argument);
  EXPECT_THROW(Episode(e.robot, nullptr, Budget{}), std::invalid_argument);
  Episode episode(e.robot, e.ids, Budget{});
  EXPECT_THROW(episode.look({std::nullopt, {TypeId{e.ids->typeCount()}}}), std::invalid_argument);
  EXPECT_THROW(episode.look({std::nullopt, {TypeId{-1}}}), std::invalid_argument);
  RobotConfiguration nan = episode.configuration();
  nan.pan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(episode.look({nan, e.allTypes()}), std::invalid_argument);
  EXPECT_TRUE(e.robot.searches.empty());
  EXPECT_TRUE(episode.looks().empty());
  EXPECT_THROW(episode.setAnswer(Answer{}), std::logic_error);  // not ended yet
}

TEST(Episode, StopEndsItWithTheAnswer) {
  EpisodeSetup e;
  Episode episode(e.robot, e.ids, Budget{});
  Answer answer;
  answer.reason = RunOutcome::SurfacesCovered;
  episode.stop(answer);
  EXPECT_EQ(episode.outcome(), RunOutcome::SurfacesCovered);
  EXPECT_THROW(episode.stop(answer), std::logic_error);
  EXPECT_THROW(episode.look({std::nullopt, e.allTypes()}), std::logic_error);
}

// No outcome claims more than its answer holds: all_scenes_recognized with an incomplete scene is
// a strategy's bug, and everythingFoundOutcome tells the two ends of a search that found
// everything apart.
TEST(Episode, AllScenesRecognizedNeedsEverySceneComplete) {
  EpisodeSetup e;
  Episode episode(e.robot, e.ids, Budget{});
  Answer answer;
  answer.reason = RunOutcome::AllScenesRecognized;
  answer.scenes = {{"a", 0.9, true, std::nullopt, true, std::nullopt},
                   {"b", 0.5, false, std::nullopt, true, std::nullopt}};
  EXPECT_THROW(episode.stop(answer), std::logic_error);
  EXPECT_FALSE(episode.ended());
  answer.scenes[1].complete = true;
  episode.stop(answer);
  EXPECT_EQ(episode.outcome(), RunOutcome::AllScenesRecognized);
}

TEST(Episode, EverythingFoundIsAllScenesRecognizedOnlyAtTheRequiredConfidence) {
  std::vector<SceneAnswer> scenes{{"a", 0.9, true, std::nullopt, true, std::nullopt},
                                  {"b", 0.9, true, std::nullopt, true, std::nullopt}};
  EXPECT_EQ(everythingFoundOutcome(scenes, 0.85), RunOutcome::AllScenesRecognized);
  scenes[1].confidence = 0.8;  // complete, but below the required confidence
  EXPECT_EQ(everythingFoundOutcome(scenes, 0.85), RunOutcome::AllObjectsFound);
  scenes[1] = {"b", 0.95, false, std::nullopt, true, std::nullopt};  // confident but incomplete
  EXPECT_EQ(everythingFoundOutcome(scenes, 0.85), RunOutcome::AllObjectsFound);
  EXPECT_STREQ(outcomeName(RunOutcome::AllObjectsFound), "all_objects_found");
}

// Looks from where it stands until the episode stops it, then answers with the world model.
class LookForever : public Strategy {
 public:
  Action next(const Episode& episode) override {
    seen_ = &episode;
    return Action::lookAt({std::nullopt, {TypeId{0}}});
  }
  Answer answerSoFar() const override {
    Answer a;
    for (const ObjectEstimate& e : seen_->worldModel()) a.found.push_back(e.estimate);
    a.scenes.push_back({"breakfast", 0.25, false, 0.5, true, std::nullopt});
    return a;
  }

 private:
  const Episode* seen_ = nullptr;
};

TEST(RunEpisode, ABudgetEndsAStrategyThatNeverStopsWithItsAnswerSoFar) {
  EpisodeSetup e;
  Episode episode(e.robot, e.ids, Budget{3, 3600});
  LookForever strategy;
  const RunReport report = runEpisode(episode, strategy);
  EXPECT_EQ(report.outcome, RunOutcome::ViewLimit);
  EXPECT_EQ(report.views.size(), 3u);
  EXPECT_EQ(report.found.size(), episode.worldModel().size());
  ASSERT_EQ(report.scenes.size(), 1u);
  EXPECT_EQ(report.scenes[0].presence, 0.5);
  EXPECT_EQ(report.sim_time_s, episode.time());
  EXPECT_TRUE(report.transitions.empty());  // it logs no states
}

}  // namespace
}  // namespace asr::testing
