#include "core/evaluation/scene_presence.h"

#include <algorithm>
#include <stdexcept>

namespace asr::evaluation {

std::vector<ScenePresence> scenePresences(const std::vector<SceneResult>& scenes,
                                          const std::vector<std::string>& present_scenes,
                                          double required_confidence) {
  std::vector<ScenePresence> out;
  for (const SceneResult& s : scenes) {
    ScenePresence p;
    p.scene = s.name;
    p.present =
        std::find(present_scenes.begin(), present_scenes.end(), s.name) != present_scenes.end();
    if (s.presence) {
      if (!(*s.presence >= 0.0 && *s.presence <= 1.0))
        throw std::invalid_argument("scene " + s.name + ": presence " +
                                    std::to_string(*s.presence) + " is not in [0, 1]");
      p.predicted = *s.presence;
      p.from_strategy = true;
    } else {
      p.predicted = s.complete && s.confidence >= required_confidence ? 1.0 : 0.0;
    }
    out.push_back(std::move(p));
  }
  return out;
}

std::optional<double> brierScore(const std::vector<ScenePresence>& scenes) {
  if (scenes.empty()) return std::nullopt;
  double sum = 0.0;
  for (const ScenePresence& s : scenes) {
    const double error = s.predicted - (s.present ? 1.0 : 0.0);
    sum += error * error;
  }
  return sum / static_cast<double>(scenes.size());
}

}  // namespace asr::evaluation
