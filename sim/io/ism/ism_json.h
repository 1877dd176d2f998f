#pragma once
// JSON output of `asr recognize` and `asr predict` (docs/scene-models.md, "Command line").

#include <optional>
#include <string>
#include <vector>

#include "core/ism/pose_predictor.h"
#include "core/ism/recognizer.h"
#include "core/ism/scene_prediction.h"

namespace asr::sim {

struct CallTiming {
  double median_ms = 0;  // recognition alone, model loading excluded
  int calls = 0;
};

// {"instances": [{"scene", "confidence", "reference_pose", "matched", "missing"}], "timing"?}
std::string recognitionJson(const ism::SceneModelSet& models,
                            const std::vector<ism::SceneInstance>& instances,
                            const std::optional<CallTiming>& timing);

// {"predictions": [{"scene", "confidence", "reference_pose", "missing", "poses": [...]}]}
std::string predictionJson(const ism::SceneModelSet& models,
                           const std::vector<ism::ScenePrediction>& predictions);

}  // namespace asr::sim
