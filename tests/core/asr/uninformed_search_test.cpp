// The uninformed search end to end on the loop tests' fake robot (perfect moves, detection of
// whole boxes along lines of sight): every object found, the views of the tour visited in order
// with detection of the missing types, every terminal outcome from its cause, failed moves
// skipped, determinism, the progress observer off the clock.
#include "core/asr/uninformed_search.h"

#include <chrono>
#include <memory>
#include <set>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "core/geometry/angles.h"
#include "core/scenario/scenario_catalogue.h"
#include "tests/core/asr/fake_robot.h"
#include "tests/core/asr/test_world.h"

namespace asr::testing {
namespace {

struct UsSetup {
  Scenario scenario = tableScenario();
  ism::SceneModelSet models = learnModels(scenario);
  AsrParameters asr_params = asrParametersOf(scenario);
  UninformedSearchParams params;

  Constellation& constellation() { return scenario.constellations.front(); }
  // Box c on the floor in a corner, where no view of the tour looks.
  void hideC() {
    for (auto& o : constellation().objects)
      if (o.type == "c") o.X_WO = makePlanarPose(0.3, 4.7, 0, 0.0);
  }
  // The run's catalogue, made at its first use (after a test has changed the scenario).
  std::shared_ptr<const IdentityCatalogue> ids() {
    if (!catalogue)
      catalogue = std::make_shared<const IdentityCatalogue>(catalogueOf(scenario, models));
    return catalogue;
  }
  std::string typeOf(const Detection& d) { return ids()->typeName(ids()->typeOf(d.object)); }
  RunReport run(RobotInterface& robot) {
    return runUninformedSearch(robot, ids(), scenario.known(), models, asr_params, params);
  }
  std::shared_ptr<const IdentityCatalogue> catalogue;
  UninformedTour tour(const RobotInterface& robot) const {
    const RobotConfiguration c = robot.configuration();
    return planUninformedTour(scenario.known(), robot.occupancyGrid(), {c.x, c.y}, params);
  }
};

std::size_t allViews(const UninformedTour& tour) {
  std::size_t n = 0;
  for (const TourStop& s : tour.stops) n += s.views.size();
  return n;
}

// Refuses every move to the base position of the first stop; otherwise the fake robot.
class RefusingRobot : public RobotInterface {
 public:
  RefusingRobot(FakeRobot& inner, Eigen::Vector2d refused) : inner_(inner), refused_(refused) {}
  RobotConfiguration configuration() const override { return inner_.configuration(); }
  CameraPoses cameraPoses() const override { return inner_.cameraPoses(); }
  const OccupancyGrid& occupancyGrid() const override { return inner_.occupancyGrid(); }
  double time() const override { return inner_.time(); }
  MoveResult moveTo(const RobotConfiguration& goal) override {
    if ((Eigen::Vector2d(goal.x, goal.y) - refused_).norm() < 1e-9) {
      MoveResult m;
      m.status = MoveStatus::Unreachable;
      m.reached = inner_.configuration();
      m.message = "refused by the test";
      return m;
    }
    return inner_.moveTo(goal);
  }
  DetectionResult detect(const std::vector<TypeId>& types) override { return inner_.detect(types); }

