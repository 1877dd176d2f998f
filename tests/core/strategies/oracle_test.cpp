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

  GroundTruth truthOf(const Constellation& c) const {
    GroundTruth truth;
    for (const PlacedObject& o : c.objects)
      truth.objects.push_back({*ids->findObject(o.type, o.id), o.X_WO});
    return truth;
  }
  RunReport run(FakeRobot& robot, const GroundTruth& truth) {
    const StrategyInputs in{ids, scenario.known(), models, asrParametersOf(scenario), {}, 1, {}};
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
  const RunReport report = r.run(robot, r.truthOf(c));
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
  const RunReport report = r.run(robot, r.truthOf(c));
  EXPECT_EQ(report.outcome, RunOutcome::AllScenesRecognized);  // every present object found
  EXPECT_EQ(report.found.size(), c.objects.size());
  EXPECT_FALSE(report.scenes[0].complete);
}

TEST(Oracle, NeedsTheTruth) {
  OracleRun r;
  const StrategyInputs in{r.ids, r.scenario.known(), r.models, asrParametersOf(r.scenario), {}, 1,
                          {}};
  EXPECT_THROW(makeStrategy(findStrategy("oracle"), in, nullptr), std::invalid_argument);
}

}  // namespace
}  // namespace asr::testing
