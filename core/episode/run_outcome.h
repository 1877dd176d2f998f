#pragma once
// How an episode ended (docs/asr-loop.md, "Outcomes"): the strategy's reason to stop, or the
// budget.

namespace asr {

// The closed set of terminal outcomes (docs/asr-loop.md).
enum class RunOutcome {
  AllScenesRecognized,   // every scene has a complete instance with the required confidence
  AllObjectsFound,       // every object of every scene was found, but not every scene recognised
  PredictionsExhausted,  // no scene instance left whose predictions could be searched
  ViewLimit,             // state_machine.max_views views reached
  TimeLimit,             // state_machine.time_limit_s of simulated time reached
  NothingDetected,       // the first detection at the start found nothing
  ViewsExhausted,        // uninformed search: every view of its tour was visited
  SurfacesCovered,       // ASR's direct search: no view adds enough uncovered surface targets
  QuestionAnswered,      // every scene of the question decided, some of them judged absent
};

// "all_scenes_recognized", "predictions_exhausted", ... (snake case, stable: used in files).
const char* outcomeName(RunOutcome outcome);

}  // namespace asr
