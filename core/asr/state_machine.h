#pragma once
// The states, outcomes and transitions of the ASR decision-making system (paper Fig. 1 and
// Sec. VI-A/B; the original's SMACH machine, docs/original-system.md, Indirect search) as one
// explicit table. The top level runs OBJECT_DETECTION once, then SCENE_RECOGNITION ->
// POSE_PREDICTION -> OBJECT_SEARCH in a loop; OBJECT_SEARCH is the sub-machine NBV_SET_POINT_CLOUD
// -> NBV_CALCULATION -> MOVE_TO_VIEW -> OBJECT_DETECTION -> NBV_UPDATE_POINT_CLOUD. Past the paper,
// DIRECT_SEARCH -> MOVE_TO_VIEW -> OBJECT_DETECTION searches uncovered support surfaces when no
// prediction is left (core/asr/direct_search.h; off with state_machine.direct_search: false).
// The detection and move states of all machines share their names, as in the paper (and are
// counted together in run reports); their machine tells them apart. The diagram is in
// docs/asr-loop.md.

#include <array>
#include <optional>

#include "core/episode/run_report.h"

namespace asr {

enum class State {
  ObjectDetection,  // top level: detect every type at the start view
  SceneRecognition,
  PosePrediction,
  NbvSetPointCloud,  // OBJECT_SEARCH from here on
  NbvCalculation,
  MoveToView,
  SearchDetection,  // OBJECT_SEARCH's OBJECT_DETECTION: the NBV's object set at its view
  NbvUpdatePointCloud,
  DirectSearch,  // DIRECT_SEARCH from here on: the next view at surfaces no view has covered
  DirectMove,
  DirectDetection,  // DIRECT_SEARCH's OBJECT_DETECTION: every missing type
};

enum class Outcome {
  FoundObjects,  // detection found at least one object not found before
  NoObjectsFound,
  FoundScenes,             // some scene is still incomplete
  FoundAllObjects,         // every object of every scene is found
  FoundAllRequiredScenes,  // every scene has a complete instance with the required confidence
  Predicted,               // a scene instance gave a non-empty cloud of predicted poses
  NoPredictionsLeft,       // the buffer of incomplete instances is empty
  PointCloudSet,
  TooManyDeactivatedLines,  // stored views already looked along nearly every line of the cloud
  FoundNextBestView,
  ViewAlreadySearched,  // every type of the NBV was searched at a stored view close to it
  NoNbvFound,           // no view with utility sum >= min_utility_for_moving
  ViewLimit,
  TimeLimit,
  Reached,     // the robot stopped at (or near) the view
  MoveFailed,  // unreachable or aborted: the view is retired without a detection
  Updated,
  LinesExhausted,    // the current instance is discarded (lines or attempts used up)
  SearchDirectly,    // the buffer is empty, objects are missing and direct search is on
  FoundView,         // direct search chose a view at uncovered surfaces
  SurfacesCovered,   // no candidate view adds enough uncovered targets
  QuestionAnswered,  // every scene of the question is decided, some judged absent
};

inline constexpr int kStateCount = 11;
inline constexpr int kOutcomeCount = 22;

// Where a transition leads: another state, or the end of the run with a RunOutcome.
struct Target {
  bool terminal = false;
  State state = State::ObjectDetection;                  // when !terminal
  RunOutcome result = RunOutcome::PredictionsExhausted;  // when terminal
};

struct Transition {
  State from;
  Outcome outcome;
  Target to;
};

constexpr Target toState(State s) { return {false, s, RunOutcome::PredictionsExhausted}; }
constexpr Target stop(RunOutcome r) { return {true, State::ObjectDetection, r}; }

// Every (state, outcome) pair a state handler may return, and where it leads.
inline constexpr std::array<Transition, 33> kTransitions{{
    {State::ObjectDetection, Outcome::FoundObjects, toState(State::SceneRecognition)},
    {State::ObjectDetection, Outcome::NoObjectsFound, stop(RunOutcome::NothingDetected)},
    {State::ObjectDetection, Outcome::SearchDirectly, toState(State::DirectSearch)},

    {State::SceneRecognition, Outcome::FoundScenes, toState(State::PosePrediction)},
    {State::SceneRecognition, Outcome::FoundAllObjects, stop(RunOutcome::AllObjectsFound)},
    {State::SceneRecognition, Outcome::FoundAllRequiredScenes,
     stop(RunOutcome::AllScenesRecognized)},
    {State::SceneRecognition, Outcome::QuestionAnswered, stop(RunOutcome::QuestionAnswered)},

    {State::PosePrediction, Outcome::Predicted, toState(State::NbvSetPointCloud)},
    {State::PosePrediction, Outcome::NoPredictionsLeft, stop(RunOutcome::PredictionsExhausted)},
    {State::PosePrediction, Outcome::SearchDirectly, toState(State::DirectSearch)},

    {State::NbvSetPointCloud, Outcome::PointCloudSet, toState(State::NbvCalculation)},
    {State::NbvSetPointCloud, Outcome::TooManyDeactivatedLines, toState(State::PosePrediction)},

    {State::NbvCalculation, Outcome::FoundNextBestView, toState(State::MoveToView)},
    {State::NbvCalculation, Outcome::ViewAlreadySearched, toState(State::NbvUpdatePointCloud)},
    {State::NbvCalculation, Outcome::NoNbvFound, toState(State::PosePrediction)},
    {State::NbvCalculation, Outcome::ViewLimit, stop(RunOutcome::ViewLimit)},
    {State::NbvCalculation, Outcome::TimeLimit, stop(RunOutcome::TimeLimit)},
    {State::NbvCalculation, Outcome::QuestionAnswered, stop(RunOutcome::QuestionAnswered)},

    {State::MoveToView, Outcome::Reached, toState(State::SearchDetection)},
    {State::MoveToView, Outcome::MoveFailed, toState(State::NbvUpdatePointCloud)},

    {State::SearchDetection, Outcome::FoundObjects, toState(State::SceneRecognition)},
    {State::SearchDetection, Outcome::NoObjectsFound, toState(State::NbvUpdatePointCloud)},

    {State::NbvUpdatePointCloud, Outcome::Updated, toState(State::NbvCalculation)},
    {State::NbvUpdatePointCloud, Outcome::LinesExhausted, toState(State::PosePrediction)},

    {State::DirectSearch, Outcome::FoundView, toState(State::DirectMove)},
    {State::DirectSearch, Outcome::SurfacesCovered, stop(RunOutcome::SurfacesCovered)},
    {State::DirectSearch, Outcome::ViewLimit, stop(RunOutcome::ViewLimit)},
    {State::DirectSearch, Outcome::TimeLimit, stop(RunOutcome::TimeLimit)},
    {State::DirectSearch, Outcome::QuestionAnswered, stop(RunOutcome::QuestionAnswered)},

    {State::DirectMove, Outcome::Reached, toState(State::DirectDetection)},
    {State::DirectMove, Outcome::MoveFailed, toState(State::DirectSearch)},

    {State::DirectDetection, Outcome::FoundObjects, toState(State::SceneRecognition)},
    {State::DirectDetection, Outcome::NoObjectsFound, toState(State::DirectSearch)},
}};

// The target of (state, outcome), or nothing when the table has no such row.
std::optional<Target> transitionOf(State state, Outcome outcome);

// "OBJECT_DETECTION", "NBV_CALCULATION", ... (both detection states are "OBJECT_DETECTION").
const char* stateName(State state);
// "ASR" for the top level, "OBJECT_SEARCH" for the sub-machine.
const char* machineOf(State state);
// "found_objects", "no_nbv_found", ... (snake case, stable: used in log files).
const char* outcomeName(Outcome outcome);

}  // namespace asr
