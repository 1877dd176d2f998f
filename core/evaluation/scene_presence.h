#pragma once
// Every scene of one run scored as present or absent (docs/evaluation.md, "Scene presence"): the
// truth is the constellation's present scenes (Constellation::present_scenes), the prediction p
// the strategy's belief (SceneAnswer::presence) or, when it gives none, its hard answer: 1 for a
// scene recognised completely with at least the required confidence, 0 otherwise. The run
// decides a scene present when p >= kPresenceThreshold.

#include <optional>
#include <string>
#include <vector>

#include "core/episode/run_report.h"

namespace asr::evaluation {

inline constexpr double kPresenceThreshold = 0.5;

struct ScenePresence {
  std::string scene;
  bool present = false;        // the truth
  double predicted = 0.0;      // p, in [0, 1]
  bool from_strategy = false;  // p is the strategy's belief, not the hard answer

  bool decidedPresent() const { return predicted >= kPresenceThreshold; }
  bool right() const { return decidedPresent() == present; }
};

// One entry per scene of `scenes` (the run's, one per scene model, in model order), true where
// its name is in `present_scenes`. Throws std::invalid_argument for a belief outside [0, 1] (NaN
// included): a strategy's bug, which no score should hide.
std::vector<ScenePresence> scenePresences(const std::vector<SceneResult>& scenes,
                                          const std::vector<std::string>& present_scenes,
                                          double required_confidence);

// The Brier score of a run: the mean over its scenes of (p - truth)^2, truth 1 or 0; 0 is
// perfect, 1 every scene called with certainty and wrongly. Nothing for no scenes.
std::optional<double> brierScore(const std::vector<ScenePresence>& scenes);

}  // namespace asr::evaluation
