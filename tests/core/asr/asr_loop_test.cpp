// The ASR loop end to end on a fake robot (perfect moves, detection of whole boxes along lines of
// sight): scene recognised, every terminal outcome reached from its cause, transitions and stored
// views, determinism, observers off the clock, objects the detector's rules hide.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <thread>

#include "core/asr/asr_loop.h"
#include "core/geometry/angles.h"
#include "core/geometry/stereo_frustum.h"
#include "core/robot/kinematics.h"
#include "core/scenario/scenario_catalogue.h"
#include "tests/core/asr/fake_robot.h"
#include "tests/core/asr/test_world.h"

namespace asr::testing {
namespace {

struct LoopSetup {
  Scenario scenario = tableScenario();
  ism::SceneModelSet models = learnModels(scenario);
  AsrParameters params = asrParametersOf(scenario);

  // The run's catalogue, made at its first use (after a test has changed the scenario).
  std::shared_ptr<const IdentityCatalogue> ids() {
    if (!catalogue)
      catalogue = std::make_shared<const IdentityCatalogue>(catalogueOf(scenario, models));
    return catalogue;
  }
  RunReport run(FakeRobot& robot, std::uint64_t seed = 1, const AsrCallbacks& cb = {}) {
    return runAsr(robot, ids(), scenario.known(), models, params, seed, cb);
  }
  std::shared_ptr<const IdentityCatalogue> catalogue;
  const Constellation& constellation() const { return scenario.constellations.front(); }
  // The paper's loop (AsrParameters::usePapersLoop): nothing past the paper, its NBV choices.
  void paperLoop() { params.usePapersLoop(); }
};

// The test world with a second scene, lunch, that the constellation does not hold.
LoopSetup withAbsentLunch() {
  LoopSetup r;
  r.scenario = tableScenarioWithAbsentLunch();
  r.models = learnModels(r.scenario);
  r.params = asrParametersOf(r.scenario);
  return r;
}

// The inventory with an absent scene: breakfast is recognised early, but the run must not stop
// there; it looks for lunch (its side table first) until lunch is judged absent.
TEST(AsrLoop, AnAbsentSceneIsSearchedUntilItIsJudgedAbsent) {
  LoopSetup r = withAbsentLunch();
  FakeRobot robot(r.scenario, r.constellation(), r.ids());
  const RunReport report = r.run(robot);
  EXPECT_EQ(report.outcome, RunOutcome::QuestionAnswered);
  ASSERT_EQ(report.scenes.size(), 2u);
  EXPECT_EQ(report.scenes[0].verdict, SceneVerdict::Present);
  EXPECT_DOUBLE_EQ(*report.scenes[0].presence, 1.0);
  EXPECT_EQ(report.scenes[1].verdict, SceneVerdict::Absent);
  EXPECT_LE(*report.scenes[1].presence, r.params.absence_probability);
  // Breakfast alone takes fewer views: asked for it only, the run stops when it is recognised.
  LoopSetup only = withAbsentLunch();
  only.params.find = {"breakfast"};
  FakeRobot again(only.scenario, only.constellation(), only.ids());
  const RunReport asked = only.run(again);
  EXPECT_EQ(asked.outcome, RunOutcome::AllScenesRecognized);
  EXPECT_FALSE(asked.scenes[1].asked);
  EXPECT_LT(asked.views.size(), report.views.size());
  EXPECT_LT(asked.sim_time_s, report.sim_time_s);
}

// With epsilon 0 no scene is ever judged absent: the run looks again and again where lunch could
// still be until its budget ends, and the absent scene stays undecided.
TEST(AsrLoop, WithoutAbsenceTheRunGoesOnUntilItsBudgetEnds) {
  LoopSetup r = withAbsentLunch();
  r.params.absence_probability = 0;
  r.params.max_views = 30;
  FakeRobot robot(r.scenario, r.constellation(), r.ids());
  const RunReport report = r.run(robot);
  EXPECT_EQ(report.outcome, RunOutcome::ViewLimit);
  EXPECT_EQ(report.views.size(), 30u);
  EXPECT_EQ(report.scenes[1].verdict, SceneVerdict::Undecided);
  EXPECT_GT(*report.scenes[1].presence, 0.0);
  EXPECT_LT(*report.scenes[1].presence, 0.5);
}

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

// Paper Fig. 7 (4): a false detection outside the view pair is discarded. A phantom of box c
// far behind the robot is reported by every detection and never taken; the real c is found where
// it stands.
TEST(AsrLoop, RejectsDetectionsOutsideTheViewPair) {
  LoopSetup r;
  FakeRobot robot(r.scenario, r.constellation(), r.ids());
  const ObjectId c = *r.ids()->findObject("c", "1");
  robot.phantoms.push_back({c, makePlanarPose(0.5, 0.5, 0, 0.75)});
  const RunReport report = r.run(robot);
  EXPECT_EQ(report.outcome, RunOutcome::AllScenesRecognized);
  bool found_c = false;
  for (const Detection& d : report.found) {
    if (d.object != c) continue;
    found_c = true;
    EXPECT_GT((d.X_WO.translation() - Eigen::Vector3d(0.5, 0.5, 0.75)).norm(), 1.0);
  }
  EXPECT_TRUE(found_c);
  bool noted = false;
  for (const auto& t : report.transitions)
    noted = noted || t.detail.find("rejected c/1 outside the view pair") != std::string::npos;
  EXPECT_TRUE(noted);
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
  r.paperLoop();
  r.scenario.constellations.front().objects.pop_back();  // c is not there: search until exhausted
  // Views up to 1 m and 30 deg apart count as equal, so that later NBVs come near stored ones
  // (with either reward form: aggregation weighted_sum or mean_times_inverse_cost).
  r.params.viewport_distance = 1.0;
  r.params.viewport_angle = degToRad(30);
  FakeRobot robot(r.scenario, r.constellation(), r.ids());
  const RunReport report = r.run(robot);
  EXPECT_EQ(report.outcome, RunOutcome::PredictionsExhausted);
  ASSERT_GE(report.views.size(), 2u);
  const auto& mount = r.scenario.robot.mount;
  int equal_pairs = 0;
  for (std::size_t i = 0; i < report.views.size(); ++i)
    for (std::size_t j = i + 1; j < report.views.size(); ++j) {
      const Pose3 a = cameraPoses(mount, report.views[i].reached).X_WP;
      const Pose3 b = cameraPoses(mount, report.views[j].reached).X_WP;
      const bool equal =
          (a.translation() - b.translation()).norm() <= r.params.viewport_distance &&
          orientationOf(a).angularDistance(orientationOf(b)) <= r.params.viewport_angle;
      if (!equal) continue;
      ++equal_pairs;
      for (const auto& t : report.views[j].searched_types)
        EXPECT_EQ(std::count(report.views[i].searched_types.begin(),
                             report.views[i].searched_types.end(), t),
                  0)
            << "views " << i << " and " << j << " both searched " << r.ids()->typeName(t);
    }
  // Stored views came into play: an equal pair was checked above, or the filter took every
  // type of an NBV out.
  int filtered = 0;
  for (const auto& t : report.transitions) filtered += t.outcome == "view_already_searched";
  EXPECT_GE(equal_pairs + filtered, 1);
  EXPECT_FALSE(report.scenes[0].complete);
}

// With every view equal to every other, the start view (all types searched) filters every NBV.
TEST(AsrLoop, StoredViewsFilterEveryTypeTheySearched) {
  LoopSetup r;
  r.paperLoop();
  r.params.viewport_distance = 100;
  r.params.viewport_angle = kPi;
  FakeRobot robot(r.scenario, r.constellation(), r.ids());
  const RunReport report = r.run(robot);
  EXPECT_EQ(report.outcome, RunOutcome::PredictionsExhausted);
  EXPECT_EQ(report.views.size(), 1u);
  int filtered = 0;
  for (const auto& t : report.transitions) filtered += t.outcome == "view_already_searched";
  EXPECT_GE(filtered, 1);
}

TEST(AsrLoop, DiscardsTheInstanceWhenLinesRunOut) {
  LoopSetup r;
  r.paperLoop();
  r.scenario.constellations.front().objects.pop_back();
  FakeRobot robot(r.scenario, r.constellation(), r.ids());
  const RunReport report = r.run(robot);
  // c is searched until its lines are used up: discarded at an update, not for want of an NBV.
  int discarded = 0;
  for (const auto& t : report.transitions) {
    if (t.outcome != "lines_exhausted" && t.outcome != "too_many_deactivated_lines") continue;
    ++discarded;
    EXPECT_EQ(t.next, "POSE_PREDICTION");
    EXPECT_NE(t.detail.find("dropped c/1"), std::string::npos) << t.detail;
  }
  EXPECT_GE(discarded, 1);
  EXPECT_EQ(report.transitions.back().outcome, "no_predictions_left");
}

// A start that sees nothing searches directly, demonstrated places first, and hands over to
// the relational search at the first find.
TEST(AsrLoop, AStartThatSeesNothingSearchesDirectly) {
  LoopSetup r;
  r.scenario.constellations.front().robot_start.heading = degToRad(-90);  // facing the wall
  FakeRobot robot(r.scenario, r.constellation(), r.ids());
  const RunReport report = r.run(robot);
  ASSERT_GE(report.transitions.size(), 2u);
  EXPECT_EQ(report.transitions[0].outcome, "search_directly");
  EXPECT_EQ(report.transitions[1].state, "DIRECT_SEARCH");
  EXPECT_EQ(report.outcome, RunOutcome::AllScenesRecognized);
  EXPECT_TRUE(report.scenes[0].complete);
  EXPECT_GT(report.views.size(), 1u);
}

// The paper's loop (no direct search) needs an object in view at the start.
TEST(AsrLoop, NothingDetectedAtTheStartWithoutDirectSearch) {
  LoopSetup r;
  r.params.direct_search = false;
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
  r.scenario.constellations.front().objects.pop_back();  // c is not there: the scene stays open
  r.params.max_views = 2;
  FakeRobot robot(r.scenario, r.constellation(), r.ids());
  const RunReport two = r.run(robot);
  EXPECT_EQ(two.outcome, RunOutcome::ViewLimit);
  EXPECT_EQ(two.views.size(), 2u);
  EXPECT_EQ(two.transitions.back().state, "NBV_CALCULATION");
  EXPECT_EQ(two.transitions.back().outcome, "view_limit");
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
  r.paperLoop();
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

// A step record carries the boxes that hid predictions from its NBV, those of the problem the
// estimate was made on, so that a picture rating views again (Fig. 4) rates them the same.
TEST(AsrLoop, StepRecordsCarryTheOccludersOfTheirNbvProblem) {
  LoopSetup r;
  FakeRobot robot(r.scenario, r.constellation(), r.ids());
  std::vector<StepRecord> steps;
  std::vector<std::size_t> occluders;  // per NBV problem posed
  AsrCallbacks cb;
  cb.on_step = [&](const StepRecord& s) { steps.push_back(s); };
  cb.on_nbv_problem = [&](int, const nbv::NbvProblem& p) {
    occluders.push_back(p.occluders.size());
  };
  r.run(robot, 1, cb);
  ASSERT_FALSE(steps.empty());
  ASSERT_EQ(occluders.size(), steps.size());  // every estimate on this table led to a view
  for (std::size_t i = 0; i < steps.size(); ++i) {
    EXPECT_EQ(steps[i].occluders.size(), occluders[i]) << "step " << i + 1;
    EXPECT_GT(steps[i].occluders.size(), 0u);  // something was found before every NBV
  }
}

// Pictures are drawn in the step observer, inside SCENE_RECOGNITION or SEARCH_DETECTION: their
// time must count in no state's wall time, only in observer_wall_s.
TEST(AsrLoop, ObserversRunOffTheStatesWallClock) {
  LoopSetup r;
  FakeRobot robot(r.scenario, r.constellation(), r.ids());
  constexpr auto kPicture = std::chrono::milliseconds(100);
  constexpr auto kProgress = std::chrono::milliseconds(5);
  int steps = 0;
  AsrCallbacks cb;
  cb.on_step = [&](const StepRecord&) {
    ++steps;
    std::this_thread::sleep_for(kPicture);
  };
  cb.on_transition = [&](const TransitionRecord&) { std::this_thread::sleep_for(kProgress); };
  const RunReport report = r.run(robot, 1, cb);
  ASSERT_GE(steps, 1);
  const double slept = steps * 0.1 + static_cast<double>(report.transitions.size()) * 0.005;
  EXPECT_GE(report.observer_wall_s, slept);
  // Generous margins: recognition and the fake detection take well under a millisecond, one
  // picture 100.
  double states_s = 0;
  for (const auto& t : report.transitions) {
    states_s += t.wall_duration_s;
    if (t.state == "SCENE_RECOGNITION" || t.state == "OBJECT_DETECTION") {
      EXPECT_LT(t.wall_duration_s, 0.05) << t.state;
    }
  }
  // The run's wall time is its states' alone, without the 5 ms between any two of them.
  EXPECT_NEAR(report.wall_time_s, states_s, 0.05);
  EXPECT_LE(report.transitions.back().wall_time_s, report.wall_time_s);
}

// The detector's rules (whole box in view, a favourable line of sight) decide what a view finds,
// as they decide C2's constellations 4 and 5: c is predicted where it stands, so the NBVs aimed at
// it hold its position in both frustums, which a point detector would count as found.
struct UndetectableC : ::testing::TestWithParam<const char*> {};

TEST_P(UndetectableC, IsSearchedButNeverFound) {
  LoopSetup r;
  r.paperLoop();
  PlacedObject& c = r.scenario.constellations.front().objects.back();
  ASSERT_EQ(c.type, "c");
  if (std::string(GetParam()) == "turned away") {
    // Upside down in the same space: every line of sight points below the horizon, +y.
    const double height = r.scenario.findType("c")->size.z();
    c.X_WO = c.X_WO * Eigen::Translation3d(0, 0, height) *
             Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitX());
  } else {  // 0.6 m cubed: more than the 20 deg high frustum holds at fcp = 1.5 m (0.53 m)
    for (auto& t : r.scenario.object_types)
      if (t.name == "c") t.size = Eigen::Vector3d::Constant(0.6);
  }
  FakeRobot robot(r.scenario, r.constellation(), r.ids());
  const RunReport report = r.run(robot);
  EXPECT_EQ(report.outcome, RunOutcome::PredictionsExhausted);
  EXPECT_EQ(report.found.size(), 2u);
  EXPECT_FALSE(report.scenes[0].complete);
  const TypeId type_c = *r.ids()->findType("c");
  const double height = r.scenario.findType("c")->size.z();
  const Eigen::Vector3d centre_W = c.X_WO * Eigen::Vector3d(0, 0, height / 2);
  int views_holding_c = 0;
  for (const ViewRecord& v : report.views) {
    const bool searched = std::count(v.searched_types.begin(), v.searched_types.end(), type_c) > 0;
    const StereoFrustum view(cameraPoses(r.scenario.robot.mount, v.reached).X_WP,
                             r.scenario.robot.mount.stereo_baseline, r.scenario.robot.frustum);
    views_holding_c += searched && view.contains(centre_W, StereoMode::Both);
  }
  EXPECT_GE(views_holding_c, 1);
}

// c turned by `degrees` about the centroid of a and b (the objects it is predicted from), with
// its own orientation: the error Sec. VII-C describes, 1.3 m from them.
void turnC(LoopSetup& r, double degrees) {
  PlacedObject& c = r.scenario.constellations.front().objects.back();
  const Eigen::Vector3d pivot(2.5, 3.0, 0.75);
  c.X_WO = Eigen::Translation3d(pivot) *
           Eigen::AngleAxisd(degToRad(degrees), Eigen::Vector3d::UnitZ()) *
           Eigen::Translation3d(-pivot) * c.X_WO;
}

int count(const RunReport& report, const std::string& outcome) {
  int n = 0;
  for (const auto& t : report.transitions) n += t.outcome == outcome;
  return n;
}

// Sec. VII-C: turned by 20 degrees, c stands 0.45 m from where the paper's clouds put it. The
// paper's loop gives it up; clouds widened by an assumed error of 10 degrees find it without a
// direct search.
TEST(AsrLoop, WidenedPredictionsFindAnObjectTurnedAboutTheOthers) {
  LoopSetup paper, widened;
  paper.paperLoop();
  widened.params.direct_search = false;
  widened.params.prediction_orientation_error = degToRad(10);
  for (LoopSetup* r : {&paper, &widened}) turnC(*r, 20);
  FakeRobot paper_robot(paper.scenario, paper.constellation(), paper.ids());
  const RunReport lost = paper.run(paper_robot);
  EXPECT_EQ(lost.outcome, RunOutcome::PredictionsExhausted);
  EXPECT_EQ(lost.found.size(), 2u);
  FakeRobot robot(widened.scenario, widened.constellation(), widened.ids());
  const RunReport found = widened.run(robot);
  EXPECT_EQ(found.outcome, RunOutcome::AllScenesRecognized);
  EXPECT_EQ(found.found.size(), 3u);
  bool widened_note = false;
  for (const auto& t : found.transitions)
    widened_note = widened_note || (t.state == "POSE_PREDICTION" &&
                                    t.detail.find("widened to 10 deg") != std::string::npos);
  EXPECT_TRUE(widened_note);
  EXPECT_EQ(count(found, "search_directly"), 0);
}

// Moved to the table's far end, c is nowhere near any prediction, widened or not: the direct
// search looks at the table's uncovered parts and finds it, and the run ends with every object
// found; so far from where the demonstrations had it, c does not complete the scene at the
// required confidence, and the outcome says so (all_objects_found, not all_scenes_recognized).
TEST(AsrLoop, DirectSearchFindsWhatNoPredictionReaches) {
  LoopSetup r;
  r.params.widening_steps = 0;
  PlacedObject& c = r.scenario.constellations.front().objects.back();
  c.X_WO = makePlanarPose(2.05, 3.25, 0, 0.75);
  FakeRobot robot(r.scenario, r.constellation(), r.ids());
  const RunReport report = r.run(robot);
  EXPECT_EQ(report.outcome, RunOutcome::AllObjectsFound);
  ASSERT_EQ(report.scenes.size(), 1u);
  EXPECT_FALSE(report.scenes[0].complete &&
               report.scenes[0].confidence >= r.params.required_scene_confidence);
  EXPECT_EQ(report.found.size(), 3u);
  EXPECT_EQ(count(report, "search_directly"), 1);
  EXPECT_GE(count(report, "found_view"), 1);
  ASSERT_FALSE(report.transitions.empty());
  // The detection that found c was the direct search's, of every missing type.
  bool found_directly = false;
  for (const auto& t : report.transitions)
    found_directly =
        found_directly || (t.machine == "DIRECT_SEARCH" && t.state == "OBJECT_DETECTION" &&
                           t.outcome == "found_objects");
  EXPECT_TRUE(found_directly);
  r.paperLoop();
  r.catalogue.reset();
  FakeRobot paper_robot(r.scenario, r.constellation(), r.ids());
  EXPECT_EQ(r.run(paper_robot).outcome, RunOutcome::PredictionsExhausted);
}

// A c that no view can detect: the direct search covers what it can reach and ends, within the
// view limit, with surfaces_covered.
TEST(AsrLoop, DirectSearchEndsWhenTheSurfacesAreCovered) {
  LoopSetup r;
  for (auto& t : r.scenario.object_types)
    if (t.name == "c") t.size = Eigen::Vector3d::Constant(0.6);  // never wholly in a frustum
  r.params.max_views = 1000;
  FakeRobot robot(r.scenario, r.constellation(), r.ids());
  const RunReport report = r.run(robot);
  EXPECT_EQ(report.outcome, RunOutcome::SurfacesCovered);
  EXPECT_EQ(report.found.size(), 2u);
  EXPECT_LT(report.views.size(), 200u);
  EXPECT_GE(count(report, "found_view"), 3);
}

INSTANTIATE_TEST_SUITE_P(AsrLoop, UndetectableC, ::testing::Values("turned away", "too large"),
                         [](const auto& info) {
                           return std::string(info.param) == "turned away" ? "TurnedAway"
                                                                           : "TooLarge";
                         });

}  // namespace
}  // namespace asr::testing
