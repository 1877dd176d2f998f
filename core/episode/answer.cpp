#include "core/episode/answer.h"

#include <algorithm>

namespace asr {

const char* toString(SceneVerdict verdict) {
  switch (verdict) {
    case SceneVerdict::Present:
      return "present";
    case SceneVerdict::Absent:
      return "absent";
    case SceneVerdict::Undecided:
      return "undecided";
  }
  return "undecided";  // unreachable for valid enumerators
}

RunOutcome everythingFoundOutcome(const std::vector<SceneAnswer>& scenes,
                                  double required_confidence) {
  const bool all = std::all_of(scenes.begin(), scenes.end(), [&](const SceneAnswer& s) {
    return s.complete && s.confidence >= required_confidence;
  });
  return all ? RunOutcome::AllScenesRecognized : RunOutcome::AllObjectsFound;
}

}  // namespace asr
