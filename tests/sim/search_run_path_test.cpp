// The path a run drove, as its report and its step records hold it: the planner's path as the
// simulated robot followed it around the furniture, not straight lines between the views
// (issue 34; the top view and the replay page draw it).

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "sim/io/scenario/scenario_loader.h"
#include "sim/io/scenario/scenario_scene_models.h"
#include "sim/search_run.h"

namespace asr::sim {
namespace {

TEST(SearchRunPath, TheReportAndEveryStepHoldThePathAsDriven) {
  MeshLibrary meshes;
  const Scenario s = loadScenario(std::string(ASR_SOURCE_DIR) + "/scenarios/C2.yaml");
  const Constellation& c = *s.findConstellation(5);  // its views lie on both sides of tables
  const ism::SceneModelSet models = learnScenarioSceneModels(s);
  const auto world = buildRunWorld(s, c, meshes);
  std::vector<StepRecord> steps;
  AsrCallbacks callbacks;
  callbacks.on_step = [&](const StepRecord& step) { steps.push_back(step); };
  const RunReport report = runSearch(s, c, models, "asr", 1, world, meshes, callbacks);
  ASSERT_GE(report.views.size(), 5u);
  ASSERT_FALSE(steps.empty());

  const std::vector<Eigen::Vector2d>& path = report.path_W;
  ASSERT_GE(path.size(), 2u);
  EXPECT_EQ(path.front(), Eigen::Vector2d(c.robot_start.x, c.robot_start.y));
  double length = 0;
  for (std::size_t i = 0; i < path.size(); ++i) {
    EXPECT_NE(world->floor.stateAt(path[i]), CellState::Occupied) << i;
    if (i == 0) continue;
    const double step = (path[i] - path[i - 1]).norm();
    length += step;
    // The trace's 5 cm, or the positioning noise at a goal: never a jump from view to view.
    EXPECT_LE(step, 0.25) << i;
  }
  EXPECT_NEAR(length, report.distance_m, 0.05 * report.distance_m);

  std::size_t before = 1;
  for (const ViewRecord& v : report.views) {
    EXPECT_GE(v.path_end, before);
    EXPECT_LE(v.path_end, path.size());
    EXPECT_EQ(path[v.path_end - 1], Eigen::Vector2d(v.reached.x, v.reached.y));
    before = v.path_end;
  }
  for (const StepRecord& step : steps) {
    SCOPED_TRACE(step.step);
    ASSERT_GE(step.view, 1);
    ASSERT_LE(step.view, static_cast<int>(report.views.size()));
    const ViewRecord& v = report.views[static_cast<std::size_t>(step.view - 1)];
    EXPECT_EQ(step.reached.x, v.reached.x);
    EXPECT_EQ(step.reached.y, v.reached.y);
    ASSERT_EQ(step.path_W.size(), v.path_end);
    EXPECT_TRUE(std::equal(step.path_W.begin(), step.path_W.end(), path.begin()));
  }
}

}  // namespace
}  // namespace asr::sim
