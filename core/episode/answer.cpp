#include "core/episode/answer.h"

#include <algorithm>

namespace asr {

RunOutcome everythingFoundOutcome(const std::vector<SceneAnswer>& scenes,
                                  double required_confidence) {
  const bool all = std::all_of(scenes.begin(), scenes.end(), [&](const SceneAnswer& s) {
    return s.complete && s.confidence >= required_confidence;
  });
  return all ? RunOutcome::AllScenesRecognized : RunOutcome::AllObjectsFound;
}

}  // namespace asr
