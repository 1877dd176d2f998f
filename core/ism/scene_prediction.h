#pragma once
// Pose prediction for every scene recognised (paper Sec. V, `asr predict`, asr_sim's
// SceneModels.predict): for each scene's best instance, poses of its missing objects from the
// shortest-path or the exhaustive predictor.

#include <random>
#include <string>
#include <vector>

#include "core/ism/pose_predictor.h"
#include "core/ism/recognizer.h"

namespace asr::ism {

enum class PredictorKind { ShortestPath, Exhaustive };

struct ScenePrediction {
  SceneInstance instance;            // the best instance of the scene
  std::vector<PredictedPose> poses;  // predicted poses of its missing objects
};

// For each scene of `models` (in model order) with an instance among `instances` (by descending
// confidence, as Recognizer::recognize gives them), `poses` predictions per missing object of
// its best instance, every draw from `rng`.
std::vector<ScenePrediction> predictScenes(const SceneModelSet& models,
                                           const std::vector<SceneInstance>& instances,
                                           PredictorKind kind, int poses, std::mt19937_64& rng);

}  // namespace asr::ism
