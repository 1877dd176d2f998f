#include "sim/io/scenario/scenario_scene_models.h"

#include <stdexcept>

#include "core/ism/scene_demonstration.h"
#include "sim/io/ism/ism_sqlite.h"

namespace asr::sim {

ism::SceneModelSet learnScenarioSceneModels(const Scenario& scenario,
                                            const ism::LearningParams& params) {
  ism::SceneModelSet models;
  std::vector<ism::Demonstration> demos;
  for (const auto& d : scenario.scenes) {
    if (d.recording_path.empty()) {
      demos.push_back(ism::demonstrationFromScenario(d, models));
      continue;
    }
    bool found = false;
    for (auto& r : loadRecordings(d.recording_path, models.type_names, models.instance_ids))
      if (r.scene_name == d.recording_pattern) {
        r.scene_name = d.name;
        demos.push_back(std::move(r));
        found = true;
      }
    if (!found)
      throw std::invalid_argument(d.recording_path + ": no pattern '" + d.recording_pattern + "'");
  }
  for (const auto& d : demos) ism::addSceneModel(models, ism::learnSceneModel(d, params));
  models.demonstrations = std::move(demos);
  return models;
}

}  // namespace asr::sim
