#include "core/episode/score.h"

#include <algorithm>

namespace asr {

Score scoreAnswer(const Answer& answer, const GroundTruth& truth) {
  Score score;
  score.objects_total = static_cast<int>(truth.objects.size());
  for (const Detection& d : answer.found) {
    const auto same = [&](const Detection& t) { return t.object == d.object; };
    const auto it = std::find_if(truth.objects.begin(), truth.objects.end(), same);
    if (it == truth.objects.end())
      ++score.objects_false;
    else if ((it->X_WO.translation() - d.X_WO.translation()).norm() <= kScoreDistance)
      ++score.objects_found;
    else
      ++score.objects_misplaced;
  }
  for (const SceneAnswer& s : answer.scenes) score.scenes_complete += s.complete;
  return score;
}

}  // namespace asr
