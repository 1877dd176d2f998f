#include "core/episode/run_outcome.h"

namespace asr {

const char* outcomeName(RunOutcome outcome) {
  switch (outcome) {
    case RunOutcome::AllScenesRecognized:
      return "all_scenes_recognized";
    case RunOutcome::AllObjectsFound:
      return "all_objects_found";
    case RunOutcome::PredictionsExhausted:
      return "predictions_exhausted";
    case RunOutcome::ViewLimit:
      return "view_limit";
    case RunOutcome::TimeLimit:
      return "time_limit";
    case RunOutcome::NothingDetected:
      return "nothing_detected";
    case RunOutcome::ViewsExhausted:
      return "views_exhausted";
    case RunOutcome::SurfacesCovered:
      return "surfaces_covered";
    case RunOutcome::QuestionAnswered:
      return "question_answered";
  }
  return "unknown";
}

}  // namespace asr
