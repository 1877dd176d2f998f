// The transition table itself: unique rows, every state reachable and able to continue, every
// terminal outcome of the ASR loop present, and every state and transition of the paper's Fig. 1.
#include <gtest/gtest.h>

#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "core/asr/state_machine.h"

namespace asr {
namespace {

TEST(StateMachine, RowsAreUnique) {
  std::set<std::pair<int, int>> keys;
  for (const auto& t : kTransitions)
    EXPECT_TRUE(keys.insert({static_cast<int>(t.from), static_cast<int>(t.outcome)}).second)
        << stateName(t.from) << " " << outcomeName(t.outcome);
}

TEST(StateMachine, EveryStateIsReachableAndHasAWayOut) {
  std::set<State> reached{State::ObjectDetection};
  bool grew = true;
  while (grew) {
    grew = false;
    for (const auto& t : kTransitions)
      if (reached.count(t.from) && !t.to.terminal && reached.insert(t.to.state).second) grew = true;
  }
  EXPECT_EQ(static_cast<int>(reached.size()), kStateCount);
  for (int s = 0; s < kStateCount; ++s) {
    int rows = 0;
    for (const auto& t : kTransitions) rows += static_cast<int>(t.from) == s;
    EXPECT_GE(rows, 2) << stateName(static_cast<State>(s));
  }
}

TEST(StateMachine, TerminalOutcomesAreTheDocumentedOnes) {
  std::set<RunOutcome> results;
  for (const auto& t : kTransitions)
    if (t.to.terminal) results.insert(t.to.result);
  EXPECT_EQ(results,
            (std::set<RunOutcome>{RunOutcome::AllScenesRecognized, RunOutcome::AllObjectsFound,
                                  RunOutcome::PredictionsExhausted, RunOutcome::ViewLimit,
                                  RunOutcome::TimeLimit, RunOutcome::NothingDetected,
                                  RunOutcome::SurfacesCovered, RunOutcome::QuestionAnswered}));
}

TEST(StateMachine, LooksUpTransitions) {
  const auto t = transitionOf(State::SearchDetection, Outcome::NoObjectsFound);
  ASSERT_TRUE(t.has_value());
  EXPECT_FALSE(t->terminal);
  EXPECT_EQ(t->state, State::NbvUpdatePointCloud);
  EXPECT_FALSE(transitionOf(State::MoveToView, Outcome::FoundScenes).has_value());
  const auto e = transitionOf(State::ObjectDetection, Outcome::NoObjectsFound);
  ASSERT_TRUE(e && e->terminal);
  EXPECT_EQ(e->result, RunOutcome::NothingDetected);
}

TEST(StateMachine, NamesFollowThePaper) {
  EXPECT_STREQ(stateName(State::ObjectDetection), "OBJECT_DETECTION");
  EXPECT_STREQ(stateName(State::SearchDetection), "OBJECT_DETECTION");
  EXPECT_STREQ(machineOf(State::ObjectDetection), "ASR");
  EXPECT_STREQ(machineOf(State::SearchDetection), "OBJECT_SEARCH");
  EXPECT_STREQ(stateName(State::NbvUpdatePointCloud), "NBV_UPDATE_POINT_CLOUD");
  std::set<std::string> outcomes;
  for (int o = 0; o < kOutcomeCount; ++o) outcomes.insert(outcomeName(static_cast<Outcome>(o)));
  EXPECT_EQ(static_cast<int>(outcomes.size()), kOutcomeCount);
  EXPECT_EQ(outcomes.count("unknown"), 0u);
}

// One edge of a state diagram by name: state, its machine, outcome, next state or run outcome.
using Edge = std::tuple<std::string, std::string, std::string, std::string>;

Edge edgeOf(const Transition& t) {
  return {stateName(t.from), machineOf(t.from), outcomeName(t.outcome),
          t.to.terminal ? outcomeName(t.to.result) : stateName(t.to.state)};
}

// The paper's Fig. 1 (2: the top level, 3: OBJECT_SEARCH), as Sec. VI-A/B describes it.
const std::vector<Edge> kFigureOne{
    // "ASR begins once an initial set of objects is detected in OBJECT DETECTION."
    {"OBJECT_DETECTION", "ASR", "found_objects", "SCENE_RECOGNITION"},
    // "In case all objects of all scenes are found, ASR stops" (found_all_objects in Fig. 1).
    {"SCENE_RECOGNITION", "ASR", "found_all_objects", "all_objects_found"},
    // Otherwise the incomplete instances are buffered and the best one predicts poses.
    {"SCENE_RECOGNITION", "ASR", "found_scenes", "POSE_PREDICTION"},
    // The poses go to OBJECT SEARCH, whose first substate is NBV SET POINT CLOUD.
    {"POSE_PREDICTION", "ASR", "predicted", "NBV_SET_POINT_CLOUD"},
    // "We exhaustively process all scene instances in the buffer ... until ... ASR is aborted."
    {"POSE_PREDICTION", "ASR", "no_predictions_left", "predictions_exhausted"},
    {"NBV_SET_POINT_CLOUD", "OBJECT_SEARCH", "point_cloud_set", "NBV_CALCULATION"},
    // "In case a NBV ... is found, [its] configuration ... is transmitted to ... MOVE TO VIEW."
    {"NBV_CALCULATION", "OBJECT_SEARCH", "found_next_best_view", "MOVE_TO_VIEW"},
    // "Once navigation has stopped ..., a transition to OBJECT DETECTION is triggered."
    {"MOVE_TO_VIEW", "OBJECT_SEARCH", "reached", "OBJECT_DETECTION"},
    // "If at least one object is found, OBJECT SEARCH is left ... in SCENE RECOGNITION."
    {"OBJECT_DETECTION", "OBJECT_SEARCH", "found_objects", "SCENE_RECOGNITION"},
    // "Otherwise ... NBV UPDATE POINT CLOUD triggers updateSet(V_C)", and the search goes on ...
    {"OBJECT_DETECTION", "OBJECT_SEARCH", "no_objects_found", "NBV_UPDATE_POINT_CLOUD"},
    {"NBV_UPDATE_POINT_CLOUD", "OBJECT_SEARCH", "updated", "NBV_CALCULATION"},
    // ... until the remaining lines fall below a threshold: the instance is discarded.
    {"NBV_UPDATE_POINT_CLOUD", "OBJECT_SEARCH", "lines_exhausted", "POSE_PREDICTION"},
};

// Our rows beyond the figure (docs/asr-loop.md, "The state machine").
const std::vector<Edge> kAdded{
    {"OBJECT_DETECTION", "ASR", "no_objects_found", "nothing_detected"},
    {"SCENE_RECOGNITION", "ASR", "found_all_required_scenes", "all_scenes_recognized"},
    {"NBV_SET_POINT_CLOUD", "OBJECT_SEARCH", "too_many_deactivated_lines", "POSE_PREDICTION"},
    {"NBV_CALCULATION", "OBJECT_SEARCH", "view_already_searched", "NBV_UPDATE_POINT_CLOUD"},
    {"NBV_CALCULATION", "OBJECT_SEARCH", "no_nbv_found", "POSE_PREDICTION"},
    {"NBV_CALCULATION", "OBJECT_SEARCH", "view_limit", "view_limit"},
    {"NBV_CALCULATION", "OBJECT_SEARCH", "time_limit", "time_limit"},
    {"MOVE_TO_VIEW", "OBJECT_SEARCH", "move_failed", "NBV_UPDATE_POINT_CLOUD"},
    // The direct search when no prediction is left (state_machine.direct_search).
    {"POSE_PREDICTION", "ASR", "search_directly", "DIRECT_SEARCH"},
    {"DIRECT_SEARCH", "DIRECT_SEARCH", "found_view", "MOVE_TO_VIEW"},
    {"DIRECT_SEARCH", "DIRECT_SEARCH", "surfaces_covered", "surfaces_covered"},
    {"DIRECT_SEARCH", "DIRECT_SEARCH", "view_limit", "view_limit"},
    {"DIRECT_SEARCH", "DIRECT_SEARCH", "time_limit", "time_limit"},
    {"MOVE_TO_VIEW", "DIRECT_SEARCH", "reached", "OBJECT_DETECTION"},
    {"MOVE_TO_VIEW", "DIRECT_SEARCH", "move_failed", "DIRECT_SEARCH"},
    {"OBJECT_DETECTION", "DIRECT_SEARCH", "found_objects", "SCENE_RECOGNITION"},
    {"OBJECT_DETECTION", "DIRECT_SEARCH", "no_objects_found", "DIRECT_SEARCH"},
    // A start that sees nothing searches directly; a question answered ends the run.
    {"OBJECT_DETECTION", "ASR", "search_directly", "DIRECT_SEARCH"},
    {"SCENE_RECOGNITION", "ASR", "question_answered", "question_answered"},
    {"NBV_CALCULATION", "OBJECT_SEARCH", "question_answered", "question_answered"},
    {"DIRECT_SEARCH", "DIRECT_SEARCH", "question_answered", "question_answered"},
};

TEST(StateMachine, HoldsEveryStateAndTransitionOfThePapersFigureOne) {
  std::set<Edge> table;
  std::set<std::pair<std::string, std::string>> states;  // (name, machine)
  for (const auto& t : kTransitions) {
    table.insert(edgeOf(t));
    states.insert({stateName(t.from), machineOf(t.from)});
  }
  for (const Edge& e : kFigureOne)
    EXPECT_TRUE(table.count(e)) << std::get<0>(e) << " (" << std::get<1>(e) << ") --"
                                << std::get<2>(e) << "--> " << std::get<3>(e);
  // The figure's states: the top level's three and OBJECT_SEARCH's five.
  const std::set<std::pair<std::string, std::string>> figure_states{
      {"OBJECT_DETECTION", "ASR"},
      {"SCENE_RECOGNITION", "ASR"},
      {"POSE_PREDICTION", "ASR"},
      {"NBV_SET_POINT_CLOUD", "OBJECT_SEARCH"},
      {"NBV_CALCULATION", "OBJECT_SEARCH"},
      {"MOVE_TO_VIEW", "OBJECT_SEARCH"},
      {"OBJECT_DETECTION", "OBJECT_SEARCH"},
      {"NBV_UPDATE_POINT_CLOUD", "OBJECT_SEARCH"}};
  // Beyond the figure, the direct search's three.
  std::set<std::pair<std::string, std::string>> all_states = figure_states;
  all_states.insert({{"DIRECT_SEARCH", "DIRECT_SEARCH"},
                     {"MOVE_TO_VIEW", "DIRECT_SEARCH"},
                     {"OBJECT_DETECTION", "DIRECT_SEARCH"}});
  EXPECT_EQ(states, all_states);
  // Every other row is one of the documented additions.
  std::set<Edge> expected(kFigureOne.begin(), kFigureOne.end());
  expected.insert(kAdded.begin(), kAdded.end());
  EXPECT_EQ(table, expected);
}

}  // namespace
}  // namespace asr
