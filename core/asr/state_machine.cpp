#include "core/asr/state_machine.h"

namespace asr {

std::optional<Target> transitionOf(State state, Outcome outcome) {
  for (const Transition& t : kTransitions)
    if (t.from == state && t.outcome == outcome) return t.to;
  return std::nullopt;
}

const char* stateName(State state) {
  switch (state) {
    case State::ObjectDetection:
      return "OBJECT_DETECTION";
    case State::SceneRecognition:
      return "SCENE_RECOGNITION";
    case State::PosePrediction:
      return "POSE_PREDICTION";
    case State::NbvSetPointCloud:
      return "NBV_SET_POINT_CLOUD";
    case State::NbvCalculation:
      return "NBV_CALCULATION";
    case State::MoveToView:
      return "MOVE_TO_VIEW";
    case State::SearchDetection:
      return "OBJECT_DETECTION";
    case State::NbvUpdatePointCloud:
      return "NBV_UPDATE_POINT_CLOUD";
    case State::DirectSearch:
      return "DIRECT_SEARCH";
    case State::DirectMove:
      return "MOVE_TO_VIEW";
    case State::DirectDetection:
      return "OBJECT_DETECTION";
  }
  return "UNKNOWN";
}

const char* machineOf(State state) {
  switch (state) {
    case State::ObjectDetection:
    case State::SceneRecognition:
    case State::PosePrediction:
      return "ASR";
    case State::NbvSetPointCloud:
    case State::NbvCalculation:
    case State::MoveToView:
    case State::SearchDetection:
    case State::NbvUpdatePointCloud:
      return "OBJECT_SEARCH";
    case State::DirectSearch:
    case State::DirectMove:
    case State::DirectDetection:
      return "DIRECT_SEARCH";
  }
  return "UNKNOWN";
}

const char* outcomeName(Outcome outcome) {
  switch (outcome) {
    case Outcome::FoundObjects:
      return "found_objects";
    case Outcome::NoObjectsFound:
      return "no_objects_found";
    case Outcome::FoundScenes:
      return "found_scenes";
    case Outcome::FoundAllObjects:
      return "found_all_objects";
    case Outcome::FoundAllRequiredScenes:
      return "found_all_required_scenes";
    case Outcome::Predicted:
      return "predicted";
    case Outcome::NoPredictionsLeft:
      return "no_predictions_left";
    case Outcome::PointCloudSet:
      return "point_cloud_set";
    case Outcome::TooManyDeactivatedLines:
      return "too_many_deactivated_lines";
    case Outcome::FoundNextBestView:
      return "found_next_best_view";
    case Outcome::ViewAlreadySearched:
      return "view_already_searched";
    case Outcome::NoNbvFound:
      return "no_nbv_found";
    case Outcome::ViewLimit:
      return "view_limit";
    case Outcome::TimeLimit:
      return "time_limit";
    case Outcome::Reached:
      return "reached";
    case Outcome::MoveFailed:
      return "move_failed";
    case Outcome::Updated:
      return "updated";
    case Outcome::LinesExhausted:
      return "lines_exhausted";
    case Outcome::SearchDirectly:
      return "search_directly";
    case Outcome::FoundView:
      return "found_view";
    case Outcome::SurfacesCovered:
      return "surfaces_covered";
    case Outcome::QuestionAnswered:
      return "question_answered";
  }
  return "unknown";
}

}  // namespace asr
