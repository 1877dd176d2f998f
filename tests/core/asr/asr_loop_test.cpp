// The ASR loop end to end on a fake robot (perfect moves, frustum detection): scene recognised,
// every terminal outcome reached from its cause, transitions and stored views, determinism.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "core/asr/asr_loop.h"
#include "core/geometry/angles.h"
#include "core/robot/kinematics.h"
#include "tests/core/asr/fake_robot.h"
#include "tests/core/asr/test_world.h"

namespace asr::testing {
namespace {

struct LoopSetup {
  Scenario scenario = tableScenario();
  ism::SceneModelSet models = learnModels(scenario);
  AsrParameters params{scenario};

  // The run's catalogue, made at its first use (after a test has changed the scenario).
  std::shared_ptr<const IdentityCatalogue> ids() {
    if (!catalogue) catalogue = std::make_shared<const IdentityCatalogue>(scenario, models);
    return catalogue;
  }
  RunReport run(FakeRobot& robot, std::uint64_t seed = 1, const AsrCallbacks& cb = {}) {
    return runAsr(robot, ids(), models, params, seed, cb);
  }
  std::shared_ptr<const IdentityCatalogue> catalogue;
  const Constellation& constellation() const { return scenario.constellations.front(); }
};

TEST(AsrLoop, RecognisesTheSceneCompletely) {
  LoopSetup r;
  FakeRobot robot(r.scenario, r.constellation(), r.ids());
  const RunReport report = r.run(robot);
  EXPECT_EQ(report.outcome, RunOutcome::AllScenesRecognized);
  ASSERT_EQ(report.scenes.size(), 1u);
  EXPECT_EQ(report.scenes[0].name, "breakfast");
  EXPECT_TRUE(report.scenes[0].complete);
  EXPECT_DOUBLE_EQ(report.scenes[0].confidence, 1.0);
  EXPECT_EQ(report.found.size(), 3u);
  EXPECT_GE(report.views.size(), 2u);
  EXPECT_LE(report.views.size(), 6u);
  // The first view searched every type, at the start.
  EXPECT_EQ(typeNames(*report.catalogue, report.views[0].searched_types),
            (std::vector<std::string>{"a", "b", "c"}));
  ASSERT_EQ(report.views[0].detections.size(), 1u);
  EXPECT_EQ(report.catalogue->objectName(report.views[0].detections[0].object), "a/1");
  EXPECT_GT(report.distance_m, 0.5);
}

TEST(AsrLoop, LogsEveryTransitionInOrderWithTimes) {
  LoopSetup r;
  FakeRobot robot(r.scenario, r.constellation(), r.ids());
  std::vector<TransitionRecord> streamed;
  AsrCallbacks cb;
  cb.on_transition = [&](const TransitionRecord& t) { streamed.push_back(t); };
  const RunReport report = r.run(robot, 1, cb);
  const auto& log = report.transitions;
  ASSERT_GE(log.size(), 8u);
  ASSERT_EQ(streamed.size(), log.size());
  EXPECT_EQ(log.front().state, "OBJECT_DETECTION");
  EXPECT_EQ(log.front().machine, "ASR");
  EXPECT_EQ(log.front().next, "SCENE_RECOGNITION");
  EXPECT_EQ(log.back().next, "all_scenes_recognized");
  int counted = 0;
  for (std::size_t i = 0; i < log.size(); ++i) {
    if (i > 0) {
      EXPECT_EQ(log[i].state, log[i - 1].next) << i;
      EXPECT_GE(log[i].sim_time_s, log[i - 1].sim_time_s);
      EXPECT_GE(log[i].wall_time_s, log[i - 1].wall_time_s);
    }
    EXPECT_GE(log[i].sim_duration_s, 0);
    EXPECT_FALSE(log[i].detail.empty()) << log[i].state;
  }
  for (const auto& [name, s] : report.states) counted += s.count;
  EXPECT_EQ(counted, static_cast<int>(log.size()));
  // Simulated time passes only while moving and detecting.
  EXPECT_EQ(report.states.at("NBV_CALCULATION").total_sim_s, 0.0);
  EXPECT_GT(report.states.at("OBJECT_DETECTION").total_sim_s, 0.0);
  EXPECT_EQ(report.states.at("OBJECT_DETECTION").count, static_cast<int>(report.views.size()));
  EXPECT_DOUBLE_EQ(report.sim_time_s, robot.time());
}

TEST(AsrLoop, SameSeedSameRun) {
  LoopSetup r;
  FakeRobot a(r.scenario, r.constellation(), r.ids()), b(r.scenario, r.constellation(), r.ids());
  const RunReport x = r.run(a, 7), y = r.run(b, 7);
  ASSERT_EQ(x.transitions.size(), y.transitions.size());
  for (std::size_t i = 0; i < x.transitions.size(); ++i) {
    EXPECT_EQ(x.transitions[i].outcome, y.transitions[i].outcome);
    EXPECT_EQ(x.transitions[i].detail, y.transitions[i].detail);
    EXPECT_EQ(x.transitions[i].sim_time_s, y.transitions[i].sim_time_s);
  }
  ASSERT_EQ(x.views.size(), y.views.size());
  for (std::size_t i = 0; i < x.views.size(); ++i) {
    EXPECT_EQ(x.views[i].goal.x, y.views[i].goal.x);
    EXPECT_EQ(x.views[i].goal.heading, y.views[i].goal.heading);
  }
}

TEST(AsrLoop, NeverSearchesAStoredViewForTheSameTypeTwice) {
  LoopSetup r;
  r.scenario.constellations.front().objects.pop_back();  // c is not there: search until exhausted
  FakeRobot robot(r.scenario, r.constellation(), r.ids());
  const RunReport report = r.run(robot);
  EXPECT_EQ(report.outcome, RunOutcome::PredictionsExhausted);
  ASSERT_GE(report.views.size(), 3u);
  const auto& mount = r.scenario.robot.mount;
  for (std::size_t i = 0; i < report.views.size(); ++i)
    for (std::size_t j = i + 1; j < report.views.size(); ++j) {
      const Pose3 a = cameraPoses(mount, report.views[i].reached).X_WP;
      const Pose3 b = cameraPoses(mount, report.views[j].reached).X_WP;
      const bool equal =
          (a.translation() - b.translation()).norm() <= r.params.viewport_distance &&
          orientationOf(a).angularDistance(orientationOf(b)) <= r.params.viewport_angle;
      if (!equal) continue;
      for (const auto& t : report.views[j].searched_types)
        EXPECT_EQ(std::count(report.views[i].searched_types.begin(),
                             report.views[i].searched_types.end(), t),
                  0)
            << "views " << i << " and " << j << " both searched " << r.ids()->typeName(t);
    }
  EXPECT_FALSE(report.scenes[0].complete);
  EXPECT_EQ(report.found.size(), 2u);
}

TEST(AsrLoop, DiscardsTheInstanceWhenLinesRunOut) {
  LoopSetup r;
  r.scenario.constellations.front().objects.pop_back();
  FakeRobot robot(r.scenario, r.constellation(), r.ids());
  const RunReport report = r.run(robot);
  int discarded = 0;
  for (const auto& t : report.transitions)
    if (t.outcome == "lines_exhausted" || t.outcome == "too_many_deactivated_lines" ||
        t.outcome == "no_nbv_found")
      ++discarded;
  EXPECT_GE(discarded, 1);
  EXPECT_EQ(report.transitions.back().outcome, "no_predictions_left");
}

TEST(AsrLoop, NothingDetectedAtTheStart) {
  LoopSetup r;
  r.scenario.constellations.front().robot_start.heading = degToRad(-90);  // facing the wall
  FakeRobot robot(r.scenario, r.constellation(), r.ids());
  const RunReport report = r.run(robot);
  EXPECT_EQ(report.outcome, RunOutcome::NothingDetected);
  EXPECT_EQ(report.views.size(), 1u);
  ASSERT_EQ(report.transitions.size(), 1u);
  EXPECT_EQ(report.transitions[0].outcome, "no_objects_found");
  EXPECT_FALSE(report.scenes[0].complete);
  EXPECT_EQ(report.scenes[0].confidence, 0.0);
}

TEST(AsrLoop, StopsAtTheViewLimit) {
  LoopSetup r;
  r.params.max_views = 2;
  FakeRobot robot(r.scenario, r.constellation(), r.ids());
  const RunReport report = r.run(robot);
  if (report.outcome != RunOutcome::AllScenesRecognized) {
    EXPECT_EQ(report.outcome, RunOutcome::ViewLimit);
    EXPECT_EQ(report.views.size(), 2u);
  }
  r.params.max_views = 1;
  FakeRobot again(r.scenario, r.constellation(), r.ids());
  const RunReport one = r.run(again);
  EXPECT_EQ(one.outcome, RunOutcome::ViewLimit);
  EXPECT_EQ(one.views.size(), 1u);
  EXPECT_EQ(one.transitions.back().state, "NBV_CALCULATION");
}

TEST(AsrLoop, StopsAtTheTimeLimit) {
  LoopSetup r;
  r.params.time_limit_s = 5;  // the first detection of three types alone takes 9 s
  FakeRobot robot(r.scenario, r.constellation(), r.ids());
  const RunReport report = r.run(robot);
  EXPECT_EQ(report.outcome, RunOutcome::TimeLimit);
  EXPECT_EQ(report.views.size(), 1u);
}

TEST(AsrLoop, RetiresViewsTheRobotCannotReach) {
  LoopSetup r;
  FakeRobot robot(r.scenario, r.constellation(), r.ids());
  robot.refuse_moves = true;
  const RunReport report = r.run(robot);
  EXPECT_EQ(report.outcome, RunOutcome::PredictionsExhausted);
  EXPECT_EQ(report.views.size(), 1u);
  int failed = 0;
  for (const auto& t : report.transitions) failed += t.outcome == "move_failed";
  EXPECT_GE(failed, 1);
}

TEST(AsrLoop, SendsOneStepRecordPerNbvView) {
  LoopSetup r;
  FakeRobot robot(r.scenario, r.constellation(), r.ids());
  std::vector<StepRecord> steps;
  AsrCallbacks cb;
  cb.on_step = [&](const StepRecord& s) { steps.push_back(s); };
  const RunReport report = r.run(robot, 1, cb);
  ASSERT_EQ(steps.size(), report.views.size() - 1);
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const StepRecord& s = steps[i];
    EXPECT_EQ(s.step, static_cast<int>(i) + 1);
    ASSERT_NE(s.nbv, nullptr);
    EXPECT_TRUE(s.nbv->found);
    EXPECT_FALSE(s.searched_types.empty());
    ASSERT_NE(s.predictions, nullptr);
    EXPECT_GT(s.predictions->size(), 0u);
    // The run's NBV parameters, one object shared by every step, and which poses its view sees.
    ASSERT_NE(s.nbv_parameters, nullptr);
    EXPECT_EQ(s.nbv_parameters, steps.front().nbv_parameters);
    EXPECT_EQ(s.nbv_parameters->robot_radius, r.params.nbv.robot_radius);
    EXPECT_EQ(s.nbv_parameters->aggregation, r.params.nbv.aggregation);
    EXPECT_EQ(s.seen_from_nbv, posesSeenFromNbv(*s.predictions, *s.nbv, *s.nbv_parameters));
    EXPECT_GT(std::count(s.seen_from_nbv.begin(), s.seen_from_nbv.end(), 1), 0);
    EXPECT_EQ(s.path_W.size(), i + 2);
    ASSERT_EQ(s.scenes.size(), 1u);
    EXPECT_EQ(s.searched_types, report.views[i + 1].searched_types);
  }
  EXPECT_TRUE(steps.back().scenes[0].complete);
  EXPECT_EQ(steps.back().found.size(), 3u);
  EXPECT_EQ(steps.back().scenes[0].matched.size(), 3u);
}

}  // namespace
}  // namespace asr::testing
