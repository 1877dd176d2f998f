#pragma once
// What a strategy answers when it stops (docs/strategies.md): the objects it found, with their
// estimated poses, and what it concluded about every scene.

#include <optional>
#include <string>
#include <vector>

#include "core/episode/robot_interface.h"
#include "core/episode/run_outcome.h"

namespace asr {

// What a strategy concluded about a scene: present (recognised completely at the required
// confidence), absent (its presence at most the run's absence probability), or undecided.
enum class SceneVerdict { Present, Absent, Undecided };
const char* toString(SceneVerdict verdict);  // "present" | "absent" | "undecided"

struct SceneAnswer {
  std::string name;       // the scene model's name
  double confidence = 0;  // of the best instance recognised, in [0, 1]
  bool complete = false;  // the best instance matched every object of the scene
  // The strategy's belief that the scene is present, in [0, 1]; nothing when it does not say.
  std::optional<double> presence;
  bool asked = true;  // in the episode's question (every scene unless the run asks for some)
  std::optional<SceneVerdict> verdict;  // nothing when the strategy does not say
};

struct Answer {
  RunOutcome reason = RunOutcome::PredictionsExhausted;  // why the strategy stopped
  std::vector<Detection> found;                          // every object it found, by its estimate
  std::vector<SceneAnswer> scenes;                       // one per scene model, in model order
};

// How a search that found every object it looks for ends: all_scenes_recognized when every scene
// of `scenes` is complete with at least `required_confidence`, all_objects_found otherwise. No
// outcome name claims more than the answer holds (docs/asr-loop.md, "Outcomes").
RunOutcome everythingFoundOutcome(const std::vector<SceneAnswer>& scenes,
                                  double required_confidence);

}  // namespace asr
