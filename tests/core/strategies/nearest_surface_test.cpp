// The example strategy of docs/strategies.md, on the test table (tests/core/asr/test_world.h).
#include <gtest/gtest.h>

#include <memory>

#include "core/episode/episode.h"
#include "core/episode/run_episode.h"
#include "core/scenario/scenario_catalogue.h"
#include "core/strategies/registry.h"
#include "tests/core/asr/fake_robot.h"
#include "tests/core/asr/test_world.h"

namespace asr::testing {
namespace {

struct SurfaceRun {
  Scenario scenario = tableScenario();
  ism::SceneModelSet models = learnModels(scenario);
  std::shared_ptr<const IdentityCatalogue> ids =
      std::make_shared<const IdentityCatalogue>(catalogueOf(scenario, models));

  RunReport run(FakeRobot& robot) {
    const StrategyInputs in{ids, scenario.known(), models, asrParametersOf(scenario), {}, 1, {},
                            {}};
    const StrategyEntry& entry = findStrategy("nearest-surface");
    const std::unique_ptr<Strategy> strategy = makeStrategy(entry, in, nullptr);
    Episode episode(robot, ids, entry.budget(in));
    return runEpisode(episode, *strategy);
  }
};

TEST(NearestSurface, FindsEveryObjectOnTheTableAndRecognisesTheScene) {
  SurfaceRun r;
  FakeRobot robot(r.scenario, r.scenario.constellations.front(), r.ids);
  const RunReport report = r.run(robot);
  EXPECT_EQ(report.outcome, RunOutcome::AllScenesRecognized);
  EXPECT_EQ(report.found.size(), r.scenario.constellations.front().objects.size());
  EXPECT_GE(report.views.size(), 1u);
  ASSERT_EQ(report.scenes.size(), 1u);
  EXPECT_TRUE(report.scenes[0].complete);
}

TEST(NearestSurface, EndsWhenEverySurfacePointIsGivenUp) {
  SurfaceRun r;
  FakeRobot robot(r.scenario, r.scenario.constellations.front(), r.ids);
  robot.refuse_moves = true;  // no view is ever reached
  const RunReport report = r.run(robot);
  EXPECT_EQ(report.outcome, RunOutcome::SurfacesCovered);
  EXPECT_TRUE(report.views.empty());
  EXPECT_TRUE(report.found.empty());
}

TEST(NearestSurface, IsDeterministic) {
  SurfaceRun r;
  FakeRobot a(r.scenario, r.scenario.constellations.front(), r.ids);
  FakeRobot b(r.scenario, r.scenario.constellations.front(), r.ids);
  const RunReport ra = r.run(a), rb = r.run(b);
  ASSERT_EQ(ra.views.size(), rb.views.size());
  for (std::size_t i = 0; i < ra.views.size(); ++i) {
    EXPECT_EQ(ra.views[i].goal.x, rb.views[i].goal.x);
    EXPECT_EQ(ra.views[i].goal.pan, rb.views[i].goal.pan);
  }
}

}  // namespace
}  // namespace asr::testing
