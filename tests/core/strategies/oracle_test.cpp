// The oracle bound of docs/strategies.md, on the test table (tests/core/asr/test_world.h).
#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>

#include "core/episode/episode.h"
#include "core/episode/run_episode.h"
#include "core/scenario/scenario_catalogue.h"
#include "core/strategies/registry.h"
#include "tests/core/asr/fake_robot.h"
#include "tests/core/asr/test_world.h"

namespace asr::testing {
namespace {

struct OracleRun {
  Scenario scenario = tableScenario();
  ism::SceneModelSet models = learnModels(scenario);
  std::shared_ptr<const IdentityCatalogue> ids =
      std::make_shared<const IdentityCatalogue>(catalogueOf(scenario, models));

  // The truth of `c`, whose detector is `robot`'s.
  GroundTruth truthOf(const Constellation& c, const FakeRobot& robot) const {
    GroundTruth truth;
    for (const PlacedObject& o : c.objects)
      truth.objects.push_back({*ids->findObject(o.type, o.id), o.X_WO});
    truth.visible_from = [&robot](const RobotConfiguration& at) { return robot.visibleFrom(at); };
    truth.detection_startup_s = 2.0;
    return truth;
  }
  RunReport run(FakeRobot& robot, const GroundTruth& truth) {
    const StrategyInputs in{ids, scenario.known(), models, asrParametersOf(scenario), {}, 1, {},
                            {}};
    const StrategyEntry& entry = findStrategy("oracle");
    const std::unique_ptr<Strategy> strategy = makeStrategy(entry, in, &truth);
    Episode episode(robot, ids, entry.budget(in));
    return runEpisode(episode, *strategy);
  }
};

TEST(Oracle, FindsEveryObjectWithAtMostOneViewEach) {
  OracleRun r;
  const Constellation& c = r.scenario.constellations.front();
  FakeRobot robot(r.scenario, c, r.ids);
  const RunReport report = r.run(robot, r.truthOf(c, robot));
  EXPECT_EQ(report.outcome, RunOutcome::AllScenesRecognized);
  EXPECT_EQ(report.found.size(), c.objects.size());
  EXPECT_LE(report.views.size(), c.objects.size());
  ASSERT_EQ(report.scenes.size(), 1u);
  EXPECT_TRUE(report.scenes[0].complete);
}

TEST(Oracle, NeverSearchesForAnAbsentObject) {
  OracleRun r;
  Constellation c = r.scenario.constellations.front();
  c.objects.pop_back();  // one object of the scene is not in the world
  FakeRobot robot(r.scenario, c, r.ids);
  const RunReport report = r.run(robot, r.truthOf(c, robot));
  // Every present object found; the scene is incomplete, so not all_scenes_recognized.
  EXPECT_EQ(report.outcome, RunOutcome::AllObjectsFound);
  EXPECT_EQ(report.found.size(), c.objects.size());
  EXPECT_FALSE(report.scenes[0].complete);
}

// Each look runs only the detectors of what it was planned to detect, and the first look is
// from the start, which faces box a.
TEST(Oracle, RunsOnlyTheDetectorsOfWhatALookIsToDetect) {
  OracleRun r;
  const Constellation& c = r.scenario.constellations.front();
  FakeRobot robot(r.scenario, c, r.ids);
  const RunReport report = r.run(robot, r.truthOf(c, robot));
  ASSERT_EQ(robot.searches.size(), report.views.size());
  std::size_t searched = 0;
  for (const auto& types : robot.searches) searched += types.size();
  EXPECT_EQ(searched, c.objects.size()) << "three boxes of three types, each searched once";
  EXPECT_EQ(report.views.front().goal.x, configurationOf(c.robot_start).x);
}

// A move that never arrives is a miss: the oracle plans again, gives each object up after
// kMaxAttempts misses and ends views_exhausted with what the start view showed.
TEST(Oracle, GivesUpWhatItCannotReach) {
  OracleRun r;
  const Constellation& c = r.scenario.constellations.front();
  FakeRobot robot(r.scenario, c, r.ids);
  robot.refuse_moves = true;
  const RunReport report = r.run(robot, r.truthOf(c, robot));
  EXPECT_EQ(report.outcome, RunOutcome::ViewsExhausted);
  EXPECT_EQ(report.found.size(), robot.visibleFrom(configurationOf(c.robot_start)).size());
  EXPECT_LT(report.found.size(), c.objects.size());
  int plans = 0;
  for (const auto& t : report.transitions) plans += t.state == "ORACLE_PLANNING";
  EXPECT_GT(plans, 1);
}

TEST(Oracle, NeedsTheTruthAndTheDetectorsRule) {
  OracleRun r;
  const StrategyInputs in{
      r.ids, r.scenario.known(), r.models, asrParametersOf(r.scenario), {}, 1, {}, {}};
  EXPECT_THROW(makeStrategy(findStrategy("oracle"), in, nullptr), std::invalid_argument);
  const GroundTruth without_rule;  // objects, but no visible_from
  EXPECT_THROW(makeStrategy(findStrategy("oracle"), in, &without_rule), std::invalid_argument);
}

}  // namespace
}  // namespace asr::testing
