// The relation-free baseline `coverage` (docs/strategies.md), on the test table
// (tests/core/asr/test_world.h) with a small side table beside it.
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

// The test table, and a 0.5 m x 0.5 m side table in the room's corner that box c stands on:
// smaller than any view of the uninformed tour would be chosen for (min_new_targets 3).
Scenario withSideTable() {
  Scenario s = tableScenario();
  Furniture side;
  side.name = "side_table";
  side.kind = FurnitureKind::Table;
  side.X_WF = makePlanarPose(5.0, 1.6, 0);
  side.size = {0.5, 0.5, 0.6};
  s.world.furniture.push_back(side);
  s.constellations.front().objects.back().X_WO = makePlanarPose(5.0, 1.6, 0, 0.6);
  return s;
}

struct CoverageRun {
  Scenario scenario = withSideTable();
  ism::SceneModelSet models = learnModels(scenario);
  std::shared_ptr<const IdentityCatalogue> ids =
      std::make_shared<const IdentityCatalogue>(catalogueOf(scenario, models));

  RunReport run(FakeRobot& robot, const DetectorModel& detector = {}) {
    const StrategyInputs in{ids, scenario.known(), models, asrParametersOf(scenario), {}, 1,
                            {},  detector};
    const StrategyEntry& entry = findStrategy("coverage");
    const std::unique_ptr<Strategy> strategy = makeStrategy(entry, in, nullptr);
    Episode episode(robot, ids, entry.budget(in));
    return runEpisode(episode, *strategy);
  }
};

TEST(Coverage, LooksAtTheSmallSideTableAndFindsWhatStandsOnIt) {
  CoverageRun r;
  const Constellation& c = r.scenario.constellations.front();
  FakeRobot robot(r.scenario, c, r.ids);
  const RunReport report = r.run(robot);
  EXPECT_EQ(report.found.size(), c.objects.size());
  // c is far from where the demonstrations had it: every object found, the scene not accepted.
  EXPECT_EQ(report.outcome, RunOutcome::AllObjectsFound);
  const ObjectId box_c = *r.ids->findObject("c", "1");
  bool c_found = false;
  for (const Detection& d : report.found) c_found = c_found || d.object == box_c;
  EXPECT_TRUE(c_found);
  // The first look is from the start, with no move, as ASR's first detection is.
  EXPECT_EQ(report.views.front().reached.x, configurationOf(c.robot_start).x);
}

TEST(Coverage, EndsSurfacesCoveredWhenItsPlanIsDone) {
  CoverageRun r;
  FakeRobot robot(r.scenario, r.scenario.constellations.front(), r.ids);
  robot.refuse_moves = true;  // only the look from the start is ever made
  const RunReport report = r.run(robot);
  EXPECT_EQ(report.outcome, RunOutcome::SurfacesCovered);
  EXPECT_EQ(report.views.size(), 1u);
  EXPECT_LT(report.found.size(), r.scenario.constellations.front().objects.size());
}

// A detector that needs the whole box in view (the test robot's, and the original's) makes
// every view hold a larger ball around its samples: another plan, which still finds every object.
TEST(Coverage, PlansWithTheFootprintOfItsDetectorsRule) {
  CoverageRun r;
  const Constellation& c = r.scenario.constellations.front();
  FakeRobot half_box(r.scenario, c, r.ids), whole_box(r.scenario, c, r.ids);
  const RunReport a = r.run(half_box);
  const RunReport b = r.run(whole_box, DetectorModel{1.0, StereoMode::Both, 0.0});
  EXPECT_EQ(b.found.size(), c.objects.size());
  bool differs = a.views.size() != b.views.size();
  for (std::size_t i = 0; !differs && i < a.views.size(); ++i)
    differs = a.views[i].goal.x != b.views[i].goal.x || a.views[i].goal.pan != b.views[i].goal.pan;
  EXPECT_TRUE(differs);
}

TEST(Coverage, IsDeterministic) {
  CoverageRun r;
  FakeRobot a(r.scenario, r.scenario.constellations.front(), r.ids);
  FakeRobot b(r.scenario, r.scenario.constellations.front(), r.ids);
  const RunReport ra = r.run(a), rb = r.run(b);
  ASSERT_EQ(ra.views.size(), rb.views.size());
  for (std::size_t i = 0; i < ra.views.size(); ++i) {
    EXPECT_EQ(ra.views[i].goal.x, rb.views[i].goal.x);
    EXPECT_EQ(ra.views[i].goal.tilt, rb.views[i].goal.tilt);
  }
}

}  // namespace
}  // namespace asr::testing