 private:
  FakeRobot& inner_;
  Eigen::Vector2d refused_;
};

TEST(UninformedSearch, FindsEveryObjectAndRecognisesTheScene) {
  UsSetup u;
  FakeRobot robot(u.scenario, u.constellation(), u.ids());
  const UninformedTour tour = u.tour(robot);
  const RunReport report = u.run(robot);
  EXPECT_EQ(report.outcome, RunOutcome::AllScenesRecognized);
  ASSERT_EQ(report.found.size(), 3u);
  std::set<std::string> types;
  for (const auto& d : report.found) types.insert(u.typeOf(d));
  EXPECT_EQ(types, (std::set<std::string>{"a", "b", "c"}));
  ASSERT_EQ(report.scenes.size(), 1u);
  EXPECT_EQ(report.scenes[0].name, "breakfast");
  EXPECT_TRUE(report.scenes[0].complete);
  EXPECT_DOUBLE_EQ(report.scenes[0].confidence, 1.0);
  EXPECT_GE(report.views.size(), 2u);
  EXPECT_LT(report.views.size(), allViews(tour));
  EXPECT_GT(report.distance_m, 0.0);
  EXPECT_GT(report.sim_time_s, 0.0);
}

TEST(UninformedSearch, VisitsTheTourInOrderSearchingWhatIsStillMissing) {
  UsSetup u;
  FakeRobot robot(u.scenario, u.constellation(), u.ids());
  const UninformedTour tour = u.tour(robot);
  const RunReport report = u.run(robot);
  std::set<std::string> missing{"a", "b", "c"};
  std::size_t stop = 0, view = 0;
  for (const ViewRecord& v : report.views) {
    ASSERT_LT(stop, tour.stops.size());
    const TourStop& s = tour.stops[stop];
    EXPECT_DOUBLE_EQ(v.goal.x, s.x);  // perfect moves: the base stays at the stop
    EXPECT_DOUBLE_EQ(v.goal.y, s.y);
    EXPECT_DOUBLE_EQ(v.goal.heading, s.heading);
    EXPECT_DOUBLE_EQ(v.goal.pan, s.views[view].pan);
    EXPECT_DOUBLE_EQ(v.goal.tilt, s.views[view].tilt);
    const std::vector<std::string> searched = typeNames(*u.ids(), v.searched_types);
    EXPECT_EQ(std::set<std::string>(searched.begin(), searched.end()), missing);
    for (const auto& d : v.detections) missing.erase(u.typeOf(d));
    if (++view == s.views.size()) ++stop, view = 0;
  }
  EXPECT_TRUE(missing.empty());
}

TEST(UninformedSearch, LogsItsStatesWithTimes) {
  UsSetup u;
  FakeRobot robot(u.scenario, u.constellation(), u.ids());
  std::vector<TransitionRecord> streamed;
  const RunReport report =
      runUninformedSearch(robot, u.ids(), u.scenario.known(), u.models, u.asr_params, u.params,
                          [&](const TransitionRecord& t) { streamed.push_back(t); });
  const auto& log = report.transitions;
  ASSERT_EQ(streamed.size(), log.size());
  EXPECT_EQ(log.front().state, "US_TOUR_PLANNING");
  EXPECT_EQ(log.front().next, "MOVE_TO_VIEW");
  EXPECT_EQ(log.back().state, "SCENE_RECOGNITION");
  EXPECT_EQ(log.back().next, "all_scenes_recognized");
  for (std::size_t i = 0; i < log.size(); ++i) {
    EXPECT_EQ(log[i].machine, "US");
    if (i + 1 < log.size()) {
      EXPECT_EQ(log[i].next, log[i + 1].state) << i;
    }
    if (i > 0) {
      EXPECT_GE(log[i].sim_time_s, log[i - 1].sim_time_s);
    }
  }
  const int views = static_cast<int>(report.views.size());
  EXPECT_EQ(report.states.at("MOVE_TO_VIEW").count, views);
  EXPECT_EQ(report.states.at("OBJECT_DETECTION").count, views);
  EXPECT_EQ(report.states.at("SCENE_RECOGNITION").count, 1);
  // Three types of 3 s each at the first view, fewer later.
  EXPECT_GE(report.states.at("OBJECT_DETECTION").total_sim_s, 9.0);
}

TEST(UninformedSearch, RunsOutOfViewsWhenAnObjectIsNowhereItLooks) {
  UsSetup u;
  u.hideC();
  FakeRobot robot(u.scenario, u.constellation(), u.ids());
  const UninformedTour tour = u.tour(robot);
  const RunReport report = u.run(robot);
  EXPECT_EQ(report.outcome, RunOutcome::ViewsExhausted);
  EXPECT_EQ(report.views.size(), allViews(tour));
  EXPECT_EQ(report.found.size(), 2u);
  ASSERT_EQ(report.scenes.size(), 1u);
  EXPECT_FALSE(report.scenes[0].complete);
  EXPECT_EQ(typeNames(*u.ids(), report.views.back().searched_types),
            (std::vector<std::string>{"c"}));
}

TEST(UninformedSearch, StopsAtTheViewLimitAndTheTimeLimit) {
  UsSetup u;
  u.hideC();
  u.params.max_views = 3;
  {
    FakeRobot robot(u.scenario, u.constellation(), u.ids());
    const RunReport report = u.run(robot);
    EXPECT_EQ(report.outcome, RunOutcome::ViewLimit);
    EXPECT_EQ(report.views.size(), 3u);
  }
  u.params = {};
  u.asr_params.time_limit_s = 1.0;  // the first detection alone takes 9 s
  {
    FakeRobot robot(u.scenario, u.constellation(), u.ids());
    const RunReport report = u.run(robot);
    EXPECT_EQ(report.outcome, RunOutcome::TimeLimit);
    EXPECT_EQ(report.views.size(), 1u);
  }
}

TEST(UninformedSearch, SkipsAStopItCannotReach) {
  UsSetup u;
  FakeRobot inner(u.scenario, u.constellation(), u.ids());
  const UninformedTour tour = u.tour(inner);
  ASSERT_GE(tour.stops.size(), 2u);
  RefusingRobot robot(inner, {tour.stops[0].x, tour.stops[0].y});
  const RunReport report = u.run(robot);
  ASSERT_GE(report.transitions.size(), 2u);
  EXPECT_EQ(report.transitions[1].state, "MOVE_TO_VIEW");
  EXPECT_EQ(report.transitions[1].outcome, "move_failed");
  EXPECT_EQ(report.transitions[1].detail, "refused by the test");
  ASSERT_FALSE(report.views.empty());
  EXPECT_DOUBLE_EQ(report.views[0].goal.x, tour.stops[1].x);
  EXPECT_DOUBLE_EQ(report.views[0].goal.y, tour.stops[1].y);

  FakeRobot stuck(u.scenario, u.constellation(), u.ids());
  stuck.refuse_moves = true;
  const RunReport none = u.run(stuck);
  EXPECT_EQ(none.outcome, RunOutcome::ViewsExhausted);
  EXPECT_TRUE(none.views.empty());
  EXPECT_EQ(none.states.at("MOVE_TO_VIEW").count, static_cast<int>(tour.stops.size()));
}

TEST(UninformedSearch, IsDeterministicAndItsViewsDoNotDependOnTheObjects) {
  UsSetup u;
  FakeRobot r1(u.scenario, u.constellation(), u.ids()), r2(u.scenario, u.constellation(), u.ids());
  const RunReport a = u.run(r1), b = u.run(r2);
  ASSERT_EQ(a.views.size(), b.views.size());
  UsSetup hidden;
  hidden.hideC();
  FakeRobot r3(hidden.scenario, hidden.constellation(), hidden.ids());
  const RunReport c = hidden.run(r3);
  ASSERT_GE(c.views.size(), a.views.size());
  for (std::size_t i = 0; i < a.views.size(); ++i) {
    EXPECT_EQ(a.views[i].goal.x, b.views[i].goal.x);
    EXPECT_EQ(a.views[i].goal.pan, b.views[i].goal.pan);
    EXPECT_EQ(a.views[i].detections.size(), b.views[i].detections.size());
    EXPECT_EQ(a.views[i].goal.x, c.views[i].goal.x);  // the same tour, only ended later
    EXPECT_EQ(a.views[i].goal.tilt, c.views[i].goal.tilt);
  }
  EXPECT_EQ(a.sim_time_s, b.sim_time_s);
}

// The progress observer runs off the wall clock, as in the ASR loop.
TEST(UninformedSearch, ProgressObserverCountsInNoStateWallTime) {
  UsSetup u;
  FakeRobot robot(u.scenario, u.constellation(), u.ids());
  const auto progress = [](const TransitionRecord&) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  };
  const RunReport report = runUninformedSearch(robot, u.ids(), u.scenario.known(), u.models,
                                               u.asr_params, u.params, progress);
  ASSERT_GE(report.transitions.size(), 3u);
  EXPECT_GE(report.observer_wall_s, 0.01 * static_cast<double>(report.transitions.size()));
  double states_s = 0;
  for (const auto& t : report.transitions) states_s += t.wall_duration_s;
  // The observer took at least 30 ms in all.
  EXPECT_NEAR(report.wall_time_s, states_s, 0.015);
}

}  // namespace
}  // namespace asr::testing
