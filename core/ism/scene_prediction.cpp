#include "core/ism/scene_prediction.h"

#include <algorithm>
#include <memory>

#include "core/ism/exhaustive_predictor.h"
#include "core/ism/shortest_path_predictor.h"

namespace asr::ism {

std::vector<ScenePrediction> predictScenes(const SceneModelSet& models,
                                           const std::vector<SceneInstance>& instances,
                                           PredictorKind kind, int poses, std::mt19937_64& rng) {
  std::vector<ScenePrediction> out;
  for (int scene = 0; scene < static_cast<int>(models.scenes.size()); ++scene) {
    const auto best = std::find_if(instances.begin(), instances.end(),
                                   [&](const SceneInstance& s) { return s.scene == scene; });
    if (best == instances.end()) continue;
    std::unique_ptr<PosePredictor> p;
    if (kind == PredictorKind::Exhaustive)
      p = std::make_unique<ExhaustivePredictor>(models, scene, ExhaustiveParams{poses});
    else
      p = std::make_unique<ShortestPathPredictor>(models, scene, ShortestPathParams{poses});
    out.push_back({*best, p->predict(*best, rng)});
  }
  return out;
}

}  // namespace asr::ism
